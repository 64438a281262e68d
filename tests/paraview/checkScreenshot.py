"""Check a pvbatch screenshot of a tutorial's view.py (tests/paraview/chrootCheck).

    checkScreenshot.py PNG CASE PVBATCH_LOG

- not blank: at least 20 % of the pixels differ from the background colour (the view's
  background, 0.32 0.34 0.43, within 3 levels), and they hold more than 50 colours;
- the walls are there: at least 1 % of the pixels have the wall colour's brown hue
  (red > green > blue, each by more than 8 levels), which the grey surface, the
  blue-grey background, the black cracks and the viridis stress colours (blue or green
  above red) do not have;
- the cracks are there: at least 100 pixels darker than luminance 40 on the surface;
- the time steps: the crack series' count in the log equals the number of files in
  CASE/postProcessing/surfaceCracks/cracks.vtp.series (read here as JSON), and the
  scene has at least as many.
"""
import json
import os
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

BACKGROUND = np.array([0.32, 0.34, 0.43]) * 255


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def main(png, case, log):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    if width * height == 0:
        fail(f"cannot read {png}")
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3].astype(int)
    background = np.all(np.abs(rgb - BACKGROUND) <= 3, axis=2)
    content = ~background
    colours = len(np.unique(rgb[content].reshape(-1, 3), axis=0))
    r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
    wall = (r > g + 8) & (g > b + 8) & (r < 230)
    luminance = rgb @ np.array([0.2126, 0.7152, 0.0722])
    dark = content & (luminance < 40)
    print(f"{png}: {width}x{height}, {100 * content.mean():.1f} % not background, {colours} colours, "
          f"{100 * wall.mean():.1f} % wall-coloured, {dark.sum()} dark (crack) px")
    if content.mean() < 0.2:
        fail("blank: less than 20 % of the image differs from the background")
    if colours <= 50:
        fail(f"only {colours} colours")
    if wall.mean() < 0.01:
        fail("no walls (less than 1 % wall-coloured pixels)")
    if dark.sum() < 100:
        fail("no crack pixels")
    with open(os.path.join(case, "postProcessing", "surfaceCracks", "cracks.vtp.series")) as stream:
        files = len(json.load(stream)["files"])
    text = open(log).read()
    match = re.search(r"(\d+) time steps in the scene, (\d+) in the crack series", text)
    if not match:
        fail(f"{log}: no time step counts")
    scene, cracks = int(match.group(1)), int(match.group(2))
    print(f"time steps: scene {scene}, crack series {cracks} in ParaView, {files} files in cracks.vtp.series")
    if cracks != files:
        fail("ParaView's crack series does not have as many time steps as cracks.vtp.series")
    if scene < files:
        fail("the scene has fewer time steps than the crack series")
    print("PASS")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
