# pvbatch imageCoverage.py IMAGE...: for each PNG the fraction of its pixels that are not the
# white background, and the number of distinct colours; exits 1 when an image is (nearly)
# blank: under 3 % covered or fewer than 8 colours.
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

status = 0
for path in sys.argv[1:]:
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    covered = (pixels.min(axis=1) < 250).mean()
    colours = len({tuple(p) for p in pixels[:: max(1, len(pixels) // 20000)]})
    blank = covered < 0.03 or colours < 8
    status |= blank
    print(f"{path}: {100 * covered:.1f} % covered, {colours} colours{'  BLANK' if blank else ''}")
sys.exit(status)
