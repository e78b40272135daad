// Light is linear: two lights together give the sum of each alone.
//
// A trench (floor of width 1 between walls of height 1, 20 long, albedo 0.6),
// seen obliquely, with two bounces, under light A = the sun (azimuth 90: from
// +x, so it lights the wall at x = -1/2 and part of the floor; elevation 50,
// DNI 2) and light B = a uniform sky (DHI 1). Three renders: A alone (sky
// irradiance 0), B alone (sun irradiance 0) and A + B (both, which share one
// VPL budget split by their flux). Checks (the bounds):
// - the mean radiance of A + B within 3% of mean(A) + mean(B);
// - the per-pixel relative RMSE of A + B against A + B's sum at most 0.05,
//   the order of the VPL noise (measured here: the relative RMSE between two
//   renders of A alone with 256 and 1024 VPLs, printed for scale);
// - each light alone contributes: mean(A) and mean(B) each at least 10% of the sum.
// The same for A and C = a point light of 0.5 W/sr in the trench (six light views of
// its own, added to the sun: vtkPointGIPass::AddPointLight).
//
// Measured (llvmpipe, 160 x 120, 24k points): mean +0.37%, relative RMSE 0.036 (the
// VPL noise for scale: 0.027); A is 65% of the sum. With one bounce: +2.8%, 0.055.
#include "PointGITestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
std::vector<float> Render(vtkPolyData* data, double sun, double sky, int vpls, double point = 0.0)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);
  vtkNew<vtkPointGIPass> gi;
  gi->SetLightMode(vtkPointGIPass::LIGHT_SUN);
  gi->SetUpDirection(0.0, 1.0, 0.0);
  gi->SetSunAzimuth(90.0);
  gi->SetSunElevation(50.0);
  gi->SetSunIrradiance(sun);
  gi->SetSkyIrradiance(sky);
  gi->SetSkyModel(vtkPointGIPass::SKY_UNIFORM);
  gi->SetBounces(2);
  gi->SetBounceThreshold(0.0);
  gi->SetNumberOfVPLs(vpls);
  if (point > 0.0)
  {
    // A point light in the trench, added to the sun and the sky.
    const double p[3] = { 0.2, 0.7, 0.5 };
    const double warm[3] = { 1.0, 0.7, 0.4 };
    gi->AddPointLight(p, point, warm);
  }
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(1.2, 2.2, 2.5);
  cam->SetFocalPoint(0.0, 0.3, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(50.0);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(160, 120);
  win->AddRenderer(ren);
  ren->ResetCameraClippingRange();
  win->Render();
  std::vector<float> hdr;
  int w = 0, h = 0;
  gi->ReadHDRImage(ren, hdr, w, h);
  gi->ReleaseGraphicsResources(win);
  return hdr;
}

double Mean(const std::vector<float>& v)
{
  double s = 0.0;
  for (float x : v)
  {
    s += x;
  }
  return v.empty() ? 0.0 : s / v.size();
}
}

int TestPointGILightLinearity(int, char*[])
{
  vtkSmartPointer<vtkPolyData> trench = PointGITestTrench(1.0, 1.0, 20.0, 0.05, 0.6);
  const std::vector<float> a = Render(trench, 2.0, 0.0, 256);
  const std::vector<float> b = Render(trench, 0.0, 1.0, 256);
  const std::vector<float> ab = Render(trench, 2.0, 1.0, 256);
  const std::vector<float> a1024 = Render(trench, 2.0, 0.0, 1024);
  if (a.empty() || a.size() != b.size() || a.size() != ab.size() || a.size() != a1024.size())
  {
    std::printf("FAIL: no HDR image\n");
    return EXIT_FAILURE;
  }
  std::vector<float> sum(a.size());
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum[i] = a[i] + b[i];
  }
  const double ma = Mean(a), mb = Mean(b), mab = Mean(ab);
  const double rel = mab / (ma + mb) - 1.0;
  const double rmse = PointGIRelRMSE(ab, sum);
  const double noise = PointGIRelRMSE(a, a1024);
  bool ok = true;
  auto expect = [&ok](bool c, const char* what) {
    std::printf("%s %s\n", c ? "ok  " : "FAIL", what);
    ok = ok && c;
  };
  char line[256];
  std::snprintf(line, sizeof(line), "mean(A + B) %.5f against mean(A) + mean(B) = %.5f + %.5f (%+.2f%%, bound +-3%%)",
    mab, ma, mb, 100 * rel);
  expect(std::fabs(rel) <= 0.03, line);
  std::snprintf(line, sizeof(line), "relative RMSE of A + B against A alone + B alone: %.4f (bound 0.05; VPL noise for scale, A at 256 against 1024 VPLs: %.4f)",
    rmse, noise);
  expect(rmse <= 0.05, line);
  std::snprintf(line, sizeof(line), "each light contributes: A %.1f%%, B %.1f%% of the sum (each at least 10%%)",
    100 * ma / (ma + mb), 100 * mb / (ma + mb));
  expect(ma >= 0.1 * (ma + mb) && mb >= 0.1 * (ma + mb), line);
  {
    // The sun and a point light (its six face views): A + C against A alone + C alone.
    const std::vector<float> c = Render(trench, 0.0, 0.0, 256, 0.5);
    const std::vector<float> ac = Render(trench, 2.0, 0.0, 256, 0.5);
    std::vector<float> sumAC(a.size());
    for (size_t i = 0; i < a.size(); ++i)
    {
      sumAC[i] = a[i] + c[i];
    }
    const double mc = Mean(c), mac = Mean(ac);
    const double relAC = mac / (ma + mc) - 1.0;
    const double rmseAC = PointGIRelRMSE(ac, sumAC);
    std::snprintf(line, sizeof(line), "sun and point light: mean(A + C) %.5f against %.5f + %.5f (%+.2f%%, bound +-3%%)",
      mac, ma, mc, 100 * relAC);
    expect(c.size() == a.size() && std::fabs(relAC) <= 0.03, line);
    std::snprintf(line, sizeof(line), "sun and point light: relative RMSE %.4f (bound 0.05); the point light is %.1f%% of the sum",
      rmseAC, 100 * mc / (ma + mc));
    expect(rmseAC <= 0.05 && mc >= 0.1 * (ma + mc), line);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
