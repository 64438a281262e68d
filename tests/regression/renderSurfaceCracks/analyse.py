"""Pixel checks of renderSurfaceCracks frames (read with VTK's PNG reader).

    analyse.py top PNG HALF_LENGTH [rim]   top view of the fixture with one crack along y = 0.5
    analyse.py pixels PNG                   prints "surface dark spread" counts
    analyse.py box PNG                      prints the surface's rectangle "left right top bottom"
    analyse.py walls PNG                    prints "wall background" fractions of the image
    analyse.py band PNG                     prints the crack's thickness in px (top view, one
                                            crack along x: the median over its middle half)

Pixel classes: background = the colour of the bottom-right corner (within 3 levels);
surface = not background, luminance > 150; crack = luminance < 60.
Exit 1 with a message when a check fails.
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

SURFACE_LUMINANCE = 150
CRACK_LUMINANCE = 60


def read_png(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    if width * height == 0:
        sys.exit(f"cannot read {path}")
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    return rgb[::-1].astype(float)      # row 0 at the top, as in an image viewer


def classes(rgb):
    background_colour = rgb[-1, -1]
    background = np.all(np.abs(rgb - background_colour) <= 3, axis=2)
    luminance = rgb @ np.array([0.2126, 0.7152, 0.0722])
    surface = ~background & (luminance > SURFACE_LUMINANCE)
    crack = ~background & (luminance < CRACK_LUMINANCE)
    return background, surface, crack, luminance


def fail(message):
    print(f"  check failed: {message}")
    sys.exit(1)


def surface_box(surface, crack):
    """The surface's rectangle: rows and columns that are mostly surface (not the time label)."""
    rows = np.nonzero((surface | crack).mean(axis=1) > 0.3)[0]
    cols = np.nonzero((surface | crack).mean(axis=0) > 0.3)[0]
    return cols.min(), cols.max(), rows.min(), rows.max()


def top(path, half_length, rim):
    """One straight crack along y = 0.5 from x = 1 - h to 1 + h on the 2 x 1 surface."""
    rgb = read_png(path)
    background, surface, crack, luminance = classes(rgb)
    left, right, top_row, bottom_row = surface_box(surface, crack)
    box_width, box_height = right - left + 1, bottom_row - top_row + 1
    aspect = box_width / box_height
    box = slice(top_row, bottom_row + 1), slice(left, right + 1)
    covered = (~background)[box].mean()
    light = surface[box].mean()
    centre_row = 0.5 * (top_row + bottom_row)
    crack_rows, crack_cols = np.nonzero(crack)
    if len(crack_rows) == 0:
        fail("no crack pixels")
    in_band = np.abs(crack_rows - centre_row) <= 4
    extent = (crack_cols.max() - crack_cols.min() + 1) / box_width
    print(f"  {path.split('/')[-1]}: surface box {box_width}x{box_height} px (aspect {aspect:.3f}, expected 2),"
          f" {100 * covered:.1f} % covered, {100 * light:.1f} % light; {len(crack_rows)} crack px, {100 * in_band.mean():.1f} % within 4 px"
          f" of the centre row; crack extent {extent:.3f} of the width (expected {half_length})")
    if abs(aspect - 2) > 0.03:
        fail("the surface is not seen as its 2:1 rectangle")
    if covered < 0.99:
        fail("background inside the surface's rectangle")
    if light < 0.8:
        fail("less than 80 % of the surface is light")
    if in_band.mean() < 0.95:
        fail("crack pixels off the crack line")
    if abs(extent - half_length) > 0.015:
        fail("crack pixels do not span the crack")
    if rim:
        # Rows just beside the crack band within its x range: darker than the surface far away
        # (colouring by crackDistance), lighter than the crack itself.
        span = slice(crack_cols.min() + 10, crack_cols.max() - 10)
        first, last = int(crack_rows.min()), int(crack_rows.max())
        near = np.concatenate([luminance[first - 4:first - 1, span].ravel(),
                               luminance[last + 2:last + 5, span].ravel()])
        far = luminance[int(centre_row) - box_height // 4, span]
        print(f"  rim: luminance beside the crack {near.mean():.0f}, a quarter height away {far.mean():.0f}")
        if not near.mean() < far.mean() - 30:
            fail("no dark rim beside the crack")


BACKGROUND = np.array([0.32, 0.34, 0.43]) * 255     # renderSurfaceCracks's background


def walls(path):
    """Wall pixels: the walls' brown (0.55 0.47 0.38, shaded): red > green > blue by more
    than 8 levels each, which the grey surface, the blue-grey background and the black
    cracks are not."""
    rgb = read_png(path)
    r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
    wall = (r > g + 8) & (g > b + 8)
    background = np.all(np.abs(rgb - BACKGROUND) <= 3, axis=2)
    print(f"{wall.mean():.4f} {background.mean():.4f}")


def band(path):
    rgb = read_png(path)
    background, surface, crack, luminance = classes(rgb)
    cols = np.nonzero(crack.any(axis=0))[0]
    if len(cols) == 0:
        fail("no crack pixels")
    middle = cols[len(cols) // 4: 3 * len(cols) // 4]
    print(f"{np.median(crack[:, middle].sum(axis=0)):.1f}")


def pixels(path):
    rgb = read_png(path)
    background, surface, crack, luminance = classes(rgb)
    values = luminance[surface]
    spread = np.percentile(values, 95) - np.percentile(values, 5) if len(values) else 0
    print(f"{surface.sum()} {crack.sum()} {spread:.1f}")


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "top":
        top(sys.argv[2], float(sys.argv[3]), len(sys.argv) > 4 and sys.argv[4] == "rim")
    elif len(sys.argv) == 3 and sys.argv[1] == "box":
        background, surface, crack, luminance = classes(read_png(sys.argv[2]))
        print(*surface_box(surface, crack))
    elif len(sys.argv) == 3 and sys.argv[1] == "walls":
        walls(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "band":
        band(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "pixels":
        pixels(sys.argv[2])
    else:
        sys.exit(__doc__)
