// The light-side cache (vtkPointGIPass::CacheLightStages) and the camera
// G-buffer cache (CacheCameraGBuffer): a frame whose light side did not change
// runs none of the light-side stages (light G-buffer, VPL seeding, ISM,
// pull-push, redistribution); one whose camera, viewport, points and splat
// settings did not change does not redraw the camera G-buffer; one where
// neither changed nor any shading setting runs no shading stage (indirect
// shading, direct lighting, filter) and only re-composes. Invalidation is
// exact: each dependency changed in turn (camera only, exposure, resize,
// light intensity, light position, VPL count, ISM bias, bounces, transport,
// two-sided splats, interleave, direct light, edge clipping, the points, the
// material) runs exactly the stages it should (stage counters; the light
// G-buffer is kept when only VPL settings change, as each light view's G-buffer
// is kept while its own key stands), and the image
// equals that of a pass without either cache rendering the same state
// (relative RMSE <= 1e-6; both are deterministic). The per-point indirect
// cache (CacheIndirectLight) is off here: it makes a camera-only frame show the
// light points got in earlier views (TestPointGIIndirectCache).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIFrameGraph.h"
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
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* LightStages[] = { "light-gbuffer", "vpl-seeding", "ism", "pull-push", "redistribution" };
const char* ShadingStages[] = { "indirect-shading", "direct-lighting", "merge-filter" };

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
  fresh->SetCacheCameraGBuffer(false);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  PointGIUseSceneCamera(scene, ren->GetActiveCamera());
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(96, 72);
  win->AddRenderer(ren);

  bool ok = true;
  // Render with the cached pass, check which stages ran, compare with the uncached pass.
  // light / camera / shading: whether the light-side stages, the camera G-buffer
  // and the shading stages must run (the compose stage always does).
  // lightGBuffer: whether the light G-buffer must be redrawn too (-1: as the light
  // side); it is kept while the light and what it draws stand, whatever the VPL
  // settings (each light view's own key).
  auto step = [&](const char* what, bool light, bool camera, bool shading, int lightGBuffer = -1) {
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
    bool good = cached->GetLastFrameReusedLight() == !light &&
      cached->GetLastFrameReusedCamera() == !camera &&
      cached->GetLastFrameReusedRadiance() == !shading;
    std::string ran;
    auto expect = [&](const char* st, bool must) {
      long d = Delta(before, after, st);
      ran += std::string(" ") + st + "=" + std::to_string(d);
      good = good && (must ? d >= 1 : d == 0);
    };
    for (const char* st : LightStages)
    {
      const bool gbuffer = std::string(st) == "light-gbuffer";
      expect(st, gbuffer && lightGBuffer >= 0 ? lightGBuffer == 1 : light);
    }
    expect("camera-gbuffer", camera);
    for (const char* st : ShadingStages)
    {
      expect(st, shading);
    }
    expect("compose", true);
    const double e = PointGIRelRMSE(a, b);
    good = good && e <= 1e-6;
    std::printf("%s %s: light side %s, camera G-buffer %s, shading %s; ran%s; relRMSE against no "
                "cache %.2g\n",
      good ? "ok  " : "FAIL", what, light ? "recomputed" : "reused", camera ? "redrawn" : "kept",
      shading ? "run" : "kept", ran.c_str(), e);
    ok = ok && good;
  };
  auto both = [&](const std::function<void(vtkPointGIPass*)>& f) {
    f(cached);
    f(fresh);
  };

  step("first frame", true, true, true);
  step("nothing changed", false, false, false);
  ren->GetActiveCamera()->Azimuth(10.0);
  ren->ResetCameraClippingRange();
  step("camera moved", false, true, true);
  both([](vtkPointGIPass* gi) { gi->SetExposure(2.0); });
  step("exposure", false, false, false);
  win->SetSize(80, 60);
  step("resize", false, true, true);
  both([](vtkPointGIPass* gi) { gi->SetLightIntensity(gi->GetLightIntensity() * 1.5); });
  step("light intensity", true, false, true);
  double p[3];
  cached->GetLightPosition(p);
  p[0] += 0.1;
  both([&](vtkPointGIPass* gi) { gi->SetLightPosition(p); });
  step("light position", true, false, true);
  both([](vtkPointGIPass* gi) { gi->SetNumberOfVPLs(128); });
  step("VPL count", true, false, true, 0);
  both([](vtkPointGIPass* gi) { gi->SetISMBias(0.05); });
  step("ISM bias", true, false, true, 0);
  both([](vtkPointGIPass* gi) { gi->SetBounces(3); });
  step("bounces", true, false, true, 0);
  both([](vtkPointGIPass* gi) { gi->SetPreviousVPLOnly(false); });
  step("transport", true, false, true, 0);
  both([](vtkPointGIPass* gi) { gi->SetTwoSided(true); });
  // Two-sided: edges are found with normals compared up to their sign, so the
  // clip planes change and the light side (whose splats are clipped too) reruns.
  step("two-sided splats", true, true, true);
  both([](vtkPointGIPass* gi) { gi->SetInterleave(2); });
  step("interleave", false, false, true);
  both([](vtkPointGIPass* gi) { gi->SetDirectLighting(false); });
  step("direct light off", false, false, true);
  both([](vtkPointGIPass* gi) { gi->SetDirectLighting(true); });
  step("direct light on", false, false, true);
  both([](vtkPointGIPass* gi) { gi->SetClipSplatsAtEdges(false); });
  step("edge clipping off", true, true, true);
  scene->SetSeed(7);
  step("points", true, true, true);
  actor->GetProperty()->SetDiffuseColor(0.9, 0.5, 0.5);
  step("material", true, true, true);
  step("nothing changed again", false, false, false);

  // The stages' declarations (vtkPointGIFrameGraph): every read has an earlier writer,
  // every resource one writer, and the frame lists each node with what it reads.
  const vtkPointGIFrameGraph* graph = cached->GetFrameGraph();
  std::ostringstream listing;
  const_cast<vtkPointGIFrameGraph*>(graph)->Print(listing);
  std::printf("%s: frame graph declarations (%zu errors)\n", graph->GetErrors().empty() ? "ok  " : "FAIL",
    graph->GetErrors().size());
  for (const std::string& e : graph->GetErrors())
  {
    std::printf("      %s\n", e.c_str());
  }
  ok = ok && graph->GetErrors().empty();
  const bool listed = listing.str().find("light-side") != std::string::npos &&
    listing.str().find("reads light-gbuffer/0") != std::string::npos;
  std::printf("%s: the graph lists the light side and its reads\n", listed ? "ok  " : "FAIL");
  ok = ok && listed;

  cached->ReleaseGraphicsResources(win);
  fresh->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
