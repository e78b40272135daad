// The light-side cache (vtkPointGIPass::CacheLightStages): a frame whose
// light side did not change runs none of the light-side stages (light
// G-buffer, VPL seeding, ISM, pull-push, redistribution), and invalidation is
// exact: each dependency changed in turn (camera only, exposure, light
// intensity, light position, VPL count, ISM bias, bounces, transport, the
// points, the material) runs exactly the stages it should (stage counters), and
// the image equals that of a pass without the cache rendering the same state
// (relative RMSE <= 1e-6; both are deterministic). The per-point indirect
// cache (CacheIndirectLight) is off here: it makes a camera-only frame show the
// light points got in earlier views (TestPointGIIndirectCache).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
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
const char* LightStages[] = { "light-gbuffer", "vpl-seeding", "ism", "pull-push", "redistribution" };
const char* ViewStages[] = { "camera-gbuffer", "indirect-shading", "direct-lighting", "merge-filter",
  "compose" };

std::map<std::string, long> Runs(vtkPointGIPass* gi)
{
  return gi->GetStageRuns();
}

long Delta(const std::map<std::string, long>& a, const std::map<std::string, long>& b,
  const char* stage)
{
  auto ia = a.find(stage);
  auto ib = b.find(stage);
  return (ib == b.end() ? 0 : ib->second) - (ia == a.end() ? 0 : ia->second);
}

}

int TestPointGILightCache(int, char*[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::CORNELL);
  scene->SetNumberOfPoints(30000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  vtkNew<vtkPointGIPass> cached, fresh;
  for (vtkPointGIPass* gi : { cached.Get(), fresh.Get() })
  {
    PointGIUseSceneLight(scene, gi);
    gi->SetNumberOfVPLs(64);
    gi->SetBounces(2);
    gi->SetBounceThreshold(0.0);
    gi->SetCacheIndirectLight(false);
  }
  fresh->SetCacheLightStages(false);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  PointGIUseSceneCamera(scene, ren->GetActiveCamera());
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(96, 72);
  win->AddRenderer(ren);

  bool ok = true;
  // Render with the cached pass, check which stages ran, compare with the uncached pass.
  auto step = [&](const char* what, bool lightSide) {
    ren->SetPass(cached);
    auto before = Runs(cached);
    win->Render();
    auto after = Runs(cached);
    std::vector<float> a, b;
    int w, h;
    cached->ReadHDRImage(ren, a, w, h);
    ren->SetPass(fresh);
    win->Render();
    fresh->ReadHDRImage(ren, b, w, h);
    bool good = cached->GetLastFrameReusedLight() == !lightSide;
    std::string ran;
    for (const char* st : LightStages)
    {
      long d = Delta(before, after, st);
      ran += std::string(" ") + st + "=" + std::to_string(d);
      good = good && (lightSide ? d >= 1 : d == 0);
    }
    for (const char* st : ViewStages)
    {
      long d = Delta(before, after, st);
      ran += std::string(" ") + st + "=" + std::to_string(d);
      good = good && d >= 1;
    }
    const double e = PointGIRelRMSE(a, b);
    good = good && e <= 1e-6;
    std::printf("%s %s: light side %s; ran%s; relRMSE against no cache %.2g\n", good ? "ok  " : "FAIL",
      what, lightSide ? "recomputed" : "reused", ran.c_str(), e);
    ok = ok && good;
  };

  step("first frame", true);
  step("nothing changed", false);
  ren->GetActiveCamera()->Azimuth(10.0);
  ren->ResetCameraClippingRange();
  step("camera moved", false);
  cached->SetExposure(2.0);
  fresh->SetExposure(2.0);
  step("exposure", false);
  win->SetSize(80, 60);
  step("resize", false);
  for (vtkPointGIPass* gi : { cached.Get(), fresh.Get() })
    gi->SetLightIntensity(gi->GetLightIntensity() * 1.5);
  step("light intensity", true);
  double p[3];
  cached->GetLightPosition(p);
  p[0] += 0.1;
  cached->SetLightPosition(p);
  fresh->SetLightPosition(p);
  step("light position", true);
  cached->SetNumberOfVPLs(128);
  fresh->SetNumberOfVPLs(128);
  step("VPL count", true);
  cached->SetISMBias(0.05);
  fresh->SetISMBias(0.05);
  step("ISM bias", true);
  cached->SetBounces(3);
  fresh->SetBounces(3);
  step("bounces", true);
  cached->SetPreviousVPLOnly(false);
  fresh->SetPreviousVPLOnly(false);
  step("transport", true);
  scene->SetSeed(7);
  step("points", true);
  actor->GetProperty()->SetDiffuseColor(0.9, 0.5, 0.5);
  step("material", true);
  step("nothing changed again", false);

  cached->ReleaseGraphicsResources(win);
  fresh->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
