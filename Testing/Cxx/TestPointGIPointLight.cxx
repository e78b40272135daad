// The point-light furnace: inside a closed sphere of radius R and albedo rho
// with an isotropic point light of intensity I at its centre, every wall point
// receives E = I / R^2, so
//     L0 = rho I / (pi R^2)       (direct light)
//     L1 = rho^2 I / (pi R^2)     (the first bounce: the form factor from any
//                                  wall point to the whole sphere is 1)
// and every further bounce multiplies by rho. The point light has six shadow
// maps (the faces of a cube, vtkPointGILightRecord::MakePointFaces) and seeds
// its VPLs over the whole sphere of directions, split between the faces by
// their flux.
// (a) Direct light, per pixel: L0 within 1% on every wall pixel (the faces
//     partition the directions: no pixel lit twice, none missed at the face
//     edges), the HDR finite.
// (b) Bounces 1 .. 3 (direct off): the k-th bounce's mean within 3% of
//     L1 rho^(k-1) for k = 1, 2 (the bound) and 4% for k = 3: each
//     redistribution loses a little energy to the geometry-term clamp, as the
//     spot's furnace does (TestPointGIFurnaceBounces: -1.2% at bounce 2, -1.8%
//     at 3). Measured (100k points, 160 x 160): -0.62%, -1.86%, -2.91%.
// (c) Two point lights of intensities I1 and I2 at (+-0.3, 0, 0): direct light
//     (mean over the wall pixels) within 2% of the sum of each alone.
// (d) The light side is kept per light: moving the second of the two point
//     lights redraws its six light G-buffers only (6 "light-gbuffer" runs, not
//     12), and gives the same image as a pass that draws all of them afresh
//     (relative RMSE < 1e-5).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct Stats
{
  double Mean = 0.0, Min = 1e30, Max = 0.0;
  int Pixels = 0, NonFinite = 0;
};

Stats Measure(vtkPointGIPass* gi, vtkRenderer* ren)
{
  Stats s;
  std::vector<float> hdr, pos;
  int w = 0, h = 0, pw = 0, ph = 0;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || !gi->ReadResource(ren, "camera-position", pos, pw, ph))
  {
    return s;
  }
  double sum = 0.0;
  for (int i = 0; i < w * h; ++i)
  {
    if (pos[4 * static_cast<size_t>(i) + 3] <= 0.0f)
    {
      continue;
    }
    const float L = hdr[3 * static_cast<size_t>(i)];
    if (!std::isfinite(L))
    {
      ++s.NonFinite;
      continue;
    }
    sum += L;
    s.Min = std::min(s.Min, static_cast<double>(L));
    s.Max = std::max(s.Max, static_cast<double>(L));
    ++s.Pixels;
  }
  s.Mean = s.Pixels ? sum / s.Pixels : 0.0;
  return s;
}
}

int TestPointGIPointLight(int, char*[])
{
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::SPHERE, 100000, 160, 160);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  const double rho = vtkPointGISceneSource::SphereAlbedo, R = vtkPointGISceneSource::SphereRadius;
  const double I = 2.0;
  const double centre[3] = { 0.0, 0.0, 0.0 };
  gi->SetLightMode(vtkPointGIPass::LIGHT_POINT);
  gi->AddPointLight(centre, I);
  gi->SetNumberOfVPLs(256);
  gi->SetBounceThreshold(0.0);
  bool ok = true;

  // (a) direct light.
  gi->SetBounces(0);
  win->Render();
  const double L0 = rho * I / (vtkMath::Pi() * R * R);
  {
    const Stats s = Measure(gi, ren);
    const bool good = s.Pixels > 5000 && s.NonFinite == 0 && s.Min >= 0.99 * L0 && s.Max <= 1.01 * L0;
    std::printf("direct: %d pixels, L from %.6g to %.6g, analytic L0 %.6g (bound +-1%% per pixel), "
                "%d non-finite%s\n",
      s.Pixels, s.Min, s.Max, L0, s.NonFinite, good ? "" : "  <- FAIL");
    ok = ok && good;
  }

  // (b) bounces, direct light off.
  gi->SetDirectLighting(false);
  double previous = 0.0;
  for (int k = 1; k <= 3; ++k)
  {
    gi->SetBounces(k);
    win->Render();
    const Stats s = Measure(gi, ren);
    const double added = s.Mean - previous;
    previous = s.Mean;
    const double Lk = rho * rho * I / (vtkMath::Pi() * R * R) * std::pow(rho, k - 1);
    const double bound = k < 3 ? 0.03 : 0.04;
    const bool good = s.Pixels > 5000 && s.NonFinite == 0 && std::fabs(added / Lk - 1.0) <= bound;
    std::printf("bounce %d: added %.6g, analytic %.6g (%+.2f%%, bound +-%.0f%%)%s\n", k, added, Lk,
      100.0 * (added / Lk - 1.0), 100.0 * bound, good ? "" : "  <- FAIL");
    ok = ok && good;
  }

  // (c) two point lights: the sum of each alone.
  gi->SetDirectLighting(true);
  gi->SetBounces(0);
  const double p1[3] = { 0.3, 0.0, 0.0 }, p2[3] = { -0.3, 0.0, 0.0 };
  const double red[3] = { 1.0, 0.2, 0.2 };
  double alone = 0.0;
  for (int pass = 0; pass < 3; ++pass)
  {
    gi->RemoveAllPointLights();
    if (pass != 1)
    {
      gi->AddPointLight(p1, 1.0, red);
    }
    if (pass != 0)
    {
      gi->AddPointLight(p2, 3.0);
    }
    win->Render();
    const Stats s = Measure(gi, ren);
    if (pass < 2)
    {
      alone += s.Mean;
      continue;
    }
    const bool good = s.NonFinite == 0 && std::fabs(s.Mean / alone - 1.0) <= 0.02;
    std::printf("two point lights: mean %.6g, each alone summed %.6g (%+.2f%%, bound +-2%%)%s\n",
      s.Mean, alone, 100.0 * (s.Mean / alone - 1.0), good ? "" : "  <- FAIL");
    ok = ok && good;
  }
  // (d) moving one of two lights redraws only its own views.
  {
    auto runs = [gi]() {
      const auto& m = gi->GetStageRuns();
      const auto it = m.find("light-gbuffer");
      return it == m.end() ? 0L : it->second;
    };
    gi->SetBounces(1);
    win->Render();
    const long before = runs();
    const double moved[3] = { -0.3, 0.2, 0.1 };
    gi->RemoveAllPointLights();
    gi->AddPointLight(p1, 1.0, red);
    gi->AddPointLight(moved, 3.0);
    win->Render();
    const long redrawn = runs() - before;
    std::vector<float> kept;
    int w = 0, h = 0;
    gi->ReadHDRImage(ren, kept, w, h);
    // The same lights in a fresh pass.
    PointGISceneView fresh = PointGIMakeSceneView(vtkPointGISceneSource::SPHERE, 100000, 160, 160);
    fresh.GI->SetLightMode(vtkPointGIPass::LIGHT_POINT);
    fresh.GI->AddPointLight(p1, 1.0, red);
    fresh.GI->AddPointLight(moved, 3.0);
    fresh.GI->SetNumberOfVPLs(256);
    fresh.GI->SetBounceThreshold(0.0);
    fresh.GI->SetBounces(1);
    fresh.Window->Render();
    std::vector<float> full;
    fresh.GI->ReadHDRImage(fresh.Renderer, full, w, h);
    const double e = PointGIRelRMSE(kept, full);
    fresh.GI->ReleaseGraphicsResources(fresh.Window);
    const bool good = redrawn == 6 && e < 1e-5;
    std::printf("moving one of two point lights: %ld light G-buffers redrawn (expected 6), relative "
                "RMSE against a fresh pass %.2g (bound 1e-5)%s\n",
      redrawn, e, good ? "" : "  <- FAIL");
    ok = ok && good;
  }
  gi->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
