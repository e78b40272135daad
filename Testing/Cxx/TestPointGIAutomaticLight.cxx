// Automatic light placement (LightMode AUTOMATIC): from inside the closed
// Cornell room (its default camera) the spot must hang inside the room, under
// the ceiling, and light it: at least 30% of the room's pixels receive direct
// light (measured: 48%, about what the room's own spot lights), where the
// outside placement, above the bounds, lights none through the ceiling (under
// 5%: the old behaviour, a dark room). From outside (the camera moved 10 m
// back) the spot sits above the bounds, as for aerial scans.
// LightMode AUTOMATIC, the light that fits the scene (vtkPointGISceneAnalysis):
// the room from inside gets the same spot under the ceiling; the room from
// outside (its normals face inwards: the camera sees the inside through the
// back-facing front wall) the spot under the ceiling too, which lights at least
// 20% of the room's pixels (measured 29%; a spot at the camera, behind the
// front wall, 8%; the spot above the bounds none); a closed box with outward
// normals (a single object: its top faces up, no ceiling) the sun and the sky;
// the same box without normals (no ceiling can be told from a roof) a spot at
// the camera, which lights at least 90% of the box's pixels; the street (an open scene) the sun and the sky,
// with the sun's azimuth over the camera's shoulder, and orbiting the camera
// then keeps the sun (fixed in the world) and the light G-buffer (no redraw).
#include "PointGITestUtilities.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int TestPointGIAutomaticLight(int, char*[])
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 30000, 96, 72);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC_SPOT);
  v.GI->SetLightIntensity(3.14159265358979);
  v.GI->SetBounces(0);
  v.Window->Render();
  const double* b = v.GI->GetPointBuffer()->GetBounds();
  double p[3], f[3], cutoff, beam, intensity;
  v.GI->GetLastLight(p, f, cutoff, beam, intensity);
  const bool inside = p[0] > b[0] && p[0] < b[1] && p[1] > b[2] && p[1] < b[3] && p[2] > b[4] &&
    p[2] < b[5] && p[1] > 0.5 * (b[2] + b[3]);
  int room = 0;
  auto litShare = [&]() {
    std::vector<float> hdr, pos;
    int w, h, pw, ph;
    v.GI->ReadHDRImage(v.Renderer, hdr, w, h);
    v.GI->ReadResource(v.Renderer, "camera-position", pos, pw, ph);
    int lit = 0;
    room = 0;
    for (int i = 0; i < w * h; ++i)
    {
      if (pos[4 * i + 3] > 0.0f)
      {
        ++room;
        lit += (hdr[3 * i] + hdr[3 * i + 1] + hdr[3 * i + 2]) > 3e-3 ? 1 : 0;
      }
    }
    return room ? double(lit) / room : 0.0;
  };
  const double share = litShare();
  // The outside placement for the same view, as an explicit light.
  double up[3], op[3], of[3], oc, ob, oi;
  v.Renderer->GetActiveCamera()->GetViewUp(up);
  vtkPointGIPass::ComputeAutomaticLight(b, up, 3.14159265358979, op, of, oc, ob, oi);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  v.GI->SetLightPosition(op);
  v.GI->SetLightFocalPoint(of);
  v.GI->SetLightCutoffAngle(oc);
  v.GI->SetLightBeamAngle(ob);
  v.GI->SetLightIntensity(oi);
  v.Window->Render();
  const double outsideShare = litShare();
  std::printf("outside placement from the same view: %.0f%% lit\n", 100 * outsideShare);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC_SPOT);
  v.GI->SetLightIntensity(3.14159265358979);
  std::printf("inside view: spot at (%.2f, %.2f, %.2f), cutoff %.1f deg, %s the bounds; %.0f%% "
              "of %d room pixels lit\n",
    p[0], p[1], p[2], cutoff, inside ? "inside" : "OUTSIDE", 100 * share, room);
  bool ok = inside && share >= 0.3 && outsideShare < 0.05;

  vtkCamera* cam = v.Renderer->GetActiveCamera();
  double cp[3];
  cam->GetPosition(cp);
  cam->SetPosition(cp[0], cp[1], cp[2] + 10.0);
  v.Renderer->ResetCameraClippingRange();
  v.Window->Render();
  v.GI->GetLastLight(p, f, cutoff, beam, intensity);
  const bool above = p[1] > b[3];
  std::printf("outside view: spot at (%.2f, %.2f, %.2f), %s the bounds\n", p[0], p[1], p[2],
    above ? "above" : "NOT above");
  ok = ok && above;

  // LIGHT_AUTOMATIC from inside (the scene's camera): the spot under the ceiling.
  PointGIUseSceneCamera(v.Scene, cam);
  v.Renderer->ResetCameraClippingRange();
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC);
  v.Window->Render();
  double ap[3], af[3], ac, abeam, ai;
  v.GI->GetLastLight(ap, af, ac, abeam, ai);
  const std::string inLight = v.GI->GetLastAutomaticLight();
  const bool sameSpot = std::fabs(ap[1] - b[3]) < std::fabs(ap[1] - b[2]) && ap[1] < b[3];
  std::printf("automatic, inside: %s at (%.2f, %.2f, %.2f), up from %s, roofed %.2f\n", inLight.c_str(),
    ap[0], ap[1], ap[2], v.GI->GetLastUpSource(), v.GI->GetLastRoofedFraction());
  ok = ok && inLight == "spot under the ceiling" && sameSpot;

  // From outside (10 m back, a new data version so that it chooses again): a spot at the camera.
  v.Scene->SetSeed(2);
  cam->GetPosition(cp);
  cam->SetPosition(cp[0], cp[1], cp[2] + 10.0);
  v.Renderer->ResetCameraClippingRange();
  v.Window->Render();
  const std::string outLight = v.GI->GetLastAutomaticLight();
  v.GI->GetLastLight(ap, af, ac, abeam, ai);
  const double outShare = litShare();
  std::printf("automatic, outside: %s at (%.2f, %.2f, %.2f), %.0f%% of %d room pixels lit\n",
    outLight.c_str(), ap[0], ap[1], ap[2], 100 * outShare, room);
  ok = ok && outLight == "spot under the ceiling" && outShare >= 0.2 && ap[2] < b[5];

  // A closed box (a cube of side 1, outward normals) seen from outside: a spot at the camera.
  {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> nrm;
    nrm->SetName("Normals");
    nrm->SetNumberOfComponents(3);
    vtkNew<vtkCellArray> verts;
    const int g = 60;
    for (int f = 0; f < 6; ++f)
    {
      const int a = f / 2;
      const double sgn = (f % 2) ? -1.0 : 1.0;
      for (int i = 0; i < g; ++i)
      {
        for (int j = 0; j < g; ++j)
        {
          double p3[3], n3[3] = { 0, 0, 0 };
          p3[a] = 0.5 * sgn;
          p3[(a + 1) % 3] = (i + 0.5) / g - 0.5;
          p3[(a + 2) % 3] = (j + 0.5) / g - 0.5;
          n3[a] = sgn;
          const vtkIdType id = pts->InsertNextPoint(p3);
          nrm->InsertNextTuple(n3);
          verts->InsertNextCell(1, &id);
        }
      }
    }
    vtkNew<vtkPolyData> box;
    box->SetPoints(pts);
    box->SetVerts(verts);
    box->GetPointData()->SetNormals(nrm);
    vtkNew<vtkPolyDataMapper> bm;
    bm->SetInputData(box);
    v.Actor->SetMapper(bm);
    cam->SetPosition(1.8, 1.2, 2.5);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    v.Renderer->ResetCameraClippingRange();
    v.GI->SetUpDirection(0, 1, 0);
    v.GI->SetSkySamples(8);
    v.Window->Render();
    const std::string objectLight = v.GI->GetLastAutomaticLight();
    std::printf("automatic, closed box with outward normals: %s (roofed %.2f)\n", objectLight.c_str(),
      v.GI->GetLastRoofedFraction());
    ok = ok && objectLight == "sun and sky";
    // Without normals: a closed shell, seen from outside: a spot at the camera.
    box->GetPointData()->SetNormals(nullptr);
    box->Modified();
    v.Window->Render();
    const std::string boxLight = v.GI->GetLastAutomaticLight();
    const double boxShare = litShare();
    std::printf("automatic, closed box without normals from outside: %s, %.0f%% of %d box pixels lit "
                "(roofed %.2f)\n", boxLight.c_str(), 100 * boxShare, room, v.GI->GetLastRoofedFraction());
    ok = ok && boxLight == "spot at the camera" && boxShare >= 0.9;
  }
  v.GI->ReleaseGraphicsResources(v.Window);

  // The street, an open scene: the sun and the sky, over the camera's shoulder, fixed in the world.
  PointGISceneView st = PointGIMakeSceneView(vtkPointGISceneSource::STREET, 20000, 96, 72);
  st.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC);
  st.GI->SetBounces(0);
  st.GI->SetSkySamples(8);
  st.Window->Render();
  double sun0[3], az, el;
  st.GI->GetLastSunDirection(sun0);
  st.GI->GetLastSunAngles(az, el);
  // The camera looks from +z (south, seen from above with north -z for up +y) towards -z:
  // the direction to the camera has azimuth 180; the sun 35 degrees clockwise from it.
  double campos[3], camfoc[3];
  st.Renderer->GetActiveCamera()->GetPosition(campos);
  st.Renderer->GetActiveCamera()->GetFocalPoint(camfoc);
  double north[3], east[3], back[3] = { campos[0] - camfoc[0], 0.0, campos[2] - camfoc[2] };
  const double yUp[3] = { 0.0, 1.0, 0.0 };
  vtkPointGIPass::ComputeSunDirection(yUp, 0.0, 0.0, north);
  vtkPointGIPass::ComputeSunDirection(yUp, 90.0, 0.0, east);
  const double camAz = vtkMath::DegreesFromRadians(std::atan2(vtkMath::Dot(back, east), vtkMath::Dot(back, north)));
  const double wantAz = std::fmod(camAz + 35.0 + 720.0, 360.0);
  const std::string stLight = st.GI->GetLastAutomaticLight();
  const long lightRuns = st.GI->GetStageRuns().count("light-gbuffer") ? st.GI->GetStageRuns().at("light-gbuffer") : -1;
  st.Renderer->GetActiveCamera()->Azimuth(40.0);
  st.Renderer->ResetCameraClippingRange();
  st.Window->Render();
  double sun1[3];
  st.GI->GetLastSunDirection(sun1);
  const long lightRuns1 = st.GI->GetStageRuns().count("light-gbuffer") ? st.GI->GetStageRuns().at("light-gbuffer") : -1;
  const double moved = std::sqrt(vtkMath::Distance2BetweenPoints(sun0, sun1));
  std::printf("automatic, street: %s, sun azimuth %.1f (camera %.1f, expected %.1f), elevation %.1f; "
              "after a 40 degree orbit the sun moved by %.2g, light G-buffer runs %ld -> %ld\n",
    stLight.c_str(), az, camAz, wantAz, el, moved, lightRuns, lightRuns1);
  ok = ok && stLight == "sun and sky" && st.GI->GetLastFrameHadSky() &&
    std::fabs(std::remainder(az - wantAz, 360.0)) < 0.5 && std::fabs(el - 45.0) < 1e-6 && moved < 1e-9 &&
    lightRuns1 == lightRuns && lightRuns > 0;
  st.GI->ReleaseGraphicsResources(st.Window);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
