// Work skipped when it contributes nothing, and the output unchanged:
//  - a purely diffuse cloud is shaded by shaders built without the specular
//    lobe (PGI_DIFFUSE_ONLY): the image equals the general path's
//    (ForceSpecularPath) within float rounding;
//  - background pixels get no indirect shading: their radiance is exactly 0;
//  - no GI prop visible: no GI stage runs (stage counters unchanged) and the
//    frame is the delegate's plain rendering (LastFrameRanGI false).
// (The light G-buffer is limited to the spot's cone by construction: its
// frustum is the cone's; adaptive bounces: TestPointGICornellBounces.)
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

int TestPointGISkips(int, char*[])
{
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 30000, 96, 72);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  vtkActor* actor = view.Actor;
  gi->SetNumberOfVPLs(64);
  gi->SetBounces(2);
  gi->SetCacheLightStages(false);
  ren->GetActiveCamera()->Dolly(0.6); // some background in view
  ren->ResetCameraClippingRange();
  bool ok = true;
  auto expect = [&ok](bool c, const char* what, double v) {
    std::printf("%s: %s (%.3g)\n", c ? "ok  " : "FAIL", what, v);
    ok = ok && c;
  };

  // Diffuse-only shaders against the general path (the per-point indirect
  // cache off: the general path, which assumes specular points, cannot use it).
  std::vector<float> fast, general, pos;
  int w, h;
  gi->SetCacheIndirectLight(false);
  win->Render();
  gi->ReadHDRImage(ren, fast, w, h);
  gi->SetForceSpecularPath(true);
  win->Render();
  gi->ReadHDRImage(ren, general, w, h);
  gi->SetForceSpecularPath(false);
  gi->SetCacheIndirectLight(true);
  double num = 0, den = 0;
  for (size_t i = 0; i < fast.size(); ++i)
  {
    num += (fast[i] - general[i]) * (fast[i] - general[i]);
    den += general[i] * general[i];
  }
  const double e = std::sqrt(num / std::max(den, 1e-30));
  expect(!fast.empty() && e <= 1e-6, "diffuse-only shaders give the general path's image, relRMSE", e);

  // Background pixels.
  gi->ReadResource(ren, "camera-position", pos, w, h);
  int background = 0;
  double backgroundSum = 0.0;
  for (int i = 0; i < w * h; ++i)
  {
    if (pos[4 * i + 3] <= 0.0f)
    {
      ++background;
      backgroundSum += std::fabs(fast[3 * i]) + std::fabs(fast[3 * i + 1]) + std::fabs(fast[3 * i + 2]);
    }
  }
  expect(background > 100 && backgroundSum == 0.0, "background pixels hold no radiance, count",
    background);

  // No GI prop visible.
  auto before = gi->GetStageRuns();
  actor->VisibilityOff();
  win->Render();
  expect(!gi->GetLastFrameRanGI() && gi->GetStageRuns() == before,
    "hidden GI prop: no GI stage ran", 0.0);
  actor->VisibilityOn();

  gi->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
