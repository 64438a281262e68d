"""The walls of an OpenFOAM case (its patches of type wall: bed, valley sides, ...), drawn
under the free surface by bin/renderSurfaceCracks and shown by bin/paraviewView.py.

    from caseWalls import wall_patches, read_walls
    wall_patches(case)     # ["bed", "sides"]: names of the wall patches, boundary file order
    read_walls(case)       # their faces as one vtkPolyData (VTK's OpenFOAM reader), or None

The patch types come from <case>/constant/polyMesh/boundary (a patch is a wall if its type
is wall, or wall is in its inGroups). A case without that file has no walls (None, []);
a boundary file that cannot be read is a WallsError naming it.
"""
import os
import re


class WallsError(Exception):
    pass


def boundary_file(case):
    return os.path.join(case, "constant", "polyMesh", "boundary")


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def wall_patches(case):
    path = boundary_file(case)
    if not os.path.isfile(path):
        return []
    try:
        with open(path, errors="replace") as stream:
            text = _strip_comments(stream.read())
    except OSError as err:
        raise WallsError(f"cannot read {path}: {err.strerror}")
    body = re.sub(r"FoamFile\s*\{[^}]*\}", " ", text, count=1)
    entries = re.findall(r"([A-Za-z_][\w.:\-]*)\s*\{([^{}]*)\}", body)
    if not entries:
        raise WallsError(f"{path}: no patches")
    walls = []
    for name, content in entries:
        kind = re.search(r"\btype\s+(\w+)\s*;", content)
        if kind is None:
            raise WallsError(f"{path}: patch {name} has no type")
        groups = re.search(r"\binGroups\s+[^;]*\(([^)]*)\)", content)
        if kind.group(1) == "wall" or (groups and "wall" in groups.group(1).split()):
            walls.append(name)
    return walls


def read_walls(case):
    """The wall patches' faces (static mesh: constant/polyMesh) as one vtkPolyData."""
    import vtk
    names = wall_patches(case)
    if not names:
        return None
    reader = vtk.vtkOpenFOAMReader()
    reader.SetFileName(os.path.join(case, "walls.foam"))    # names the case folder only
    reader.CreateCellToPointOff()
    reader.ReadZonesOff()
    reader.UpdateInformation()
    reader.DisableAllCellArrays()
    reader.DisableAllPointArrays()
    reader.DisableAllLagrangianArrays()
    available = [reader.GetPatchArrayName(i) for i in range(reader.GetNumberOfPatchArrays())]
    for name in available:
        reader.SetPatchArrayStatus(name, 0)
    found = []
    for name in names:
        # VTK 9.1 names a patch "patch/<name>", older versions "<name>"
        for candidate in (f"patch/{name}", name):
            if candidate in available:
                reader.SetPatchArrayStatus(candidate, 1)
                found.append(name)
                break
    if not found:
        raise WallsError(f"{boundary_file(case)}: VTK's OpenFOAM reader finds none of the wall patches "
                         f"{' '.join(names)}")
    reader.Update()
    merged = vtk.vtkAppendPolyData()
    surfaces = []
    iterator = reader.GetOutput().NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        block = iterator.GetCurrentDataObject()
        if block is not None and block.GetNumberOfCells() > 0:
            geometry = vtk.vtkGeometryFilter()
            geometry.SetInputData(block)
            geometry.Update()
            surfaces.append(geometry.GetOutput())
            merged.AddInputData(surfaces[-1])
        iterator.GoToNextItem()
    if not surfaces:
        raise WallsError(f"{boundary_file(case)}: the wall patches {' '.join(found)} have no faces")
    merged.Update()
    walls = vtk.vtkPolyData()
    walls.ShallowCopy(merged.GetOutput())
    return walls
