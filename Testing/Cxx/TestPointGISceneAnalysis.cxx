// What the data say about themselves (vtkPointGISceneAnalysis), on synthetic
// scenes of each kind, and the automatic exposure's histogram rule
// (vtkPointGIComposePass::ExposureFromHistogram):
//  (a) a terrain with normals, z up: up +z from the normals, open;
//  (b) the same terrain without normals: up +z from the shape;
//  (c) a building's exterior (four walls and a roof, normals outward, y up,
//      the walls' points outnumbering the roof's): up +y from the normals, open;
//  (d) a room (floor, ceiling, four walls, a table; normals inward, z up):
//      enclosed, the camera inside it;
//  (e) an "UpDirection" field-data array wins (-x here); a "CRS" string gives +z;
//  (f) the cloud under an actor matrix (rotated 90 degrees about x): up follows;
//  (g) exposure: a uniform image of luminance Y gives 0.18 / Y (within the
//      bin width), a few very bright pixels do not move it, black pixels do not
//      count, an empty histogram gives 1.
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGIComposePass.h"
#include "vtkPointGISceneAnalysis.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  failures += ok ? 0 : 1;
}

using Sampler = std::function<void(std::mt19937&, double p[3], double n[3])>;

/// n points from samplers chosen with the given weights.
vtkSmartPointer<vtkPolyData> Cloud(int n, const std::vector<std::pair<double, Sampler>>& parts, bool normals)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double total = 0.0;
  for (const auto& p : parts)
  {
    total += p.first;
  }
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> nrm;
  nrm->SetName("Normals");
  nrm->SetNumberOfComponents(3);
  for (int i = 0; i < n; ++i)
  {
    double r = u(rng) * total;
    size_t k = 0;
    while (k + 1 < parts.size() && r > parts[k].first)
    {
      r -= parts[k].first;
      ++k;
    }
    double p[3], q[3];
    parts[k].second(rng, p, q);
    pts->InsertNextPoint(p);
    nrm->InsertNextTuple(q);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  if (normals)
  {
    pd->GetPointData()->SetNormals(nrm);
  }
  return pd;
}

/// A face of an axis-aligned box: axis a fixed at value v, the two others in [lo, hi], normal s along a.
Sampler Face(int a, double v, double s, const double lo[3], const double hi[3])
{
  return [=](std::mt19937& rng, double p[3], double n[3]) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int c = 0; c < 3; ++c)
    {
      p[c] = c == a ? v : lo[c] + u(rng) * (hi[c] - lo[c]);
      n[c] = c == a ? s : 0.0;
    }
  };
}

bool Along(const double up[3], double x, double y, double z)
{
  return std::fabs(up[0] - x) < 1e-6 && std::fabs(up[1] - y) < 1e-6 && std::fabs(up[2] - z) < 1e-6;
}

std::string Describe(const vtkPointGISceneAnalysis::Result& r)
{
  char buf[256];
  std::snprintf(buf, sizeof(buf), "up (%.3g, %.3g, %.3g) from %s, roofed %.2f", r.Up[0], r.Up[1],
    r.Up[2], r.UpSource.c_str(), r.RoofedFraction);
  return buf;
}
} // namespace

int TestPointGISceneAnalysis(int, char*[])
{
  // (a), (b) A terrain: z = small hills over 100 x 100, normals from the slope.
  Sampler terrain = [](std::mt19937& rng, double p[3], double n[3]) {
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    p[0] = u(rng);
    p[1] = u(rng);
    p[2] = 3.0 * std::sin(p[0] / 9.0) * std::cos(p[1] / 13.0);
    const double gx = 3.0 / 9.0 * std::cos(p[0] / 9.0) * std::cos(p[1] / 13.0);
    const double gy = -3.0 / 13.0 * std::sin(p[0] / 9.0) * std::sin(p[1] / 13.0);
    n[0] = -gx;
    n[1] = -gy;
    n[2] = 1.0;
    vtkMath::Normalize(n);
  };
  {
    auto pd = Cloud(20000, { { 1.0, terrain } }, true);
    vtkPointGISceneAnalysis::Input in;
    in.Data = pd;
    auto r = vtkPointGISceneAnalysis::Analyse({ in });
    Check(Along(r.Up, 0, 0, 1) && r.UpSource == "normals" && !r.Enclosed,
      "(a) terrain with normals: up +z from the normals, open (" + Describe(r) + ")");
    auto pd2 = Cloud(20000, { { 1.0, terrain } }, false);
    in.Data = pd2;
    r = vtkPointGISceneAnalysis::Analyse({ in });
    Check(Along(r.Up, 0, 0, 1) && r.UpSource == "shape" && !r.Enclosed,
      "(b) terrain without normals: up +z from the shape, open (" + Describe(r) + ")");
  }
  // (c) A building, y up: walls 10 high around 12 x 8, a flat roof; the long walls
  // (normals +-z) hold more points than the roof (normal +y).
  {
    const double lo[3] = { -6, 0, -4 }, hi[3] = { 6, 10, 4 };
    auto pd = Cloud(30000,
      { { 120, Face(2, 4, 1, lo, hi) }, { 120, Face(2, -4, -1, lo, hi) }, { 80, Face(0, 6, 1, lo, hi) },
        { 80, Face(0, -6, -1, lo, hi) }, { 96, Face(1, 10, 1, lo, hi) } },
      true);
    vtkPointGISceneAnalysis::Input in;
    in.Data = pd;
    auto r = vtkPointGISceneAnalysis::Analyse({ in });
    Check(Along(r.Up, 0, 1, 0) && r.UpSource == "normals" && !r.Enclosed,
      "(c) building exterior: up +y from the normals, open (" + Describe(r) + ")");
  }
  // (d) A room 6 x 5 x 2.6, z up, normals inward, a table top at 0.75.
  {
    const double lo[3] = { 0, 0, 0 }, hi[3] = { 6, 5, 2.6 };
    const double tlo[3] = { 2, 2, 0.75 }, thi[3] = { 3.5, 3, 0.75 };
    auto pd = Cloud(30000,
      { { 30, Face(2, 0, 1, lo, hi) }, { 30, Face(2, 2.6, -1, lo, hi) }, { 13, Face(0, 0, 1, lo, hi) },
        { 13, Face(0, 6, -1, lo, hi) }, { 15.6, Face(1, 0, 1, lo, hi) }, { 15.6, Face(1, 5, -1, lo, hi) },
        { 1.5, Face(2, 0.75, 1, tlo, thi) } },
      true);
    vtkPointGISceneAnalysis::Input in;
    in.Data = pd;
    auto r = vtkPointGISceneAnalysis::Analyse({ in });
    const double inside[3] = { 3, 2.5, 1.6 }, outside[3] = { 3, 12, 1.6 };
    Check(Along(r.Up, 0, 0, 1) && r.Enclosed && vtkPointGISceneAnalysis::Inside(r, inside) &&
        !vtkPointGISceneAnalysis::Inside(r, outside),
      "(d) room: up +z, enclosed, the camera at its centre inside, one outside not (" + Describe(r) + ")");
    // The open scenes are not enclosed; this one is, by a wide margin.
    Check(r.RoofedFraction > 0.9, "(d) room: nearly every column roofed");
  }
  // (e) Metadata: an UpDirection field array (-x), a CRS string (+z).
  {
    auto pd = Cloud(5000, { { 1.0, terrain } }, true);
    vtkNew<vtkDoubleArray> up;
    up->SetName("UpDirection");
    up->SetNumberOfComponents(3);
    up->InsertNextTuple3(-2, 0, 0);
    pd->GetFieldData()->AddArray(up);
    vtkPointGISceneAnalysis::Input in;
    in.Data = pd;
    auto r = vtkPointGISceneAnalysis::EstimateUp({ in });
    Check(Along(r.Up, -1, 0, 0) && r.UpSource == "field", "(e) UpDirection field data: -x (" + Describe(r) + ")");
    auto pd2 = Cloud(5000, { { 1.0, terrain } }, false);
    // stand the terrain on its side (x up) so that only the CRS can say +z
    for (vtkIdType i = 0; i < pd2->GetNumberOfPoints(); ++i)
    {
      double p[3];
      pd2->GetPoints()->GetPoint(i, p);
      pd2->GetPoints()->SetPoint(i, p[2], p[1], p[0]);
    }
    vtkNew<vtkStringArray> crs;
    crs->SetName("CRS");
    crs->InsertNextValue("EPSG:2992");
    pd2->GetFieldData()->AddArray(crs);
    in.Data = pd2;
    r = vtkPointGISceneAnalysis::EstimateUp({ in });
    Check(Along(r.Up, 0, 0, 1) && r.UpSource == "crs", "(e) CRS field data: +z (" + Describe(r) + ")");
  }
  // (f) An actor matrix rotating z to -y: the terrain's up follows it.
  {
    auto pd = Cloud(20000, { { 1.0, terrain } }, true);
    vtkNew<vtkMatrix4x4> m;
    m->SetElement(1, 1, 0);
    m->SetElement(1, 2, 1);
    m->SetElement(2, 1, -1);
    m->SetElement(2, 2, 0); // (x, y, z) -> (x, z, -y)
    vtkPointGISceneAnalysis::Input in;
    in.Data = pd;
    in.Matrix = m;
    auto r = vtkPointGISceneAnalysis::Analyse({ in });
    Check(Along(r.Up, 0, 1, 0), "(f) actor matrix: up follows the rotation to +y (" + Describe(r) + ")");
  }
  // (g) The exposure from a luminance histogram.
  {
    auto binOf = [](double y) { return 1 + static_cast<int>(std::floor((std::log2(y) + 20.0) * 6.0)); };
    unsigned int bins[256] = { 0 };
    bins[binOf(0.5)] = 10000;
    double e = vtkPointGIComposePass::ExposureFromHistogram(bins);
    Check(std::fabs(e * 0.5 / 0.18 - 1.0) < 0.07, "(g) uniform luminance 0.5: exposure 0.36 (" + std::to_string(e) + ")");
    bins[binOf(5000.0)] = 150; // 1.5% of very bright pixels
    bins[0] = 30000;           // black pixels (shadow) do not count
    const double e2 = vtkPointGIComposePass::ExposureFromHistogram(bins);
    Check(std::fabs(e2 / e - 1.0) < 0.02, "(g) 1.5% highlights and black pixels leave it (" + std::to_string(e2) + ")");
    unsigned int none[256] = { 0 };
    none[0] = 100;
    Check(vtkPointGIComposePass::ExposureFromHistogram(none) == 1.0, "(g) nothing lit: exposure 1");
  }
  return failures == 0 ? 0 : 1;
}
