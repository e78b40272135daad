#include "vtkPointGISceneAnalysis.h"
#include "vtkPointGIFaults.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
struct Sample
{
  std::array<double, 3> P;
  std::array<double, 3> N; // zero when the point has no usable normal
};

vtkDataArray* NormalsOf(vtkPointSet* data)
{
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* n = pd->GetNormals();
  if (!n)
  {
    n = pd->GetArray("Normals");
  }
  return (n && n->GetNumberOfComponents() == 3) ? n : nullptr;
}

std::vector<Sample> Gather(const std::vector<vtkPointGISceneAnalysis::Input>& inputs)
{
  vtkIdType total = 0;
  for (const auto& in : inputs)
  {
    total += in.Data ? in.Data->GetNumberOfPoints() : 0;
  }
  std::vector<Sample> out;
  if (total <= 0)
  {
    return out;
  }
  const double stride =
    std::max(1.0, static_cast<double>(total) / vtkPointGISceneAnalysis::SampleBudget);
  out.reserve(static_cast<size_t>(total / stride) + inputs.size() + 1);
  for (const auto& in : inputs)
  {
    if (!in.Data || in.Data->GetNumberOfPoints() == 0 || !in.Data->GetPoints())
    {
      continue;
    }
    vtkPoints* pts = in.Data->GetPoints();
    vtkDataArray* normals = NormalsOf(in.Data);
    const vtkIdType n = in.Data->GetNumberOfPoints();
    for (double x = 0.0; x < static_cast<double>(n); x += stride)
    {
      const vtkIdType i = static_cast<vtkIdType>(x);
      Sample s;
      pts->GetPoint(i, s.P.data());
      s.N = { 0.0, 0.0, 0.0 };
      if (normals)
      {
        normals->GetTuple(i, s.N.data());
      }
      if (in.Matrix)
      {
        double p4[4] = { s.P[0], s.P[1], s.P[2], 1.0 }, q[4];
        in.Matrix->MultiplyPoint(p4, q);
        s.P = { q[0], q[1], q[2] };
        double n4[4] = { s.N[0], s.N[1], s.N[2], 0.0 }, m[4];
        in.Matrix->MultiplyPoint(n4, m);
        s.N = { m[0], m[1], m[2] };
      }
      if (!std::isfinite(s.P[0]) || !std::isfinite(s.P[1]) || !std::isfinite(s.P[2]))
      {
        continue;
      }
      const double len = vtkMath::Norm(s.N.data());
      if (len > 0.0 && std::isfinite(len))
      {
        for (double& c : s.N)
        {
          c /= len;
        }
      }
      else
      {
        s.N = { 0.0, 0.0, 0.0 };
      }
      out.push_back(s);
    }
  }
  return out;
}

bool FieldUp(const std::vector<vtkPointGISceneAnalysis::Input>& inputs, double up[3])
{
  for (const auto& in : inputs)
  {
    vtkFieldData* fd = in.Data ? in.Data->GetFieldData() : nullptr;
    vtkDataArray* a = fd ? fd->GetArray("UpDirection") : nullptr;
    if (a && a->GetNumberOfComponents() == 3 && a->GetNumberOfTuples() > 0)
    {
      a->GetTuple(0, up);
      if (in.Matrix)
      {
        double n4[4] = { up[0], up[1], up[2], 0.0 }, m[4];
        in.Matrix->MultiplyPoint(n4, m);
        std::copy_n(m, 3, up);
      }
      const double len = vtkMath::Norm(up);
      if (len > 0.0 && std::isfinite(len))
      {
        vtkMath::MultiplyScalar(up, 1.0 / len);
        return true;
      }
    }
  }
  return false;
}

bool HasCRS(const std::vector<vtkPointGISceneAnalysis::Input>& inputs)
{
  for (const auto& in : inputs)
  {
    vtkFieldData* fd = in.Data ? in.Data->GetFieldData() : nullptr;
    auto crs = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("CRS")) : nullptr;
    if (crs && crs->GetNumberOfValues() > 0 && !crs->GetValue(0).empty())
    {
      return true;
    }
  }
  return false;
}

void FindUp(const std::vector<vtkPointGISceneAnalysis::Input>& inputs,
  const std::vector<Sample>& samples, vtkPointGISceneAnalysis::Result& r)
{
  if (FieldUp(inputs, r.Up))
  {
    r.UpSource = "field";
    return;
  }
  if (HasCRS(inputs))
  {
    r.Up[0] = r.Up[1] = 0.0;
    r.Up[2] = 1.0;
    r.UpSource = "crs";
    return;
  }
  if (vtkPointGIFaultActive("up-default")) // planted fault: a viewer's default up
  {
    r.Up[0] = r.Up[2] = 0.0;
    r.Up[1] = 1.0;
    r.UpSource = "default";
    return;
  }
  // The normals: scanned surfaces face up, walls come in opposite pairs.
  const double cos30 = std::cos(vtkMath::RadiansFromDegrees(30.0));
  size_t withNormal = 0;
  double count[6] = { 0, 0, 0, 0, 0, 0 };
  double mean[3] = { 0, 0, 0 };
  for (const Sample& s : samples)
  {
    if (s.N[0] == 0.0 && s.N[1] == 0.0 && s.N[2] == 0.0)
    {
      continue;
    }
    ++withNormal;
    for (int a = 0; a < 3; ++a)
    {
      mean[a] += s.N[a];
      if (s.N[a] > cos30)
      {
        count[2 * a] += 1.0;
      }
      else if (s.N[a] < -cos30)
      {
        count[2 * a + 1] += 1.0;
      }
    }
  }
  const size_t n = samples.size();
  for (int k = 0; k < 6; ++k)
  {
    r.AxisFractions[k] = n ? count[k] / static_cast<double>(n) : 0.0;
  }
  if (withNormal > 0 && 2 * withNormal >= n)
  {
    double score[3];
    int sign[3];
    for (int a = 0; a < 3; ++a)
    {
      const double fp = count[2 * a] / withNormal, fm = count[2 * a + 1] / withNormal;
      const double hi = std::max(fp, fm), lo = std::min(fp, fm);
      score[a] = hi > 0.0 ? hi * (1.0 - lo / hi) * (1.0 - lo / hi) : 0.0;
      sign[a] = fp >= fm ? 1 : -1;
    }
    int best = 0;
    for (int a = 1; a < 3; ++a)
    {
      best = score[a] > score[best] ? a : best;
    }
    double second = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      second = a != best ? std::max(second, score[a]) : second;
    }
    if (score[best] >= 0.05 && score[best] >= 1.3 * second)
    {
      r.Up[0] = r.Up[1] = r.Up[2] = 0.0;
      r.Up[best] = sign[best];
      r.UpSource = "normals";
      return;
    }
  }
  // The shape: a flat cloud's smallest principal axis.
  if (n >= 3)
  {
    double c[3] = { 0, 0, 0 };
    for (const Sample& s : samples)
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] += s.P[a];
      }
    }
    vtkMath::MultiplyScalar(c, 1.0 / n);
    double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    for (const Sample& s : samples)
    {
      const double d[3] = { s.P[0] - c[0], s.P[1] - c[1], s.P[2] - c[2] };
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          cov[i][j] += d[i] * d[j];
        }
      }
    }
    double* rows[3] = { cov[0], cov[1], cov[2] };
    double w[3], v[3][3];
    double* vrows[3] = { v[0], v[1], v[2] };
    if (vtkMath::Jacobi(rows, w, vrows)) // eigenvalues descending, vectors in columns
    {
      if (w[1] > 0.0 && w[2] < 0.25 * w[1])
      {
        double e[3] = { v[0][2], v[1][2], v[2][2] };
        vtkMath::Normalize(e);
        int axis = 0;
        for (int a = 1; a < 3; ++a)
        {
          axis = std::fabs(e[a]) > std::fabs(e[axis]) ? a : axis;
        }
        if (std::fabs(e[axis]) > std::cos(vtkMath::RadiansFromDegrees(15.0)))
        {
          e[0] = e[1] = e[2] = 0.0;
          e[axis] = 1.0;
        }
        const double m = vtkMath::Dot(mean, e);
        const bool signFromNormals = withNormal > 0 && std::fabs(m) > 0.2 * withNormal;
        const double s = signFromNormals ? (m > 0.0 ? 1.0 : -1.0) : (e[axis] >= 0.0 ? 1.0 : -1.0);
        for (int a = 0; a < 3; ++a)
        {
          r.Up[a] = s * e[a];
        }
        r.UpSource = "shape";
        return;
      }
    }
  }
  r.Up[0] = r.Up[1] = 0.0;
  r.Up[2] = 1.0;
  r.UpSource = "default";
}

void Bounds(const std::vector<Sample>& samples, double b[6])
{
  b[0] = b[2] = b[4] = VTK_DOUBLE_MAX;
  b[1] = b[3] = b[5] = -VTK_DOUBLE_MAX;
  for (const Sample& s : samples)
  {
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], s.P[a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], s.P[a]);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkPointGISceneAnalysis::Result vtkPointGISceneAnalysis::EstimateUp(const std::vector<Input>& inputs)
{
  return Analyse(inputs); // the enclosure costs one pass over the sampled points more
}

//------------------------------------------------------------------------------
vtkPointGISceneAnalysis::Result vtkPointGISceneAnalysis::Analyse(
  const std::vector<Input>& inputs, const double* up)
{
  Result r;
  const std::vector<Sample> samples = Gather(inputs);
  if (samples.empty())
  {
    r.UpSource = "default";
    return r;
  }
  r.Valid = true;
  Bounds(samples, r.Bounds);
  double given[3] = { 0, 0, 0 };
  if (up)
  {
    std::copy_n(up, 3, given);
  }
  const double len = vtkMath::Norm(given);
  if (len > 0.0 && std::isfinite(len))
  {
    for (int a = 0; a < 3; ++a)
    {
      r.Up[a] = given[a] / len;
    }
    r.UpSource = "setting";
  }
  else
  {
    FindUp(inputs, samples, r);
  }

  // Which way the normals face: away from the centre or towards it.
  {
    const double c[3] = { 0.5 * (r.Bounds[0] + r.Bounds[1]), 0.5 * (r.Bounds[2] + r.Bounds[3]),
      0.5 * (r.Bounds[4] + r.Bounds[5]) };
    double sum = 0.0;
    size_t count = 0;
    for (const Sample& s : samples)
    {
      if (s.N[0] == 0.0 && s.N[1] == 0.0 && s.N[2] == 0.0)
      {
        continue;
      }
      const double d = (s.P[0] - c[0]) * s.N[0] + (s.P[1] - c[1]) * s.N[1] + (s.P[2] - c[2]) * s.N[2];
      sum += d > 0.0 ? 1.0 : (d < 0.0 ? -1.0 : 0.0);
      ++count;
    }
    r.Outwardness = count ? sum / count : 0.0;
    r.InwardNormals = r.Outwardness < -0.2;
  }

  // The ground plane's axes and each point's height.
  double u[3], v[3];
  vtkMath::Perpendiculars(r.Up, u, v, 0.0);
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  std::vector<std::array<double, 3>> q(samples.size());
  for (size_t i = 0; i < samples.size(); ++i)
  {
    const double* p = samples[i].P.data();
    q[i] = { vtkMath::Dot(p, u), vtkMath::Dot(p, v), vtkMath::Dot(p, r.Up) };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], q[i][a]);
      hi[a] = std::max(hi[a], q[i][a]);
    }
  }
  const double height = hi[2] - lo[2];
  if (!(height > 0.0))
  {
    return r; // a flat sheet: open
  }
  constexpr int G = 24;
  std::vector<unsigned char> flags(G * G, 0); // 1: occupied, 2: low points, 4: a ceiling above
  for (size_t idx = 0; idx < q.size(); ++idx)
  {
    const auto& p = q[idx];
    const double* n = samples[idx].N.data();
    const bool hasNormal = n[0] != 0.0 || n[1] != 0.0 || n[2] != 0.0;
    // A ceiling faces down; a point without a normal might.
    const bool ceiling = !hasNormal || vtkMath::Dot(n, r.Up) < -0.25;
    int gi[2];
    for (int a = 0; a < 2; ++a)
    {
      const double ext = hi[a] - lo[a];
      gi[a] = ext > 0.0 ? std::min(G - 1, static_cast<int>((p[a] - lo[a]) / ext * G)) : 0;
    }
    unsigned char& f = flags[gi[1] * G + gi[0]];
    f |= 1;
    const double t = (p[2] - lo[2]) / height;
    f |= t <= 0.25 ? 2 : 0;
    f |= (t >= 0.75 && ceiling) ? 4 : 0;
  }
  int occupied = 0, roofed = 0;
  for (unsigned char f : flags)
  {
    occupied += (f & 1) ? 1 : 0;
    roofed += (f & 7) == 7 ? 1 : 0;
  }
  r.RoofedFraction = occupied ? static_cast<double>(roofed) / occupied : 0.0;
  r.Enclosed = r.RoofedFraction >= 0.6;
  return r;
}

//------------------------------------------------------------------------------
bool vtkPointGISceneAnalysis::Inside(const Result& r, const double eye[3])
{
  if (!r.Valid)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(eye[a] > r.Bounds[2 * a] && eye[a] < r.Bounds[2 * a + 1]))
    {
      return false;
    }
  }
  return true;
}
