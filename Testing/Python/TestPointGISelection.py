"""(c) Point selection returns the right point ids while "Point Cloud GI" is shown.

A 10 x 10 grid of points (spacing 1, z = 0, normals +z, ids y*10 + x) seen from
above with a parallel camera; a rectangle around the 3 x 3 block x in [2,4],
y in [3,5] must select exactly those 9 ids, while the GI pass stays installed,
the highlight must show over the GI points, and the GI image must still render
afterwards.
"""
import pointgi_pvtest as t
from paraview.simple import *
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkPoints, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.util.numpy_support import vtk_to_numpy

args = t.parse_args()
t.load_plugin(args, globals())

N = 10
pd = vtkPolyData()
pts = vtkPoints()
normals = vtkFloatArray()
normals.SetName("Normals")
normals.SetNumberOfComponents(3)
verts = vtkCellArray()
for j in range(N):
    for i in range(N):
        pid = pts.InsertNextPoint(float(i), float(j), 0.0)
        normals.InsertNextTuple3(0.0, 0.0, 1.0)
        verts.InsertNextCell(1)
        verts.InsertCellPoint(pid)
pd.SetPoints(pts)
pd.SetVerts(verts)
pd.GetPointData().SetNormals(normals)

src = PVTrivialProducer()
src.GetClientSideObject().SetOutput(pd)
src.UpdatePipeline()

view = t.make_view()
view.CameraPosition = [4.5, 4.5, 20.0]
view.CameraFocalPoint = [4.5, 4.5, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 6.0

display = Show(src, view)
display.SetRepresentationType("Point Cloud GI")
display.PointSize = 5.0
display.DiffuseColor = [0.8, 0.8, 0.8]
display.GISplatScale = 1.0
display.GILightMode = "Explicit"
display.GILightPosition = [4.5, 4.5, 10.0]
display.GILightFocalPoint = [4.5, 4.5, 0.0]
display.GILightCutoffAngle = 60.0
display.GILightBeamAngle = 55.0
display.GILightIntensity = 300.0
img = t.grab(view, t.out_path(args, "selection_gi_before"))
t.check(t.gi_pass_count(view) == 1, "GI pass installed before selecting")
t.check_lit(img, "GI grid image", min_fraction=0.05, min_mean=2.0)

ren = view.GetClientSideObject().GetRenderer()


def to_display(x, y):
    ren.SetWorldPoint(x, y, 0.0, 1.0)
    ren.WorldToDisplay()
    return ren.GetDisplayPoint()[:2]


x0, y0 = to_display(1.5, 2.5)
x1, y1 = to_display(4.5, 5.5)
rect = [int(round(min(x0, x1))), int(round(min(y0, y1))), int(round(max(x0, x1))), int(round(max(y0, y1)))]
print("selection rectangle (display pixels):", rect)
expected = sorted(j * N + i for j in range(3, 6) for i in range(2, 5))

SelectSurfacePoints(Rectangle=rect, View=view)
sel = src.GetSelectionInput(src.Port)
t.check(sel is not None, "a selection was made")
extract = ExtractSelection(Input=src, Selection=sel)
extract.UpdatePipeline()
out = servermanager.Fetch(extract)
if out.IsA("vtkCompositeDataSet"):
    out = out.GetBlock(0)
ids_array = out.GetPointData().GetArray("vtkOriginalPointIds") if out else None
got = sorted(int(v) for v in vtk_to_numpy(ids_array)) if ids_array is not None else []
print("selected ids:", got)
print("expected ids:", expected)
t.check(got == expected, "the selection holds exactly the 9 points in the rectangle")

t.check(t.gi_pass_count(view) == 1, "GI pass still installed after selecting")

# The selection highlight (ParaView's selection representation, drawn by the
# view's own passes) shows over the GI points: magenta pixels only inside the
# selection rectangle, as with the plain Points representation.
shown = t.grab(view, t.out_path(args, "selection_gi_highlight"))
magenta = (shown[:, :, 0] > 150) & (shown[:, :, 1] < 100) & (shown[:, :, 2] > 150)
ys, xs = magenta.nonzero()
# (rows bottom first, as VTK's display coordinates: t.read_png keeps vtkPNGReader's order)
inside = (xs >= rect[0] - 4) & (xs <= rect[2] + 4) & (ys >= rect[1] - 4) & (ys <= rect[3] + 4)
print("highlight: %d magenta pixels, %d inside the rectangle" % (magenta.sum(), inside.sum()))
t.check(magenta.sum() >= 9 and inside.all(), "the selection highlight shows over the GI points, inside the rectangle only")
t.check(t.gi_pass_count(view) == 1, "GI pass installed while the highlight shows")
ClearSelection(src)
after = t.grab(view, t.out_path(args, "selection_gi_after"))
t.check_lit(after, "GI grid image after selection", min_fraction=0.05, min_mean=2.0)

Delete(extract)
t.finish(displays=[display], views=[view], sources=[src])
