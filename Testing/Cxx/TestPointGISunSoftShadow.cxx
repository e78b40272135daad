// The sun's soft shadows (vtkPointGIPass::SetSunAngularDiameter) against the
// analytic penumbra of a straight edge under a disc-shaped sun.
//
// The PLANE scene's occluder (a 0.4 x 0.4 square at height h = 0.5, x in
// [0.4, 0.8]) under the sun straight overhead casts its shadow onto the floor
// (y = 0). Across the edge x = 0.4, a floor point sees the part of the sun's
// disc (angular diameter theta) that the edge does not hide: the penumbra is
// w = 2 h tan(theta / 2) wide, and the lit fraction at u = (0.4 - x) / (w / 2)
// in [-1, 1] is the disc's segment, f(u) = 1/2 + (u sqrt(1 - u^2) + asin u) / pi,
// so the fraction rises from 10% to 90% over 0.690 w. The test measures that
// 10%-90% width along the floor's line z = 0 (HDR radiance over the lit floor's)
// and expects, for theta = 5 degrees (w = 0.0437), 0.690 w within 30%; for
// theta = 2.5 degrees half of it (a ratio of 0.5 within 0.15); for theta = 0 (hard
// shadows) under 40% of the 5-degree width (what is left: the 3x3 PCF and the splats).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace
{
/// The 10%-90% width of the lit fraction across the edge x = 0.4 (negative: not measurable).
double PenumbraWidth(double diameterDeg)
{
  const int W = 240, H = 120;
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetOccluder(true);
  scene->SetNumberOfPoints(200000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);
  vtkNew<vtkPointGIPass> gi;
  gi->SetLightMode(vtkPointGIPass::LIGHT_SUN);
  gi->SetUpDirection(0.0, 1.0, 0.0);
  gi->SetSunDirection(0.0, 1.0, 0.0); // overhead
  gi->SetSunAngularDiameter(diameterDeg);
  gi->SetSkyIrradiance(0.0);
  gi->SetBounces(0);
  gi->SetShadowMapResolution(2048);
  gi->SetExposure(1.0);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  vtkCamera* cam = ren->GetActiveCamera();
  // Looking down at the edge from its lit side, so that the occluder's top hides no floor
  // before x = 0.5 (past the penumbra).
  cam->SetPosition(0.25, 1.2, 0.0);
  cam->SetFocalPoint(0.4, 0.0, 0.0);
  cam->SetViewUp(0.0, 0.0, -1.0);
  cam->SetViewAngle(10.0);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(W, H);
  win->AddRenderer(ren);
  ren->ResetCameraClippingRange();
  win->Render();
  std::vector<float> hdr, pos;
  int w = 0, h = 0, pw = 0, ph = 0;
  const bool ok = gi->ReadHDRImage(ren, hdr, w, h) && gi->ReadResource(ren, "camera-position", pos, pw, ph);
  const double* origin = gi->GetPointBuffer()->GetOrigin();
  gi->ReleaseGraphicsResources(win);
  if (!ok || w != W || h != H || pw != W || ph != H)
  {
    return -1.0;
  }
  // Floor pixels near z = 0, binned along x.
  const double lit = vtkPointGISceneSource::PlaneAlbedo / 3.14159265358979 * gi->GetSunIrradiance();
  const double x0 = 0.30, x1 = 0.50, bin = 0.002;
  std::vector<double> sum(static_cast<size_t>((x1 - x0) / bin) + 1, 0.0), n(sum.size(), 0.0);
  for (int i = 0; i < W * H; ++i)
  {
    if (pos[4 * i + 3] <= 0.0f)
    {
      continue;
    }
    const double x = pos[4 * i] + origin[0], y = pos[4 * i + 1] + origin[1], z = pos[4 * i + 2] + origin[2];
    if (y > 0.25 || std::fabs(z) > 0.05 || x < x0 || x >= x1)
    {
      continue;
    }
    const size_t b = static_cast<size_t>((x - x0) / bin);
    sum[b] += hdr[3 * i + 1] / lit;
    n[b] += 1.0;
  }
  // The lit fraction falls from 1 (x < edge) to 0 (under the occluder): the first
  // bin from the left under 0.9 and the first under 0.1.
  double x90 = -1.0, x10 = -1.0;
  for (size_t b = 0; b < sum.size(); ++b)
  {
    if (n[b] < 1.0)
    {
      continue;
    }
    const double f = sum[b] / n[b];
    const double x = x0 + (b + 0.5) * bin;
    if (x90 < 0.0 && f < 0.9)
    {
      x90 = x;
    }
    if (x10 < 0.0 && f < 0.1)
    {
      x10 = x;
      break;
    }
  }
  return (x90 > 0.0 && x10 > 0.0) ? x10 - x90 + bin : -1.0;
}
} // namespace

int TestPointGISunSoftShadow(int, char*[])
{
  const double h = vtkPointGISceneSource::PlaneOccluderHeight;
  const double w5 = 2.0 * h * std::tan(0.5 * 5.0 * 3.14159265358979 / 180.0);
  const double expected = 0.690 * w5;
  const double soft5 = PenumbraWidth(5.0), soft25 = PenumbraWidth(2.5), hard = PenumbraWidth(0.0);
  std::printf("10%%-90%% penumbra: 5 deg %.4f (expected %.4f), 2.5 deg %.4f (ratio %.2f), hard %.4f\n",
    soft5, expected, soft25, soft5 > 0.0 ? soft25 / soft5 : 0.0, hard);
  bool ok = soft5 > 0.0 && soft25 > 0.0 && hard > 0.0;
  ok = ok && std::fabs(soft5 / expected - 1.0) <= 0.3;
  ok = ok && std::fabs(soft25 / soft5 - 0.5) <= 0.15;
  ok = ok && hard < 0.4 * soft5;
  std::printf("%s\n", ok ? "ok" : "FAILED: the soft shadow's penumbra");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
