"""(m) Progressive still frames and interactive renders through the representation.

GIProgressiveFrames N > 1: each still render with nothing changed adds a frame to the
mean the view shows (information property GIAccumulation: frames in the mean, and
whether another render would add one). A script renders while GIAccumulation[1] is 1;
the ParaView client does so by itself after each still render (the plugin's
progressive-rendering behaviour, tested by TestPointGIProgressiveGUI). Checked here:
- N = 1 (default): one frame, nothing pending;
- the first still render with N = 6 shows the single frame's image;
- renders while pending: exactly N - 1 more, then a complete mean of N frames,
  which differs from the first frame (new samples) and renders unchanged after;
- a camera move restarts the mean;
- the view's interactive render (vtkSMViewProxy::InteractiveRender, as while the mouse
  drags) is seen as interactive by the GI pass: it draws the camera image from a subset
  of GIInteractivePointBudget points (the image differs from the still one by a little)
  and does not accumulate; the still render after it starts a new mean.
"""
import pointgi_pvtest as t
from paraview.simple import *
from paraview.vtk.util import numpy_support
from paraview.vtk.vtkRenderingCore import vtkWindowToImageFilter

args = t.parse_args()
t.load_plugin(args, globals())

src, view, display = t.cornell_scene()


def accumulation():
    display.UpdatePropertyInformation()
    frames, pending, refine = [int(x) for x in display.GetPropertyValue("GIAccumulation")]
    return frames, pending


single = t.grab(view, t.out_path(args, "progressive_single")).astype(float)
t.check_lit(single, "single frame")
t.check(accumulation() == (1, 0), "GIProgressiveFrames 1: one frame, nothing pending %s" % (accumulation(),))
display.UpdatePropertyInformation()
refine = int(display.GetPropertyValue("GIAccumulation")[2])
t.check(refine == 500000, "pvpython: clouds above 500,000 points are refined after the first picture (%d)" % refine)
display.GIRefinePoints = 123456
Render(view)
display.UpdatePropertyInformation()
refine = int(display.GetPropertyValue("GIAccumulation")[2])
t.check(refine == 123456, "GIRefinePoints reaches the pass (%d)" % refine)
display.GIRefinePoints = 500000

N = 6
display.GIProgressiveFrames = N
Render(view)
t.check(accumulation() == (1, 1), "first still render: 1 frame in the mean, more pending %s" % (accumulation(),))
renders = 1
while accumulation()[1] == 1 and renders < 3 * N:
    Render(view)
    renders += 1
t.check(renders == N and accumulation() == (N, 0),
        "renders while pending: %d renders give a complete mean %s" % (renders, accumulation()))
mean = t.grab(view, t.out_path(args, "progressive_mean")).astype(float)
diff = abs(mean - single).mean()
t.check(diff > 0.3, "the mean of %d frames differs from the single frame (mean abs difference %.2f)" % (N, diff))
again = t.grab(view, t.out_path(args, "progressive_again")).astype(float)
t.check(abs(again - mean).max() == 0 and accumulation() == (N, 0), "a complete mean renders unchanged")

view.GetActiveCamera().Azimuth(4.0)
Render(view)
t.check(accumulation() == (1, 1), "a camera move restarts the mean %s" % (accumulation(),))

# Interactive renders: a quarter of the points.
def window_image():
    """The render window's pixels as they are (no new render)."""
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ShouldRerenderOff()
    w2i.ReadFrontBufferOff()
    w2i.SetInputBufferTypeToRGB()
    w2i.Update()
    img = w2i.GetOutput()
    x, y, _ = img.GetDimensions()
    return numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(y, x, 3).astype(float)


view.GetActiveCamera().Azimuth(-4.0)
display.GIProgressiveFrames = 1
Render(view)
still = window_image()
display.GIProgressiveFrames = N
display.GIInteractivePointBudget = 10000
view.SMProxy.InteractiveRender()
moving = window_image()
t.check(accumulation() == (1, 0), "an interactive render does not accumulate %s" % (accumulation(),))
lost = abs(moving - still).mean()
t.check(0.05 < lost < 12.0, "the interactive frame draws a subset: mean abs difference to the still frame %.2f" % lost)
t.check_lit(moving, "interactive frame")
Render(view)
t.check(accumulation() == (1, 1), "the still render after it starts a new mean %s" % (accumulation(),))
t.finish([display], [view], [src])
