// Unit checks of the Imperfect Shadow Maps (paper 4.2).
// (a) CPU, formula header: the paraboloid map round trip
//     unproject(project(d, n), n) = d for 20000 random (normal, direction) pairs
//     (direction in the normal's hemisphere), max angle error < 1e-5 rad; and
//     the Jacobian 4 / (1 + |m|^2)^2 against the solid angle of the unprojected
//     image of a small map square (side h = 0.01, two spherical triangles, Van
//     Oosterom-Strackee) divided by h^2, relative error < 1e-3, over a grid of
//     map points with |m| <= 0.95.
// (b) GPU pull-push on the sphere scene: every splatted texel (> 0) of
//     "ism-raw" holds exactly the same value in the filled "ism" (valid depths
//     left alone); inside each tile's unit disk the fraction of empty (0)
//     texels is smaller after pull-push than before (holes filled).
#include "PointGITestUtilities.h"
#include "PointGIPathCheck.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIFormulas.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
double TriangleSolidAngle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c)
{
  double num = glm::dot(a, glm::cross(b, c));
  double den = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
  return 2.0 * std::atan2(std::fabs(num), den);
}
}

int TestPointGIISMUnits(int, char*[])
{
  int failures = 0;
  // (a) round trip
  std::mt19937 rng(7);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  double worstAngle = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
    if (i < 6) // the axis-aligned normals, both signs (the basis's special cases)
    {
      n = glm::vec3(0.0f);
      n[i % 3] = (i < 3) ? 1.0f : -1.0f;
    }
    glm::vec3 d = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
    if (glm::dot(d, n) < 0.0f)
    {
      d = -d;
    }
    glm::vec2 m = pointgi::pgiParaboloidProject(d, n);
    glm::vec3 back = pointgi::pgiParaboloidUnproject(m, n);
    glm::dvec3 a(d), b(back);
    double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    worstAngle = std::max(worstAngle, angle);
    if (glm::dot(m, m) > 1.0f + 1e-5f)
    {
      ++failures;
    }
  }
  // Jacobian
  double worstJac = 0.0;
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
  const float hs = 0.01f;
  for (float mx = -0.95f; mx <= 0.95f; mx += 0.05f)
  {
    for (float my = -0.95f; my <= 0.95f; my += 0.05f)
    {
      if (mx * mx + my * my > 0.95f * 0.95f)
      {
        continue;
      }
      glm::vec2 m(mx, my);
      glm::dvec3 c00(pointgi::pgiParaboloidUnproject(m + glm::vec2(-hs, -hs) * 0.5f, n));
      glm::dvec3 c10(pointgi::pgiParaboloidUnproject(m + glm::vec2(hs, -hs) * 0.5f, n));
      glm::dvec3 c11(pointgi::pgiParaboloidUnproject(m + glm::vec2(hs, hs) * 0.5f, n));
      glm::dvec3 c01(pointgi::pgiParaboloidUnproject(m + glm::vec2(-hs, hs) * 0.5f, n));
      c00 = glm::normalize(c00);
      c10 = glm::normalize(c10);
      c11 = glm::normalize(c11);
      c01 = glm::normalize(c01);
      double omega = TriangleSolidAngle(c00, c10, c11) + TriangleSolidAngle(c00, c11, c01);
      double fd = omega / (double(hs) * hs);
      double jac = pointgi::pgiParaboloidJacobian(m);
      worstJac = std::max(worstJac, std::fabs(fd - jac) / jac);
    }
  }
  std::printf("paraboloid: max round-trip angle error %.3g rad (bound 1e-5), max Jacobian "
              "relative error vs finite-difference solid angle %.3g (bound 1e-3)\n",
    worstAngle, worstJac);
  if (worstAngle >= 1e-5 || worstJac >= 1e-3)
  {
    ++failures;
  }

  // (b) pull-push
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::SPHERE, 30000, 64, 64);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  const int NV = 64, R = 64;
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(NV);
  gi->SetISMResolution(R);
  gi->SetPullPushIterations(2);
  gi->SetDirectLighting(false);
  win->Render();
  std::vector<float> raw, ism;
  int rw = 0, rh = 0, fw = 0, fh = 0;
  if (!gi->ReadResource(ren, "ism-raw", raw, rw, rh) || !gi->ReadResource(ren, "ism", ism, fw, fh) ||
    rw != fw || rh != fh)
  {
    std::cerr << "could not read the ISM atlas\n";
    return EXIT_FAILURE;
  }
  const int tiles = static_cast<int>(std::ceil(std::sqrt(double(NV))));
  if (rw != tiles * R || rh != tiles * R)
  {
    std::printf("atlas %dx%d, expected %dx%d\n", rw, rh, tiles * R, tiles * R);
    ++failures;
  }
  long inDisk = 0, emptyRaw = 0, emptyFilled = 0, changed = 0, splatted = 0;
  for (int y = 0; y < rh; ++y)
  {
    for (int x = 0; x < rw; ++x)
    {
      const size_t i = 4 * (static_cast<size_t>(y) * rw + x);
      const float r = raw[i], fl = ism[i];
      if (r > 0.0f)
      {
        ++splatted;
        if (fl != r)
        {
          if (changed < 5)
          {
            std::printf("texel %d,%d: raw %.9g, filled %.9g\n", x, y, r, fl);
          }
          ++changed;
        }
      }
      const int j = (x / R) + tiles * (y / R);
      if (j >= NV)
      {
        continue;
      }
      float mx = ((x % R) + 0.5f) / R * 2.0f - 1.0f, my = ((y % R) + 0.5f) / R * 2.0f - 1.0f;
      if (mx * mx + my * my >= 1.0f)
      {
        continue;
      }
      ++inDisk;
      emptyRaw += (r == 0.0f) ? 1 : 0;
      emptyFilled += (fl == 0.0f) ? 1 : 0;
    }
  }
  const double fracRaw = double(emptyRaw) / inDisk, fracFilled = double(emptyFilled) / inDisk;
  std::printf("pull-push (%d VPLs, %d^2 tiles, 2 iterations, 30k points): %ld splatted texels, %ld "
              "changed; empty fraction inside the unit disks: raw %.4f, filled %.4f\n",
    NV, R, splatted, changed, fracRaw, fracFilled);
  if (changed != 0 || splatted == 0 || !(fracFilled < fracRaw))
  {
    ++failures;
  }

  // (c) automatic tile size (ISMResolution 0): the VPLs share an atlas of
  // about ISMAtlasResolution^2 texels, the tile the largest power of two with
  // ceil(sqrt(VPLs)) tiles in it; a fixed ISMResolution makes the atlas grow.
  struct AtlasCase
  {
    int VPLs, Resolution, Atlas, Tile;
  };
  const AtlasCase cases[] = { { 64, 0, 1024, 128 }, { 256, 0, 1024, 64 }, { 1024, 0, 1024, 32 },
    { 100, 0, 1024, 64 }, { 300, 0, 1024, 32 }, { 1024, 0, 4096, 128 }, { 4, 0, 4096, 512 },
    { 1024, 64, 1024, 64 }, { 64, 5, 1024, 8 } };
  for (const AtlasCase& c : cases)
  {
    gi->SetNumberOfVPLs(c.VPLs);
    gi->SetISMResolution(c.Resolution);
    gi->SetISMAtlasResolution(c.Atlas);
    win->Render();
    const int t = static_cast<int>(std::ceil(std::sqrt(double(c.VPLs))));
    int aw = 0, ah = 0;
    if (!gi->ReadResource(ren, "ism-raw", raw, aw, ah))
    {
      std::cerr << "could not read the ISM atlas\n";
      return EXIT_FAILURE;
    }
    const bool ok = gi->GetEffectiveISMResolution() == c.Tile && aw == t * c.Tile && ah == aw &&
      (c.Resolution > 0 || aw <= c.Atlas);
    std::printf("%4d VPLs, ISMResolution %3d, atlas budget %4d: tile %3d (expected %3d), atlas %dx%d %s\n",
      c.VPLs, c.Resolution, c.Atlas, gi->GetEffectiveISMResolution(), c.Tile, aw, ah,
      ok ? "ok" : "WRONG");
    failures += ok ? 0 : 1;
  }
  failures += PointGICheckForcedPaths(gi, "ISM units") ? 0 : 1;
  gi->ReleaseGraphicsResources(win);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
