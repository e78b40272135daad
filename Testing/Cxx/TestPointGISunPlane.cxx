// Analytic checks of the sun (vtkPointGIPass::LIGHT_SUN, a directional light)
// on the PLANE scene: a 4 x 4 floor (y = 0, normal +y, albedo rho = 0.5) and a
// 0.4 x 0.4 occluder square at y = 0.5 (x in [0.4, 0.8], z in [-0.2, 0.2],
// facing up like the floor).
//
// The sun is given by azimuth and elevation in the frame of the up direction
// (0, 1, 0). The expected direction towards it is written out here from the
// documented convention (vtkPointGIPass::SetSunAzimuth), on purpose without
// vtkPointGIPass::ComputeSunDirection: north is +y projected on the ground,
// which for up = +y is -z; east = north x up = +x; azimuth clockwise from north,
//   s = cos(el) (sin(az) east + cos(az) north) + sin(el) up.
//
// (a) Direct light, per pixel: every floor pixel outside the occluder's shadow
//     has the HDR radiance (each channel c)
//         L_c = rho / pi * DNI * colour_c * sin(el)
//     within 0.5% (the bound is 2%); every pixel in the umbra (the
//     square projected onto the floor along -s, shrunk by the splat and PCF
//     size) is 0; the penumbra band and pixels that see the occluder are
//     skipped. Enough umbra pixels must be checked, so a wrong azimuth (the
//     shadow elsewhere) fails. Two suns: (az 30, el 55) and (az 250, el 35).
// (b) Units of the sun's VPLs: with one bounce, the first VPL set's flux sums to
//     the flux the sun delivers to the lit floor,
//         Phi = DNI * lum(colour) * sin(el) * (A_floor - A_shadow + A_occluder),
//     A_floor = 16, A_shadow = A_occluder = 0.16 (the whole shadow lies on the
//     floor, and the occluder's top is lit), within 2% (splats overhang the
//     floor's edges by a fraction of a spacing).
//
// Measured (llvmpipe, 200 x 200, 60k points): worst relative error 0.0000% in
// (a), the VPL flux 0.9% above Phi in (b).
#include "PointGIPathCheck.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;
const double Color[3] = { 1.0, 0.8, 0.6 };
const double DNI = 2.0;

struct Result
{
  int Lit = 0, Umbra = 0, Bad = 0;
  double WorstRel = 0.0;
  double VPLFlux = 0.0, ExpectedFlux = 0.0;
  bool Valid = false;
  bool Paths = true;
};

void SunToward(double azDeg, double elDeg, double s[3])
{
  const double az = azDeg * Pi / 180.0, el = elDeg * Pi / 180.0;
  const double north[3] = { 0.0, 0.0, -1.0 }, east[3] = { 1.0, 0.0, 0.0 }, up[3] = { 0, 1, 0 };
  for (int i = 0; i < 3; ++i)
  {
    s[i] = std::cos(el) * (std::sin(az) * east[i] + std::cos(az) * north[i]) + std::sin(el) * up[i];
  }
}

Result RenderAndCheck(double azDeg, double elDeg, int bounces, const char* label)
{
  Result res;
  const int W = 200, H = 200;
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetOccluder(true);
  scene->SetNumberOfPoints(60000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  vtkNew<vtkPointGIPass> gi;
  gi->SetLightMode(vtkPointGIPass::LIGHT_SUN);
  gi->SetUpDirection(0.0, 1.0, 0.0);
  gi->SetSunAzimuth(azDeg);
  gi->SetSunElevation(elDeg);
  gi->SetSunIrradiance(DNI);
  gi->SetSunColor(Color[0], Color[1], Color[2]);
  gi->SetSkyIrradiance(0.0); // the sun alone (the sky: TestPointGISky)
  gi->SetBounces(bounces);
  gi->SetDirectLighting(true);
  if (bounces > 0)
  {
    gi->SetNumberOfVPLs(1024);
    gi->SetISMResolution(16);
  }

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetViewUp(0.0, 0.0, -1.0);
  cam->SetViewAngle(45.0);
  // Close over the occluder, so that its shadow covers many pixels.
  cam->SetPosition(0.7, 2.6, 0.2);
  cam->SetFocalPoint(0.7, 0.0, 0.0);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(W, H);
  win->AddRenderer(ren);
  ren->ResetCameraClippingRange();
  win->Render();

  double s[3];
  SunToward(azDeg, elDeg, s);
  double used[3];
  gi->GetLastSunDirection(used);
  const double cosUsed = s[0] * used[0] + s[1] * used[1] + s[2] * used[2];
  if (!(cosUsed > std::cos(0.01 * Pi / 180.0)))
  {
    std::printf("%s: the pass's sun direction (%g %g %g) is not the expected (%g %g %g)  <- FAIL\n",
      label, used[0], used[1], used[2], s[0], s[1], s[2]);
    ++res.Bad;
  }

  std::vector<float> hdr;
  int w = 0, h = 0;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || w != W || h != H)
  {
    std::cerr << label << ": no HDR image\n";
    gi->ReleaseGraphicsResources(win);
    return res;
  }
  res.Valid = true;

  if (bounces > 0)
  {
    // (b) the first VPL set's flux (luminance) against the sun's flux on the lit floor.
    std::vector<float> vf;
    int nw = 0, nh = 0;
    if (!gi->ReadResource(ren, "vpl-flux", vf, nw, nh))
    {
      std::cerr << label << ": no VPL flux\n";
      res.Valid = false;
    }
    for (int j = 0; j < std::min(nw, 1024); ++j)
    {
      const float* f = &vf[4 * j];
      res.VPLFlux += 0.2126 * f[0] + 0.7152 * f[1] + 0.0722 * f[2];
    }
    const double lum = 0.2126 * Color[0] + 0.7152 * Color[1] + 0.0722 * Color[2];
    res.ExpectedFlux = DNI * lum * std::sin(elDeg * Pi / 180.0) * (16.0 - 0.16 + 0.16);
  }

  vtkNew<vtkMatrix4x4> inv;
  inv->DeepCopy(cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  inv->Invert();
  auto unproject = [&](double x, double y, double z, double out[3]) {
    double in[4] = { x, y, z, 1.0 }, o[4];
    inv->MultiplyPoint(in, o);
    for (int i = 0; i < 3; ++i)
    {
      out[i] = o[i] / o[3];
    }
  };
  const double radius = gi->GetPointBuffer()->GetMaximumRadius();
  const double rho = vtkPointGISceneSource::PlaneAlbedo;
  const double yo = vtkPointGISceneSource::PlaneOccluderHeight;
  auto inSquare = [](double x, double z, double margin) {
    return x >= 0.4 - margin && x <= 0.8 + margin && z >= -0.2 - margin && z <= 0.2 + margin;
  };
  const double sinEl = std::sin(elDeg * Pi / 180.0);
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double a[3], b[3];
      const double nx = (i + 0.5) / W * 2.0 - 1.0, ny = (j + 0.5) / H * 2.0 - 1.0;
      unproject(nx, ny, -1.0, a);
      unproject(nx, ny, 1.0, b);
      const double dir[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double to = (yo - a[1]) / dir[1];
      if (inSquare(a[0] + to * dir[0], a[2] + to * dir[2], 2.0 * radius))
      {
        continue; // sees the occluder
      }
      const double t = -a[1] / dir[1];
      const double P[3] = { a[0] + t * dir[0], 0.0, a[2] + t * dir[2] };
      if (std::fabs(P[0]) > 2.0 - 2.0 * radius || std::fabs(P[2]) > 2.0 - 2.0 * radius)
      {
        continue;
      }
      // Where the ray from P towards the sun crosses the occluder's plane.
      const double k = yo / s[1];
      const double cx = P[0] + k * s[0], cz = P[2] + k * s[2];
      const double pen = 4.0 * radius + 0.03;
      const bool umbra = inSquare(cx, cz, -pen);
      if (!umbra && inSquare(cx, cz, pen))
      {
        continue; // penumbra band
      }
      const float* g = &hdr[3 * (static_cast<size_t>(j) * W + i)];
      if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
      {
        ++res.Bad;
        continue;
      }
      if (umbra)
      {
        ++res.Umbra;
        if (bounces == 0 && (g[0] != 0.0f || g[1] != 0.0f || g[2] != 0.0f))
        {
          if (res.Bad < 5)
          {
            std::printf("%s: pixel %d,%d expected 0 (umbra), got %g %g %g\n", label, i, j, g[0],
              g[1], g[2]);
          }
          ++res.Bad;
        }
        continue;
      }
      if (bounces > 0)
      {
        continue; // (b) checks the VPLs, not the pixels
      }
      ++res.Lit;
      for (int c = 0; c < 3; ++c)
      {
        const double expected = rho / Pi * DNI * Color[c] * sinEl;
        const double rel = (g[c] - expected) / expected;
        res.WorstRel = std::max(res.WorstRel, std::fabs(rel));
        if (!(std::fabs(rel) <= 0.005))
        {
          if (res.Bad < 5)
          {
            std::printf("%s: pixel %d,%d channel %d expected %g got %g (%+.3f%%, bound +-0.5%%)\n",
              label, i, j, c, expected, g[c], 100 * rel);
          }
          ++res.Bad;
          break;
        }
      }
    }
  }
  res.Paths = PointGICheckForcedPaths(gi, label);
  gi->ReleaseGraphicsResources(win);
  return res;
}
}

int TestPointGISunPlane(int, char*[])
{
  bool ok = true;
  const double suns[2][2] = { { 30.0, 55.0 }, { 250.0, 35.0 } };
  for (const auto& sun : suns)
  {
    char label[64];
    std::snprintf(label, sizeof(label), "sun az %g el %g", sun[0], sun[1]);
    const Result r = RenderAndCheck(sun[0], sun[1], 0, label);
    std::printf("%s: %d lit floor pixels, %d in the umbra; worst relative error %.4f%% (bound "
                "+-0.5%%); %d failures%s\n",
      label, r.Lit, r.Umbra, 100 * r.WorstRel, r.Bad, r.Bad ? "  <- FAIL" : "");
    const bool enough = r.Lit > 10000 && r.Umbra > 100;
    if (!enough)
    {
      std::printf("%s: too few pixels of some class were checked (the shadow is not where the "
                  "sun puts it?)  <- FAIL\n",
        label);
    }
    ok = ok && r.Valid && r.Paths && r.Bad == 0 && enough;
  }
  {
    const Result r = RenderAndCheck(30.0, 55.0, 1, "sun VPLs");
    const double rel = r.ExpectedFlux > 0 ? r.VPLFlux / r.ExpectedFlux - 1.0 : 1.0;
    const bool fluxOk = r.Valid && std::fabs(rel) <= 0.02;
    std::printf("sun VPLs: first VPL set's flux %.5g W, expected %.5g W (%+.2f%%, bound +-2%%)%s\n",
      r.VPLFlux, r.ExpectedFlux, 100 * rel, fluxOk ? "" : "  <- FAIL");
    ok = ok && fluxOk && r.Paths && r.Bad == 0;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
