// Two-sided splats (vtkPointGIPass::TwoSided): a splat whose normal points away
// from the camera is culled by default and drawn flipped with TwoSided on.
// The built-in plane seen from above, direct light only:
//   R  normals up (towards the camera), one-sided: the reference image;
//   A  every normal flipped (down), one-sided: the splats are culled, under 1%
//      of R's covered pixels remain;
//   B  every normal flipped, two-sided: the same image as R (relative RMSE
//      under 1e-3), since a flipped splat is shaded with its normal turned back;
//   C  every other normal flipped, two-sided: the same image as R too. Edges
//      are found with the normals compared up to their sign when two-sided
//      (vtkPointGIPointBuffer::SetClipIgnoresNormalSign); before that, the
//      flipped neighbours looked like another surface and the splats were cut
//      (relative RMSE 0.053 here).
// The input polydata are copies: the scene's output is never modified.
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <vector>

namespace
{
struct Shot
{
  std::vector<float> HDR;
  int Covered = 0;
};

Shot Render(vtkPolyData* pd, bool twoSided, vtkPointGISceneSource* scene)
{
  Shot s;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);
  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetBounces(0);
  gi->SetTwoSided(twoSided);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  PointGIUseSceneCamera(scene, ren->GetActiveCamera());
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(120, 90);
  win->AddRenderer(ren);
  win->Render();
  int w = 0, h = 0;
  std::vector<float> pos;
  if (gi->ReadHDRImage(ren, s.HDR, w, h) && gi->ReadResource(ren, "camera-position", pos, w, h))
  {
    for (size_t i = 3; i < pos.size(); i += 4)
    {
      s.Covered += pos[i] > 0.0f ? 1 : 0;
    }
  }
  gi->ReleaseGraphicsResources(win);
  return s;
}

vtkSmartPointer<vtkPolyData> Flipped(vtkPolyData* in, int every)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(in);
  vtkDataArray* n = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; n && i < n->GetNumberOfTuples(); i += every)
  {
    double v[3];
    n->GetTuple(i, v);
    v[0] = -v[0];
    v[1] = -v[1];
    v[2] = -v[2];
    n->SetTuple(i, v);
  }
  return out;
}
}

int TestPointGITwoSided(int, char*[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetNumberOfPoints(20000);
  scene->Update();
  vtkPolyData* plane = scene->GetOutput();
  if (!plane->GetPointData()->GetNormals())
  {
    std::printf("FAIL: the plane scene has no normals\n");
    return EXIT_FAILURE;
  }
  const Shot ref = Render(plane, false, scene);
  const Shot culled = Render(Flipped(plane, 1), false, scene);
  const Shot flipped = Render(Flipped(plane, 1), true, scene);
  const Shot mixed = Render(Flipped(plane, 2), true, scene);
  bool ok = true;
  auto expect = [&ok](bool c, const char* what, double value, const char* bound) {
    std::printf("%s %s: %.6g (%s)\n", c ? "ok  " : "FAIL", what, value, bound);
    ok = ok && c;
  };
  expect(ref.Covered > 1000, "R: pixels covered by the plane", ref.Covered, "> 1000");
  expect(culled.Covered < 0.01 * ref.Covered, "A: flipped, one-sided: covered pixels",
    culled.Covered, "< 1% of R");
  const double eB = PointGIRelRMSE(flipped.HDR, ref.HDR), eC = PointGIRelRMSE(mixed.HDR, ref.HDR);
  expect(flipped.Covered == ref.Covered, "B: flipped, two-sided: covered pixels", flipped.Covered,
    "as many as R");
  expect(eB < 1e-3, "B: flipped, two-sided: relative RMSE against R", eB, "< 1e-3");
  expect(eC < 1e-3, "C: every other flipped, two-sided: relative RMSE against R", eC, "< 1e-3");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
