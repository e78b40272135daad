// Progressive still frames (vtkPointGIPass::ProgressiveFrames) and interactive
// renders (InteractiveMode, InteractivePointBudget), on the Cornell cloud:
//  - frame 0 of an accumulation is the single frame's image, bit for bit;
//  - after N still renders the mean holds N frames and differs from frame 0 (the
//    frames draw new samples: with the planted fault progressive-sample every
//    frame repeats frame 0's and the mean stays frame 0); raising N continues
//    it, and the mean converges (the mean of N is closer to that of 2N than
//    frame 0 is; PointGI.Accuracy.progressive measures it against a
//    path-traced reference);
//  - edge pixels get fractional coverage (anti-aliasing); frame 0 has only 0 or 1;
//  - past N frames a render only re-composes the mean;
//  - a camera move restarts the mean and shades from frame 0's light-side cache;
//  - an interactive render draws the camera G-buffer from a subset, never
//    accumulates, and loses a bounded amount against the still frame.
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISkyPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

int TestPointGIProgressive(int, char*[])
{
  const int points = 30000;
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, points, 96, 72);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetNumberOfVPLs(64);
  gi->SetBounces(2);
  bool ok = true;
  auto expect = [&ok](bool c, const char* what, double v) {
    std::printf("%s: %s (%.4g)\n", c ? "ok  " : "FAIL", what, v);
    ok = ok && c;
  };
  int w = 0, h = 0;

  std::vector<float> single, first, mean, again;
  win->Render();
  gi->ReadHDRImage(ren, single, w, h);
  expect(gi->GetAccumulatedFrames() == 1 && !gi->GetAccumulationPending(),
    "ProgressiveFrames 1: one frame, nothing pending", gi->GetAccumulatedFrames());

  const int N = 12;
  gi->SetProgressiveFrames(N);
  win->Render();
  gi->ReadHDRImage(ren, first, w, h);
  expect(first == single && gi->GetAccumulatedFrames() == 1 && gi->GetAccumulationPending(),
    "frame 0 of the accumulation is the single frame's image, more pending", PointGIRelRMSE(first, single));
  int renders = 1;
  while (gi->GetAccumulationPending() && renders < 2 * N)
  {
    win->Render();
    ++renders;
  }
  gi->ReadHDRImage(ren, mean, w, h);
  expect(renders == N && gi->GetAccumulatedFrames() == N, "N renders give a mean of N frames",
    gi->GetAccumulatedFrames());
  const double moved = PointGIRelRMSE(mean, first);
  expect(moved > 0.01, "the mean differs from frame 0, relative RMSE", moved);

  // Complete: only re-composed.
  win->Render();
  gi->ReadHDRImage(ren, again, w, h);
  expect(again == mean && gi->GetLastFrameReusedRadiance() && gi->GetAccumulatedFrames() == N,
    "past N frames a render re-composes the mean", gi->GetAccumulatedFrames());

  // The running mean converges: the mean of N frames is much closer to the mean of
  // 2N than frame 0 is (the accuracy test PointGI.Accuracy.progressive measures it
  // against a path-traced reference).
  std::vector<float> mean2;
  gi->SetProgressiveFrames(2 * N);
  while (gi->GetAccumulationPending() && renders < 4 * N)
  {
    win->Render();
    ++renders;
  }
  gi->ReadHDRImage(ren, mean2, w, h);
  const double e1 = PointGIRelRMSE(first, mean2);
  const double eN = PointGIRelRMSE(mean, mean2);
  std::printf("      relative RMSE to the mean of %d frames: frame 0 %.4f, mean of %d %.4f\n", 2 * N, e1, N, eN);
  expect(gi->GetAccumulatedFrames() == 2 * N && e1 > 0.01 && eN < 0.6 * e1,
    "raising ProgressiveFrames continues the mean, which converges (ratio)", eN / std::max(e1, 1e-30));

  // A camera move restarts it, from frame 0's light-side cache.
  ren->GetActiveCamera()->Azimuth(3.0);
  win->Render();
  expect(gi->GetAccumulatedFrames() == 1 && gi->GetLastFrameReusedLight(),
    "a camera move restarts the mean and replays frame 0's light side", gi->GetAccumulatedFrames());

  // Interactive renders: a quarter of the points, no accumulation.
  std::vector<float> still, moving;
  gi->SetProgressiveFrames(1);
  win->Render();
  gi->ReadHDRImage(ren, still, w, h);
  gi->SetProgressiveFrames(N);
  gi->SetInteractivePointBudget(points / 4);
  gi->SetInteractiveMode(vtkPointGIPass::INTERACTIVE_ALWAYS);
  win->Render();
  win->Render();
  gi->ReadHDRImage(ren, moving, w, h);
  const double lost = PointGIRelRMSE(moving, still);
  std::printf("      interactive (a quarter of the points) against the still frame: relative RMSE %.4f\n", lost);
  expect(gi->GetLastFrameInteractive() && gi->GetAccumulatedFrames() == 1 &&
      !gi->GetAccumulationPending(),
    "interactive renders never accumulate", gi->GetAccumulatedFrames());
  expect(lost > 1e-4 && lost < 0.25, "an interactive frame draws a subset, and loses little", lost);
  gi->SetInteractiveMode(vtkPointGIPass::INTERACTIVE_NEVER);
  win->Render();
  expect(!gi->GetLastFrameInteractive() && gi->GetAccumulationPending(),
    "the next still render starts accumulating", gi->GetAccumulatedFrames());

  gi->ReleaseGraphicsResources(win);

  // Coverage: fractional at the edges of the plane scene's floor and occluder
  // against the background after jittered frames; frame 0 has only 0 or 1.
  PointGISceneView plane = PointGIMakeSceneView(vtkPointGISceneSource::PLANE, 20000, 96, 72);
  plane.Renderer->GetActiveCamera()->Zoom(0.6);
  plane.Renderer->ResetCameraClippingRange();
  plane.GI->SetBounces(1);
  plane.GI->SetNumberOfVPLs(64);
  plane.GI->SetProgressiveFrames(8);
  auto coverage = [&](int& partial, int& covered) {
    std::vector<float> acc;
    plane.GI->ReadResource(plane.Renderer, "accumulation", acc, w, h);
    partial = covered = 0;
    for (size_t i = 3; i < acc.size(); i += 4)
    {
      partial += (acc[i] > 0.01f && acc[i] < 0.99f) ? 1 : 0;
      covered += acc[i] > 0.0f ? 1 : 0;
    }
  };
  int partial0 = 0, covered0 = 0, partial = 0, covered = 0;
  plane.Window->Render();
  coverage(partial0, covered0);
  while (plane.GI->GetAccumulationPending())
  {
    plane.Window->Render();
  }
  coverage(partial, covered);
  std::printf("      covered %d of %d pixels, %d partly (frame 0: %d, %d)\n", covered, w * h, partial,
    covered0, partial0);
  expect(partial0 == 0 && partial > 20 && partial < covered / 4 && covered < w * h,
    "anti-aliasing: edge pixels with fractional coverage", partial);
  plane.GI->ReleaseGraphicsResources(plane.Window);

  // A large cloud's sky over several frames (RefinePoints): the first frame takes the first
  // batch of vtkPointGISkyPass::PlanBatches (one direction here: 20,000 points are 20 x
  // RefinePoints), renders while pending add the rest, and the result is the sky computed
  // in one frame (the batches' estimate rescaled each time: exact on open ground in between).
  std::vector<float> once, firstBatch, refined;
  auto street = [&](vtkIdType refine, std::vector<float>& firstImage, std::vector<float>& lastImage,
                  long& directionsFirst, int& frames) {
    PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
    v.GI->SetLightMode(vtkPointGIPass::LIGHT_SUN);
    v.GI->SetBounces(1);
    v.GI->SetNumberOfVPLs(64);
    v.GI->SetRefinePoints(refine);
    v.Window->Render();
    v.GI->ReadHDRImage(v.Renderer, firstImage, w, h);
    directionsFirst = v.GI->GetStageRuns().at("sky-directions");
    frames = 1;
    while (v.GI->GetAccumulationPending() && frames < 32)
    {
      v.GI->WaitForBackgroundWork(); // the clip planes (then the sky starts again with them)
      v.Window->Render();
      ++frames;
    }
    v.GI->ReadHDRImage(v.Renderer, lastImage, w, h);
    v.GI->ReleaseGraphicsResources(v.Window);
  };
  long dirsOnce = 0, dirsFirst = 0;
  int framesOnce = 0, framesRefined = 0;
  std::vector<float> onceLast;
  street(0, once, onceLast, dirsOnce, framesOnce);
  street(1000, firstBatch, refined, dirsFirst, framesRefined);
  const std::vector<int> plan = vtkPointGISkyPass::PlanBatches(20000, 1000, static_cast<int>(dirsOnce));
  const double firstError = PointGIRelRMSE(firstBatch, once);
  const double refinedError = PointGIRelRMSE(refined, once);
  std::printf("      sky in %zu batches: first frame %ld of %ld directions, relative RMSE %.4f; after %d "
              "frames %.2g\n", plan.size(), dirsFirst, dirsOnce, firstError, framesRefined, refinedError);
  expect(framesOnce == 1 && plan.size() > 8 && dirsFirst == 1 && plan.front() == 1 &&
      framesRefined == static_cast<int>(plan.size()) + 1,
    "a large cloud's sky: the batches of PlanBatches, one per frame after the clip planes", framesRefined);
  expect(firstError > 1e-4 && firstError < 0.35 && refinedError < 1e-3,
    "the first picture (one sky direction, no clip planes) approximates the refined one, which equals the one-frame image (relative RMSE)", refinedError);

  // A large cloud's edge clip planes in the background: the first frame draws whole disks,
  // the frame after the task finished has them and equals the frame computed with them.
  {
    std::vector<float> sync, early, late;
    PointGISceneView a = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, points, 96, 72);
    a.GI->SetBounces(1);
    a.GI->SetNumberOfVPLs(64);
    a.Window->Render();
    a.GI->ReadHDRImage(a.Renderer, sync, w, h);
    const bool syncClip = a.GI->GetPointBuffer()->HasClipPlanes() && !a.GI->GetAccumulationPending();
    a.GI->ReleaseGraphicsResources(a.Window);
    PointGISceneView b = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, points, 96, 72);
    b.GI->SetBounces(1);
    b.GI->SetNumberOfVPLs(64);
    b.GI->SetRefinePoints(1000);
    b.Window->Render();
    b.GI->ReadHDRImage(b.Renderer, early, w, h);
    const bool earlyNoClip = !b.GI->GetPointBuffer()->HasClipPlanes() && b.GI->GetAccumulationPending();
    b.GI->WaitForBackgroundWork();
    b.Window->Render();
    b.GI->ReadHDRImage(b.Renderer, late, w, h);
    const bool lateClip = b.GI->GetPointBuffer()->HasClipPlanes() && !b.GI->GetAccumulationPending();
    b.GI->ReleaseGraphicsResources(b.Window);
    const double before = PointGIRelRMSE(early, sync), after = PointGIRelRMSE(late, sync);
    std::printf("      clip planes in the background: first frame against the clipped one %.4f, "
                "after them %.2g\n", before, after);
    expect(syncClip && earlyNoClip && lateClip && before > 1e-4 && after < 1e-6,
      "large clouds: the clip planes come in the background, then the image is the clipped one", after);
  }
  // Progressive frames take their own sky directions (vtkPointGISkyModel::MakeSamples): on
  // the street lit by the sky alone (direct light only), the mean of 16 frames of a
  // 16-direction sky comes closer to a 1024-direction sky than one frame does. Compared
  // over 8 x 8 pixel blocks, so that the frames' sub-pixel offsets weigh little. With the
  // planted fault sky-resample every frame repeats frame 0's directions.
  {
    auto blockError = [&](const std::vector<float>& a, const std::vector<float>& b) {
      const int B = 8;
      double num = 0.0, den = 0.0;
      for (int by = 0; by + B <= h; by += B)
      {
        for (int bx = 0; bx + B <= w; bx += B)
        {
          for (int c = 0; c < 3; ++c)
          {
            double sa = 0.0, sb = 0.0;
            for (int y = by; y < by + B; ++y)
            {
              for (int x = bx; x < bx + B; ++x)
              {
                const size_t i = (static_cast<size_t>(y) * w + x) * 3 + c;
                sa += a[i];
                sb += b[i];
              }
            }
            num += (sa - sb) * (sa - sb);
            den += sb * sb;
          }
        }
      }
      return den > 0.0 ? std::sqrt(num / den) : 1.0;
    };
    auto skyOnly = [&](PointGISceneView& v, int directions, int frames) {
      v.GI->SetLightMode(vtkPointGIPass::LIGHT_SUN);
      v.GI->SetSunIrradiance(0.0);
      v.GI->SetSkyIrradiance(100.0);
      v.GI->SetSkySamples(directions);
      v.GI->SetBounces(0);
      v.GI->SetRefinePoints(0);
      v.GI->SetProgressiveFrames(frames);
      v.Window->Render();
      int n = 1;
      while (v.GI->GetAccumulationPending() && n < 2 * frames)
      {
        v.Window->Render();
        ++n;
      }
    };
    std::vector<float> reference, one, sixteen, moved, movedFresh;
    PointGISceneView ref = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
    skyOnly(ref, 1024, 1);
    ref.GI->ReadHDRImage(ref.Renderer, reference, w, h);
    ref.GI->ReleaseGraphicsResources(ref.Window);
    PointGISceneView a = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
    skyOnly(a, 16, 1);
    a.GI->ReadHDRImage(a.Renderer, one, w, h);
    a.GI->ReleaseGraphicsResources(a.Window);
    PointGISceneView m = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
    skyOnly(m, 16, 16);
    m.GI->ReadHDRImage(m.Renderer, sixteen, w, h);
    const long runs = m.GI->GetStageRuns().at("sky-directions");
    // A camera move after the mean: frame 0's sky is kept (no sky stage) and is the one a
    // new pass computes.
    m.Renderer->GetActiveCamera()->Azimuth(2.0);
    m.Window->Render();
    m.GI->ReadHDRImage(m.Renderer, moved, w, h);
    const long runsAfter = m.GI->GetStageRuns().at("sky-directions");
    PointGISceneView f = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
    f.Renderer->GetActiveCamera()->Azimuth(2.0);
    skyOnly(f, 16, 1);
    f.GI->ReadHDRImage(f.Renderer, movedFresh, w, h);
    f.GI->ReleaseGraphicsResources(f.Window);
    m.GI->ReleaseGraphicsResources(m.Window);
    const double e1 = blockError(one, reference);
    const double e16 = blockError(sixteen, reference);
    std::printf("      sky alone, 16 directions against 1024 (8x8 blocks): one frame %.4f, mean of "
                "16 frames %.4f (ratio %.2f); sky directions run %ld\n", e1, e16, e16 / e1, runs);
    expect(e1 > 0.01 && e16 < 0.6 * e1,
      "progressive frames resample the sky: the mean of 16 frames of 16 directions has at most 0.6x one frame's error against 1024 directions (ratio)",
      e16 / e1);
    expect(runs == 16 * 16, "each of the 16 frames ran its own 16 sky directions", static_cast<double>(runs));
    const double keptError = PointGIRelRMSE(moved, movedFresh);
    expect(runsAfter == runs && keptError < 1e-5,
      "a camera move after the mean keeps frame 0's sky (no sky stage; as a new pass computes it, relative RMSE)",
      keptError);
  }

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
