// Splats clipped at sharp edges (vtkPointGIPass::ClipSplatsAtEdges, the clip
// planes of vtkPointGIPointBuffer::UpdateClipPlanes, Shaders/pointgi_splat_clip.glsl).
//  1. Clip planes on the CPU, point-sampled unit cube (exact normals): every
//     point within a splat radius of an edge has a plane, the plane is the
//     neighbouring face's (normal and offset), corner points have two, points
//     far from the edges none, and no plane cuts a splat's own centre.
//  2. Silhouettes, the same cube seen from outside a corner, in each camera
//     G-buffer path (visibility-buffer sprites, the default; direct sprites,
//     POINTGI_GBUFFER=direct; quads): pixels covered outside the cube's
//     analytic projection (ray against the box, a 0.05-spacing margin) are
//     about 0 with clipping and many without, and every pixel whose ray meets
//     a face farther than half a spacing from its edges is covered (no holes).
//  3. Shadow scallops, Cornell scene, direct light, both light G-buffer paths
//     (quads, the default at these counts, and POINTGI_LIGHT_GBUFFER=visibility):
//     pixels on the boxes' side faces whose point is robustly lit (the segment
//     to the spot unblocked from it and from five points a penumbra width
//     around it in the face's plane and off it) must not be shadowed (shadowed / unshadowed radiance < 0.5):
//     about 0 with clipping, many without (the overhang of the top faces in
//     the shadow map).
//  4. Concave edges leave no hole: inside the closed Cornell room every pixel
//     is covered, the image border included, with and without clipping (a
//     camera at (0, 1, 1.45): the ceiling's edge on the right wall runs through
//     pixel centres at the top border; before ClipMargin 3 holes, before the
//     sprites centred outside the view went to the quads 1).
//  5. Noisy normals and an open boundary: a flat square whose normals are
//     tilted by up to 30, 45 or 60 degrees at random gets no clip plane inside
//     (its noise is not an edge) and no hole; its rim is an open boundary: the
//     rim points get boundary lines, and the splats' overhang past the square
//     (covered pixels beyond 0.6 spacings outside it) shrinks to (almost) none.
#include "PointGITestGeometry.h"
#include "PointGITestUtilities.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
const double Spacing = 0.02; // of the cube's sampling grid

// A point-sampled cube [-0.5, 0.5]^3, a jittered n x n grid per face, outward
// normals; optionally (a scan's noise) normals tilted by up to tiltDeg at random
// and points moved off their face by up to offFace x the spacing.
vtkSmartPointer<vtkPolyData> MakeCube(double tiltDeg = 0.0, double offFace = 0.0)
{
  const int n = static_cast<int>(std::lround(1.0 / Spacing));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35), unit(0.0, 1.0);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = -1; side <= 1; side += 2)
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          double p[3], nn[3] = { 0, 0, 0 };
          const double u = -0.5 + (i + 0.5 + jitter(rng)) * Spacing;
          const double v = -0.5 + (j + 0.5 + jitter(rng)) * Spacing;
          p[axis] = 0.5 * side;
          p[(axis + 1) % 3] = u;
          p[(axis + 2) % 3] = v;
          nn[axis] = side;
          if (tiltDeg > 0.0)
          {
            const double tilt = tiltDeg * M_PI / 180.0 * std::sqrt(unit(rng));
            const double phi = 2.0 * M_PI * unit(rng);
            nn[axis] = side * std::cos(tilt);
            nn[(axis + 1) % 3] = std::sin(tilt) * std::cos(phi);
            nn[(axis + 2) % 3] = std::sin(tilt) * std::sin(phi);
            p[axis] += offFace * Spacing * (2.0 * unit(rng) - 1.0);
          }
          pts->InsertNextPoint(p);
          normals->InsertNextTuple(nn);
        }
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->GetPointData()->SetNormals(normals);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  pd->SetVerts(verts);
  return pd;
}

// A flat square [-1, 1]^2 at z = 0, jittered grid, normals tilted by up to maxTiltDeg at random.
vtkSmartPointer<vtkPolyData> MakeNoisyPlane(double maxTiltDeg)
{
  const int n = static_cast<int>(std::lround(2.0 / Spacing));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35), unit(0.0, 1.0);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  const double maxTilt = maxTiltDeg * M_PI / 180.0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      pts->InsertNextPoint(-1.0 + (i + 0.5 + jitter(rng)) * Spacing,
        -1.0 + (j + 0.5 + jitter(rng)) * Spacing, 0.0);
      const double tilt = maxTilt * std::sqrt(unit(rng)); // uniform over the cap's disk
      const double phi = 2.0 * M_PI * unit(rng);
      normals->InsertNextTuple3(
        std::sin(tilt) * std::cos(phi), std::sin(tilt) * std::sin(phi), std::cos(tilt));
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->GetPointData()->SetNormals(normals);
  return pd;
}

// 1b. The planes depend on the geometry only: a rebuild for a new colour keeps
// them (no second computation), one for moved points drops them.
// (`buffer` holds the planes of `in`, whose data is `cube`.)
bool CheckPlanesKeptAcrossMaterialChange(
  vtkPointGIPointBuffer* buffer, vtkPointGIPointBuffer::Input in, vtkPolyData* cube)
{
  const vtkIdType n = buffer->GetNumberOfPoints();
  std::vector<double> before(static_cast<size_t>(8 * n), 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    buffer->GetClipPlanes(i, reinterpret_cast<double(*)[4]>(&before[static_cast<size_t>(8 * i)]));
  }
  const int builds = buffer->GetNumberOfBuilds();
  in.Color[0] = 0.2; // a material change: the buffer is rebuilt
  const bool rebuilt = buffer->Update({ in }) && buffer->GetNumberOfBuilds() == builds + 1;
  bool kept = buffer->HasClipPlanes(); // without UpdateClipPlanes
  for (vtkIdType i = 0; i < n && kept; ++i)
  {
    double planes[2][4] = { { 0, 0, 0, 0 }, { 0, 0, 0, 0 } };
    buffer->GetClipPlanes(i, planes);
    kept = std::equal(&planes[0][0], &planes[0][0] + 8, &before[static_cast<size_t>(8 * i)]);
  }
  // Moved points: the planes must be computed again.
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(cube);
  double p[3];
  moved->GetPoints()->GetPoint(0, p);
  p[0] += 1e-3;
  moved->GetPoints()->SetPoint(0, p);
  in.Data = moved;
  buffer->Update({ in });
  const bool dropped = !buffer->HasClipPlanes();
  const bool ok = rebuilt && kept && dropped;
  std::printf("%s clip planes across rebuilds: colour change rebuilt the buffer %d, kept the planes "
              "%d; moved points dropped them %d\n",
    ok ? "ok  " : "FAIL", rebuilt ? 1 : 0, kept ? 1 : 0, dropped ? 1 : 0);
  return ok;
}

// 1. The planes of the cube's points.
bool CheckCubePlanes(vtkPolyData* cube)
{
  vtkNew<vtkPointGIPointBuffer> buffer;
  vtkPointGIPointBuffer::Input in;
  in.Data = cube;
  buffer->Update({ in });
  buffer->UpdateClipPlanes();
  const vtkIdType n = buffer->GetNumberOfPoints();
  const double r = buffer->GetMaximumRadius();
  const double* origin = buffer->GetOrigin();
  int missing = 0, spurious = 0, wrong = 0, corners = 0, centreCut = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], nn[3];
    cube->GetPoint(i, p);
    cube->GetPointData()->GetNormals()->GetTuple(i, nn);
    double planes[2][4];
    const int count = buffer->GetClipPlanes(i, planes);
    // Distances to the face's edges along its two in-plane axes.
    int nearEdges = 0;
    int edgeAxis[2] = { -1, -1 };
    for (int a = 0; a < 3; ++a)
    {
      if (nn[a] != 0.0)
      {
        continue;
      }
      const double d = 0.5 - std::fabs(p[a]);
      if (d < 0.95 * r)
      {
        edgeAxis[nearEdges < 2 ? nearEdges : 1] = a;
        ++nearEdges;
      }
    }
    const bool far = [&]() {
      for (int a = 0; a < 3; ++a)
      {
        if (nn[a] == 0.0 && 0.5 - std::fabs(p[a]) < 1.05 * vtkPointGIPointBuffer::ClipSearchRadius * r)
        {
          return false;
        }
      }
      return true;
    }();
    if (count < nearEdges)
    {
      ++missing;
    }
    if (far && count > 0)
    {
      ++spurious;
    }
    corners += (nearEdges == 2 && count == 2) ? 1 : 0;
    for (int k = 0; k < count; ++k)
    {
      // Kept: dot(m, x - p) <= o. The centre is kept, and the plane is a face's: m = +-e_a.
      centreCut += planes[k][3] > 0.0 ? 0 : 1;
      int axis = 0;
      for (int a = 1; a < 3; ++a)
      {
        axis = std::fabs(planes[k][a]) > std::fabs(planes[k][axis]) ? a : axis;
      }
      const double side = p[axis] > 0.0 ? 1.0 : -1.0;
      const double expectO = 0.5 - std::fabs(p[axis]);
      const double o = std::max(expectO + vtkPointGIPointBuffer::ClipMargin * r,
        vtkPointGIPointBuffer::ClipMinimumOffset * r);
      if (std::fabs(planes[k][axis] - side) > 2e-3 ||
        std::fabs(planes[k][3] - o) > 2e-3 * std::max(o, r)) // half floats
      {
        if (wrong < 5)
        {
          std::printf("  point %lld (%g %g %g): plane %d = (%g %g %g, %g), expected axis %d side %g "
                      "offset %g\n",
            static_cast<long long>(i), p[0], p[1], p[2], k, planes[k][0], planes[k][1],
            planes[k][2], planes[k][3], axis, side, expectO);
        }
        ++wrong;
      }
    }
    (void)origin;
    (void)edgeAxis;
  }
  const bool ok = missing == 0 && spurious == 0 && wrong == 0 && centreCut == 0 && corners > 0;
  std::printf("%s cube clip planes: %lld points, %lld clipped, %d near an edge without its plane, "
              "%d far from edges with one, %d wrong planes, %d corner points with two, %d cut "
              "centres; %.3f s\n",
    ok ? "ok  " : "FAIL", static_cast<long long>(n),
    static_cast<long long>(buffer->GetNumberOfClippedPoints()), missing, spurious, wrong, corners,
    centreCut, buffer->GetLastClipPlaneSeconds());
  return CheckPlanesKeptAcrossMaterialChange(buffer, in, cube) && ok;
}

// Pixel-centre rays of the renderer's camera (world coordinates).
struct Rays
{
  vtkNew<vtkMatrix4x4> Inverse;
  Rays(vtkRenderer* ren)
  {
    vtkCamera* cam = ren->GetActiveCamera();
    Inverse->DeepCopy(cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
    Inverse->Invert();
  }
  void Get(int i, int j, int w, int h, glm::dvec3& a, glm::dvec3& d) const
  {
    const double nx = (i + 0.5) / w * 2.0 - 1.0, ny = (j + 0.5) / h * 2.0 - 1.0;
    double p0[4] = { nx, ny, -1.0, 1.0 }, p1[4] = { nx, ny, 1.0, 1.0 }, o0[4], o1[4];
    Inverse->MultiplyPoint(p0, o0);
    Inverse->MultiplyPoint(p1, o1);
    a = glm::dvec3(o0[0], o0[1], o0[2]) / o0[3];
    d = glm::normalize(glm::dvec3(o1[0], o1[1], o1[2]) / o1[3] - a);
  }
};

// Entry point of the ray into the box [-e, e]^3 (false: it misses).
bool HitBox(const glm::dvec3& a, const glm::dvec3& d, double e, glm::dvec3& hit)
{
  double t0 = -1e300, t1 = 1e300;
  for (int c = 0; c < 3; ++c)
  {
    if (std::fabs(d[c]) < 1e-300)
    {
      if (std::fabs(a[c]) > e)
      {
        return false;
      }
      continue;
    }
    double ta = (-e - a[c]) / d[c], tb = (e - a[c]) / d[c];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  if (t0 > t1 || t1 < 0.0)
  {
    return false;
  }
  hit = a + t0 * d;
  return true;
}

struct Coverage
{
  int Outside = 0;   // covered pixels whose ray misses the cube (with the margin)
  int Holes = 0;     // uncovered pixels on a face's interior
  int Interior = 0;  // pixels on a face's interior
  bool Valid = false;
};

Coverage MeasureCube(PointGISceneView& v)
{
  Coverage c;
  v.Window->Render();
  std::vector<float> pos;
  int w = 0, h = 0;
  if (!v.GI->GetLastFrameRanGI() || !v.GI->ReadResource(v.Renderer, "camera-position", pos, w, h))
  {
    return c;
  }
  c.Valid = true;
  Rays rays(v.Renderer);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      glm::dvec3 a, d, hit;
      rays.Get(i, j, w, h, a, d);
      const bool covered = pos[4 * (static_cast<size_t>(j) * w + i) + 3] > 0.0f;
      if (!HitBox(a, d, 0.5 + 0.05 * Spacing, hit))
      {
        c.Outside += covered ? 1 : 0;
        continue;
      }
      if (HitBox(a, d, 0.5, hit))
      {
        // On a face, at least half a spacing from its edges?
        int inner = 0;
        for (int k = 0; k < 3; ++k)
        {
          inner += (0.5 - std::fabs(hit[k]) >= 0.5 * Spacing) ? 1 : 0;
        }
        if (inner == 2)
        {
          ++c.Interior;
          c.Holes += covered ? 0 : 1;
        }
      }
    }
  }
  return c;
}

// 2. Silhouettes in each camera G-buffer path (noisy: a scanned cube, the default path only).
bool CheckSilhouettes(vtkPolyData* cube, bool noisy = false)
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::PLANE, 1000, 300, 300);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cube);
  v.Actor->SetMapper(mapper);
  v.GI->SetBounces(0);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC_SPOT);
  vtkCamera* cam = v.Renderer->GetActiveCamera();
  cam->SetPosition(2.1, 1.6, 2.7);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(30.0);
  v.Renderer->ResetCameraClippingRange(-0.9, 0.9, -0.9, 0.9, -0.9, 0.9);
  bool ok = true;
  struct Path
  {
    const char* Name;
    const char* Env;
    bool Sprites;
  };
  const Path paths[] = { { "visibility sprites", "visibility", true },
    { "direct sprites", "direct", true }, { "quads", "visibility", false } };
  for (const Path& p : paths)
  {
    if (noisy && &p != paths)
    {
      break;
    }
    setenv("POINTGI_GBUFFER", p.Env, 1);
    v.GI->SetPointSpriteSplats(p.Sprites);
    v.GI->SetClipSplatsAtEdges(true);
    const Coverage on = MeasureCube(v);
    v.GI->SetClipSplatsAtEdges(false);
    const Coverage off = MeasureCube(v);
    // Clipped: the silhouette within rounding (a pixel centre on the clip line
    // can fall either way), no hole; whole disks overhang by many pixels.
    // A scanned cube: points off the faces reach past them, and some edge
    // points keep whole disks; clipping still removes most of the overhang.
    const bool pass = noisy
      ? (on.Valid && off.Valid && on.Holes <= off.Holes && on.Interior > 20000 &&
          4 * on.Outside < off.Outside)
      : (on.Valid && off.Valid && on.Outside <= 10 && on.Holes == 0 && on.Interior > 20000 &&
          off.Outside >= 20 * std::max(on.Outside, 10));
    std::printf("%s silhouette, %s%s: covered outside the cube %d clipped / %d whole disks; "
                "holes %d / %d of %d interior pixels\n",
      pass ? "ok  " : "FAIL", noisy ? "scanned cube (normals within 15 degrees, 0.1 spacing off "
                                      "the faces), " : "", p.Name, on.Outside, off.Outside, on.Holes,
      off.Holes, on.Interior);
    ok = ok && pass;
  }
  unsetenv("POINTGI_GBUFFER");
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok;
}

// 3. Shadow scallops below the Cornell boxes' top edges.
bool CheckShadows()
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 320, 240);
  v.GI->SetBounces(0);
  const std::vector<PointGITestRect> rects = PointGITestSceneRects(v.Scene);
  double lp[3], lf[3], cutoff, beam, intensity;
  v.Scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const glm::dvec3 light(lp[0], lp[1], lp[2]);
  const int W = 320, H = 240;
  // The box side faces: the rectangles after the room's six, with horizontal normals.
  std::vector<size_t> sides;
  for (size_t k = 6; k < rects.size(); ++k)
  {
    if (std::fabs(rects[k].Normal.y) < 0.5)
    {
      sides.push_back(k);
    }
  }
  // Pixels on a box side face whose point is robustly lit (analytic), with the
  // face it is on: the nearest rectangle the pixel's ray meets.
  struct Sample
  {
    size_t Pixel;
    glm::dvec3 Point;
  };
  std::vector<Sample> samples;
  const double pen = 0.03; // penumbra margin: splat size + 3 x 3 PCF at 1024^2 over the room
  {
    v.Window->Render(); // for the camera's matrices
    Rays rays(v.Renderer);
    for (int j = 0; j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        glm::dvec3 a, d;
        rays.Get(i, j, W, H, a, d);
        double best = 1e300;
        size_t which = rects.size();
        for (size_t k = 0; k < rects.size(); ++k)
        {
          const PointGITestRect& r = rects[k];
          const double den = glm::dot(r.Normal, d);
          if (std::fabs(den) < 1e-12)
          {
            continue;
          }
          const double t = glm::dot(r.Normal, r.Origin - a) / den;
          const glm::dvec3 q = a + t * d - r.Origin;
          const double s = glm::dot(q, r.U) / glm::dot(r.U, r.U);
          const double u = glm::dot(q, r.V) / glm::dot(r.V, r.V);
          if (t > 0.0 && t < best && s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0)
          {
            best = t;
            which = k;
          }
        }
        if (which == rects.size() || std::find(sides.begin(), sides.end(), which) == sides.end() ||
          glm::dot(rects[which].Normal, d) > 0.0)
        {
          continue;
        }
        const glm::dvec3 P = a + best * d;
        const PointGITestRect& f = rects[which];
        bool lit = glm::dot(f.Normal, light - P) > 0.0;
        // Around P in the face's plane (and off it, outwards): not into the box.
        const glm::dvec3 u = pen * glm::normalize(f.U), vv = pen * glm::normalize(f.V);
        const glm::dvec3 offsets[6] = { glm::dvec3(0), u, -u, vv, -vv, pen * f.Normal };
        for (const glm::dvec3& o : offsets)
        {
          lit = lit && !PointGITestSegmentBlocked(rects, P + o, light, 1e-3);
        }
        if (lit)
        {
          samples.push_back({ static_cast<size_t>(j) * W + i, P });
        }
      }
    }
  }
  bool ok = samples.size() > 2000;
  for (const char* path : { "quads", "visibility" })
  {
    setenv("POINTGI_LIGHT_GBUFFER", path, 1);
    int shadowed[2] = { 0, 0 }, checked[2] = { 0, 0 }, lightSprites = 0;
    for (int clip = 1; clip >= 0; --clip)
    {
      v.GI->SetClipSplatsAtEdges(clip != 0);
      std::vector<float> lit, unlit, pos;
      int w, h;
      v.GI->SetShadows(true);
      const int spritePasses = v.GI->GetNumberOfSpritePasses();
      const long cameraRuns = v.GI->GetStageRuns().count("camera-gbuffer")
        ? v.GI->GetStageRuns().at("camera-gbuffer")
        : 0;
      v.Window->Render();
      // The camera G-buffer's sprites (when it was redrawn: CacheCameraGBuffer), and the
      // light G-buffer's on its visibility path.
      lightSprites += v.GI->GetNumberOfSpritePasses() - spritePasses -
        static_cast<int>(v.GI->GetStageRuns().at("camera-gbuffer") - cameraRuns);
      v.GI->ReadHDRImage(v.Renderer, lit, w, h);
      v.GI->ReadResource(v.Renderer, "camera-position", pos, w, h);
      v.GI->SetShadows(false);
      v.Window->Render();
      v.GI->ReadHDRImage(v.Renderer, unlit, w, h);
      const double* origin = v.GI->GetPointBuffer()->GetOrigin();
      for (const Sample& s : samples)
      {
        const float* q = &pos[4 * s.Pixel];
        const glm::dvec3 g(q[0] + origin[0], q[1] + origin[1], q[2] + origin[2]);
        if (q[3] <= 0.0f || glm::length(g - s.Point) > 0.01)
        {
          continue; // the G-buffer shows another surface here (an overhanging splat)
        }
        ++checked[clip];
        const double u = unlit[3 * s.Pixel] + unlit[3 * s.Pixel + 1] + unlit[3 * s.Pixel + 2];
        const double l = lit[3 * s.Pixel] + lit[3 * s.Pixel + 1] + lit[3 * s.Pixel + 2];
        shadowed[clip] += (u > 0.0 && l < 0.5 * u) ? 1 : 0;
      }
    }
    const bool pass = checked[1] > 2000 && shadowed[1] <= 2 && shadowed[0] >= 50 &&
      lightSprites == (std::string(path) == "visibility" ? 2 : 0);
    std::printf("%s shadows, light G-buffer %s: lit box-side pixels shadowed %d of %d clipped / %d "
                "of %d whole disks (%zu analytically lit; light sprite passes %d)\n",
      pass ? "ok  " : "FAIL", path, shadowed[1], checked[1], shadowed[0], checked[0], samples.size(),
      lightSprites);
    ok = ok && pass;
  }
  unsetenv("POINTGI_LIGHT_GBUFFER");
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok;
}

// 4. No hole along the room's concave edges, the image border included: a
// point sprite is clipped by its centre, so points centred just outside the
// view whose splats reach into it are drawn as quads (Shaders/pointgi_splat_vs.glsl;
// before that, 1 and 2 border pixels stayed empty from these cameras).
bool CheckRoomCorners()
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 40000, 200, 150);
  v.Scene->SetSeed(1);
  v.GI->SetBounces(0);
  bool ok = true;
  const double cameras[2][3] = { { 0.0, 1.0, 1.45 }, { 0.3, 0.8, 1.3 } };
  for (const auto& c : cameras)
  {
    vtkCamera* cam = v.Renderer->GetActiveCamera();
    cam->SetPosition(c[0], c[1], c[2]);
    cam->SetFocalPoint(0.0, 1.0, -1.5);
    cam->SetViewUp(0.0, 1.0, 0.0);
    cam->SetViewAngle(55.0);
    v.Renderer->ResetCameraClippingRange();
    int holes[2] = { 0, 0 }, inner[2] = { 0, 0 };
    for (int clip = 0; clip <= 1; ++clip)
    {
      v.GI->SetClipSplatsAtEdges(clip != 0);
      v.Window->Render();
      std::vector<float> pos;
      int w = 0, h = 0;
      v.GI->ReadResource(v.Renderer, "camera-position", pos, w, h);
      const int border = 6;
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          const bool hole = !(pos[4 * (static_cast<size_t>(j) * w + i) + 3] > 0.0f);
          holes[clip] += hole ? 1 : 0;
          inner[clip] += (hole && i >= border && j >= border && i < w - border && j < h - border) ? 1 : 0;
        }
      }
    }
    const bool pass = holes[1] == 0 && holes[0] == 0 && inner[1] == 0;
    std::printf("%s room from (%g, %g, %g): holes %d clipped / %d whole disks (%d / %d away from "
                "the border)\n",
      pass ? "ok  " : "FAIL", c[0], c[1], c[2], holes[1], holes[0], inner[1], inner[0]);
    ok = ok && pass;
  }
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok;
}

// 5. Noisy normals punch no holes.
bool CheckNoisyNormals(double tilt)
{
  vtkSmartPointer<vtkPolyData> plane = MakeNoisyPlane(tilt);
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::PLANE, 1000, 300, 300);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(plane);
  v.Actor->SetMapper(mapper);
  v.GI->SetBounces(0);
  v.GI->SetLightMode(vtkPointGIPass::LIGHT_AUTOMATIC_SPOT);
  vtkCamera* cam = v.Renderer->GetActiveCamera();
  cam->SetPosition(0.3, -0.4, 2.2);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(40.0);
  v.Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -0.1, 0.1);
  bool ok = true;
  int outside = 0; // covered pixels more than 0.6 spacings outside the square, last render
  auto holesIn = [&](int& interior) {
    outside = 0;
    v.Window->Render();
    std::vector<float> pos;
    int w = 0, h = 0;
    v.GI->ReadResource(v.Renderer, "camera-position", pos, w, h);
    Rays rays(v.Renderer);
    int holes = 0;
    interior = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        glm::dvec3 a, d;
        rays.Get(i, j, w, h, a, d);
        const glm::dvec3 P = a + (-a.z / d.z) * d;
        const bool covered = pos[4 * (static_cast<size_t>(j) * w + i) + 3] > 0.0f;
        if (std::fabs(P.x) < 1.0 - Spacing && std::fabs(P.y) < 1.0 - Spacing)
        {
          ++interior;
          holes += covered ? 0 : 1;
        }
        else if (covered && std::max(std::fabs(P.x), std::fabs(P.y)) > 1.0 + 0.6 * Spacing)
        {
          ++outside;
        }
      }
    }
    return holes;
  };
  for (bool sprites : { true, false })
  {
    v.GI->SetPointSpriteSplats(sprites);
    int interior = 0;
    v.GI->SetClipSplatsAtEdges(false);
    const int holesOff = holesIn(interior);
    v.GI->SetClipSplatsAtEdges(true);
    const int holesOn = holesIn(interior);
    // The rim's overhang, from farther away (the whole square in view).
    cam->SetPosition(0.3, -0.4, 4.0);
    v.Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -0.1, 0.1);
    int unused = 0;
    v.GI->SetClipSplatsAtEdges(false);
    holesIn(unused);
    const int outsideOff = outside;
    v.GI->SetClipSplatsAtEdges(true);
    holesIn(unused);
    const int outsideOn = outside;
    cam->SetPosition(0.3, -0.4, 2.2);
    v.Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -0.1, 0.1);
    vtkPointGIPointBuffer* buffer = v.GI->GetPointBuffer();
    const vtkIdType n = buffer->GetNumberOfPoints();
    // Which points got planes: inside the square (more than 1.5 spacings from its
    // border: none should) and on its rim.
    vtkIdType inner = 0, innerClipped = 0, rimClipped = 0;
    for (vtkIdType k = 0; k < n && k < plane->GetNumberOfPoints(); ++k)
    {
      double x[3];
      plane->GetPoint(k, x);
      double planes[2][4];
      const bool has = buffer->GetClipPlanes(k, planes) > 0;
      if (std::max(std::fabs(x[0]), std::fabs(x[1])) < 1.0 - 1.5 * Spacing)
      {
        ++inner;
        innerClipped += has ? 1 : 0;
      }
      else
      {
        rimClipped += has ? 1 : 0;
      }
    }
    // Clipping adds no hole (whole disks of normals tilted this much leave a few already).
    const bool pass = buffer->HasClipPlanes() && interior > 30000 && holesOn <= holesOff &&
      innerClipped <= inner / 1000 && rimClipped > 0 && outsideOff > 50 &&
      4 * outsideOn <= 3 * outsideOff;
    std::printf("%s noisy normals (up to %g degrees), %s: %lld of %lld inner points clipped, %lld rim "
                "points; holes %d clipped / %d whole disks in %d interior pixels; covered outside "
                "the square %d clipped / %d whole disks\n",
      pass ? "ok  " : "FAIL", tilt, sprites ? "sprites" : "quads", static_cast<long long>(innerClipped),
      static_cast<long long>(inner), static_cast<long long>(rimClipped), holesOn, holesOff,
      interior, outsideOn, outsideOff);
    ok = ok && pass;
  }
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok;
}
}

int TestPointGIEdgeClip(int, char*[])
{
  vtkSmartPointer<vtkPolyData> cube = MakeCube();
  bool ok = CheckCubePlanes(cube);
  ok = CheckSilhouettes(cube) && ok;
  ok = CheckSilhouettes(MakeCube(15.0, 0.1), true) && ok;
  ok = CheckShadows() && ok;
  ok = CheckRoomCorners() && ok;
  for (double tilt : { 30.0, 45.0, 60.0 })
  {
    ok = CheckNoisyNormals(tilt) && ok;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
