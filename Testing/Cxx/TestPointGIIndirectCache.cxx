// The per-point indirect-light cache (vtkPointGIPass::CacheIndirectLight,
// vtkPointGIIndirectCachePass) on the diffuse Cornell scene, against a pass
// that recomputes everything every frame (CacheLightStages off: it fills the
// cache each frame, mode 1) and one without the cache (per-pixel light):
//  - the first frame fills it (mode 1) and equals the recomputing pass;
//  - an unchanged frame reuses it (mode 2) and still equals it (relRMSE <= 1e-6:
//    the same view gives the same image);
//  - after a 10 degree orbit it reuses it, shades only the pixels of points not
//    seen before and their filter windows (at most 55% of the covered pixels
//    shaded; measured 49% with whole disks, 50% with splats clipped at edges,
//    the default: at the straight silhouettes more filter windows are
//    incomplete, so more points there stay uncached), and differs from the recomputing pass by at
//    most 4% relative RMSE with the mean within 1% (points keep the light of the
//    view they were first seen in); per-pixel light differs from per-point
//    light by a similar amount (at most 4%);
//  - changing the interleave or the light refills it (mode 1);
//  - without the filter an orbit frame's mean agrees with the recomputing
//    pass's within 2% (the block mask indexed by its own block size);
//  - a scene with specular points does not use it (mode 0).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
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

double MeanRatio(const std::vector<float>& a, const std::vector<float>& b)
{
  double sa = 0.0, sb = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    sa += a[i];
    sb += b[i];
  }
  return sa / std::max(sb, 1e-30);
}
}

int TestPointGIIndirectCache(int, char*[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::CORNELL);
  scene->SetNumberOfPoints(40000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  vtkNew<vtkPointGIPass> cached, fresh, perPixel;
  for (vtkPointGIPass* gi : { cached.Get(), fresh.Get(), perPixel.Get() })
  {
    PointGIUseSceneLight(scene, gi);
    gi->SetNumberOfVPLs(64);
    gi->SetBounces(2);
    gi->SetBounceThreshold(0.0);
  }
  fresh->SetCacheLightStages(false);
  perPixel->SetCacheIndirectLight(false);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  PointGIUseSceneCamera(scene, ren->GetActiveCamera());
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(160, 120);
  win->AddRenderer(ren);

  bool ok = true;
  auto render = [&](vtkPointGIPass* gi, std::vector<float>& img) {
    ren->SetPass(gi);
    win->Render();
    int w, h;
    gi->ReadHDRImage(ren, img, w, h);
  };
  // Fraction of covered pixels the last frame's indirect stage shaded (alpha of
  // the raw indirect target > 0) .
  auto shaded = [&](vtkPointGIPass* gi) {
    std::vector<float> ind, pos;
    int w, h;
    if (!gi->ReadResource(ren, "indirect", ind, w, h) ||
      !gi->ReadResource(ren, "camera-position", pos, w, h))
    {
      return -1.0;
    }
    long covered = 0, done = 0;
    for (size_t i = 3; i < ind.size() && i < pos.size(); i += 4)
    {
      if (pos[i] > 0.0f)
      {
        ++covered;
        done += ind[i] > 0.0f ? 1 : 0;
      }
    }
    return covered > 0 ? double(done) / covered : -1.0;
  };
  auto check = [&](bool good, const char* what) {
    std::printf("%s %s\n", good ? "ok  " : "FAIL", what);
    ok = ok && good;
  };

  std::vector<float> a, b, c;
  render(cached, a);
  render(fresh, b);
  double e = PointGIRelRMSE(a, b);
  std::printf("first frame: mode %d, relRMSE against the recomputing pass %.3g, shaded %.3f\n",
    cached->GetLastIndirectCacheMode(), e, shaded(cached));
  check(cached->GetLastIndirectCacheMode() == 1 && e <= 1e-6, "the first frame fills the cache");

  render(cached, a);
  e = PointGIRelRMSE(a, b);
  const double unchanged = shaded(cached);
  std::printf("unchanged: mode %d, relRMSE %.3g, shaded %.3f\n", cached->GetLastIndirectCacheMode(), e,
    unchanged);
  check(cached->GetLastIndirectCacheMode() == 2 && e <= 1e-6,
    "an unchanged frame reuses the cache and gives the same image");

  ren->GetActiveCamera()->Azimuth(10.0);
  ren->ResetCameraClippingRange();
  render(cached, a);
  const double moved = shaded(cached);
  render(fresh, b);
  render(perPixel, c);
  e = PointGIRelRMSE(a, b);
  const double m = MeanRatio(a, b);
  const double ep = PointGIRelRMSE(c, b);
  std::printf("orbit 10 deg: mode %d, shaded %.3f of the covered pixels, relRMSE against the "
              "recomputing pass %.4f (mean ratio %.4f); per-pixel light against it %.4f\n",
    cached->GetLastIndirectCacheMode(), moved, e, m, ep);
  check(cached->GetLastIndirectCacheMode() == 2 && moved >= 0.0 && moved <= 0.55,
    "after an orbit only the pixels of newly seen points are shaded");
  check(e <= 0.04 && std::fabs(m - 1.0) <= 0.01, "the orbit frame agrees with a recomputed one");
  check(ep <= 0.04, "per-point and per-pixel light agree");

  cached->SetInterleave(2);
  render(cached, a);
  check(cached->GetLastIndirectCacheMode() == 1, "changing the interleave refills the cache");
  render(cached, a);
  check(cached->GetLastIndirectCacheMode() == 2, "and the next frame reuses it");
  cached->SetLightIntensity(cached->GetLightIntensity() * 1.5);
  render(cached, a);
  check(cached->GetLastIndirectCacheMode() == 1, "changing the light refills the cache");

  // Without the filter (window 1, mask blocks still S x S): an orbit frame
  // shades exactly the pixels whose own block shows an uncached point. The
  // mask was once indexed by the filter window instead of the block, which
  // skipped pixels that needed shading (their indirect light black: the image
  // mean 4.7% too dark here, 7% at 100k points and 320 x 240).
  fresh->SetLightIntensity(cached->GetLightIntensity());
  for (vtkPointGIPass* gi : { cached.Get(), fresh.Get() })
  {
    gi->SetFilter(false);
    gi->SetInterleave(4);
  }
  render(cached, a);
  ren->GetActiveCamera()->Azimuth(10.0);
  ren->ResetCameraClippingRange();
  render(cached, a);
  const int noFilterMode = cached->GetLastIndirectCacheMode();
  render(fresh, b);
  const double mf = MeanRatio(a, b);
  std::printf("no filter, orbit 10 deg: mode %d, mean ratio against the recomputing pass %.4f\n",
    noFilterMode, mf);
  check(noFilterMode == 2 && std::fabs(mf - 1.0) <= 0.02,
    "without the filter an orbit frame shades every pixel it needs (mean within 2%)");

  scene->SetScene(vtkPointGISceneSource::CORNELL_GLOSSY);
  render(cached, a);
  check(cached->GetLastIndirectCacheMode() == 0, "a scene with specular points does not use it");

  cached->ReleaseGraphicsResources(win);
  fresh->ReleaseGraphicsResources(win);
  perPixel->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
