"""Write a surfaceCracks fixture: a wavy height-field surface with straight cracks.

    fixture.py DIR [-nx 80] [-ny 40] [-times 0.5,1,1.5] [-emptyTimes 0.5] [-noCracksFileTimes 1]
                   [-cracks 1] [-drift 0] [-walls 0] [-crackWidth 0]

DIR/postProcessing/surfaceCracks/ gets <time>/surface.vtp, <time>/cracks.vtp and the two
.series files in the layout of issue 8. The surface is z = 0.03 sin(2 pi x) cos(pi y) on
[0,2]x[0,1] (nx x ny quads, two triangles each). Crack k (k < -cracks) runs along y = y_k
(0.5, then 0.25, 0.75, ...), centred at x = 1, with half length 0.5 + 0.25 i in frame i
(capped at 1, the full width), sampled on the surface; one line cell per edge. Point
crackDistance is the 3D distance to the nearest crack edge (a large value with no cracks).
-drift DX moves
frame i (surface and cracks) by i DX along x.
-walls 1: DIR/constant/polyMesh is one hex cell x in [-0.5, 2.5], y in [-0.25, 1.25],
z in [-0.3, 0.7] around the surface, with wall patches bed (z = -0.3), front (y = -0.25),
back (y = 1.25) and ends (x = -0.5, 2.5) and a patch atmosphere (z = 0.7, not a wall).
-crackWidth W: the cracks carry a cell array crackWidth = W [m] (and a point array
crackWidth = W too with -crackWidth pW).
-emptyTimes: the surface has no cells there (and no cracks); -noCracksFileTimes: no
cracks.vtp there (and no entry in cracks.vtp.series). Prints one line per frame:
"time cells crackCells halfLength".
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../bin"))
from surfaceCracksSeries import write_series  # noqa: E402

AMPLITUDE = 0.03
NO_CRACK_DISTANCE = 1e3


def height(x, y):
    return AMPLITUDE * np.sin(2 * np.pi * x) * np.cos(np.pi * y)


def array(values, name):
    data = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    data.SetName(name)
    return data


def cell_array(connectivity, points_per_cell):
    count = len(connectivity) // points_per_cell
    offsets = np.arange(0, (count + 1) * points_per_cell, points_per_cell, dtype=np.int64)
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_to_vtkIdTypeArray(np.asarray(connectivity, dtype=np.int64), deep=1))
    return cells


def write(polydata, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()    # inline arrays: ParaView 5.11's reader on Debian 12 cannot parse appended ones
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    if not writer.Write():
        sys.exit(f"fixture: cannot write {path}")


def crack_lines(count, half_length, samples_per_metre=40):
    """[(points (n,3), crack id)] of the straight cracks."""
    lines = []
    for k in range(count):
        y = 0.5 if k == 0 else (0.5 - 0.25 * ((k + 1) // 2) if k % 2 else 0.5 + 0.25 * (k // 2))
        n = max(2, int(round(2 * half_length * samples_per_metre)) + 1)
        x = np.linspace(1 - half_length, 1 + half_length, n)
        yy = np.full(n, y)
        lines.append((np.column_stack([x, yy, height(x, yy)]), k))
    return lines


def distance_to_segments(points, a, b):
    """Distance of each point to the nearest segment a_j b_j."""
    best = np.full(len(points), np.inf)
    for start, end in zip(a, b):
        d = end - start
        t = np.clip(((points - start) @ d) / (d @ d), 0, 1)
        nearest = start + t[:, None] * d
        best = np.minimum(best, np.linalg.norm(points - nearest, axis=1))
    return best


def surface(nx, ny, lines):
    x, y = np.meshgrid(np.linspace(0, 2, nx + 1), np.linspace(0, 1, ny + 1))
    x, y = x.ravel(), y.ravel()
    points = np.column_stack([x, y, height(x, y)])
    index = np.arange((nx + 1) * (ny + 1)).reshape(ny + 1, nx + 1)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, 1:].ravel(), index[1:, :-1].ravel()
    triangles = np.column_stack([a, b, c, a, c, d]).reshape(-1, 3)   # counter-clockwise from +z
    mesh = vtk.vtkPolyData()
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points, deep=1))
    mesh.SetPoints(vtk_points)
    mesh.SetPolys(cell_array(triangles.ravel(), 3))
    if lines:
        starts = np.vstack([p[:-1] for p, _ in lines])
        ends = np.vstack([p[1:] for p, _ in lines])
        distance = distance_to_segments(points, starts, ends)
        tips = np.vstack([p[[0, -1]] for p, _ in lines])
        tip = (distance_to_segments(points, tips, tips + 1e-12) < 0.75 * 2 / nx).astype(np.int32)
    else:
        distance = np.full(len(points), NO_CRACK_DISTANCE)
        tip = np.zeros(len(points), dtype=np.int32)
    velocity = np.column_stack([0.1 + 0 * x, 0.02 * y, -points[:, 2]])
    mesh.GetPointData().AddArray(array(velocity, "U"))
    mesh.GetPointData().AddArray(array(distance, "crackDistance"))
    mesh.GetPointData().AddArray(array(tip, "crackTip"))
    centre_y = points[triangles, 1].mean(axis=1)
    stress = np.zeros((len(triangles), 6))
    stress[:, 0] = 1 - centre_y          # xx
    stress[:, 3] = 0.5                   # yy
    mesh.GetCellData().AddArray(array(stress, "stress"))
    return mesh


def empty_surface():
    mesh = vtk.vtkPolyData()
    mesh.SetPoints(vtk.vtkPoints())
    mesh.SetPolys(vtk.vtkCellArray())
    for name, components in (("U", 3), ("crackDistance", 1), ("crackTip", 1)):
        data = vtk.vtkDoubleArray() if name != "crackTip" else vtk.vtkIntArray()
        data.SetName(name)
        data.SetNumberOfComponents(components)
        mesh.GetPointData().AddArray(data)
    stress = vtk.vtkDoubleArray()
    stress.SetName("stress")
    stress.SetNumberOfComponents(6)
    mesh.GetCellData().AddArray(stress)
    return mesh


def cracks(lines):
    points, connectivity, crack_id, crack_length = [], [], [], []
    offset = 0
    for line, k in lines:
        length = float(np.linalg.norm(np.diff(line, axis=0), axis=1).sum())
        for i in range(len(line) - 1):
            connectivity += [offset + i, offset + i + 1]
            crack_id.append(k)
            crack_length.append(length)
        points.append(line)
        offset += len(line)
    mesh = vtk.vtkPolyData()
    vtk_points = vtk.vtkPoints()
    all_points = np.vstack(points) if points else np.zeros((0, 3))
    vtk_points.SetData(numpy_to_vtk(all_points, deep=1))
    mesh.SetPoints(vtk_points)
    mesh.SetLines(cell_array(np.asarray(connectivity, dtype=np.int64), 2))
    mesh.GetPointData().AddArray(array(np.column_stack([0.1 + 0 * all_points[:, 0],
                                                         0 * all_points[:, 0],
                                                         -all_points[:, 2]]), "U"))
    mesh.GetCellData().AddArray(array(np.asarray(crack_id, dtype=np.int32), "crackId"))
    mesh.GetCellData().AddArray(array(np.asarray(crack_length, dtype=np.float64), "crackLength"))
    return mesh


WALL_BOX = (-0.5, 2.5, -0.25, 1.25, -0.3, 0.7)
FOAM_HEADER = """FoamFile
{{
    version 2.0;
    format ascii;
    class {cls};
    location "constant/polyMesh";
    object {obj};
}}
"""


def write_poly_mesh(root):
    """One hex cell, its faces in the order of the boundary patches below."""
    x0, x1, y0, y1, z0, z1 = WALL_BOX
    points = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
              (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    patches = [("bed", "wall", [(0, 3, 2, 1)]), ("front", "wall", [(0, 1, 5, 4)]),
               ("back", "wall", [(3, 7, 6, 2)]), ("ends", "wall", [(0, 4, 7, 3), (1, 2, 6, 5)]),
               ("atmosphere", "patch", [(4, 5, 6, 7)])]
    faces = [f for _, _, fs in patches for f in fs]
    mesh = os.path.join(root, "constant", "polyMesh")
    os.makedirs(mesh, exist_ok=True)
    os.makedirs(os.path.join(root, "system"), exist_ok=True)

    def write_file(name, cls, body):
        with open(os.path.join(mesh, name), "w") as stream:
            stream.write(FOAM_HEADER.format(cls=cls, obj=name) + body)
    write_file("points", "vectorField",
               f"{len(points)}\n(\n" + "".join(f"({x:g} {y:g} {z:g})\n" for x, y, z in points) + ")\n")
    write_file("faces", "faceList",
               f"{len(faces)}\n(\n" + "".join(f"4({' '.join(map(str, f))})\n" for f in faces) + ")\n")
    write_file("owner", "labelList", f"{len(faces)}\n(\n" + "0\n" * len(faces) + ")\n")
    write_file("neighbour", "labelList", "0\n(\n)\n")
    start, entries = 0, []
    for name, kind, fs in patches:
        entries.append(f"    {name}\n    {{\n        type {kind};\n"
                       + ("        inGroups 1(wall);\n" if kind == "wall" else "")
                       + f"        nFaces {len(fs)};\n        startFace {start};\n    }}\n")
        start += len(fs)
    write_file("boundary", "polyBoundaryMesh", f"{len(patches)}\n(\n" + "".join(entries) + ")\n")
    with open(os.path.join(root, "system", "controlDict"), "w") as stream:
        stream.write(FOAM_HEADER.format(cls="dictionary", obj="controlDict").replace('"constant/polyMesh"', "system")
                     + "application rigidPlasticInterFoam;\nstartTime 0;\nendTime 1;\ndeltaT 1;\n"
                       "writeControl timeStep;\nwriteInterval 1;\n")


def add_crack_width(crack_mesh, width, on_points):
    count = crack_mesh.GetNumberOfPoints() if on_points else crack_mesh.GetNumberOfCells()
    data = crack_mesh.GetPointData() if on_points else crack_mesh.GetCellData()
    data.AddArray(array(np.full(count, width, dtype=np.float64), "crackWidth"))


def moved(polydata, dx):
    transform = vtk.vtkTransform()
    transform.Translate(dx, 0, 0)
    mover = vtk.vtkTransformPolyDataFilter()
    mover.SetTransform(transform)
    mover.SetInputData(polydata)
    mover.Update()
    return mover.GetOutput()


def time_name(time):
    return f"{time:g}"


def main(argv):
    if not argv:
        sys.exit(__doc__)
    options = {"-nx": "80", "-ny": "40", "-times": "0.5,1,1.5", "-emptyTimes": "",
               "-noCracksFileTimes": "", "-cracks": "1", "-drift": "0", "-walls": "0",
               "-crackWidth": "0"}
    root, rest = argv[0], argv[1:]
    while rest:
        if rest[0] not in options or len(rest) < 2:
            sys.exit(f"fixture: bad option {rest[0]}")
        options[rest[0]] = rest[1]
        rest = rest[2:]
    times = [float(t) for t in options["-times"].split(",")]
    empty = {float(t) for t in options["-emptyTimes"].split(",") if t}
    no_file = {float(t) for t in options["-noCracksFileTimes"].split(",") if t}
    out = os.path.join(root, "postProcessing", "surfaceCracks")
    os.makedirs(out, exist_ok=True)
    if options["-walls"] != "0":
        write_poly_mesh(root)
    width_on_points = options["-crackWidth"].startswith("p")
    crack_width = float(options["-crackWidth"].lstrip("p"))
    surfaces, crack_files = [], []
    for frame, time in enumerate(times):
        name = time_name(time)
        os.makedirs(os.path.join(out, name), exist_ok=True)
        half_length = min(1.0, 0.5 + 0.25 * frame)
        lines = [] if time in empty else crack_lines(int(options["-cracks"]), half_length)
        mesh = empty_surface() if time in empty else surface(int(options["-nx"]), int(options["-ny"]), lines)
        crack_mesh = cracks(lines)
        if crack_width > 0:
            add_crack_width(crack_mesh, crack_width, width_on_points)
        shift = frame * float(options["-drift"])
        if shift:
            mesh, crack_mesh = moved(mesh, shift), moved(crack_mesh, shift)
        write(mesh, os.path.join(out, name, "surface.vtp"))
        if time not in no_file:
            write(crack_mesh, os.path.join(out, name, "cracks.vtp"))
        surfaces.append((time, f"{name}/surface.vtp"))
        if time not in no_file:
            crack_files.append((time, f"{name}/cracks.vtp"))
        print(f"{time:g} {mesh.GetNumberOfCells()} {crack_mesh.GetNumberOfCells() if time not in no_file else 0}"
              f" {half_length if lines else 0:g}")
    write_series(os.path.join(out, "surface.vtp.series"), surfaces)
    write_series(os.path.join(out, "cracks.vtp.series"), crack_files)


if __name__ == "__main__":
    main(sys.argv[1:])
