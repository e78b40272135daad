// Analytic check of direct lighting: a flat point plane (y = 0, albedo rho,
// normal +y) under the PLANE scene's spot light. For each pixel whose surface
// point P lies on the floor, the HDR radiance (every channel) must equal
//     L = f * I * falloff(theta) * cos(theta_surface) / d^2
// within 0.1% inside the beam and 1% in the falloff band (lower and upper
// bounds), be 0 beyond the cutoff, and be 0 in the umbra of the occluder square
// between the light and the floor. Two renders:
//  (a) diffuse, occluder on: f = rho / pi (the umbra is checked);
//  (b) glossy, occluder off: the prop's Specular ks and SpecularPower n add the
//      normalized (Lafortune) Phong lobe documented in Shaders/pointgi_formulas.glsl,
//          f = rho / pi + ks (n + 2) / (2 pi) max(0, cos alpha)^n,
//      alpha the angle between the view direction and the mirror direction of
//      the light direction; the lobe must be a sizeable part of L (at least 20%
//      on many pixels), so that a lobe dropped or scaled breaks the 1% bound.
// The expected value is written out here from those definitions, on purpose
// without Rendering/vtkPointGIFormulas.h (which compiles the shaders' own
// formula file): a wrong term there must not cancel out. The spot's profile is
// Mitsuba's spot (README, vtkPointGIPass.h): 1 inside the beam half-angle,
// falling linearly in angle to 0 at the cutoff half-angle, theta measured at
// the light between the spot axis and the direction to P. P comes from the
// pixel-centre ray of the same camera matrices.
//
// Measured (llvmpipe, 240x240, 90k points): worst relative error in the beam
// 0.0000% in (a), 0.0002% in (b); in the falloff band 0.74% in both (next to
// the skipped 0.01 rad around the beam and cutoff edges). The lobe is at least
// 20% of the diffuse part on 10066 of the 15296 lit pixels of (b), up to 500%.
#include "PointGIPathCheck.h"
#include "PointGITestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;

struct Vec
{
  double x, y, z;
};
Vec Sub(const Vec& a, const Vec& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
double Dot(const Vec& a, const Vec& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec Unit(const Vec& a)
{
  const double n = std::sqrt(Dot(a, a));
  return { a.x / n, a.y / n, a.z / n };
}

// Mitsuba's spot profile, angles in radians.
double SpotProfile(double theta, double beam, double cutoff)
{
  if (theta >= cutoff)
  {
    return 0.0;
  }
  if (theta <= beam)
  {
    return 1.0;
  }
  return (cutoff - theta) / (cutoff - beam);
}

struct Expected
{
  double Radiance = 0.0; ///< the whole L
  double Lobe = 0.0;     ///< the lobe's part of it
  double Theta = 0.0;    ///< angle at the light between the spot axis and P [rad]
};

// L at the floor point P (normal +y) seen from the camera at C, from first principles.
Expected FloorRadiance(const Vec& P, const Vec& C, const Vec& light, const Vec& axis,
  double intensity, double beam, double cutoff, double rho, double ks, double n)
{
  Expected e;
  const Vec toLight = Sub(light, P);
  const double d2 = Dot(toLight, toLight);
  const Vec l = Unit(toLight);
  const Vec fromLight = { -l.x, -l.y, -l.z };
  e.Theta = std::acos(std::max(-1.0, std::min(1.0, Dot(fromLight, axis))));
  const double cosSurface = l.y; // dot(l, (0, 1, 0))
  if (cosSurface <= 0.0)
  {
    return e;
  }
  const double irradiance = intensity * SpotProfile(e.Theta, beam, cutoff) * cosSurface / d2;
  // Mirror direction of l about the normal (0, 1, 0), against the view direction.
  const Vec mirror = { -l.x, l.y, -l.z };
  const double cosAlpha = Dot(mirror, Unit(Sub(C, P)));
  const double lobe = (ks > 0.0 && cosAlpha > 0.0)
    ? ks * (n + 2.0) / (2.0 * Pi) * std::pow(cosAlpha, n)
    : 0.0;
  e.Radiance = (rho / Pi + lobe) * irradiance;
  e.Lobe = lobe * irradiance;
  return e;
}

struct Result
{
  int Beam = 0, Band = 0, Out = 0, Umbra = 0, LobeHeavy = 0, Bad = 0;
  double WorstRel = 0.0, WorstBeam = 0.0, MaxLobeShare = 0.0;
  bool Valid = false;
  bool Paths = true;
};

Result RenderAndCheck(bool occluder, double ks, double shininess, const char* label)
{
  Result res;
  const int W = 240, H = 240;
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetOccluder(occluder);
  scene->SetNumberOfPoints(90000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(ks);
  actor->GetProperty()->SetSpecularPower(shininess);
  vtkPointGIPass::MarkGIProp(actor);

  double lp[3], lf[3], cutoffDeg, beamDeg, intensity;
  scene->GetDefaultLight(lp, lf, cutoffDeg, beamDeg, intensity);
  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetBounces(0); // direct light only

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  double cp[3], cf[3], up[3], angle;
  scene->GetDefaultCamera(cp, cf, up, angle);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);
  // From the +x side, so that the occluder's umbra on the floor is in view.
  cam->SetPosition(2.5, 6.0, 0.0);
  cam->SetFocalPoint(0.4, 0.0, 0.0);
  const Vec C = { 2.5, 6.0, 0.0 };
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(W, H);
  win->AddRenderer(ren);
  win->Render();

  std::vector<float> hdr;
  int w = 0, h = 0;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || w != W || h != H)
  {
    std::cerr << label << ": no HDR image\n";
    gi->ReleaseGraphicsResources(win);
    return res;
  }
  res.Valid = true;

  // Pixel-centre rays from the inverse of the same world -> clip matrix.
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
  // occluder square x in [0.4, 0.8], z in [-0.2, 0.2]
  auto inSquare = [](double x, double z, double margin) {
    return x >= 0.4 - margin && x <= 0.8 + margin && z >= -0.2 - margin && z <= 0.2 + margin;
  };
  const Vec L = { lp[0], lp[1], lp[2] };
  const Vec axis = Unit(Sub(Vec{ lf[0], lf[1], lf[2] }, L));
  const double beam = beamDeg * Pi / 180.0;
  const double cutoff = cutoffDeg * Pi / 180.0;

  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double a[3], b[3];
      double nx = (i + 0.5) / W * 2.0 - 1.0, ny = (j + 0.5) / H * 2.0 - 1.0;
      unproject(nx, ny, -1.0, a);
      unproject(nx, ny, 1.0, b);
      double dir[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      // Skip pixels that see the occluder (or near its edge).
      double to = (yo - a[1]) / dir[1];
      if (occluder && inSquare(a[0] + to * dir[0], a[2] + to * dir[2], 2.0 * radius))
      {
        continue;
      }
      double t = (0.0 - a[1]) / dir[1];
      const Vec P = { a[0] + t * dir[0], 0.0, a[2] + t * dir[2] };
      if (std::fabs(P.x) > 2.0 - 2.0 * radius || std::fabs(P.z) > 2.0 - 2.0 * radius)
      {
        continue;
      }
      // Where the segment P -> light crosses the occluder's plane.
      double s = (yo - P.y) / (L.y - P.y);
      double cx = P.x + s * (L.x - P.x), cz = P.z + s * (L.z - P.z);
      const double pen = 4.0 * radius + 0.05; // splat size + shadow-map filtering
      bool umbra = occluder && inSquare(cx, cz, -pen);
      bool penumbra = occluder && !umbra && inSquare(cx, cz, pen);
      if (penumbra)
      {
        continue;
      }
      const Expected e =
        FloorRadiance(P, C, L, axis, intensity, beam, cutoff, rho, ks, shininess);
      const double edge = 0.01; // radians: pixels this close to the beam or cutoff edge are skipped
      if (std::fabs(e.Theta - cutoff) < edge || std::fabs(e.Theta - beam) < edge)
      {
        continue;
      }
      const float* g = &hdr[3 * (static_cast<size_t>(j) * W + i)];
      if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
      {
        ++res.Bad;
        continue;
      }
      if (e.Theta > cutoff || umbra)
      {
        umbra ? ++res.Umbra : ++res.Out;
        if (g[0] != 0.0f || g[1] != 0.0f || g[2] != 0.0f)
        {
          if (res.Bad < 5)
          {
            std::printf("%s: pixel %d,%d expected 0 (%s), got %g %g %g\n", label, i, j,
              umbra ? "umbra" : "outside", g[0], g[1], g[2]);
          }
          ++res.Bad;
        }
        continue;
      }
      e.Theta < beam ? ++res.Beam : ++res.Band;
      const double share = e.Lobe / (e.Radiance - e.Lobe);
      res.MaxLobeShare = std::max(res.MaxLobeShare, share);
      res.LobeHeavy += share >= 0.2 ? 1 : 0;
      // Bounds: +-0.1% in the beam, +-1% in the falloff band (pixels there span a
      // range of the linear profile).
      const double bound = e.Theta < beam ? 0.001 : 0.01;
      for (int c = 0; c < 3; ++c)
      {
        const double rel = (g[c] - e.Radiance) / e.Radiance;
        res.WorstRel = std::max(res.WorstRel, std::fabs(rel));
        if (e.Theta < beam)
        {
          res.WorstBeam = std::max(res.WorstBeam, std::fabs(rel));
        }
        if (!(rel >= -bound && rel <= bound))
        {
          if (res.Bad < 5)
          {
            std::printf("%s: pixel %d,%d (%s) channel %d expected %g got %g (%+.3f%%, bounds "
                        "+-%g%%)\n",
              label, i, j, e.Theta < beam ? "beam" : "falloff", c, e.Radiance, g[c], 100 * rel,
              100 * bound);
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

int TestPointGIAnalyticPlane(int, char*[])
{
  bool ok = true;
  {
    // (a) diffuse, with the occluder's umbra.
    const Result r = RenderAndCheck(true, 0.0, 0.0, "diffuse");
    std::printf("diffuse: checked %d in beam, %d in falloff band, %d beyond cutoff, %d in umbra; "
                "worst relative error %.4f%% (in the beam %.4f%%; bounds +-1%%, in the beam "
                "+-0.1%%); %d failures%s\n",
      r.Beam, r.Band, r.Out, r.Umbra, 100 * r.WorstRel, 100 * r.WorstBeam, r.Bad,
      r.Bad ? "  <- FAIL" : "");
    const bool enough = r.Beam > 1000 && r.Band > 1000 && r.Out > 1000 && r.Umbra > 50;
    if (!enough)
    {
      std::cerr << "diffuse: too few pixels of some class were checked  <- FAIL\n";
    }
    ok = ok && r.Valid && r.Paths && r.Bad == 0 && enough;
  }
  {
    // (b) glossy: normalized Phong lobe, ks 0.5, n 8 (broad, so that it covers much of the floor).
    const double ks = 0.5, n = 8.0;
    const Result r = RenderAndCheck(false, ks, n, "glossy");
    std::printf("glossy (ks %g, n %g): checked %d in beam, %d in falloff band, %d beyond cutoff; "
                "lobe >= 20%% of the diffuse part on %d pixels (need > 2000), at most %.0f%%; worst "
                "relative error %.4f%% (in the beam %.4f%%; bounds +-1%%, in the beam +-0.1%%); %d "
                "failures%s\n",
      ks, n, r.Beam, r.Band, r.Out, r.LobeHeavy, 100 * r.MaxLobeShare, 100 * r.WorstRel,
      100 * r.WorstBeam, r.Bad, r.Bad ? "  <- FAIL" : "");
    const bool enough = r.Beam > 1000 && r.Band > 1000 && r.Out > 1000 && r.LobeHeavy > 2000;
    if (!enough)
    {
      std::cerr << "glossy: too few pixels of some class were checked  <- FAIL\n";
    }
    ok = ok && r.Valid && r.Paths && r.Bad == 0 && enough;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
