"""Check a postProcessing/surfaceCracks folder against the format of issue 8.

    checkSeries.py DIR [-expect T:SURFACE_CELLS:CRACK_CELLS,...]

Reads DIR/surface.vtp.series and DIR/cracks.vtp.series as ParaView's file-series reader does
(JSON, "file-series-version" "1.0", "files" [{name, time}], names relative to DIR) and every
listed file with vtkXMLPolyDataReader; shares no code with the writers or the renderer.
- series: times strictly increasing, each name <time name>/surface.vtp (cracks.vtp) whose
  folder is an OpenFOAM time name equal to the time; every listed file exists and reads;
  every cracks time is a surface time;
- surface.vtp: Polys only, all triangles, indices in range; point data U (3), crackDistance (1),
  crackTip (1); cell data stress (6); finite values;
- cracks.vtp: Lines only, 2 points each; point data U (3); cell data crackId, crackLength (1);
  crackLength is the total length of the edges with that crackId (1e-6 relative);
- with crack edges: crackDistance at each surface vertex equals its distance to the nearest
  crack edge (within 1e-6 of the bounds' diagonal);
- -expect: the list of times and the cell counts per time.
Prints one line per time; exit 1 with the reasons when a check fails.
"""
import json
import math
import os
import sys
from collections import defaultdict

import vtk

problems = []


def problem(message):
    problems.append(message)


def read_series(path):
    try:
        data = json.load(open(path))
    except (OSError, ValueError) as err:
        problem(f"{path}: {err}")
        return []
    if data.get("file-series-version") != "1.0" or not isinstance(data.get("files"), list):
        problem(f"{path}: not a file-series-version 1.0 file with a files list")
        return []
    entries = []
    for entry in data["files"]:
        name, time = entry.get("name"), entry.get("time")
        if not isinstance(name, str) or not isinstance(time, (int, float)):
            problem(f"{path}: entry {entry} lacks name or numeric time")
            continue
        entries.append((float(time), name))
    times = [t for t, _ in entries]
    if any(b <= a for a, b in zip(times, times[1:])):
        problem(f"{path}: times not strictly increasing: {times}")
    return entries


def check_name(series, time, name, leaf):
    folder, _, file = name.rpartition("/")
    try:
        ok = file == leaf and "/" not in folder and math.isclose(float(folder), time, rel_tol=1e-12, abs_tol=1e-15)
    except ValueError:
        ok = False
    if not ok:
        problem(f"{series}: entry {name} (time {time:g}) is not <time>/{leaf} of its time")


def read(path):
    if not os.path.isfile(path):
        problem(f"listed file {path} does not exist")
        return None
    errors = []
    reader = vtk.vtkXMLPolyDataReader()
    reader.AddObserver("ErrorEvent", lambda caller, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    if errors:
        problem(f"{path}: unreadable")
        return None
    return reader.GetOutput()


def array(data, name, components, path, where):
    values = data.GetArray(name)
    if values is None:
        problem(f"{path}: no {where} array {name}")
        return None
    if values.GetNumberOfComponents() != components:
        problem(f"{path}: {where} array {name} has {values.GetNumberOfComponents()} components,"
                f" expected {components}")
        return None
    for i in range(values.GetNumberOfTuples()):
        if not all(math.isfinite(v) for v in values.GetTuple(i)):
            problem(f"{path}: {where} array {name} has a non-finite value at {i}")
            break
    return values


def check_surface(path, mesh):
    if mesh.GetNumberOfVerts() or mesh.GetNumberOfLines() or mesh.GetNumberOfStrips():
        problem(f"{path}: cells other than polygons")
    points = mesh.GetNumberOfPoints()
    for i in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(i).GetPointIds()
        if ids.GetNumberOfIds() != 3 or any(not 0 <= ids.GetId(k) < points for k in range(3)):
            problem(f"{path}: cell {i} is not a triangle of the file's points")
            break
    # An empty surface (0 cells) may also come without arrays
    if mesh.GetNumberOfCells() == 0 and mesh.GetPointData().GetNumberOfArrays() == 0:
        return None
    array(mesh.GetPointData(), "U", 3, path, "point")
    array(mesh.GetPointData(), "crackTip", 1, path, "point")
    array(mesh.GetCellData(), "stress", 6, path, "cell")
    return array(mesh.GetPointData(), "crackDistance", 1, path, "point")


def check_cracks(path, mesh):
    if mesh.GetNumberOfVerts() or mesh.GetNumberOfPolys() or mesh.GetNumberOfStrips():
        problem(f"{path}: cells other than lines")
    if mesh.GetNumberOfCells() == 0 and mesh.GetPointData().GetNumberOfArrays() == 0:
        return
    array(mesh.GetPointData(), "U", 3, path, "point")
    ids = array(mesh.GetCellData(), "crackId", 1, path, "cell")
    lengths = array(mesh.GetCellData(), "crackLength", 1, path, "cell")
    total = defaultdict(float)
    for i in range(mesh.GetNumberOfCells()):
        cell = mesh.GetCell(i)
        if cell.GetCellType() != vtk.VTK_LINE or cell.GetNumberOfPoints() != 2:
            problem(f"{path}: cell {i} is not a line of 2 points")
            return
        a, b = mesh.GetPoint(cell.GetPointId(0)), mesh.GetPoint(cell.GetPointId(1))
        if ids is not None:
            total[ids.GetValue(i)] += math.dist(a, b)
    if ids is None or lengths is None:
        return
    for i in range(mesh.GetNumberOfCells()):
        expected = total[ids.GetValue(i)]
        if not math.isclose(lengths.GetValue(i), expected, rel_tol=1e-6):
            problem(f"{path}: cell {i}: crackLength {lengths.GetValue(i):.6g}, but crack"
                    f" {ids.GetValue(i):g} is {expected:.6g} long")
            return


def check_distance(path, surface, distance, cracks):
    locator = vtk.vtkCellLocator()
    locator.SetDataSet(cracks)
    locator.BuildLocator()
    bounds = surface.GetBounds()
    tolerance = 1e-6 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    closest, cell, sub, squared = [0.0] * 3, vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    worst = 0.0
    for i in range(surface.GetNumberOfPoints()):
        locator.FindClosestPoint(surface.GetPoint(i), closest, cell, sub, squared)
        worst = max(worst, abs(distance.GetValue(i) - math.sqrt(squared.get())))
    if worst > tolerance:
        problem(f"{path}: crackDistance differs from the distance to the crack edges by up to {worst:.3g}")
    return worst


def main(argv):
    if not argv:
        sys.exit(__doc__)
    folder = argv[0]
    expect = None
    if len(argv) == 3 and argv[1] == "-expect":
        expect = [tuple(float(v) for v in item.split(":")) for item in argv[2].split(",")]
    surface_series = os.path.join(folder, "surface.vtp.series")
    cracks_series = os.path.join(folder, "cracks.vtp.series")
    surfaces = read_series(surface_series)
    cracks = dict(read_series(cracks_series)) if os.path.isfile(cracks_series) else {}
    if not os.path.isfile(cracks_series):
        problem(f"no {cracks_series}")
    for time in cracks:
        if time not in dict(surfaces):
            problem(f"{cracks_series}: time {time:g} is not in {surface_series}")
    found = []
    for time, name in surfaces:
        check_name(surface_series, time, name, "surface.vtp")
        surface = read(os.path.join(folder, name))
        surface_cells = crack_cells = 0
        note = ""
        if surface is not None:
            surface_cells = surface.GetNumberOfCells()
            distance = check_surface(name, surface)
            if time in cracks:
                check_name(cracks_series, time, cracks[time], "cracks.vtp")
                crack_mesh = read(os.path.join(folder, cracks[time]))
                if crack_mesh is not None:
                    crack_cells = crack_mesh.GetNumberOfCells()
                    check_cracks(cracks[time], crack_mesh)
                    if crack_cells and surface_cells and distance is not None:
                        note = f", crackDistance within {check_distance(name, surface, distance, crack_mesh):.1e}"
        print(f"  t = {time:g}: {surface_cells} triangles, {crack_cells} crack edges{note}")
        found.append((time, surface_cells, crack_cells))
    if expect is not None and found != expect:
        problem(f"found (time, triangles, crack edges) {found}, expected {expect}")
    if problems:
        for message in problems:
            print(f"  problem: {message}")
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
