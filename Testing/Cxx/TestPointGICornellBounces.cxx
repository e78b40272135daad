// Bounces on the Cornell scene (indirect light only, 256 VPLs):
//  - per-bounce energy falls monotonically: the image mean each bounce adds
//    (Bounces = k against k - 1, previous-VPL-only transport, k = 1..8) and the
//    flux each new VPL set carries (GetLastBounceFlux, both transports);
//  - the two transports agree: full (direct + previous) against previous-VPL-only
//    at 3 bounces, within 5% of the mean (their measured difference: about 1%);
//  - the previous-VPL-only chain shades once per bounce, the full transport twice
//    in all (stage counters);
//  - the adaptive bounce stop (BounceThreshold), checked without the pass's own
//    flux readback: the documented rule (vtkPointGIPass.h) stops once the next
//    set would carry under t x the first set's flux. The expected count comes
//    from the image alone: a_k, the mean radiance bounce k adds to the
//    threshold-0 renders above, stands for set k's flux, so a threshold t runs
//    K bounces where K is the last k with a_j >= t a_1 for every j <= k. The
//    thresholds are t_1 = 1 and, for K = 2, 3, the geometric midpoints
//    t_K = sqrt(r_K r_(K+1)) of the measured ratios r_k = a_k / a_1, so that the
//    answer is K unless the flux ratio of a set and its image ratio differ by
//    more than the margin (t_1 / r_2, sqrt(r_K / r_(K+1)); required >= 1.25).
//    Measured: r_2 0.769, r_3 0.339, r_4 0.207, margins 1.30, 1.51, 1.28; the
//    flux ratios of sets 2-4 (0.633, 0.386, 0.210) differ from the image
//    ratios by up to 20%, inside those margins. For each:
//    GetLastBouncesRun() == K, and the HDR image of Bounces = 8 with threshold
//    t_K equals the threshold-0 image of Bounces = K (relative RMSE < 1e-4;
//    measured 0) and not those of K - 1 or K + 1 (relative RMSE > 100 x that).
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
double MeanRadiance(vtkPointGIPass* gi, vtkRenderer* ren, std::vector<float>* image = nullptr)
{
  std::vector<float> local;
  std::vector<float>& hdr = image ? *image : local;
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

  // Per-bounce image energy, previous-VPL-only; images[k] = threshold-0 image of k bounces.
  gi->SetPreviousVPLOnly(true);
  const int MaxBounces = 8;
  std::vector<std::vector<float>> images(MaxBounces + 1);
  std::vector<double> increment(MaxBounces + 1, 0.0);
  double previous = 0.0, lastAdded = 1e30, chain3 = 0.0;
  bool falling = true;
  for (int k = 1; k <= MaxBounces; ++k)
  {
    gi->SetBounces(k);
    const long before = Runs(gi, "indirect-shading");
    win->Render();
    const double mean = MeanRadiance(gi, ren, &images[k]);
    const double added = mean - previous;
    increment[k] = added;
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

  // The threshold, against the image increments (not the pass's flux readback).
  gi->SetPreviousVPLOnly(true);
  gi->SetBounces(MaxBounces);
  for (int K = 1; K <= 3; ++K)
  {
    const double rK = increment[K] / increment[1], rNext = increment[K + 1] / increment[1];
    // K = 1: t = 1 (no later set carries as much as the first: the first bounce always
    // runs); margin t / r_2. K > 1: the geometric midpoint, margin sqrt(r_K / r_(K+1)).
    const double t = K == 1 ? 1.0 : std::sqrt(rK * rNext);
    const double margin = K == 1 ? t / rNext : std::sqrt(rK / rNext);
    // Expected count from the rule applied to the image ratios.
    int expected = 1;
    while (expected < MaxBounces && increment[expected + 1] >= t * increment[1])
    {
      ++expected;
    }
    gi->SetBounceThreshold(t);
    win->Render();
    std::vector<float> img;
    MeanRadiance(gi, ren, &img);
    const int ran = gi->GetLastBouncesRun();
    const std::vector<double>& flux = gi->GetLastBounceFlux();
    std::printf("threshold %.4f (image ratios r_%d %.4f, r_%d %.4f; margin x%.3f, need >= 1.25; "
                "flux ratio of set %d to set 1 %.4f, for information): expected %d bounce(s), "
                "ran %d\n",
      t, K, rK, K + 1, rNext, margin, K, flux.size() >= static_cast<size_t>(K) ? flux[K - 1] / flux[0] : -1.0,
      expected, ran);
    expect(margin >= 1.25 && expected == K, "the threshold lies well between two image ratios");
    expect(ran == expected, "GetLastBouncesRun() is the count the image increments give");
    const double same = PointGIRelRMSE(img, images[expected]);
    const double fewer = expected > 1 ? PointGIRelRMSE(img, images[expected - 1]) : 1e30;
    const double more = expected < MaxBounces ? PointGIRelRMSE(img, images[expected + 1]) : 1e30;
    std::printf("  image against threshold 0: %d bounces rel RMSE %.3g (bound < 1e-4), %d: %.3g, "
                "%d: %.3g (bound > 1e-2)\n",
      expected, same, expected - 1, fewer, expected + 1, more);
    expect(same < 1e-4, "the threshold image equals the image of the expected bounce count");
    expect(fewer > 1e-2 && more > 1e-2, "and differs from one bounce fewer or more");
  }
  gi->SetBounceThreshold(0.0);
  gi->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
