// Analytic geometry of the built-in rectangle scenes (CORNELL, PLANE) for the
// C++ tests: the rectangles parsed back from
// vtkPointGISceneSource::GetSceneDescriptionJSON() (the scene's one source of
// truth), a segment-versus-rectangle occlusion test and the distance of a
// point to the nearest rectangle.
#ifndef PointGITestGeometry_h
#define PointGITestGeometry_h

#include "vtkPointGISceneSource.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

struct PointGITestRect
{
  glm::dvec3 Origin, U, V, Normal, Albedo;
};

// Every rectangle of the scene's JSON description: each is one line holding
// "origin", "u", "v", "normal" and "albedo", 15 numbers in that order.
inline std::vector<PointGITestRect> PointGITestSceneRects(vtkPointGISceneSource* scene)
{
  std::vector<PointGITestRect> rects;
  const std::string json = scene->GetSceneDescriptionJSON();
  size_t pos = json.find("\"rectangles\"");
  const size_t end = json.find("\"spheres\"");
  if (pos == std::string::npos)
  {
    return rects;
  }
  while ((pos = json.find("{\"origin\"", pos)) != std::string::npos && pos < end)
  {
    const size_t close = json.find('}', pos);
    double v[15];
    int n = 0;
    const char* c = json.c_str() + pos;
    const char* stop = json.c_str() + close;
    while (c < stop && n < 15)
    {
      if ((*c >= '0' && *c <= '9') || *c == '-' || *c == '.')
      {
        char* e = nullptr;
        v[n++] = std::strtod(c, &e);
        c = e;
      }
      else
      {
        ++c;
      }
    }
    if (n == 15)
    {
      PointGITestRect r;
      r.Origin = glm::dvec3(v[0], v[1], v[2]);
      r.U = glm::dvec3(v[3], v[4], v[5]);
      r.V = glm::dvec3(v[6], v[7], v[8]);
      r.Normal = glm::dvec3(v[9], v[10], v[11]);
      r.Albedo = glm::dvec3(v[12], v[13], v[14]);
      rects.push_back(r);
    }
    pos = close;
  }
  return rects;
}

// True when the open segment a -> b crosses a rectangle at a point farther than
// `endGap` (world units) from both ends (the ends themselves lie on surfaces).
inline bool PointGITestSegmentBlocked(
  const std::vector<PointGITestRect>& rects, const glm::dvec3& a, const glm::dvec3& b, double endGap)
{
  const glm::dvec3 d = b - a;
  const double len = glm::length(d);
  if (len <= 2.0 * endGap)
  {
    return false;
  }
  for (const PointGITestRect& r : rects)
  {
    const double den = glm::dot(r.Normal, d);
    if (std::fabs(den) < 1e-12)
    {
      continue;
    }
    const double t = glm::dot(r.Normal, r.Origin - a) / den;
    if (t * len <= endGap || (1.0 - t) * len <= endGap)
    {
      continue;
    }
    const glm::dvec3 q = a + t * d - r.Origin;
    const double s = glm::dot(q, r.U) / glm::dot(r.U, r.U);
    const double u = glm::dot(q, r.V) / glm::dot(r.V, r.V);
    if (s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0)
    {
      return true;
    }
  }
  return false;
}

// Distance from p to the nearest rectangle (to its closest point, edges included).
inline double PointGITestDistanceToScene(const std::vector<PointGITestRect>& rects, const glm::dvec3& p)
{
  double best = 1e300;
  for (const PointGITestRect& r : rects)
  {
    const glm::dvec3 q = p - r.Origin;
    const double s = std::min(1.0, std::max(0.0, glm::dot(q, r.U) / glm::dot(r.U, r.U)));
    const double u = std::min(1.0, std::max(0.0, glm::dot(q, r.V) / glm::dot(r.V, r.V)));
    best = std::min(best, glm::length(p - (r.Origin + s * r.U + u * r.V)));
  }
  return best;
}

#endif
