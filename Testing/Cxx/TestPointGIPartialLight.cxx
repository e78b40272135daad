// Per-light light-side caches (vtkPointGIPass::PartialLightUpdates): with several
// light views the light side keeps its VPL sets and ISM atlases per range of VPL
// slots, one range per light view, and a change of one light remakes only its
// range.
//
// The Cornell room (30k points, 128 VPLs, 3 bounces) lit by its spot (light view
// 0), a second spot B and a point light C (six views). Two cached passes render
// the same changes side by side: `part` with partial updates, `full` without
// (every light change remakes the whole light side, with the same budget split).
// For each change:
// - `part` remade only the changed light's slots (the light-side-slots counters:
//   made anew against kept), and the seeding and ISM stages ran;
// - its HDR image equals `full`'s (relative RMSE <= 1e-6: both deterministic), so
//   the kept ranges are exactly what a full recompute gives;
// - against a new pass rendering the same lights (whose budget split is the one
//   of this frame's fluxes, not the kept one), the image is within the VPL noise:
//   mean within 3%, relative RMSE <= 0.08.
// Changes: spot B moved, point light C 1.5x brighter and warmer, the first spot
// moved a little (it calibrates the point areas; the calibration, rounded to 1/128,
// stands: only its range is remade), the first spot moved far (the calibration
// changes: its range of the first set, then every range of the later sets), nothing
// (the light side is kept).
#include "PointGITestUtilities.h"

#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{
long Get(const std::map<std::string, long>& m, const char* k)
{
  auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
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

struct Lights
{
  double B[3] = { -0.25, 0.8, 0.3 };
  double BAim[3] = { 0.0, 0.0, 0.0 };
  double C[3] = { 0.25, 0.35, -0.1 };
  double CIntensity = 1.0;
  double CColor[3] = { 1.0, 1.0, 1.0 };
};

void Apply(vtkPointGISceneSource* scene, vtkPointGIPass* gi, const Lights& l, double spotShift)
{
  PointGIUseSceneLight(scene, gi);
  double p[3];
  gi->GetLightPosition(p);
  p[0] += spotShift;
  gi->SetLightPosition(p);
  gi->RemoveAllSpotLights();
  gi->RemoveAllPointLights();
  gi->AddSpotLight(l.B, l.BAim, 40.0, 30.0, 4.0);
  gi->AddPointLight(l.C, l.CIntensity, l.CColor);
}
}

int TestPointGIPartialLight(int, char*[])
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 30000, 96, 72);
  vtkPointGISceneSource* scene = v.Scene;
  vtkRenderer* ren = v.Renderer;
  vtkRenderWindow* win = v.Window;

  auto setup = [](vtkPointGIPass* gi) {
    gi->SetNumberOfVPLs(128);
    gi->SetBounces(3);
    gi->SetBounceThreshold(0.0);
    gi->SetCacheIndirectLight(false);
  };
  vtkPointGIPass* part = v.GI;
  vtkNew<vtkPointGIPass> full;
  setup(part);
  setup(full);
  full->SetPartialLightUpdates(false);
  Lights lights;
  double spotShift = 0.0;
  auto render = [&](vtkPointGIPass* gi) {
    ren->SetPass(gi);
    win->Render();
    std::vector<float> hdr;
    int w = 0, h = 0;
    gi->ReadHDRImage(ren, hdr, w, h);
    return hdr;
  };

  bool ok = true;
  const int n = 128;
  const int sets = 3;
  // made: the slots part must make anew over the frame's sets (-1: some, fewer than all;
  // 0: none, the light side kept).
  auto step = [&](const char* what, const std::function<void()>& change, int made) {
    change();
    Apply(scene, part, lights, spotShift);
    Apply(scene, full, lights, spotShift);
    const auto before = part->GetStageRuns();
    const std::vector<float> a = render(part);
    const auto after = part->GetStageRuns();
    const std::vector<float> b = render(full);
    vtkNew<vtkPointGIPass> fresh;
    setup(fresh);
    Apply(scene, fresh, lights, spotShift);
    const std::vector<float> c = render(fresh);
    fresh->ReleaseGraphicsResources(win);
    const long slots = Get(after, "light-side-slots") - Get(before, "light-side-slots");
    const long kept = Get(after, "light-side-slots-kept") - Get(before, "light-side-slots-kept");
    const long seeding = Get(after, "vpl-seeding") - Get(before, "vpl-seeding");
    const long ism = Get(after, "ism") - Get(before, "ism");
    const double same = PointGIRelRMSE(a, b);
    const double noise = PointGIRelRMSE(a, c);
    const double mean = Mean(c) > 0.0 ? Mean(a) / Mean(c) - 1.0 : 1.0;
    bool good = !a.empty() && a.size() == b.size() && a.size() == c.size() && same <= 1e-6 &&
      noise <= 0.08 && std::fabs(mean) <= 0.03;
    if (made > 0)
    {
      good = good && slots == n * sets && kept == 0;
    }
    else if (made == 0)
    {
      good = good && seeding == 0 && ism == 0 && slots == 0 && kept == 0;
    }
    else if (made < 0)
    {
      good = good && seeding == 1 && ism == sets && slots > 0 && kept > 0 && slots + kept == n * sets;
    }
    std::printf("%s %s: slots made anew %ld, kept %ld (of %d x %d sets); seeding %ld, ISM %ld runs; "
                "relRMSE against the full recompute %.2g (bound 1e-6), against a new pass %.3f "
                "(bound 0.08), mean %+.2f%% (bound 3%%)\n",
      good ? "ok  " : "FAIL", what, slots, kept, n, sets, seeding, ism, same, noise, 100 * mean);
    ok = ok && good;
    return std::make_pair(slots, kept);
  };

  // The first frame makes everything (both passes), and a frame with no change keeps it.
  step("first frame", [] {}, 1);
  step("nothing changed", [] {}, 0);
  const auto b = step("spot B moved", [&] { lights.B[0] += 0.15; lights.BAim[2] -= 0.1; }, -1);
  const auto c = step("point light C brighter and warmer", [&] {
    lights.CIntensity *= 1.5;
    lights.CColor[2] = 0.7;
  }, -1);
  const auto s = step("the first spot moved", [&] { spotShift = 0.05; }, -1);
  const auto far = step("the first spot moved far", [&] { spotShift = -0.4; }, -1);
  step("nothing changed again", [] {}, 0);
  // Spot B and point light C: their own ranges, under half of the slots. The first spot,
  // moved a little: its own range in each set (the rounded calibration stands: 3 x its
  // count); moved far: its range of set 1, then every slot of sets 2 and 3 (recalibrated).
  const long first = s.first / 3;
  const bool shares = b.first < n * sets / 2 && c.first < n * sets / 2 && s.first % 3 == 0 &&
    first > 0 && first < n && far.first == first + (sets - 1) * n;
  std::printf("%s what each change made anew: spot B %ld slots, point light C %ld (six views), "
              "first spot %ld (its range in each set), moved far %ld (its range of set 1, then "
              "every slot of the later sets: the calibration changed)\n",
    shares ? "ok  " : "FAIL", b.first, c.first, s.first, far.first);
  ok = ok && shares;

  part->ReleaseGraphicsResources(win);
  full->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
