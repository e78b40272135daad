// Automatic light placement (LightMode AUTOMATIC): from inside the closed
// Cornell room (its default camera) the spot must hang inside the room, under
// the ceiling, and light it: at least 30% of the room's pixels receive direct
// light (measured: 48%, about what the room's own spot lights), where the
// outside placement, above the bounds, lights none through the ceiling (under
// 5%: the old behaviour, a dark room). From outside (the camera moved 10 m
// back) the spot sits above the bounds, as for aerial scans.
#include "PointGITestUtilities.h"

#include <cmath>
#include <cstdio>
#include <vector>

int TestPointGIAutomaticLight(int, char*[])
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 30000, 96, 72);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC);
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
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC);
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
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
