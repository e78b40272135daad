// LightMode "follow view's lights" (vtkPointGIPass::LIGHT_FOLLOW_ALL): every
// switched-on vtkLight of the renderer drives GI. On the PLANE scene, direct
// light only:
// (a) a positional scene spot S and a directional scene light D give the image
//     of the same lights set explicitly: the sun D (LIGHT_SUN, sky off) plus
//     the added spot S (AddSpotLight), within float rounding (relative RMSE
//     < 1e-5), and more light than either alone;
// (b) a camera light (vtkLight::SetLightTypeToCameraLight: it moves with the
//     camera) redraws the light G-buffer on a camera move, a scene light does not;
// (c) with every light switched off, the automatic spot (the image of
//     LIGHT_AUTOMATIC_SPOT).
#include "PointGITestUtilities.h"

#include "vtkCamera.h"
#include "vtkLight.h"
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
std::vector<float> HDR(PointGISceneView& v)
{
  v.Window->Render();
  std::vector<float> hdr;
  int w = 0, h = 0;
  v.GI->ReadHDRImage(v.Renderer, hdr, w, h);
  return hdr;
}

long Runs(vtkPointGIPass* gi, const char* stage)
{
  const auto& m = gi->GetStageRuns();
  const auto it = m.find(stage);
  return it == m.end() ? 0L : it->second;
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
}

int TestPointGIFollowLights(int, char*[])
{
  bool ok = true;
  auto expect = [&ok](bool c, const char* what) {
    std::printf("%s %s\n", c ? "ok  " : "FAIL", what);
    ok = ok && c;
  };
  char line[256];
  const double sp[3] = { 0.0, 2.0, 0.0 }, sf[3] = { 0.3, 0.0, 0.0 };
  const double dp[3] = { 1.0, 2.0, 0.5 }, df[3] = { 0.0, 0.0, 0.0 };
  const double warm[3] = { 1.0, 0.8, 0.6 };

  // (a) followed lights against the same lights set explicitly.
  PointGISceneView follow = PointGIMakeSceneView(vtkPointGISceneSource::PLANE, 20000, 120, 120);
  follow.GI->SetBounces(0);
  follow.GI->SetLightMode(vtkPointGIPass::LIGHT_FOLLOW_ALL);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(sp[0], sp[1], sp[2]);
  spot->SetFocalPoint(sf[0], sf[1], sf[2]);
  spot->SetConeAngle(40.0);
  spot->SetIntensity(0.8);
  spot->SetDiffuseColor(warm[0], warm[1], warm[2]);
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(dp[0], dp[1], dp[2]);
  sun->SetFocalPoint(df[0], df[1], df[2]);
  sun->SetIntensity(0.5);
  follow.Renderer->AddLight(spot);
  follow.Renderer->AddLight(sun);
  follow.Renderer->SetAutomaticLightCreation(false);
  const std::vector<float> followed = HDR(follow);

  PointGISceneView expl = PointGIMakeSceneView(vtkPointGISceneSource::PLANE, 20000, 120, 120);
  expl.GI->SetBounces(0);
  expl.GI->SetLightMode(vtkPointGIPass::LIGHT_SUN);
  expl.GI->SetSkyIrradiance(0.0);
  const double toward[3] = { dp[0] - df[0], dp[1] - df[1], dp[2] - df[2] };
  expl.GI->SetSunDirection(toward[0], toward[1], toward[2]);
  expl.GI->SetSunIrradiance(0.5 * expl.GI->GetSunIrradiance());
  expl.GI->AddSpotLight(sp, sf, 40.0, std::min(40.0, expl.GI->GetLightBeamAngle()),
    0.8 * expl.GI->GetLightIntensity(), warm);
  const std::vector<float> explicitLights = HDR(expl);
  const double e = PointGIRelRMSE(followed, explicitLights);
  std::snprintf(line, sizeof(line), "a scene spot and a directional light: relative RMSE %.2g against the explicit sun + spot (bound 1e-5)", e);
  expect(!followed.empty() && e < 1e-5, line);

  spot->SwitchOff();
  const double sunOnly = Mean(HDR(follow));
  spot->SwitchOn();
  sun->SwitchOff();
  const double spotOnly = Mean(HDR(follow));
  sun->SwitchOn();
  const double both = Mean(HDR(follow));
  std::snprintf(line, sizeof(line), "both lights %.5f, the sum of each alone %.5f + %.5f (within 0.1%%)", both, sunOnly, spotOnly);
  expect(sunOnly > 0.0 && spotOnly > 0.0 && std::fabs(both / (sunOnly + spotOnly) - 1.0) < 1e-3, line);

  // (b) a camera light moves with the camera: the light side follows it; a scene light stays.
  vtkCamera* cam = follow.Renderer->GetActiveCamera();
  long before = Runs(follow.GI, "light-gbuffer");
  cam->Azimuth(5.0);
  HDR(follow);
  const long sceneRuns = Runs(follow.GI, "light-gbuffer") - before;
  vtkNew<vtkLight> head;
  head->SetLightTypeToCameraLight();
  head->SetPositional(false);
  head->SetIntensity(0.3);
  follow.Renderer->AddLight(head);
  HDR(follow);
  before = Runs(follow.GI, "light-gbuffer");
  cam->Azimuth(5.0);
  HDR(follow);
  const long cameraRuns = Runs(follow.GI, "light-gbuffer") - before;
  std::snprintf(line, sizeof(line), "camera move: %ld light G-buffers redrawn with scene lights only (expected 0), %ld with a camera light (expected 1: its own)",
    sceneRuns, cameraRuns);
  expect(sceneRuns == 0 && cameraRuns == 1, line);

  // (c) no light switched on: the automatic spot.
  spot->SwitchOff();
  sun->SwitchOff();
  head->SwitchOff();
  const std::vector<float> none = HDR(follow);
  follow.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC_SPOT);
  const std::vector<float> automatic = HDR(follow);
  const double ea = PointGIRelRMSE(none, automatic);
  std::snprintf(line, sizeof(line), "every light off: relative RMSE %.2g against the automatic spot (bound 1e-6)", ea);
  expect(!none.empty() && Mean(none) > 0.0 && ea < 1e-6, line);

  follow.GI->ReleaseGraphicsResources(follow.Window);
  expl.GI->ReleaseGraphicsResources(expl.Window);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
