"""Both methods of a weir run in ParaView at one time: the particles (RUN_DIR/mps/particles.xdmf)
coloured by speed above the VOF's alpha.water (RUN_DIR/foam/case), one camera for both, saved
as a PNG. The time is the latest particle snapshot at which the VOF also wrote its fields
(within 0.01 s, as compare picks it), or the snapshot nearest --time.
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython scripts/paraview_weir.py RUN_DIR [--out PNG] [--time T] [--size W H]
(default --out RUN_DIR/paraview_weir.png; RUN_DIR is what scripts/weir writes, default runs/weir).
Xvfb's -noreset: without it the server resets when pvpython's first X client closes, and the
render window's connection then fails now and then ("bad X server connection").
"""
import os
import sys

from weirlab.cli import Parser

TOLERANCE = 0.01  # s, between a particle snapshot and a VOF time directory (compare's)


def fail(what):
    print("error: paraview_weir.py: " + what, file=sys.stderr)
    sys.exit(1)


ap = Parser(__doc__)
ap.add_argument("run_dir", nargs="?", default="runs/weir", metavar="RUN_DIR", help="what scripts/weir writes (default runs/weir)")
ap.add_argument("--out", metavar="PNG", help="default RUN_DIR/paraview_weir.png")
ap.add_argument("--time", type=float, metavar="T", help="the particle snapshot nearest T (default: the latest both methods wrote)")
ap.add_argument("--size", type=int, nargs=2, default=[1600, 900], metavar=("W", "H"), help="the picture's size in pixels")
a = ap.parse()
# after the command line, so that --help answers without ParaView
from paraview.simple import (Calculator, CreateLayout, CreateView, ColorBy, Delete, GetColorTransferFunction,
                             GetDisplayProperties, GetScalarBar, GetSources, OpenFOAMReader, SaveScreenshot, Show,
                             Text, Threshold, Xdmf3ReaderS)  # noqa: E402
xdmf = os.path.join(a.run_dir, "mps", "particles.xdmf")
case = os.path.join(a.run_dir, "foam", "case")
foam_file = os.path.join(case, "case.foam")
if not os.path.exists(foam_file):  # a case written before foam_run wrote case.foam
    foam_file = os.path.join(case, "system", "controlDict")
for f in (xdmf, foam_file):
    if not os.path.exists(f):
        fail("%s: missing (RUN_DIR holds mps/ and foam/ as scripts/weir writes them)" % f)
out = a.out or os.path.join(a.run_dir, "paraview_weir.png")

particles = Xdmf3ReaderS(FileName=[xdmf])
foam = OpenFOAMReader(FileName=foam_file)
foam.SkipZeroTime = 0
foam.CellArrays = ["alpha.water"]
t_mps, t_foam = list(particles.TimestepValues), list(foam.TimestepValues)
if not t_mps or not t_foam:
    fail("no particle snapshots or no VOF times")


def nearest(t, times):
    return min(times, key=lambda s: abs(s - t))


if a.time is not None:
    tp = nearest(a.time, t_mps)
    pairs = [(tp, nearest(tp, t_foam))]
else:
    pairs = [(tp, nearest(tp, t_foam)) for tp in reversed(t_mps)]
pairs = [(tp, tf) for tp, tf in pairs if abs(tp - tf) <= TOLERANCE]
if not pairs:
    fail("no particle snapshot within %g s of a VOF time (particles %g-%g s, VOF %g-%g s)"
         % (TOLERANCE, t_mps[0], t_mps[-1], t_foam[0], t_foam[-1]))
tp, tf = pairs[0]

# particles: walls and ghosts (kind 1, 2) grey, the water (fluid and buffers) by speed
speed = Calculator(Input=particles, ResultArrayName="speed", Function="sqrt(u^2+v^2)")
walls = Threshold(Input=speed, Scalars=["POINTS", "kind"], LowerThreshold=1, UpperThreshold=2)
water = Threshold(Input=speed, Scalars=["POINTS", "kind"], LowerThreshold=1, UpperThreshold=2, Invert=1)

layout = CreateLayout("weir")
top = CreateView("RenderView")
layout.AssignView(0, top)
layout.SplitVertical(0, 0.5)
bottom = CreateView("RenderView")
layout.AssignView(2, bottom)
layout.SetSize(*a.size)
for v, t in ((top, tp), (bottom, tf)):
    v.ViewTime = t
    v.OrientationAxesVisibility = 0
    v.Background = [1, 1, 1]
    try:
        v.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

d = Show(walls, top)
d.SetRepresentationType("Points")
d.PointSize = 2
ColorBy(d, None)
d.AmbientColor = d.DiffuseColor = [0.45, 0.45, 0.45]
d = Show(water, top)
d.SetRepresentationType("Points")
d.PointSize = 3
ColorBy(d, ("POINTS", "speed"))
lut = GetColorTransferFunction("speed")
lut.ApplyPreset("Turbo", True)
water.UpdatePipeline(tp)
lut.RescaleTransferFunction(*water.PointData["speed"].GetRange())
bar = GetScalarBar(lut, top)
bar.Title, bar.ComponentTitle, bar.Visibility = "speed (m/s)", "", 1
bar.TitleColor = bar.LabelColor = [0, 0, 0]

d = Show(foam, bottom)
d.Ambient, d.Diffuse = 1.0, 0.0  # the colours as mapped, unshaded
ColorBy(d, ("CELLS", "alpha.water"))
lut = GetColorTransferFunction("alpha.water")
lut.RGBPoints = [0.0, 1.0, 1.0, 1.0, 1.0, 0.12, 0.35, 0.75]  # air white, water blue
lut.AutomaticRescaleRangeMode = "Never"
bar = GetScalarBar(lut, bottom)
bar.Title, bar.ComponentTitle, bar.Visibility = "alpha.water", "", 1
bar.TitleColor = bar.LabelColor = [0, 0, 0]

for v, label in ((top, "particles (mps), t = %.3f s, coloured by speed" % tp),
                 (bottom, "VOF (interFoam), t = %.3f s, alpha.water" % tf)):
    d = Show(Text(Text=label), v)
    d.Color = [0, 0, 0]
    d.WindowLocation = "Upper Center"
    d.FontSize = 20

# one camera, fitted to what both show, looking down z on the x-y plane
speed.UpdatePipeline(tp)
foam.UpdatePipeline(tf)
b1, b2 = speed.GetDataInformation().GetBounds(), foam.GetDataInformation().GetBounds()
x0, x1, y0, y1 = min(b1[0], b2[0]), max(b1[1], b2[1]), min(b1[2], b2[2]), max(b1[3], b2[3])
cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
aspect = a.size[0] / (a.size[1] / 2.0)
for v in (top, bottom):
    v.CameraParallelProjection = 1
    v.CameraFocalPoint = [cx, cy, 0]
    v.CameraPosition = [cx, cy, 10]
    v.CameraViewUp = [0, 1, 0]
    v.CameraParallelScale = 0.55 * max(y1 - y0, (x1 - x0) / aspect) * 1.15

SaveScreenshot(out, layout, ImageResolution=a.size)
print("paraview_weir.py: %s (particles t = %.4f s, VOF t = %.4f s)" % (out, tp, tf))
for s in list(GetSources().values()):
    Delete(s)
