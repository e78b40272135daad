// Unit checks of VPL seeding (paper 4.1, hierarchical sample warping).
// (a) CORNELL, 100 VPLs (not a power of two): the VPL buffer is N texels wide;
//     every VPL is valid (the whole cone hits surfaces), inside the spot cone
//     (angle to the axis <= cutoff + 0.5 degree: one light G-buffer texel is
//     ~0.1 degree) and on the scene surface (distance to the nearest analytic
//     rectangle <= 2 x the largest splat radius, since the light G-buffer holds
//     splat positions and a splat overhangs its rectangle's edge by up to a
//     radius), and in the plane of a rectangle facing the VPL's normal
//     (|offset along the normal| <= 2 mm: splats lie in the tangent plane).
// (b) Density follows importance: PLANE without occluder, 1024 VPLs. From
//     "light-importance" (level 0, r) and "light-position" the expected share
//     of the importance inside the beam (angle < beam) against the falloff band
//     (beam <= angle <= cutoff) is f; the share of VPLs inside the beam must be
//     within 4 binomial sigmas sqrt(f (1 - f) / N) of f. Also checked per ring
//     (4 rings of equal angular width over [0, cutoff]).
#include "PointGITestGeometry.h"
#include "PointGITestUtilities.h"
#include "PointGIPathCheck.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct Setup
{
  vtkNew<vtkPointGISceneSource> scene;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkPointGIPass> gi;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  void Run(int sceneId, bool occluder, int nv)
  {
    scene->SetScene(sceneId);
    scene->SetOccluder(occluder);
    scene->SetNumberOfPoints(40000);
    mapper->SetInputConnection(scene->GetOutputPort());
    actor->SetMapper(mapper);
    vtkPointGIPass::MarkGIProp(actor);
    PointGIUseSceneLight(scene, gi);
    gi->SetShadowMapResolution(256);
    gi->SetBounces(1);
    gi->SetNumberOfVPLs(nv);
    gi->SetISMResolution(16);
    gi->SetDirectLighting(false);
    ren->AddActor(actor);
    ren->SetPass(gi);
    PointGIUseSceneCamera(scene, ren->GetActiveCamera());
    win->SetMultiSamples(0);
    win->SetSize(64, 64);
    win->AddRenderer(ren);
    win->Render();
  }
  // Angle (degrees) between the spot axis and the direction light -> p (p relative to the origin).
  double Angle(const float* p)
  {
    double lp[3], lf[3], cutoff, beam, intensity;
    gi->GetLastLight(lp, lf, cutoff, beam, intensity);
    const double* o = gi->GetPointBuffer()->GetOrigin();
    glm::dvec3 L(lp[0], lp[1], lp[2]), F(lf[0], lf[1], lf[2]);
    glm::dvec3 P(p[0] + o[0], p[1] + o[1], p[2] + o[2]);
    double c = glm::dot(glm::normalize(P - L), glm::normalize(F - L));
    return std::acos(std::min(1.0, std::max(-1.0, c))) * 180.0 / M_PI;
  }
};
}

int TestPointGIVPLSeeding(int, char*[])
{
  int failures = 0;
  {
    const int NV = 100;
    Setup s;
    s.Run(vtkPointGISceneSource::CORNELL, true, NV);
    std::vector<float> vp, vn, vf;
    int w = 0, h = 0, nw = 0, nh = 0;
    if (!s.gi->ReadResource(s.ren, "vpl-position", vp, w, h) ||
      !s.gi->ReadResource(s.ren, "vpl-normal", vn, nw, nh) || nw != w ||
      !s.gi->ReadResource(s.ren, "vpl-flux", vf, nw, nh) || nw != w)
    {
      std::cerr << "no VPL buffer\n";
      return EXIT_FAILURE;
    }
    double lp[3], lf[3], cutoff, beam, intensity;
    s.gi->GetLastLight(lp, lf, cutoff, beam, intensity);
    const std::vector<PointGITestRect> rects = PointGITestSceneRects(s.scene);
    const double* o = s.gi->GetPointBuffer()->GetOrigin();
    const double tolSurface = 2.0 * s.gi->GetPointBuffer()->GetMaximumRadius();
    int valid = 0, outside = 0, off = 0;
    double worstAngle = 0.0, worstDist = 0.0, worstPlane = 0.0, offFlux = 0.0, allFlux = 0.0;
    for (int j = 0; j < w; ++j)
    {
      const float* p = &vp[4 * j];
      if (p[3] <= 0.0f)
      {
        continue;
      }
      ++valid;
      double a = s.Angle(p);
      double d = PointGITestDistanceToScene(rects, glm::dvec3(p[0] + o[0], p[1] + o[1], p[2] + o[2]));
      // Off-plane distance: to the nearest plane among the rectangles facing the VPL's normal.
      const glm::dvec3 P(p[0] + o[0], p[1] + o[1], p[2] + o[2]);
      const glm::dvec3 n(vn[4 * j], vn[4 * j + 1], vn[4 * j + 2]);
      double plane = 1e300;
      for (const PointGITestRect& r : rects)
      {
        if (glm::dot(r.Normal, glm::normalize(n)) > 0.99)
        {
          plane = std::min(plane, std::fabs(glm::dot(P - r.Origin, r.Normal)));
        }
      }
      worstPlane = std::max(worstPlane, plane);
      off += plane > 2e-3 ? 1 : 0;
      if (plane > 2e-3)
      {
        // Diagnosis: a splat of the opposite-facing rectangle (its back seen by the light,
        // normal flipped) shows up as a plane distance ~0 to a rectangle facing -n.
        double back = 1e300;
        for (const PointGITestRect& r : rects)
        {
          if (glm::dot(r.Normal, glm::normalize(n)) < -0.99)
          {
            back = std::min(back, std::fabs(glm::dot(P - r.Origin, r.Normal)));
          }
        }
        offFlux += vf[4 * j] + vf[4 * j + 1] + vf[4 * j + 2];
        std::printf("VPL %d at (%.4f, %.4f, %.4f), normal (%.3f, %.3f, %.3f): no rectangle with "
                    "that normal within 2 mm (nearest such plane %.3f away; nearest plane of a "
                    "rectangle facing the other way %.2g away)\n",
          j, P.x, P.y, P.z, n.x, n.y, n.z, plane, back);
      }
      allFlux += vf[4 * j] + vf[4 * j + 1] + vf[4 * j + 2];
      worstAngle = std::max(worstAngle, a);
      worstDist = std::max(worstDist, d);
      outside += a > cutoff + 0.5 ? 1 : 0;
      off += d > tolSurface ? 1 : 0;
    }
    std::printf("seeding (CORNELL, %d requested): buffer %dx%d, %d valid, max angle to axis %.3f "
                "deg (cutoff %.1f), max distance to the surface %.4g (tolerance %.4g), max "
                "offset from the plane %.3g (tolerance 2e-3); %d outside the cone, %d off the "
                "surface (%.2f%% of the VPL flux)\n",
      NV, w, h, valid, worstAngle, cutoff, worstDist, tolSurface, worstPlane, outside, off, 100.0 * offFlux / allFlux);
    if (w != NV || h != 1 || valid != NV || outside || off)
    {
      ++failures;
    }
    failures += PointGICheckForcedPaths(s.gi, "seeding (CORNELL)") ? 0 : 1;
  }
  {
    const int NV = 1024;
    Setup s;
    s.Run(vtkPointGISceneSource::PLANE, false, NV);
    std::vector<float> imp, lpos, vp;
    int iw = 0, ih = 0, pw = 0, ph = 0, w = 0, h = 0;
    if (!s.gi->ReadResource(s.ren, "light-importance", imp, iw, ih) ||
      !s.gi->ReadResource(s.ren, "light-position", lpos, pw, ph) || iw != pw || ih != ph ||
      !s.gi->ReadResource(s.ren, "vpl-position", vp, w, h))
    {
      std::cerr << "could not read the light G-buffer or the VPLs\n";
      return EXIT_FAILURE;
    }
    double lp[3], lf[3], cutoff, beam, intensity;
    s.gi->GetLastLight(lp, lf, cutoff, beam, intensity);
    const int rings = 4;
    auto ring = [&](double a) { return std::min(rings - 1, static_cast<int>(a / cutoff * rings)); };
    double total = 0.0, inBeam = 0.0, ringImp[rings] = { 0, 0, 0, 0 };
    for (int i = 0; i < iw * ih; ++i)
    {
      const float* p = &lpos[4 * i];
      const double v = imp[4 * i];
      if (v <= 0.0)
      {
        continue;
      }
      double a = s.Angle(p);
      total += v;
      inBeam += a < beam ? v : 0.0;
      ringImp[ring(a)] += v;
    }
    int valid = 0, vBeam = 0, vRing[rings] = { 0, 0, 0, 0 };
    for (int j = 0; j < w; ++j)
    {
      const float* p = &vp[4 * j];
      if (p[3] <= 0.0f)
      {
        continue;
      }
      ++valid;
      double a = s.Angle(p);
      vBeam += a < beam ? 1 : 0;
      vRing[ring(a)] += 1;
    }
    const double f = inBeam / total, fv = double(vBeam) / valid;
    const double sigma = std::sqrt(f * (1.0 - f) / valid);
    std::printf("density (PLANE, %d VPLs, %d valid): importance share in the beam %.4f, VPL share "
                "%.4f, |diff| = %.2f sigma (sigma %.4f, bound 4)\n",
      NV, valid, f, fv, std::fabs(fv - f) / sigma, sigma);
    if (valid != NV || !(std::fabs(fv - f) <= 4.0 * sigma))
    {
      ++failures;
    }
    for (int r = 0; r < rings; ++r)
    {
      double fr = ringImp[r] / total, fvr = double(vRing[r]) / valid;
      double sr = std::sqrt(fr * (1.0 - fr) / valid);
      std::printf("  ring %d (%.1f-%.1f deg): importance %.4f, VPLs %.4f, %.2f sigma\n", r,
        r * cutoff / rings, (r + 1) * cutoff / rings, fr, fvr, std::fabs(fvr - fr) / sr);
      if (!(std::fabs(fvr - fr) <= 4.0 * sr))
      {
        ++failures;
      }
    }
    failures += PointGICheckForcedPaths(s.gi, "density (PLANE)") ? 0 : 1;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
