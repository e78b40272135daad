// Bounces on the Cornell scene (indirect light only, 256 VPLs):
//  - per-bounce energy falls monotonically: the image mean each bounce adds
//    (Bounces = k against k - 1, previous-VPL-only transport) and the flux each
//    new VPL set carries (GetLastBounceFlux, both transports);
//  - the two transports agree: full (direct + previous) against previous-VPL-only
//    at 3 bounces, within 5% of the mean (their measured difference: about 1%);
//  - the previous-VPL-only chain shades once per bounce, the full transport twice
//    in all (stage counters);
//  - the bounce threshold stops early: with BounceThreshold = 0.5 the frame runs
//    exactly the bounces whose new set carries at least half the first set's flux.
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
double MeanRadiance(vtkPointGIPass* gi, vtkRenderer* ren)
{
  std::vector<float> hdr;
  int w, h;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || hdr.empty())
  {
    return -1.0;
  }
  double sum = 0.0;
  for (float v : hdr)
  {
    if (!std::isfinite(v))
    {
      return -1.0;
    }
    sum += v;
  }
  return sum / hdr.size();
}

long Runs(vtkPointGIPass* gi, const char* stage)
{
  auto it = gi->GetStageRuns().find(stage);
  return it == gi->GetStageRuns().end() ? 0 : it->second;
}
}

int TestPointGICornellBounces(int, char*[])
{
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 160, 120);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetNumberOfVPLs(256);
  gi->SetDirectLighting(false);
  gi->SetBounceThreshold(0.0);

  bool ok = true;
  auto expect = [&ok](bool c, const char* what) {
    std::printf("%s: %s\n", c ? "ok  " : "FAIL", what);
    ok = ok && c;
  };

  // Per-bounce image energy, previous-VPL-only.
  gi->SetPreviousVPLOnly(true);
  double previous = 0.0, lastAdded = 1e30, chain3 = 0.0;
  bool falling = true;
  for (int k = 1; k <= 4; ++k)
  {
    gi->SetBounces(k);
    const long before = Runs(gi, "indirect-shading");
    win->Render();
    const double mean = MeanRadiance(gi, ren);
    const double added = mean - previous;
    std::printf("bounce %d adds %.6g (mean %.6g), shading passes %ld\n", k, added, mean,
      Runs(gi, "indirect-shading") - before);
    falling = falling && mean >= 0.0 && added > 0.0 && added < lastAdded;
    if (k == 3)
    {
      chain3 = mean;
      expect(Runs(gi, "indirect-shading") - before == 3, "previous-VPL-only: 3 shading passes");
    }
    lastAdded = added;
    previous = mean;
  }
  expect(falling, "each bounce adds less than the one before, and more than 0");
  for (int chain = 0; chain <= 1; ++chain)
  {
    gi->SetPreviousVPLOnly(chain == 1);
    gi->SetBounces(5);
    win->Render();
    const std::vector<double>& flux = gi->GetLastBounceFlux();
    bool f = flux.size() == 5;
    for (size_t i = 1; f && i < flux.size(); ++i)
    {
      f = flux[i] > 0.0 && flux[i] < flux[i - 1];
    }
    std::printf("%s flux per set:", chain ? "previous-VPL-only" : "full");
    for (double v : flux)
    {
      std::printf(" %.4g", v);
    }
    std::printf("\n");
    expect(f, "the flux each new VPL set carries falls");
  }

  // Full transport against the chain.
  gi->SetPreviousVPLOnly(false);
  gi->SetBounces(3);
  const long before = Runs(gi, "indirect-shading");
  win->Render();
  const double full3 = MeanRadiance(gi, ren);
  std::printf("3 bounces: full %.6g, previous-VPL-only %.6g (%+.2f%%)\n", full3, chain3,
    100.0 * (full3 / chain3 - 1.0));
  expect(std::fabs(full3 / chain3 - 1.0) <= 0.05, "the two transports agree within 5%");
  expect(Runs(gi, "indirect-shading") - before == 2, "full transport: 2 shading passes");

  // The threshold.
  gi->SetPreviousVPLOnly(true);
  gi->SetBounces(8);
  gi->SetBounceThreshold(0.5);
  win->Render();
  const std::vector<double>& flux = gi->GetLastBounceFlux();
  int expected = 1;
  while (expected < static_cast<int>(flux.size()) && flux[expected] >= 0.5 * flux[0])
  {
    ++expected;
  }
  std::printf("threshold 0.5: %d bounce(s) ran of 8\n", gi->GetLastBouncesRun());
  expect(gi->GetLastBouncesRun() < 8 && gi->GetLastBouncesRun() == expected &&
      static_cast<int>(flux.size()) == expected,
    "the bounce threshold stops where the next set carries under half the first's flux");
  gi->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
