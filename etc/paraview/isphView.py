"""The ISPH suite's ParaView view of a case: the particles in the x-z plane, coloured by one
field, each particle drawn as a disc of diameter dp (read from constant/domain).

Each tutorial's pvView.py calls show(); run it either way from the case folder:
    pvbatch pvView.py [time]        writes paraview/<field>_<time>.png (default: latest time)
    paraview --script=pvView.py     sets up the same view in the GUI
etc/paraview/pvbatch runs ParaView's pvbatch installed by etc/paraview/installParaView (under
a virtual X server when there is no display).
"""

import os
import re
import sys

from paraview import simple


def _dp(case):
    path = os.path.join(case, "constant", "domain")
    try:
        with open(path) as domain:
            match = re.search(r"^\s*dp\s+([0-9.eE+-]+)\s*;", domain.read(), re.M)
    except OSError:
        match = None
    if not match:
        sys.exit(f"{path}: no 'dp' entry; run blockParticles first")
    return float(match.group(1))


def show(field, component=None, title=None):
    """The case in the working directory. field: a point array of particles.vtp (p, U, rho,
    phase, kind, freeSurface, ...); component: 'Magnitude', 'X', 'Z' or None for a scalar."""
    case = os.getcwd()
    pvd = os.path.join(case, "particles.pvd")
    if not os.path.isfile(pvd):
        sys.exit(f"{pvd} not found: run the case (./Allrun) first")
    dp = _dp(case)
    reader = simple.PVDReader(registrationName="particles", FileName=pvd)
    view = simple.GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 1
    try:
        times = list(reader.TimestepValues)
    except TypeError:  # a single time
        times = [reader.TimestepValues]
    batch = simple.servermanager.vtkProcessModule.GetProcessType() == \
        simple.servermanager.vtkProcessModule.PROCESS_BATCH
    arguments = [a for a in sys.argv[1:] if not a.startswith("-")] if batch else []
    time = float(arguments[0]) if arguments else times[-1]
    time = min(times, key=lambda t: abs(t - time))
    simple.GetAnimationScene().AnimationTime = time
    reader.UpdatePipeline(time)
    if field not in reader.PointData.keys():
        sys.exit(f"{pvd}: no point array '{field}' at time {time:g} (it has: "
                 f"{', '.join(reader.PointData.keys()) or 'none: is the file readable?'})")
    display = simple.Show(reader, view)
    display.SetRepresentationType("Point Gaussian")
    display.GaussianRadius = 0.5 * dp
    display.ShaderPreset = "Plain circle"
    simple.ColorBy(display, ("POINTS", field, component) if component else ("POINTS", field))
    display.RescaleTransferFunctionToDataRange(True, False)
    lut = simple.GetColorTransferFunction(field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = title or field
    bar.ComponentTitle = component or ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    bar.ScalarBarLength = 0.4
    bar.TitleFontSize = bar.LabelFontSize = 14
    display.SetScalarBarVisibility(view, True)
    # The image 1600 pixels wide and as high as the particles' extent needs (320-900 pixels);
    # the particles fill it, but for the lower fifth, which the colour bar takes.
    xmin, xmax, _, _, zmin, zmax = reader.GetDataInformation().GetBounds()
    width = 1600
    height = int(min(900, max(320, 1.25 * width * (zmax - zmin) / max(xmax - xmin, 1e-12))))
    view.ViewSize = [width, height]
    simple.Render(view)  # the first render resets the camera: the view is set after it
    # The x-z plane: look along +y with z up.
    view.CameraParallelProjection = 1
    view.CameraViewUp = [0, 0, 1]
    view.CameraFocalPoint = [0.5 * (xmin + xmax), 0, 0.5 * (zmin + zmax) - 0.12 * (zmax - zmin)]
    view.CameraPosition = [view.CameraFocalPoint[0], -1, view.CameraFocalPoint[2]]
    view.CameraParallelScale = 0.52 * max((zmax - zmin) / 0.78, (xmax - xmin) * height / width)
    simple.Render(view)
    if batch:
        folder = os.path.join(case, "paraview")
        os.makedirs(folder, exist_ok=True)
        image = os.path.join(folder, f"{field}{component or ''}_{time:g}.png")
        simple.SaveScreenshot(image, view, ImageResolution=[width, height])
        print(f"wrote {image} (t = {time:g} s)")
