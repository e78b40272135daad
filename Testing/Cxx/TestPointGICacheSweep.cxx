// Every cached path gives the image an uncached pass gives, bit for bit, over
// a sweep of VPL counts, ISM tile resolutions and atlas sizes, including tiles
// that the 8192-texel atlas limit shrinks (289 VPLs at ISM 512: 17 tiles per
// row, 8704 > 8192, so the tile becomes 256; 1024 VPLs at 512 -> 256).
// For each case a pass with every cache on renders, in one window:
//   A  the scene's camera              (fills the light-side cache)
//   B  the camera orbited 12 degrees   (replays the light side)
//   C  the light dimmed, camera still  (reuses the camera G-buffer)
//   D  nothing changed                 (re-composes the kept radiance)
// and after each frame a second pass with no cache renders the same state;
// the HDR images must be identical (both are deterministic on one machine).
// With the per-point indirect cache (CacheIndirectLight, diffuse Cornell) the
// reference keeps that cache on too (its frames all fill it, mode 1): frames
// with a still camera must be identical; after the orbit (B, mode 2) points
// keep the light filtered in view A, by design within a relative RMSE of 0.03
// (measured 0.009-0.020).
// Before the ISM tile was clamped in one place (GetEffectiveISMResolution), a
// replay read the atlas with the unclamped tile: 289 VPLs at ISM 512 differed
// by a relative RMSE of 0.0097 here.
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <vector>

namespace
{
struct Case
{
  int VPLs, ISM, Atlas;
  bool IndirectCache;
};

bool Render(vtkRenderWindow* win, vtkRenderer* ren, vtkPointGIPass* gi, std::vector<float>& hdr)
{
  ren->SetPass(gi);
  win->Render();
  int w = 0, h = 0;
  return gi->GetLastFrameRanGI() && gi->ReadHDRImage(ren, hdr, w, h) && !hdr.empty();
}
}

int TestPointGICacheSweep(int, char*[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::CORNELL);
  scene->SetNumberOfPoints(20000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(96, 72);
  win->AddRenderer(ren);

  // The clamped cases need a 4352^2 atlas (76 MB): one of them is enough here.
  const Case cases[] = { { 256, 0, 1024, false }, { 256, 0, 1024, true }, { 289, 512, 1024, false },
    { 100, 0, 512, false }, { 64, 128, 1024, true }, { 30, 8, 1024, false } };
  int failures = 0, compared = 0;
  for (const Case& c : cases)
  {
    {
      const int indirectCache = c.IndirectCache ? 1 : 0;
      vtkNew<vtkPointGIPass> cached, fresh;
      for (vtkPointGIPass* gi : { cached.Get(), fresh.Get() })
      {
        PointGIUseSceneLight(scene, gi);
        gi->SetNumberOfVPLs(c.VPLs);
        gi->SetISMResolution(c.ISM);
        gi->SetISMAtlasResolution(c.Atlas);
        gi->SetBounces(2);
        gi->SetBounceThreshold(0.0);
        gi->SetCacheIndirectLight(indirectCache != 0);
      }
      fresh->SetCacheLightStages(false);
      fresh->SetCacheCameraGBuffer(false);
      PointGIUseSceneCamera(scene, ren->GetActiveCamera());
      const double intensity = cached->GetLightIntensity();
      const char* frames[] = { "A first", "B camera orbited", "C light dimmed", "D unchanged" };
      const bool expectReplay[] = { false, true, false, true };
      const bool expectCamera[] = { false, false, true, true };
      const bool expectRadiance[] = { false, false, false, true };
      for (int f = 0; f < 4; ++f)
      {
        if (f == 1)
        {
          ren->GetActiveCamera()->Azimuth(12.0);
        }
        if (f == 2)
        {
          cached->SetLightIntensity(0.6 * intensity);
          fresh->SetLightIntensity(0.6 * intensity);
        }
        std::vector<float> a, b;
        const bool ok = Render(win, ren, cached, a) && Render(win, ren, fresh, b);
        const double e = ok ? PointGIRelRMSE(a, b) : 1e30;
        const bool paths = cached->GetLastFrameReusedLight() == expectReplay[f] &&
          cached->GetLastFrameReusedCamera() == expectCamera[f] &&
          cached->GetLastFrameReusedRadiance() == expectRadiance[f];
        // The per-point indirect cache shows, after a camera move, the light the
        // points got in the view that filled it (by design, 1-2% relative RMSE
        // against per-pixel filtering: vtkPointGIPass::CacheIndirectLight).
        const double limit = (indirectCache && f == 1) ? 0.03 : 0.0;
        const bool pass = ok && e <= limit && paths;
        ++compared;
        std::printf("%s VPLs %4d ISM %3d (tile %3d) atlas %4d, indirect cache %d, %-17s: replay %d "
                    "camera %d radiance %d indirect mode %d, relRMSE against uncached %.3g\n",
          pass ? "ok  " : "FAIL", c.VPLs, c.ISM, cached->GetEffectiveISMResolution(), c.Atlas,
          indirectCache, frames[f], cached->GetLastFrameReusedLight(),
          cached->GetLastFrameReusedCamera(), cached->GetLastFrameReusedRadiance(),
          cached->GetLastIndirectCacheMode(), e);
        failures += pass ? 0 : 1;
      }
      cached->ReleaseGraphicsResources(win);
      fresh->ReleaseGraphicsResources(win);
    }
  }
  std::printf("%d of %d cached frames differ from the uncached pass or took another path\n",
    failures, compared);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
