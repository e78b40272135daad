// Analytic checks of the sky (vtkPointGISkyPass: each point's sky irradiance
// from its visibility along the sampled sky directions), a uniform sky of
// diffuse horizontal irradiance DHI = 2 W/m^2, the sun off, direct light only,
// up = +y, albedo rho = 0.5 (the points' "albedo" array).
//
// (a) An open plane (the PLANE scene without its occluder): every floor pixel
//     has L = rho / pi * DHI, within 2% (the bound; the sampled
//     directions are normalised so that an open horizontal surface gets the
//     DHI exactly, so the error is the occlusion test's alone). Also with 16
//     samples (the minimum is 8): the open plane does not depend on K.
// (b) A long trench (floor of width w = 1 between two walls of height h = 1,
//     20 long, open at its ends and top): a point on the floor's centre line
//     sees the fraction F = sin(atan(w / 2h)) = 0.4472 of a uniform sky (the
//     view factor of the slot: the cosine-weighted share of the directions
//     between the walls' top edges), so L = rho / pi * DHI * F, within 5%,
//     on the centre strip (|x| < 0.05, |z| < 3). 128 sky samples.
// (c) The cache: a second frame with only the camera moved runs no sky stage
//     ("sky" stage runs stay 1) and gives the same floor radiance.
// (d) The sky's light bounces: with one bounce the trench floor's centre line
//     also receives the sky light the walls reflect once. For the infinite
//     trench (2D view factors, Hottel's crossed strings): a wall point at
//     height y sees the sky fraction F_w(y) = (1 - sin(atan((h - y) / w))) / 2,
//     so its radiance is rho / pi DHI F_w(y); the floor's centre sees the wall
//     strip dy through d(sin phi) / 2, sin phi = (w/2) / sqrt((w/2)^2 + y^2),
//     so both walls add
//         L1 = rho / pi * 2 * int_0^h (rho DHI F_w(y)) (1/2) |d sin phi / dy| dy
//     (integrated numerically here). The centre strip's L must be
//     L0 + L1 within 8% (VPL noise and the trench's finite length), and L1
//     must be at least half of what it should be (the sky's VPLs exist).
//
// (e) Per-light caching: moving the sun under a uniform sky keeps the sky's per-point
//     visibility (no "sky" stage run; the image equals a fresh pass's), under the CIE
//     clear sky (which follows the sun) it is recomputed.
//
// Measured (llvmpipe): see the printed lines.
#include "PointGITestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;
const double DHI = 2.0;
const double Rho = 0.5;

struct Shot
{
  double Mean = 0.0, Min = 1e30, Max = 0.0;
  int Pixels = 0;
  long SkyRuns = 0;
  bool Valid = false;
};

// Renders `data` (or the plane scene) under the sky; the floor pixels within |x| < xMax, |z| < zMax.
class Rig
{
public:
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPointGIPass> GI;
  vtkNew<vtkRenderer> Ren;
  vtkNew<vtkRenderWindow> Win;

  Rig(vtkPolyData* data, vtkAlgorithm* source, int samples)
  {
    if (data)
    {
      this->Mapper->SetInputData(data);
    }
    else
    {
      this->Mapper->SetInputConnection(source->GetOutputPort());
    }
    this->Actor->SetMapper(this->Mapper);
    vtkPointGIPass::MarkGIProp(this->Actor);
    this->GI->SetLightMode(vtkPointGIPass::LIGHT_SUN);
    this->GI->SetUpDirection(0.0, 1.0, 0.0);
    this->GI->SetSunIrradiance(0.0);
    this->GI->SetSkyIrradiance(DHI);
    this->GI->SetSkyModel(vtkPointGIPass::SKY_UNIFORM);
    this->GI->SetSkySamples(samples);
    this->GI->SetBounces(0);
    this->Ren->AddActor(this->Actor);
    this->Ren->SetPass(this->GI);
    this->Win->SetMultiSamples(0);
    this->Win->SetSize(160, 160);
    this->Win->AddRenderer(this->Ren);
  }
  ~Rig() { this->GI->ReleaseGraphicsResources(this->Win); }

  Shot Render(const double eye[3], double xMax, double zMax)
  {
    Shot s;
    vtkCamera* cam = this->Ren->GetActiveCamera();
    cam->SetPosition(eye[0], eye[1], eye[2]);
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetViewUp(0.0, 0.0, -1.0);
    cam->SetViewAngle(40.0);
    this->Ren->ResetCameraClippingRange();
    this->Win->Render();
    std::vector<float> hdr, pos;
    int w = 0, h = 0, pw = 0, ph = 0;
    if (!this->GI->ReadHDRImage(this->Ren, hdr, w, h) ||
      !this->GI->ReadResource(this->Ren, "camera-position", pos, pw, ph) || pw != w || ph != h)
    {
      return s;
    }
    s.Valid = true;
    std::vector<float> sky;
    int sw = 0, sh = 0;
    if (this->GI->ReadResource(this->Ren, "camera-sky", sky, sw, sh))
    {
      double m = 0.0, a = 0.0;
      for (size_t i = 0; i < sky.size(); i += 4)
      {
        m = std::max(m, static_cast<double>(sky[i]));
        a = std::max(a, static_cast<double>(sky[i + 3]));
      }
      std::printf("  (camera G-buffer's sky irradiance: max %.5g W/m^2, coverage flag max %g)\n", m, a);
    }
    const double* o = this->GI->GetPointBuffer()->GetOrigin(); // positions are relative to it
    double sum = 0.0;
    for (int i = 0; i < w * h; ++i)
    {
      const float* q = &pos[4 * static_cast<size_t>(i)];
      const double p[3] = { q[0] + o[0], q[1] + o[1], q[2] + o[2] };
      if (q[3] <= 0.0f || std::fabs(p[1]) > 1e-3 || std::fabs(p[0]) > xMax || std::fabs(p[2]) > zMax)
      {
        continue; // not the floor strip
      }
      const double L = hdr[3 * static_cast<size_t>(i)];
      sum += L;
      s.Min = std::min(s.Min, L);
      s.Max = std::max(s.Max, L);
      ++s.Pixels;
    }
    s.Mean = s.Pixels ? sum / s.Pixels : 0.0;
    const auto& runs = this->GI->GetStageRuns();
    const auto it = runs.find("sky");
    s.SkyRuns = it == runs.end() ? 0 : it->second;
    return s;
  }
};

bool Report(const char* what, const Shot& s, double expected, double bound, int minPixels)
{
  const double rel = expected > 0 ? s.Mean / expected - 1.0 : 1.0;
  const double spread = expected > 0 ? std::max(s.Max / expected - 1.0, 1.0 - s.Min / expected) : 1.0;
  const bool ok = s.Valid && s.Pixels >= minPixels && std::fabs(rel) <= bound;
  std::printf("%s: %d pixels, mean L %.5f, expected %.5f (%+.2f%%, bound +-%.0f%%; pixels within "
              "%.2f%%)%s\n",
    what, s.Pixels, s.Mean, expected, 100 * rel, 100 * bound, 100 * spread, ok ? "" : "  <- FAIL");
  return ok;
}
}

int TestPointGISky(int, char*[])
{
  bool ok = true;
  {
    // (a) the open plane, 64 and 16 samples.
    vtkNew<vtkPointGISceneSource> scene;
    scene->SetScene(vtkPointGISceneSource::PLANE);
    scene->SetOccluder(false);
    scene->SetNumberOfPoints(40000);
    for (int samples : { 64, 16 })
    {
      Rig rig(nullptr, scene, samples);
      const double eye[3] = { 0.0, 4.0, 0.001 };
      const Shot s = rig.Render(eye, 1.6, 1.6);
      char label[64];
      std::snprintf(label, sizeof(label), "open plane, %d sky samples", samples);
      // Every pixel too: the open plane has no occlusion anywhere.
      const bool each = s.Valid && s.Min >= 0.98 * Rho / Pi * DHI && s.Max <= 1.02 * Rho / Pi * DHI;
      ok = Report(label, s, Rho / Pi * DHI, 0.02, 5000) && ok;
      if (!each)
      {
        std::printf("open plane, %d samples: some pixel is off by more than 2%% (min %.5f, max %.5f)  <- FAIL\n",
          samples, s.Min, s.Max);
        ok = false;
      }
    }
  }
  {
    // (b) the trench, and (c) the cache on a camera move.
    vtkSmartPointer<vtkPolyData> trench = PointGITestTrench(1.0, 1.0, 20.0, 0.05, Rho);
    Rig rig(trench, nullptr, 128);
    const double eye[3] = { 0.0, 5.0, 0.001 };
    const Shot s = rig.Render(eye, 0.05, 3.0);
    const double F = std::sin(std::atan(1.0 / 2.0));
    ok = Report("trench floor centre line, 128 sky samples (F = sin(atan(w/2h)) = 0.4472)", s,
           Rho / Pi * DHI * F, 0.05, 50) && ok;
    const double moved[3] = { 0.3, 5.0, 0.5 };
    const Shot m = rig.Render(moved, 0.05, 3.0);
    const bool cached = m.SkyRuns == s.SkyRuns && s.SkyRuns == 1;
    std::printf("camera move: sky stage runs %ld then %ld (expected 1 and 1)%s\n", s.SkyRuns,
      m.SkyRuns, cached ? "" : "  <- FAIL");
    ok = Report("trench after the camera move", m, Rho / Pi * DHI * F, 0.05, 50) && cached && ok;
  }
  {
    // (d) one bounce of the sky's light in the trench.
    vtkSmartPointer<vtkPolyData> trench = PointGITestTrench(1.0, 1.0, 20.0, 0.05, Rho);
    Rig rig(trench, nullptr, 128);
    rig.GI->SetBounces(1);
    rig.GI->SetNumberOfVPLs(256);
    const double eye[3] = { 0.0, 5.0, 0.001 };
    const Shot s = rig.Render(eye, 0.05, 3.0);
    const double w = 1.0, h = 1.0;
    const double L0 = Rho / Pi * DHI * std::sin(std::atan(w / (2.0 * h)));
    double L1 = 0.0;
    const int steps = 20000;
    for (int k = 0; k < steps; ++k)
    {
      const double y0 = h * k / steps, y1 = h * (k + 1) / steps, y = 0.5 * (y0 + y1);
      const double Fw = 0.5 * (1.0 - std::sin(std::atan((h - y) / w)));
      const double s0 = 0.5 * w / std::sqrt(0.25 * w * w + y0 * y0);
      const double s1 = 0.5 * w / std::sqrt(0.25 * w * w + y1 * y1);
      L1 += Rho / Pi * 2.0 * (Rho * DHI * Fw) * 0.5 * std::fabs(s0 - s1);
    }
    ok = Report("trench floor centre line with one bounce (L0 + L1)", s, L0 + L1, 0.08, 50) && ok;
    const bool bounced = s.Valid && s.Mean - L0 >= 0.5 * L1;
    std::printf("the sky's light bounced: L - L0 = %.5f, L1 = %.5f (at least half)%s\n", s.Mean - L0,
      L1, bounced ? "" : "  <- FAIL");
    ok = ok && bounced;
  }
  {
    // (e) Per-light caching: moving the sun under a uniform or overcast sky leaves the sky's
    //     per-point visibility as it is (its directions and weights do not follow the sun),
    //     and the image equals a fresh pass's; under the CIE clear sky, whose luminance
    //     follows the sun, the same move recomputes it.
    vtkSmartPointer<vtkPolyData> trench = PointGITestTrench(1.0, 1.0, 20.0, 0.05, Rho);
    auto configure = [](vtkPointGIPass* gi, int model, double azimuth) {
      gi->SetSunIrradiance(50.0);
      gi->SetSunElevation(60.0);
      gi->SetSunAzimuth(azimuth);
      gi->SetSkyModel(model);
    };
    auto runs = [](vtkPointGIPass* gi, const char* stage) {
      const auto& r = gi->GetStageRuns();
      const auto it = r.find(stage);
      return it == r.end() ? 0L : it->second;
    };
    Rig rig(trench, nullptr, 64);
    const double eye[3] = { 0.0, 5.0, 0.001 };
    configure(rig.GI, vtkPointGIPass::SKY_UNIFORM, 100.0);
    rig.Render(eye, 0.05, 3.0);
    const long sky0 = runs(rig.GI, "sky"), light0 = runs(rig.GI, "light-gbuffer");
    configure(rig.GI, vtkPointGIPass::SKY_UNIFORM, 160.0);
    rig.Render(eye, 0.05, 3.0);
    const long sky1 = runs(rig.GI, "sky"), light1 = runs(rig.GI, "light-gbuffer");
    std::vector<float> kept, fresh;
    int w = 0, h = 0;
    rig.GI->ReadHDRImage(rig.Ren, kept, w, h);
    double diff = 1.0;
    {
      Rig other(trench, nullptr, 64);
      configure(other.GI, vtkPointGIPass::SKY_UNIFORM, 160.0);
      other.Render(eye, 0.05, 3.0);
      other.GI->ReadHDRImage(other.Ren, fresh, w, h);
      diff = PointGIRelRMSE(kept, fresh);
    }
    const bool keptSky = sky1 == sky0 && light1 > light0 && diff <= 1e-6;
    std::printf("sun moved under a uniform sky: sky stage runs %ld -> %ld, light G-buffer %ld -> %ld, "
                "relRMSE against a fresh pass %.3g%s\n",
      sky0, sky1, light0, light1, diff, keptSky ? "" : "  <- FAIL");
    configure(rig.GI, vtkPointGIPass::SKY_CIE_CLEAR, 160.0);
    rig.Render(eye, 0.05, 3.0);
    const long sky2 = runs(rig.GI, "sky");
    configure(rig.GI, vtkPointGIPass::SKY_CIE_CLEAR, 220.0);
    rig.Render(eye, 0.05, 3.0);
    const long sky3 = runs(rig.GI, "sky");
    const bool clear = sky2 == sky1 + 1 && sky3 == sky2 + 1;
    std::printf("sun moved under the CIE clear sky: sky stage runs %ld -> %ld (it follows the sun)%s\n",
      sky2, sky3, clear ? "" : "  <- FAIL");
    ok = ok && keptSky && clear;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
