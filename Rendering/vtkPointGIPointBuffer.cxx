#include "vtkPointGIFaults.h"
#include "vtkPointGIPointBuffer.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <glm/packing.hpp> // packHalf2x16, unpackHalf2x16 (GLSL semantics)
#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <bitset>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <future>
#include <limits>
#ifdef __linux__
#include <sys/resource.h> // setpriority: the background clip-plane task
#include <sys/syscall.h>
#include <unistd.h>
#endif
#include <tuple>

vtkStandardNewMacro(vtkPointGIPointBuffer);

struct vtkPointGIPointBuffer::Internals
{
  std::vector<float> Positions; // 4 per point
  std::vector<float> Normals;   // 4 per point while a build lasts; then packed (PackedNormals)
  std::vector<uint32_t> PackedNormals; // 2 per point after a build: normal, ks, clip flag, area (PackNormals)
  std::vector<float> Materials; // 4 per point while a build lasts; then packed (PackedMaterials)
  std::vector<uint32_t> PackedMaterials; // 2 per point after a build: albedo and shininess, half floats (PackMaterials)
  std::vector<float> Areas;     // 1 per point while a build lasts: surface area it stands for (then in PackedNormals)
  std::vector<float> Levels;    // 1 per point: its COPC octree level (empty: no input has COPCLevel)
  std::vector<uint32_t> Clip;   // edge clip planes: the table of CompactClipPlanes (index, then clipped points)
  bool ClipValid = false;       // Clip holds the planes of the current points
  bool ClipIgnoresSign = false; // SetClipIgnoresNormalSign
  bool ClipChanged = false;     // Clip is newer than its GPU copy
  std::vector<double> Signature;
  bool CPUChanged = false;
  vtkSmartPointer<vtkMultiProcessController> Controller; // SetController
  bool Distributed() const
  {
    return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
  }
  GLuint Buffers[6] = { 0, 0, 0, 0, 0, 0 }; // bindings 0-3, the clip planes (binding 7), own points (10)
  std::vector<uint32_t> Own; // distributed: the buffer indices of this rank's own points
  double UploadedBytes = 0.0; // the GPU buffers' sizes after the last Upload
  double PointBytes = 0.0;    // ... of bindings 0-3 (positions, packed normals and materials, areas)
  std::vector<float> Groups; // with a controller, during a build: each point's input (-1: own radius)
  vtkOpenGLRenderWindow* Context = nullptr;
  // UpdateClipPlanes(true): the planes computed by a background task (ClipTask: Clip, clipped).
  std::future<std::pair<std::vector<uint32_t>, vtkIdType>> ClipTask;
  bool ClipTaskSign = false; // the ClipIgnoresSign the task computes with
  std::chrono::steady_clock::time_point ClipTaskStart;
  /// Wait for a background clip-plane task and drop its result (the points change).
  void DropClipTask()
  {
    if (this->ClipTask.valid())
    {
      this->ClipTask.wait();
      this->ClipTask = {};
    }
  }
};

namespace
{

// The scale of a model matrix: the cube root of its 3x3 determinant.
double MatrixScale(vtkMatrix4x4* m)
{
  double a[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[r][c] = m->GetElement(r, c);
    }
  }
  return std::cbrt(std::fabs(vtkMath::Determinant3x3(a)));
}

// A point locator over the finite points of a point set (nullptr if none):
// the neighbour searches of the spacing and area estimates.
vtkSmartPointer<vtkStaticPointLocator> FiniteLocator(vtkPointSet* data)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const vtkIdType n = data->GetNumberOfPoints();
  pts->Allocate(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      pts->InsertNextPoint(p);
    }
  }
  if (pts->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(pd);
  locator->BuildLocator();
  return locator;
}
double SRGBToLinear(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double Clamp01(double v)
{
  if (!(v >= 0.0)) // also catches NaN
  {
    return 0.0;
  }
  return v > 1.0 ? 1.0 : v;
}

// The clip planes are stored as half floats (GLM's packHalf2x16, the layout
// GLSL's unpackHalf2x16 reads); they are bounded (|component| <= 1 /
// ClipMinimumOffset), so overflow does not occur.
uint32_t PackHalf2(float a, float b)
{
  return glm::packHalf2x16(glm::vec2(a, b));
}

// The edge clip planes of a range of points (vtkPointGIPointBuffer class
// documentation): the functor of vtkSMPTools::For.
struct ClipPlaneWorker
{
  const float* Positions; // 4 per point (xyz, radius)
  const float* Normals;   // 4 per point (xyz or 0, ks)
  vtkStaticPointLocator* Locator;
  uint32_t* Clip;         // 4 per point
  vtkSMPThreadLocalObject<vtkIdList> Ids;
  vtkSMPThreadLocal<std::vector<float>> Same;   // xyz of p's surface (p first)
  vtkSMPThreadLocal<std::vector<float>> SameNormals; // their normals
  vtkSMPThreadLocal<std::vector<float>> Others; // xyz + normal of the other neighbours
  vtkSMPThreadLocal<vtkIdType> Clipped;
  bool IgnoreSign = false; // neighbours' normals compared up to their sign

  void Initialize() { this->Clipped.Local() = 0; }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    using B = vtkPointGIPointBuffer;
    const double cosNormal = std::cos(vtkMath::RadiansFromDegrees(B::ClipNormalAngle));
    const double cosGroup = std::cos(vtkMath::RadiansFromDegrees(B::ClipGroupAngle));
    vtkIdList* ids = this->Ids.Local();
    std::vector<float>& same = this->Same.Local();
    std::vector<float>& others = this->Others.Local();
    std::vector<float>& sameNormals = this->SameNormals.Local();
    std::vector<char> assigned;
    vtkIdType& clipped = this->Clipped.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      const float* pr = this->Positions + 4 * i;
      const float* pn = this->Normals + 4 * i;
      const double r = pr[3];
      const double n[3] = { pn[0], pn[1], pn[2] };
      if (!(r > 0.0) || n[0] * n[0] + n[1] * n[1] + n[2] * n[2] < 0.25)
      {
        continue; // no size or no normal: no clip
      }
      const double p[3] = { pr[0], pr[1], pr[2] };
      const double R = B::ClipSearchRadius * r;
      this->Locator->FindPointsWithinRadius(R, p, ids);
      same.assign(p, p + 3);
      sameNormals.assign(pn, pn + 3);
      others.clear();
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType j = ids->GetId(k);
        const float* qn0 = this->Normals + 4 * j;
        const double len2 = double(qn0[0]) * qn0[0] + double(qn0[1]) * qn0[1] + double(qn0[2]) * qn0[2];
        if (j == i || len2 < 0.25)
        {
          continue;
        }
        // Up to its sign (IgnoreSign): the neighbour's normal turned to p's side.
        const float sign =
          (this->IgnoreSign && n[0] * qn0[0] + n[1] * qn0[1] + n[2] * qn0[2] < 0.0) ? -1.0f : 1.0f;
        const float qn[3] = { sign * qn0[0], sign * qn0[1], sign * qn0[2] };
        const float* q = this->Positions + 4 * j;
        if (n[0] * qn[0] + n[1] * qn[1] + n[2] * qn[2] >= cosNormal)
        {
          same.insert(same.end(), q, q + 3);
          sameNormals.insert(sameNormals.end(), qn, qn + 3);
        }
        else
        {
          others.insert(others.end(), q, q + 3);
          others.insert(others.end(), qn, qn + 3);
        }
      }
      const size_t nSame = same.size() / 3; // p included
      const size_t nOthers = others.size() / 6;
      if (nSame < static_cast<size_t>(B::ClipMinimumSameSurface) + 1)
      {
        continue; // (fewer than ClipMinimumGroup others: no other surface, maybe a boundary)
      }
      double cs[3] = { 0, 0, 0 }; // centroid of p's surface
      for (size_t k = 0; k < nSame; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          cs[c] += same[3 * k + c];
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        cs[c] /= static_cast<double>(nSame);
      }
      // p's surface's normal from its points' positions (principal axes of p
      // and its same-surface neighbours): normals may be noisy, p's own an
      // outlier. Collinear points (no plane): their mean normal instead.
      double ns[3] = { n[0], n[1], n[2] };
      {
        double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
        for (size_t k = 0; k < nSame; ++k)
        {
          const double d[3] = { same[3 * k] - cs[0], same[3 * k + 1] - cs[1], same[3 * k + 2] - cs[2] };
          for (int a = 0; a < 3; ++a)
          {
            for (int b = 0; b < 3; ++b)
            {
              cov[a][b] += d[a] * d[b];
            }
          }
        }
        double w[3], vv[3][3];
        double* rows[3] = { cov[0], cov[1], cov[2] };
        double* v[3] = { vv[0], vv[1], vv[2] };
        vtkMath::Jacobi(rows, w, v); // eigenvalues decreasing, eigenvectors in columns
        if (w[2] < 0.25 * w[1])
        {
          for (int c = 0; c < 3; ++c)
          {
            ns[c] = v[c][2];
          }
        }
        else
        {
          for (size_t k = 1; k < nSame; ++k)
          {
            for (int c = 0; c < 3; ++c)
            {
              ns[c] += sameNormals[3 * k + c];
            }
          }
        }
        vtkMath::Normalize(ns);
        if (ns[0] * n[0] + ns[1] * n[1] + ns[2] * n[2] < 0.0)
        {
          ns[0] = -ns[0];
          ns[1] = -ns[1];
          ns[2] = -ns[2];
        }
      }
      struct Candidate
      {
        double M[3];
        double O;
      };
      Candidate cand[3];
      int nCand = 0;
      assigned.assign(nOthers, 0);
      const double tol = B::ClipSeparationTolerance * r;
      for (int group = 0; group < 3; ++group)
      {
        size_t first = 0;
        while (first < nOthers && assigned[first])
        {
          ++first;
        }
        if (first == nOthers)
        {
          break;
        }
        // The group: the unassigned neighbours within ClipGroupAngle of its
        // mean normal (seeded by the first one, refined twice).
        double seed[3] = { others[6 * first + 3], others[6 * first + 4], others[6 * first + 5] };
        for (int iter = 0; iter < 3; ++iter)
        {
          double sum[3] = { 0, 0, 0 };
          for (size_t k = first; k < nOthers; ++k)
          {
            const float* qn = &others[6 * k + 3];
            if (!assigned[k] && seed[0] * qn[0] + seed[1] * qn[1] + seed[2] * qn[2] >= cosGroup)
            {
              sum[0] += qn[0];
              sum[1] += qn[1];
              sum[2] += qn[2];
            }
          }
          const double len = vtkMath::Norm(sum);
          if (!(len > 0.0))
          {
            break;
          }
          for (int c = 0; c < 3; ++c)
          {
            seed[c] = sum[c] / len;
          }
        }
        double q[3] = { 0, 0, 0 };
        size_t count = 0;
        for (size_t k = first; k < nOthers; ++k)
        {
          const float* qn = &others[6 * k + 3];
          if (!assigned[k] && seed[0] * qn[0] + seed[1] * qn[1] + seed[2] * qn[2] >= cosGroup)
          {
            assigned[k] = 2; // this group
            ++count;
            for (int c = 0; c < 3; ++c)
            {
              q[c] += others[6 * k + c];
            }
          }
        }
        assigned[first] = assigned[first] ? assigned[first] : 1; // always progress
        if (count < static_cast<size_t>(B::ClipMinimumGroup))
        {
          for (size_t k = first; k < nOthers; ++k)
          {
            assigned[k] = assigned[k] ? 1 : 0;
          }
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          q[c] /= static_cast<double>(count);
        }
        // Another surface: its mean normal also differs from p's surface's, and
        // it leaves p's surface (its centroid off the plane of p's surface's
        // centroid and mean normal; noisy normals on one flat surface are not).
        const bool differs = seed[0] * ns[0] + seed[1] * ns[1] + seed[2] * ns[2] < cosNormal &&
          std::fabs(ns[0] * (q[0] - cs[0]) + ns[1] * (q[1] - cs[1]) + ns[2] * (q[2] - cs[2])) > tol;
        // Planar: RMS distance of the members to their plane.
        double rms = 0.0;
        for (size_t k = first; k < nOthers; ++k)
        {
          if (assigned[k] == 2)
          {
            const float* x = &others[6 * k];
            const double d = seed[0] * (x[0] - q[0]) + seed[1] * (x[1] - q[1]) + seed[2] * (x[2] - q[2]);
            rms += d * d;
            assigned[k] = 1;
          }
        }
        if (!differs || std::sqrt(rms / static_cast<double>(count)) > B::ClipPlanarity * r)
        {
          continue;
        }
        // The side: where p's surface lies, by the centroid of p and its
        // same-surface neighbours (p itself may lie on the plane, or by noise
        // past it). A centroid within the tolerance of the plane: p's surface
        // does not end there (a noisy set of normals on one surface).
        const double sc = seed[0] * (cs[0] - q[0]) + seed[1] * (cs[1] - q[1]) + seed[2] * (cs[2] - q[2]);
        const double sp = seed[0] * (p[0] - q[0]) + seed[1] * (p[1] - q[1]) + seed[2] * (p[2] - q[2]);
        if (!(std::fabs(sc) > tol))
        {
          continue;
        }
        const double sigma = sc > 0.0 ? 1.0 : -1.0;
        // p's surface ends at the plane: (almost) all of it on p's side.
        size_t inside = 0;
        for (size_t k = 0; k < nSame; ++k)
        {
          const float* x = &same[3 * k];
          const double d = seed[0] * (x[0] - q[0]) + seed[1] * (x[1] - q[1]) + seed[2] * (x[2] - q[2]);
          inside += sigma * d >= -tol ? 1 : 0;
        }
        if (static_cast<double>(inside) < B::ClipSeparation * static_cast<double>(nSame))
        {
          continue;
        }
        // Kept: dot(m, x - p) <= o, m pointing out of p's side, a margin past
        // the plane (a pixel centre on the edge line itself stays covered from
        // both sides); the centre stays inside.
        const double o = std::max(sigma * sp + B::ClipMargin * r, B::ClipMinimumOffset * r);
        const double mn = sigma * (seed[0] * n[0] + seed[1] * n[1] + seed[2] * n[2]);
        const double inPlane = std::sqrt(std::max(0.0, 1.0 - mn * mn));
        if (!(o < R * inPlane))
        {
          continue; // the line lies beyond the search radius in the splat's plane
        }
        Candidate& cnd = cand[nCand++];
        for (int c = 0; c < 3; ++c)
        {
          cnd.M[c] = -sigma * seed[c];
        }
        cnd.O = o;
      }
      if (nCand == 0)
      {
        // No other surface: maybe an open boundary (a sheet's rim, the border of a
        // scan), where p's surface lies on one side of p only. Outward direction u:
        // from the own surface's centroid to p, in its plane. The line is placed
        // ClipBoundaryReach r past the surface's outermost point along u (its own
        // points and the others lying in its plane: noisy normals do not open a
        // gap), so it cuts p's disk only when nothing of the surface lies beyond p
        // within about r; inside a surface the farthest neighbour along any u is
        // 1.5-2 r away and no line is kept, whatever the centroid's noise.
        double u[3] = { p[0] - cs[0], p[1] - cs[1], p[2] - cs[2] };
        const double un = vtkMath::Dot(u, ns);
        for (int c = 0; c < 3; ++c)
        {
          u[c] -= un * ns[c];
        }
        const double len = vtkMath::Norm(u);
        if (len > B::ClipBoundaryOffset * r)
        {
          for (int c = 0; c < 3; ++c)
          {
            u[c] /= len;
          }
          double extent = 0.0;
          for (size_t k = 0; k < nSame; ++k)
          {
            const float* x = &same[3 * k];
            extent = std::max(extent, u[0] * (x[0] - p[0]) + u[1] * (x[1] - p[1]) + u[2] * (x[2] - p[2]));
          }
          for (size_t k = 0; k < nOthers; ++k)
          {
            const float* x = &others[6 * k];
            const double off =
              ns[0] * (x[0] - cs[0]) + ns[1] * (x[1] - cs[1]) + ns[2] * (x[2] - cs[2]);
            if (std::fabs(off) <= tol)
            {
              extent = std::max(extent, u[0] * (x[0] - p[0]) + u[1] * (x[1] - p[1]) + u[2] * (x[2] - p[2]));
            }
          }
          const double o = std::max(extent + B::ClipBoundaryReach * r, B::ClipMinimumOffset * r);
          if (o < r)
          {
            Candidate& cnd = cand[nCand++];
            for (int c = 0; c < 3; ++c)
            {
              cnd.M[c] = u[c];
            }
            cnd.O = o;
          }
        }
      }
      if (nCand == 0)
      {
        continue;
      }
      std::sort(cand, cand + nCand, [](const Candidate& a, const Candidate& b) { return a.O < b.O; });
      nCand = std::min(nCand, 2);
      float l[6] = { 0, 0, 0, 0, 0, 0 };
      for (int k = 0; k < nCand; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          l[3 * k + c] = static_cast<float>(cand[k].M[c] * r / cand[k].O);
        }
      }
      uint32_t* out = this->Clip + 4 * i;
      out[0] = PackHalf2(l[0], l[1]);
      out[1] = PackHalf2(l[2], l[3]);
      out[2] = PackHalf2(l[4], l[5]);
      out[3] = static_cast<uint32_t>(nCand);
      ++clipped;
    }
  }

  void Reduce() {}
};

/// Whether at least 90% of an RGB(A) array's points are black (0,0,0): a colour
/// field the data left empty (LAS formats with RGB often store zeros).
bool MostlyBlack(vtkUnsignedCharArray* u)
{
  const vtkIdType n = u->GetNumberOfTuples();
  const int nc = u->GetNumberOfComponents();
  const vtkIdType stride = std::max<vtkIdType>(1, n / 10000);
  vtkIdType black = 0, seen = 0;
  for (vtkIdType i = 0; i < n; i += stride, ++seen)
  {
    const unsigned char* t = u->GetPointer(i * nc);
    black += (t[0] == 0 && t[1] == 0 && t[2] == 0) ? 1 : 0;
  }
  return seen > 0 && black >= 0.9 * seen;
}

vtkDataArray* FindColorArray(vtkPointData* pd)
{
  auto rgb = [](vtkAbstractArray* a) {
    auto u = vtkUnsignedCharArray::SafeDownCast(a);
    return (u && (u->GetNumberOfComponents() == 3 || u->GetNumberOfComponents() == 4) && !MostlyBlack(u))
      ? u
      : nullptr;
  };
  for (const char* name : { "RGB", "RGBA", "Colors", "colors", "Color", "rgb" })
  {
    if (auto u = rgb(pd->GetAbstractArray(name)))
    {
      return u;
    }
  }
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    if (auto u = rgb(pd->GetAbstractArray(i)))
    {
      return u;
    }
  }
  return nullptr;
}

vtkDataArray* FindNormals(vtkPointSet* data)
{
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* n = pd->GetNormals();
  if (!n)
  {
    n = pd->GetArray("Normals");
  }
  if (n && n->GetNumberOfComponents() != 3)
  {
    n = nullptr;
  }
  return n;
}
}

//------------------------------------------------------------------------------
vtkPointGIPointBuffer::vtkPointGIPointBuffer()
  : Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkPointGIPointBuffer::~vtkPointGIPointBuffer()
{
  this->Impl->DropClipTask();
  if (this->Impl->Buffers[0] != 0)
  {
    vtkWarningMacro("vtkPointGIPointBuffer destroyed before ReleaseGraphicsResources().");
  }
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::GetPointEntries(
  vtkIdType id, float position[4], float normal[4], float material[4]) const
{
  const Internals& im = *this->Impl;
  const size_t k = 4 * static_cast<size_t>(id);
  if (id < 0 || k + 4 > im.Positions.size() ||
    (k + 4 > im.Normals.size() && static_cast<size_t>(2 * id + 2) > im.PackedNormals.size()) ||
    (k + 4 > im.Materials.size() && static_cast<size_t>(2 * id + 2) > im.PackedMaterials.size()))
  {
    return false;
  }
  std::copy_n(&im.Positions[k], 4, position);
  if (k + 4 <= im.Normals.size())
  {
    std::copy_n(&im.Normals[k], 4, normal);
  }
  else
  {
    float area;
    this->GetNormalKsArea(id, normal, &normal[3], &area);
    if (im.PackedNormals[2 * static_cast<size_t>(id) + 1] & (1u << 12))
    {
      normal[3] += ClipFlagOffset;
    }
  }
  if (k + 4 <= im.Materials.size())
  {
    std::copy_n(&im.Materials[k], 4, material);
  }
  else
  {
    this->GetAlbedoShininess(id, material);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkPointGIPointBuffer::GetNumberOfPoints() const
{
  return static_cast<vtkIdType>(this->Impl->Positions.size() / 4);
}

//------------------------------------------------------------------------------
namespace
{
std::vector<double> InputSignature(const std::vector<vtkPointGIPointBuffer::Input>& inputs)
{
  std::vector<double> sig;
  sig.reserve(inputs.size() * 32);
  for (const vtkPointGIPointBuffer::Input& in : inputs)
  {
    sig.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(in.Data)));
    sig.push_back(in.Data ? static_cast<double>(in.Data->GetMTime()) : 0.0);
    for (int i = 0; i < 16; ++i)
    {
      sig.push_back(in.Matrix ? in.Matrix->GetElement(i / 4, i % 4) : ((i % 5 == 0) ? 1 : 0));
    }
    sig.insert(sig.end(), in.Color, in.Color + 3);
    sig.push_back(in.Specular);
    sig.push_back(in.SpecularPower);
    sig.push_back(in.SplatScale);
    sig.push_back(static_cast<double>(std::hash<std::string>()(in.AlbedoArray)));
    sig.push_back(static_cast<double>(std::hash<std::string>()(in.RadiusArray)));
    sig.push_back(static_cast<double>(std::hash<std::string>()(in.SpecularArray)));
    sig.push_back(static_cast<double>(std::hash<std::string>()(in.ShininessArray)));
    sig.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(in.ColorMap)));
    sig.push_back(static_cast<double>(in.ColorMapMTime));
    sig.push_back(static_cast<double>(std::hash<std::string>()(in.ColorArray)));
    sig.push_back(in.ColorMode);
    sig.push_back(in.AutomaticColorArray ? 1.0 : 0.0);
  }
  return sig;
}
}

bool vtkPointGIPointBuffer::NeedsBuild(const std::vector<Input>& inputs) const
{
  return this->NumberOfBuilds == 0 || InputSignature(inputs) != this->Impl->Signature;
}

bool vtkPointGIPointBuffer::Update(const std::vector<Input>& inputs)
{
  return this->Update(inputs, false);
}

bool vtkPointGIPointBuffer::Update(const std::vector<Input>& inputs, bool force)
{
  std::vector<double> sig = InputSignature(inputs);
  if (!force && sig == this->Impl->Signature && this->NumberOfBuilds > 0)
  {
    return false;
  }
  this->Impl->Signature = sig;
  const auto t0 = std::chrono::steady_clock::now();
  this->Build(inputs);
  this->LastBuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::SetController(vtkMultiProcessController* controller)
{
  if (this->Impl->Controller != controller)
  {
    this->Impl->Controller = controller;
    this->Impl->Signature.clear(); // the next Update rebuilds
    this->Modified();
  }
}

vtkMultiProcessController* vtkPointGIPointBuffer::GetController() const
{
  return this->Impl->Controller;
}

bool vtkPointGIPointBuffer::IsDistributed() const
{
  return this->Impl->Distributed();
}

vtkIdType vtkPointGIPointBuffer::GetLocalCount() const
{
  return this->LocalCount < 0 ? this->GetNumberOfPoints() : this->LocalCount;
}

//------------------------------------------------------------------------------
double vtkPointGIPointBuffer::EstimateMeanSpacing(vtkPointSet* data)
{
  if (!data || data->GetNumberOfPoints() < 2)
  {
    return 0.0;
  }
  vtkSmartPointer<vtkStaticPointLocator> locator = FiniteLocator(data);
  vtkPoints* pts = locator ? vtkPolyData::SafeDownCast(locator->GetDataSet())->GetPoints() : nullptr;
  const vtkIdType n = pts ? pts->GetNumberOfPoints() : 0;
  if (n < 2)
  {
    return 0.0;
  }

  const int k = static_cast<int>(std::min<vtkIdType>(8, n - 1));
  // Points closer than this (relative to the bounds, about float precision) coincide.
  double pb[6];
  pts->GetBounds(pb);
  const double diag2 = (pb[1] - pb[0]) * (pb[1] - pb[0]) + (pb[3] - pb[2]) * (pb[3] - pb[2]) +
    (pb[5] - pb[4]) * (pb[5] - pb[4]);
  const double tol2 = 1e-14 * diag2;
  if (!(diag2 > 0.0))
  {
    return 0.0; // all points coincide
  }
  const vtkIdType samples = std::min<vtkIdType>(2000, n);
  const double stride = static_cast<double>(n) / static_cast<double>(samples);
  std::vector<double> h;
  h.reserve(samples);
  vtkNew<vtkIdList> ids;
  for (vtkIdType s = 0; s < samples; ++s)
  {
    vtkIdType id = static_cast<vtkIdType>(s * stride);
    double p[3];
    pts->GetPoint(id, p);
    // Coincident points (duplicates, overlapping scans) do not sample the
    // surface more densely: take the k-th neighbour at a distinct position
    // (otherwise a cloud with every point twice got splats 1/sqrt(2) too small
    // and showed holes). The query doubles until it holds k distinct
    // neighbours (at most 256 points).
    vtkIdType want = k + 1;
    std::vector<std::array<double, 3>> distinct;
    for (;;)
    {
      locator->FindClosestNPoints(static_cast<int>(want), p, ids);
      distinct.clear();
      distinct.push_back({ p[0], p[1], p[2] });
      for (vtkIdType j = 0; j < ids->GetNumberOfIds() && static_cast<int>(distinct.size()) <= k; ++j)
      {
        std::array<double, 3> q;
        pts->GetPoint(ids->GetId(j), q.data());
        bool isNew = true;
        for (const auto& d : distinct)
        {
          isNew = isNew && vtkMath::Distance2BetweenPoints(d.data(), q.data()) > tol2;
        }
        if (isNew)
        {
          distinct.push_back(q);
        }
      }
      const vtkIdType next = std::min<vtkIdType>(std::min<vtkIdType>(n, 256), 2 * want);
      if (static_cast<int>(distinct.size()) > k || next <= want ||
        (distinct.size() == 1 && want >= 64))
      {
        break;
      }
      want = next;
    }
    if (distinct.size() < 2)
    {
      continue;
    }
    double rk = std::sqrt(vtkMath::Distance2BetweenPoints(p, distinct.back().data()));
    if (rk > 0.0 && std::isfinite(rk))
    {
      h.push_back(rk * std::sqrt(vtkMath::Pi() / static_cast<double>(distinct.size() - 1)));
    }
  }
  if (h.empty())
  {
    return 0.0; // all points coincide
  }
  // The median is robust against isolated points and duplicates.
  std::nth_element(h.begin(), h.begin() + h.size() / 2, h.end());
  return h[h.size() / 2];
}

//------------------------------------------------------------------------------
double vtkPointGIPointBuffer::EstimateAreaPerPoint(vtkPointSet* data, double spacing)
{
  if (!data || data->GetNumberOfPoints() < 2 || !(spacing > 0.0))
  {
    return spacing * spacing;
  }
  vtkSmartPointer<vtkStaticPointLocator> locator = FiniteLocator(data);
  vtkPoints* pts = locator ? vtkPolyData::SafeDownCast(locator->GetDataSet())->GetPoints() : nullptr;
  const vtkIdType n = pts ? pts->GetNumberOfPoints() : 0;
  if (n < 2)
  {
    return spacing * spacing;
  }
  const double R = 5.0 * spacing;
  const vtkIdType samples = std::min<vtkIdType>(2000, n);
  const double stride = static_cast<double>(n) / static_cast<double>(samples);
  std::vector<double> a;
  a.reserve(samples);
  vtkNew<vtkIdList> ids;
  for (vtkIdType s = 0; s < samples; ++s)
  {
    double p[3];
    pts->GetPoint(static_cast<vtkIdType>(s * stride), p);
    locator->FindPointsWithinRadius(R, p, ids);
    if (ids->GetNumberOfIds() >= 2)
    {
      a.push_back(vtkMath::Pi() * R * R / (ids->GetNumberOfIds() - 0.5));
    }
  }
  if (a.empty())
  {
    return spacing * spacing;
  }
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return a[a.size() / 2];
}

namespace
{
// Albedo and shininess as four half floats, 8 bytes a point (defined with the upload).
void PackMaterials(const std::vector<float>& m4, std::vector<uint32_t>& out);
// Normal, ks (+ clip flag) and area in two words a point (defined with the upload).
void PackNormals(const std::vector<float>& n4, const std::vector<float>& areas, std::vector<uint32_t>& out);
// The unit normal of a packed normal word (0 for none), as pgiNormalKsAt decodes it.
void DecodeNormal(uint32_t word, float n[3]);
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::Build(const std::vector<Input>& inputs)
{
  ++this->NumberOfBuilds;
  Internals& im = *this->Impl;
  im.DropClipTask(); // it reads the arrays rebuilt below
  // The clip planes depend on the geometry only (positions, radii, normals):
  // kept below when a rebuild (a colour, albedo or material change) leaves it
  // as it was, so only a change of the points pays for them again.
  std::vector<float> oldPositions;
  std::vector<uint32_t> oldNormals, oldClip;
  const bool hadClip = im.ClipValid;
  const vtkIdType oldClipped = this->NumberOfClippedPoints;
  if (hadClip)
  {
    oldPositions.swap(im.Positions);
    oldNormals.swap(im.PackedNormals);
    oldClip.swap(im.Clip);
  }
  im.Positions.clear();
  im.Normals.clear();
  im.PackedNormals.clear();
  im.Materials.clear();
  im.PackedMaterials.clear();
  im.Areas.clear();
  im.Levels.clear();
  im.Clip.clear();
  im.ClipValid = false;
  im.ClipChanged = true;
  im.CPUChanged = true;
  this->NumberOfClippedPoints = 0;
  this->NumberOfDroppedPoints = 0;
  this->NumberOfPointsWithoutNormals = 0;
  this->MaximumRadius = 0.0;
  this->MaximumSpecular = 0.0;

  // Pass 1: world bounds in double precision.
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  auto toWorld = [](vtkMatrix4x4* m, const double p[3], double w[3]) {
    if (!m)
    {
      w[0] = p[0];
      w[1] = p[1];
      w[2] = p[2];
      return;
    }
    double in[4] = { p[0], p[1], p[2], 1.0 };
    double out[4];
    m->MultiplyPoint(in, out);
    double iw = out[3] != 0.0 ? 1.0 / out[3] : 1.0;
    w[0] = out[0] * iw;
    w[1] = out[1] * iw;
    w[2] = out[2] * iw;
  };
  vtkIdType total = 0;
  for (const Input& in : inputs)
  {
    if (!in.Data)
    {
      continue;
    }
    vtkIdType n = in.Data->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3], w[3];
      in.Data->GetPoint(i, p);
      toWorld(in.Matrix, p, w);
      if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2])))
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        bounds[2 * c] = std::min(bounds[2 * c], w[c]);
        bounds[2 * c + 1] = std::max(bounds[2 * c + 1], w[c]);
      }
      ++total;
    }
  }
  // Distributed: the whole cloud's bounds and size (every rank takes part, with or
  // without points of its own).
  const bool distributed = im.Distributed();
  vtkMultiProcessController* ctrl = im.Controller;
  double collectiveSeconds = 0.0;
  auto collective = [&](const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    collectiveSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  this->LocalFirst = 0;
  this->LocalCount = -1;
  this->LastGatherBytes = 0.0;
  this->LastGatherSeconds = 0.0;
  vtkIdType localTotal = total;
  if (distributed)
  {
    double lo[3] = { bounds[0], bounds[2], bounds[4] };
    double hi[3] = { bounds[1], bounds[3], bounds[5] };
    double glo[3], ghi[3];
    collective([&] {
      ctrl->AllReduce(lo, glo, 3, vtkCommunicator::MIN_OP);
      ctrl->AllReduce(hi, ghi, 3, vtkCommunicator::MAX_OP);
    });
    double counts[2] = { static_cast<double>(total), 0.0 }, gcounts[2];
    for (const Input& in : inputs)
    {
      counts[1] += in.Data ? static_cast<double>(in.Data->GetNumberOfPoints()) : 0.0;
    }
    collective([&] { ctrl->AllReduce(counts, gcounts, 2, vtkCommunicator::SUM_OP); });
    total = static_cast<vtkIdType>(gcounts[0]);
    for (int c = 0; c < 3; ++c)
    {
      bounds[2 * c] = glo[c];
      bounds[2 * c + 1] = ghi[c];
    }
    if (total == 0)
    {
      this->NumberOfDroppedPoints = static_cast<vtkIdType>(gcounts[1]);
    }
  }
  if (total == 0)
  {
    std::fill(this->Bounds, this->Bounds + 6, 0.0);
    this->Bounds[1] = this->Bounds[3] = this->Bounds[5] = -1.0;
    std::copy_n(this->Bounds, 6, this->SplatBounds);
    std::fill(this->Origin, this->Origin + 3, 0.0);
    for (const Input& in : inputs)
    {
      this->NumberOfDroppedPoints += (in.Data && !distributed) ? in.Data->GetNumberOfPoints() : 0;
    }
    if (distributed)
    {
      this->LocalCount = 0;
    }
    return;
  }
  std::copy(bounds, bounds + 6, this->Bounds);
  for (int c = 0; c < 3; ++c)
  {
    this->Origin[c] = 0.5 * (bounds[2 * c] + bounds[2 * c + 1]);
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  im.Positions.reserve(4 * localTotal);
  im.Normals.reserve(4 * localTotal);
  im.Materials.reserve(4 * localTotal);
  im.Areas.reserve(localTotal);

  // Each input's splat spacing and area per point (where it has no radius array). With a
  // controller (ParaView, one process or N) they are estimated later, on the whole cloud in
  // its canonical order (EstimateGroupSpacings), so that they do not depend on how the
  // cloud was split; the points get their radii then.
  const bool late = ctrl != nullptr;
  const size_t ninputs = inputs.size();
  std::vector<double> spacings(ninputs, 0.0), areas(ninputs, 0.0);
  for (size_t k = 0; k < ninputs && !late; ++k)
  {
    const Input& in = inputs[k];
    if (!in.Data)
    {
      continue;
    }
    vtkDataArray* radius =
      in.RadiusArray.empty() ? nullptr : in.Data->GetPointData()->GetArray(in.RadiusArray.c_str());
    if (radius && radius->GetNumberOfComponents() == 1)
    {
      continue;
    }
    const double scale = in.Matrix ? MatrixScale(in.Matrix) : 1.0;
    const double sp = EstimateMeanSpacing(in.Data) * scale;
    if (sp > 0.0)
    {
      spacings[k] = sp;
      areas[k] = EstimateAreaPerPoint(in.Data, sp / scale) * scale * scale;
    }
  }
  im.Groups.clear();
  // COPC input (vtkPointGILASReader's COPCLevel): each point's octree level, for the
  // interactive level of detail (vtkPointGILevelOfDetail); points of other inputs: level 0.
  auto levelArray = [](const Input& in) -> vtkDataArray* {
    vtkDataArray* a = in.Data ? in.Data->GetPointData()->GetArray("COPCLevel") : nullptr;
    return (a && a->GetNumberOfComponents() == 1) ? a : nullptr;
  };
  const bool anyLevels = std::any_of(inputs.begin(), inputs.end(),
    [&](const Input& in) { return levelArray(in) != nullptr; });

  // Pass 2: the arrays.
  for (const Input& in : inputs)
  {
    if (!in.Data)
    {
      continue;
    }
    vtkPointSet* data = in.Data;
    vtkPointData* pd = data->GetPointData();
    vtkIdType n = data->GetNumberOfPoints();
    vtkDataArray* normals = FindNormals(data);
    vtkDataArray* albedo = in.AlbedoArray.empty() || vtkPointGIFaultActive("albedo") // planted fault
      ? nullptr
      : pd->GetArray(in.AlbedoArray.c_str());
    if (albedo && albedo->GetNumberOfComponents() < 3)
    {
      albedo = nullptr;
    }
    // What the plain mapper shows: the colour-mapped array (sRGB, opacity ignored).
    vtkSmartPointer<vtkUnsignedCharArray> mapped;
    if (!albedo && in.ColorMap && !vtkPointGIFaultActive("albedo") && !vtkPointGIFaultActive("color-map"))
    {
      vtkDataArray* s = in.ColorArray.empty() ? pd->GetScalars() : pd->GetArray(in.ColorArray.c_str());
      auto direct = vtkUnsignedCharArray::SafeDownCast(s);
      if (direct && (direct->GetNumberOfComponents() == 3 || direct->GetNumberOfComponents() == 4) &&
        !MostlyBlack(direct))
      {
        albedo = direct; // the data's own RGB(A) colours, even where the view maps them
      }
      else if (s && s->GetNumberOfTuples() == n)
      {
        mapped.TakeReference(in.ColorMap->MapScalars(s, in.ColorMode, -1, VTK_RGB));
        albedo = (mapped && mapped->GetNumberOfTuples() == n) ? mapped.Get() : nullptr;
      }
    }
    if (!albedo && in.AutomaticColorArray && !vtkPointGIFaultActive("albedo"))
    {
      albedo = FindColorArray(pd);
    }
    const bool srgb = albedo && vtkUnsignedCharArray::SafeDownCast(albedo) != nullptr;
    vtkDataArray* radius = in.RadiusArray.empty() ? nullptr : pd->GetArray(in.RadiusArray.c_str());
    if (radius && radius->GetNumberOfComponents() != 1)
    {
      radius = nullptr;
    }
    // Normal matrix: inverse transpose of the upper 3x3 of the model matrix.
    double nm[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    double scale = 1.0;
    if (in.Matrix)
    {
      double a[3][3], inv[3][3];
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          a[r][c] = in.Matrix->GetElement(r, c);
        }
      }
      scale = std::cbrt(std::fabs(vtkMath::Determinant3x3(a)));
      vtkMath::Invert3x3(a, inv);
      vtkMath::Transpose3x3(inv, nm);
    }
    double spacing = 0.0;
    const size_t inputIndex = static_cast<size_t>(&in - inputs.data());
    if (!radius && !late)
    {
      spacing = spacings[inputIndex];
      if (spacing <= 0.0)
      {
        // one point, or all points coincide: a splat 1/1000 of the bounds' size
        spacing = diagonal > 0.0 ? diagonal * 1e-3 : 1.0;
      }
      this->LastMeanSpacing = spacing;
    }
    // Surface area per point (for the VPL redistribution): estimated from the
    // point density when the radius is ours, else from the given radius
    // (assumed to be 1.3 x the local spacing, as ours is).
    const double areaPerPoint = (radius || late) ? 0.0
      : (areas[inputIndex] > 0.0 ? areas[inputIndex] : EstimateAreaPerPoint(data, spacing / scale) * scale * scale);
    // Late estimate: the point's group (its input) until EstimateGroupSpacings gives the radius.
    const float group = (late && !radius) ? static_cast<float>(inputIndex) : -1.0f;
    const double defaultRadius = 1.3 * spacing * in.SplatScale;
    const float ks = static_cast<float>(Clamp01(in.Specular));
    const float shininess = static_cast<float>(std::max(0.0, std::min(in.SpecularPower, 1.0e4)));
    auto scalarArray = [pd](const std::string& name) -> vtkDataArray* {
      vtkDataArray* a = name.empty() ? nullptr : pd->GetArray(name.c_str());
      return (a && a->GetNumberOfComponents() == 1) ? a : nullptr;
    };
    vtkDataArray* ksArray = scalarArray(in.SpecularArray);
    vtkDataArray* shininessArray = scalarArray(in.ShininessArray);
    vtkDataArray* levels = levelArray(in);

    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3], w[3];
      data->GetPoint(i, p);
      toWorld(in.Matrix, p, w);
      if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2])))
      {
        ++this->NumberOfDroppedPoints;
        continue;
      }
      double r = defaultRadius;
      if (radius)
      {
        r = radius->GetComponent(i, 0) * scale * in.SplatScale;
        if (!(r > 0.0) || !std::isfinite(r))
        {
          r = 0.0; // a point with no size is not drawn
        }
      }
      this->MaximumRadius = std::max(this->MaximumRadius, r);
      if (late)
      {
        im.Groups.push_back(group);
      }
      const double h = r / (1.3 * in.SplatScale);
      im.Areas.push_back(static_cast<float>(radius ? h * h : areaPerPoint));
      if (anyLevels)
      {
        const double lv = levels ? levels->GetComponent(i, 0) : 0.0;
        im.Levels.push_back(static_cast<float>(std::isfinite(lv) ? std::max(0.0, std::min(lv, 31.0)) : 0.0));
      }
      im.Positions.push_back(static_cast<float>(w[0] - this->Origin[0]));
      im.Positions.push_back(static_cast<float>(w[1] - this->Origin[1]));
      im.Positions.push_back(static_cast<float>(w[2] - this->Origin[2]));
      im.Positions.push_back(static_cast<float>(r));

      double nw[3] = { 0, 0, 0 };
      if (normals)
      {
        double nv[3];
        normals->GetTuple(i, nv);
        for (int r3 = 0; r3 < 3; ++r3)
        {
          nw[r3] = nm[r3][0] * nv[0] + nm[r3][1] * nv[1] + nm[r3][2] * nv[2];
        }
        double len = std::sqrt(nw[0] * nw[0] + nw[1] * nw[1] + nw[2] * nw[2]);
        if (len > 1e-12 && std::isfinite(len))
        {
          nw[0] /= len;
          nw[1] /= len;
          nw[2] /= len;
        }
        else
        {
          nw[0] = nw[1] = nw[2] = 0.0;
          ++this->NumberOfPointsWithoutNormals;
        }
      }
      else
      {
        ++this->NumberOfPointsWithoutNormals;
      }
      im.Normals.push_back(static_cast<float>(nw[0]));
      im.Normals.push_back(static_cast<float>(nw[1]));
      im.Normals.push_back(static_cast<float>(nw[2]));
      const float pointKs =
        ksArray ? static_cast<float>(Clamp01(ksArray->GetComponent(i, 0))) : ks;
      im.Normals.push_back(pointKs);
      this->MaximumSpecular = std::max(this->MaximumSpecular, static_cast<double>(pointKs));

      double rgb[3] = { in.Color[0], in.Color[1], in.Color[2] };
      if (albedo)
      {
        for (int c = 0; c < 3; ++c)
        {
          double v = albedo->GetComponent(i, c);
          rgb[c] = srgb ? SRGBToLinear(v / 255.0) : v;
        }
      }
      im.Materials.push_back(static_cast<float>(Clamp01(rgb[0])));
      im.Materials.push_back(static_cast<float>(Clamp01(rgb[1])));
      im.Materials.push_back(static_cast<float>(Clamp01(rgb[2])));
      double ni = shininessArray ? shininessArray->GetComponent(i, 0) : 0.0;
      im.Materials.push_back(shininessArray
          ? static_cast<float>(std::isfinite(ni) ? std::max(0.0, std::min(ni, 1.0e4)) : 0.0)
          : shininess);
    }
  }
  if (distributed && !vtkPointGIFaultActive("local-light-side"))
  {
    // Every rank's points, in rank order: the whole cloud on every rank.
    double maxima[2] = { this->MaximumRadius, this->MaximumSpecular }, gmaxima[2];
    double sums[2] = { static_cast<double>(this->NumberOfDroppedPoints),
      static_cast<double>(this->NumberOfPointsWithoutNormals) }, gsums[2];
    const int ranks = ctrl->GetNumberOfProcesses();
    const int me = ctrl->GetLocalProcessId();
    double local = static_cast<double>(im.Areas.size());
    std::vector<double> counts(static_cast<size_t>(ranks), 0.0);
    collective([&] {
      ctrl->AllReduce(maxima, gmaxima, 2, vtkCommunicator::MAX_OP);
      ctrl->AllReduce(sums, gsums, 2, vtkCommunicator::SUM_OP);
      ctrl->AllGather(&local, counts.data(), 1);
    });
    this->MaximumRadius = gmaxima[0];
    this->MaximumSpecular = gmaxima[1];
    this->NumberOfDroppedPoints = static_cast<vtkIdType>(gsums[0]);
    this->NumberOfPointsWithoutNormals = static_cast<vtkIdType>(gsums[1]);
    std::vector<vtkIdType> lengths(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks));
    vtkIdType all = 0;
    for (int q = 0; q < ranks; ++q)
    {
      offsets[static_cast<size_t>(q)] = all;
      lengths[static_cast<size_t>(q)] = static_cast<vtkIdType>(counts[static_cast<size_t>(q)]);
      all += lengths[static_cast<size_t>(q)];
    }
    this->LocalFirst = offsets[static_cast<size_t>(me)];
    this->LocalCount = lengths[static_cast<size_t>(me)];
    auto gather = [&](std::vector<float>& v, int width) {
      std::vector<vtkIdType> l(lengths), o(offsets);
      for (int q = 0; q < ranks; ++q)
      {
        l[static_cast<size_t>(q)] *= width;
        o[static_cast<size_t>(q)] *= width;
      }
      std::vector<float> whole(static_cast<size_t>(all) * static_cast<size_t>(width));
      collective([&] {
        ctrl->AllGatherV(v.data(), whole.data(), static_cast<vtkIdType>(v.size()), l.data(), o.data());
      });
      this->LastGatherBytes += static_cast<double>(whole.size() - v.size()) * sizeof(float);
      v.swap(whole);
    };
    gather(im.Positions, 4);
    gather(im.Normals, 4);
    gather(im.Materials, 4);
    gather(im.Areas, 1);
    gather(im.Groups, 1);
    if (!im.Levels.empty())
    {
      gather(im.Levels, 1); // every rank holds every point's level (the ranks that had none: 0)
    }
    this->LastGatherSeconds = collectiveSeconds;
  }
  im.Own.clear();
  if (this->LocalCount >= 0)
  {
    for (vtkIdType i = 0; i < this->LocalCount; ++i)
    {
      im.Own.push_back(static_cast<uint32_t>(this->LocalFirst + i));
    }
  }
  if (ctrl && !vtkPointGIFaultActive("point-order"))
  {
    // With a controller (ParaView, distributed or not): one order whatever the pieces.
    this->SortCanonical();
  }
  if (late)
  {
    this->EstimateGroupSpacings(inputs, diagonal);
  }
  // The normals, ks and areas as the GPU holds them, 8 bytes a point instead of 20.
  PackNormals(im.Normals, im.Areas, im.PackedNormals);
  std::vector<float>().swap(im.Normals);
  std::vector<float>().swap(im.Areas);
  if (hadClip && im.Positions == oldPositions && im.PackedNormals.size() == oldNormals.size())
  {
    bool sameNormals = true;
    for (size_t k = 0; k < oldNormals.size() && sameNormals; k += 2)
    {
      sameNormals = im.PackedNormals[k] == oldNormals[k]; // the second word (ks, area) is a material
    }
    if (sameNormals)
    {
      im.Clip.swap(oldClip);
      im.ClipValid = true;
      this->NumberOfClippedPoints = oldClipped;
      this->MarkClippedNormals();
    }
  }
  // The light views' bounds: each axis at least one splat wide.
  for (int a = 0; a < 3; ++a)
  {
    const double c = 0.5 * (this->Bounds[2 * a] + this->Bounds[2 * a + 1]);
    const double half = std::max(0.5 * (this->Bounds[2 * a + 1] - this->Bounds[2 * a]), this->MaximumRadius);
    this->SplatBounds[2 * a] = this->Bounds[2 * a + 1] >= this->Bounds[2 * a] ? c - half : this->Bounds[2 * a];
    this->SplatBounds[2 * a + 1] = this->Bounds[2 * a + 1] >= this->Bounds[2 * a] ? c + half : this->Bounds[2 * a + 1];
  }
  // The materials as the GPU holds them, 8 bytes a point instead of 16 (GetAlbedoShininess).
  PackMaterials(im.Materials, im.PackedMaterials);
  std::vector<float>().swap(im.Materials);
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::SetClipIgnoresNormalSign(bool ignore)
{
  Internals& im = *this->Impl;
  if (im.ClipIgnoresSign != ignore)
  {
    im.ClipIgnoresSign = ignore;
    im.DropClipTask();
    im.ClipValid = false; // recomputed by the next UpdateClipPlanes
    im.ClipChanged = true;
  }
}

bool vtkPointGIPointBuffer::GetClipIgnoresNormalSign() const
{
  return this->Impl->ClipIgnoresSign;
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::HasClipPlanes() const
{
  return this->Impl->ClipValid && this->GetNumberOfPoints() > 0;
}

//------------------------------------------------------------------------------
namespace
{
// The clip-plane table, on the host and in SSBO 7 (Shaders/pointgi_splat_clip.glsl,
// pgiClipPlanesWorld): most points have no plane, so only those with one have an
// entry. The table starts with ceil(B / 2) uvec4 of index, B = ceil(n / 32) blocks
// of 32 points: block b's (mask, first) in the xy (b even) or zw (b odd) of index
// entry b / 2, mask bit j set when point 32 b + j has planes, first the table
// entry of the block's first such point. Then one uvec4 per point with planes
// (6 half floats, w = their count), in id order: point i's entry is
// first + bitCount(mask & ((1 << j) - 1)). 0.25 bytes a point plus 16 a clipped point.
size_t ClipIndexEntries(vtkIdType n)
{
  const size_t blocks = (static_cast<size_t>(std::max<vtkIdType>(n, 0)) + 31) / 32;
  return (blocks + 1) / 2;
}

// Point i's entry in the table `clip` of `n` points, or -1 when it has no planes.
std::ptrdiff_t ClipEntry(const std::vector<uint32_t>& clip, vtkIdType n, vtkIdType i)
{
  if (i < 0 || i >= n || clip.size() < 4 * ClipIndexEntries(n))
  {
    return -1;
  }
  const size_t b = static_cast<size_t>(i) / 32;
  const uint32_t mask = clip[2 * b];
  const uint32_t first = clip[2 * b + 1];
  const uint32_t bit = static_cast<uint32_t>(i) & 31u;
  if (!(mask & (1u << bit)))
  {
    return -1;
  }
  const uint32_t below = mask & ((1u << bit) - 1u);
  const size_t e = first + static_cast<size_t>(std::bitset<32>(below).count());
  return 4 * e + 4 <= clip.size() ? static_cast<std::ptrdiff_t>(e) : -1;
}

// The table from the planes of every point (4 words each, w = count; 0: none).
std::vector<uint32_t> CompactClipPlanes(const std::vector<uint32_t>& dense, vtkIdType n)
{
  const size_t index = ClipIndexEntries(n);
  size_t clipped = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    clipped += dense[4 * static_cast<size_t>(i) + 3] > 0 ? 1 : 0;
  }
  std::vector<uint32_t> table(4 * (index + clipped), 0u);
  size_t next = index;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const size_t b = static_cast<size_t>(i) / 32;
    if ((i & 31) == 0)
    {
      table[2 * b + 1] = static_cast<uint32_t>(next);
    }
    const uint32_t* c = &dense[4 * static_cast<size_t>(i)];
    if (c[3] > 0)
    {
      table[2 * b] |= 1u << (static_cast<uint32_t>(i) & 31u);
      std::copy_n(c, 4, &table[4 * next]);
      ++next;
    }
  }
  return table;
}

// The edge clip planes of `n` points (positions and normals, 4 floats each): their
// table (CompactClipPlanes), and how many points got a plane. `threads`: with vtkSMPTools (the main thread);
// otherwise on the calling thread alone (a background task).
// The unit normals of n packed normal words (4 floats a point, w 0): what the clip planes read.
std::vector<float> UnpackNormals(const uint32_t* packed, vtkIdType n)
{
  std::vector<float> out(4 * static_cast<size_t>(std::max<vtkIdType>(n, 0)), 0.0f);
  for (vtkIdType i = 0; i < n; ++i)
  {
    DecodeNormal(packed[2 * i], &out[4 * static_cast<size_t>(i)]);
  }
  return out;
}

// The clip planes of points [first, last) (all: -1, -1), with every point of the buffer
// as their neighbours: the table (CompactClipPlanes), or with `entries` the points that
// have planes as five words each (id, then its four) for MergeClipEntries.
std::pair<std::vector<uint32_t>, vtkIdType> ComputeClipPlanes(const float* positions,
  const float* normals, vtkIdType n, bool ignoreSign, bool threads, vtkIdType first = -1,
  vtkIdType last = -1, bool entries = false)
{
  if (first < 0 || last < 0)
  {
    first = 0;
    last = n;
  }
  first = std::max<vtkIdType>(0, std::min(first, n));
  last = std::max(first, std::min(last, n));
  std::pair<std::vector<uint32_t>, vtkIdType> result;
  std::vector<uint32_t>& clip = result.first;
  vtkIdType& clippedTotal = result.second;
  clip.assign(static_cast<size_t>(4 * n), 0u);
  clippedTotal = 0;
  using B = vtkPointGIPointBuffer;
  if (n >= 2)
  {
    // A locator over every point of the buffer (all inputs: an edge between two props counts).
    vtkNew<vtkFloatArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(n);
    float* dst = xyz->GetPointer(0);
    double median = 0.0;
    std::vector<float> radii;
    radii.reserve(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      dst[3 * i] = positions[4 * i];
      dst[3 * i + 1] = positions[4 * i + 1];
      dst[3 * i + 2] = positions[4 * i + 2];
      if (positions[4 * i + 3] > 0.0f)
      {
        radii.push_back(positions[4 * i + 3]);
      }
    }
    if (!radii.empty())
    {
      std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
      median = radii[radii.size() / 2];
    }
    vtkNew<vtkPoints> pts;
    pts->SetData(xyz);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(pd);
    // Buckets about the typical search radius: the points lie on surfaces, so
    // the automatic division (which assumes a volume) would make them too large.
    const double* b = pts->GetBounds();
    const double bin = std::max(B::ClipSearchRadius * median, 1e-30);
    int div[3];
    double cells = 1.0;
    for (int c = 0; c < 3; ++c)
    {
      div[c] = static_cast<int>(std::max(1.0, std::min(1024.0, std::ceil((b[2 * c + 1] - b[2 * c]) / bin))));
      cells *= div[c];
    }
    // At most about 8 buckets per point (a cloud spread over a huge volume).
    const double maxCells = 8.0 * static_cast<double>(n) + 64.0;
    if (cells > maxCells)
    {
      const double f = std::cbrt(maxCells / cells);
      for (int c = 0; c < 3; ++c)
      {
        div[c] = std::max(1, static_cast<int>(div[c] * f));
      }
    }
    locator->AutomaticOff();
    locator->SetDivisions(div);
    locator->BuildLocator();

    auto run = [&](bool parallel) {
      ClipPlaneWorker worker;
      worker.Positions = positions;
      worker.Normals = normals;
      worker.Locator = locator;
      worker.Clip = clip.data();
      worker.IgnoreSign = ignoreSign;
      if (parallel)
      {
        vtkSMPTools::For(first, last, 256, worker);
      }
      else
      {
        worker.Initialize();
        worker(first, last);
      }
      for (vtkIdType c : worker.Clipped)
      {
        clippedTotal += c;
      }
    };
    if (threads)
    {
      // The build's default SMP backend is Sequential: use threads here unless
      // the application chose a backend (VTK_SMP_BACKEND_IN_USE, SetBackend).
      // The worker's thread-local storage follows the backend it is made under.
      const std::string backend = vtkSMPTools::GetBackend();
      vtkSMPTools::LocalScope(
        vtkSMPTools::Config(backend == "Sequential" ? "STDThread" : backend), [&]() { run(true); });
    }
    else
    {
      run(false); // a background task: this thread alone (the SMP configuration is global)
    }
  }
  if (entries)
  {
    std::vector<uint32_t> list;
    for (vtkIdType i = first; i < last; ++i)
    {
      const uint32_t* c = &clip[4 * static_cast<size_t>(i)];
      if (c[3] > 0)
      {
        list.push_back(static_cast<uint32_t>(i));
        list.insert(list.end(), c, c + 4);
      }
    }
    clip.swap(list);
    return result;
  }
  clip = CompactClipPlanes(clip, n);
  return result;
}

// The table of n points from the entries (ComputeClipPlanes with `entries`) of every
// rank: each rank computed a share of the points, every rank gets the whole table.
bool MergeClipEntries(vtkMultiProcessController* ctrl, std::pair<std::vector<uint32_t>, vtkIdType>& result,
  vtkIdType n, double* bytes)
{
  const int ranks = ctrl->GetNumberOfProcesses();
  // PGI_FAULT_CLIP_SHARE: a planted fault (vtkPointGIFaults.h): each rank sends nothing, so
  // it keeps the planes of its own share alone.
  const bool fault = vtkPointGIFaultActive("clip-share");
  const vtkIdType mine = fault ? 0 : static_cast<vtkIdType>(result.first.size());
  std::vector<vtkIdType> counts(static_cast<size_t>(ranks), 0), offsets(static_cast<size_t>(ranks), 0);
  if (!ctrl->AllGather(&mine, counts.data(), 1))
  {
    return false;
  }
  vtkIdType all = 0;
  for (int q = 0; q < ranks; ++q)
  {
    offsets[static_cast<size_t>(q)] = all;
    all += counts[static_cast<size_t>(q)];
  }
  std::vector<int> gathered(static_cast<size_t>(std::max<vtkIdType>(all, 1)));
  std::vector<int> local(result.first.begin(), result.first.end());
  local.resize(std::max<size_t>(local.size(), 1));
  if (!ctrl->AllGatherV(local.data(), gathered.data(), mine, counts.data(), offsets.data()))
  {
    return false;
  }
  *bytes = 4.0 * static_cast<double>(all - mine);
  if (fault)
  {
    gathered.assign(result.first.begin(), result.first.end());
    all = static_cast<vtkIdType>(gathered.size());
  }
  std::vector<uint32_t> dense(4 * static_cast<size_t>(n), 0u);
  vtkIdType clipped = 0;
  for (vtkIdType k = 0; k + 5 <= all; k += 5)
  {
    const uint32_t i = static_cast<uint32_t>(gathered[static_cast<size_t>(k)]);
    if (static_cast<vtkIdType>(i) < n)
    {
      for (int w = 0; w < 4; ++w)
      {
        dense[4 * static_cast<size_t>(i) + w] = static_cast<uint32_t>(gathered[static_cast<size_t>(k + 1 + w)]);
      }
      ++clipped;
    }
  }
  result.first = CompactClipPlanes(dense, n);
  result.second = clipped;
  return true;
}
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::UpdateClipPlanes(bool background)
{
  Internals& im = *this->Impl;
  if (im.ClipValid)
  {
    return;
  }
  const vtkIdType n = this->GetNumberOfPoints();
  // The planes computed (here or by the task started at `since`) become the buffer's.
  auto take = [&](std::pair<std::vector<uint32_t>, vtkIdType>& result,
                std::chrono::steady_clock::time_point since) {
    im.Clip.swap(result.first);
    this->NumberOfClippedPoints = result.second;
    im.ClipValid = true;
    im.ClipChanged = true;
    this->MarkClippedNormals();
    this->LastClipPlaneSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  };
  // Distributed: each rank computes the planes of its share of the points (a range of the
  // canonical order) with the whole cloud as neighbours, and the ranks merge their shares
  // when all are done. PGI_FAULT_LOCAL_LIGHT_SIDE leaves nothing to share.
  vtkMultiProcessController* ctrl =
    (im.Distributed() && !vtkPointGIFaultActive("local-light-side")) ? im.Controller.Get() : nullptr;
  if (ctrl && n >= 2)
  {
    const int ranks = ctrl->GetNumberOfProcesses();
    const int me = ctrl->GetLocalProcessId();
    const vtkIdType first = n * me / ranks;
    const vtkIdType last = n * (me + 1) / ranks;
    if (!im.ClipTask.valid())
    {
      im.ClipTaskSign = im.ClipIgnoresSign;
      im.ClipTaskStart = std::chrono::steady_clock::now();
      const float* positions = im.Positions.data();
      const uint32_t* packed = im.PackedNormals.data();
      const bool sign = im.ClipIgnoresSign;
      const bool threads = !background;
      im.ClipTask = std::async(background ? std::launch::async : std::launch::deferred,
        [positions, packed, n, sign, threads, first, last]() {
#ifdef __linux__
          if (!threads)
          {
            setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
          }
#endif
          const std::vector<float> normals = UnpackNormals(packed, n);
          return ComputeClipPlanes(positions, normals.data(), n, sign, threads, first, last, true);
        });
    }
    // One agreement per frame while they are computed: whether every rank's share is done.
    int ready = (!background || im.ClipTask.wait_for(std::chrono::seconds(0)) == std::future_status::ready) ? 1 : 0;
    int all = 0;
    if (!ctrl->AllReduce(&ready, &all, 1, vtkCommunicator::MIN_OP) || !all)
    {
      return; // still computing somewhere: the frame goes without them
    }
    auto result = im.ClipTask.get();
    im.ClipTask = {};
    double bytes = 0.0;
    if (MergeClipEntries(ctrl, result, n, &bytes))
    {
      this->LastClipGatherBytes = bytes;
      take(result, im.ClipTaskStart);
    }
    return;
  }
  if (im.ClipTask.valid())
  {
    if (im.ClipTask.wait_for(std::chrono::seconds(0)) != std::future_status::ready && background)
    {
      return; // still computing: the frame goes without them
    }
    auto result = im.ClipTask.get();
    im.ClipTask = {};
    if (im.ClipTaskSign == im.ClipIgnoresSign &&
      result.first.size() >= 4 * ClipIndexEntries(n) + 4 * static_cast<size_t>(result.second))
    {
      take(result, im.ClipTaskStart);
      return;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  if (background && n >= 2)
  {
    // On a thread of its own: the arrays it reads stay as they are until Build or
    // SetClipIgnoresNormalSign, which wait for it first.
    im.ClipTaskSign = im.ClipIgnoresSign;
    im.ClipTaskStart = start;
    const float* positions = im.Positions.data();
    const uint32_t* packed = im.PackedNormals.data();
    const bool sign = im.ClipIgnoresSign;
    im.ClipTask = std::async(std::launch::async, [positions, packed, n, sign]() {
#ifdef __linux__
      // Below the rendering threads (Mesa's llvmpipe renders on the same cores).
      setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
      const std::vector<float> normals = UnpackNormals(packed, n); // while the task lasts
      return ComputeClipPlanes(positions, normals.data(), n, sign, false);
    });
    return;
  }
  const std::vector<float> normals = UnpackNormals(im.PackedNormals.data(), n);
  auto result = ComputeClipPlanes(im.Positions.data(), normals.data(), n, im.ClipIgnoresSign, true);
  take(result, start);
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::IsComputingClipPlanes() const
{
  return this->Impl->ClipTask.valid() && !this->Impl->ClipValid;
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::WaitForClipPlanes()
{
  if (this->Impl->ClipTask.valid())
  {
    this->Impl->ClipTask.wait();
  }
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::MarkClippedNormals()
{
  // ks + 2 in the normal buffer's w where a point has planes
  // (Shaders/pointgi_point_buffer.glsl: pgiHasClipPlanes, pgiSpecularAlbedo), so the
  // splat shaders fetch the clip buffer only for those points.
  Internals& im = *this->Impl;
  const vtkIdType n = this->GetNumberOfPoints();
  if (!im.ClipValid || im.Clip.size() < 4 * ClipIndexEntries(n) ||
    im.PackedNormals.size() < static_cast<size_t>(2 * n))
  {
    return;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    uint32_t& w = im.PackedNormals[static_cast<size_t>(2 * i + 1)]; // bit 12: the clip flag (PackKsArea)
    const bool has = ClipEntry(im.Clip, n, i) >= 0;
    const bool marked = (w & (1u << 12)) != 0;
    if (has != marked)
    {
      w ^= 1u << 12;
      im.CPUChanged = true;
    }
  }
}

//------------------------------------------------------------------------------
int vtkPointGIPointBuffer::GetClipPlanes(vtkIdType i, double planes[2][4]) const
{
  const Internals& im = *this->Impl;
  if (!im.ClipValid || i < 0 || i >= this->GetNumberOfPoints())
  {
    return 0;
  }
  const std::ptrdiff_t e = ClipEntry(im.Clip, this->GetNumberOfPoints(), i);
  if (e < 0)
  {
    return 0;
  }
  const uint32_t* c = &im.Clip[4 * static_cast<size_t>(e)];
  const int count = static_cast<int>(std::min<uint32_t>(c[3], 2));
  const glm::vec2 h0 = glm::unpackHalf2x16(c[0]);
  const glm::vec2 h1 = glm::unpackHalf2x16(c[1]);
  const glm::vec2 h2 = glm::unpackHalf2x16(c[2]);
  const float l[6] = { h0.x, h0.y, h1.x, h1.y, h2.x, h2.y };
  const double r0 = im.Positions[4 * i + 3];
  for (int k = 0; k < count; ++k)
  {
    const double len = std::sqrt(double(l[3 * k]) * l[3 * k] + double(l[3 * k + 1]) * l[3 * k + 1] +
      double(l[3 * k + 2]) * l[3 * k + 2]);
    for (int a = 0; a < 3; ++a)
    {
      planes[k][a] = len > 0.0 ? l[3 * k + a] / len : 0.0;
    }
    planes[k][3] = len > 0.0 ? r0 / len : 0.0;
  }
  return count;
}

namespace
{
// Octahedral unit normal in two snorm16 (GLSL unpackSnorm2x16 decodes it; pgiNormalKsAt),
// 0x80008000 for none (a zero or NaN normal; -32768 is never written otherwise). The
// second word holds, from bit 0: ks as a 12-bit unorm, the clip flag (bit 12), and
// the point's area as the top 19 bits of its float (8 exponent and 11 mantissa bits,
// rounded: 0.02% relative; pgiNormalKsAt, pgiAreaAt of Shaders/pointgi_point_buffer.glsl).
uint32_t PackKsArea(float w, float area)
{
  const bool flag = w >= vtkPointGIPointBuffer::ClipFlagOffset - 0.5f;
  const float ks = std::max(0.0f, std::min(1.0f, flag ? w - vtkPointGIPointBuffer::ClipFlagOffset : w));
  const uint32_t k = static_cast<uint32_t>(std::lround((ks == ks ? ks : 0.0f) * 4095.0f));
  const float a = area > 0.0f ? std::min(area, std::numeric_limits<float>::max()) : 0.0f;
  uint32_t bits;
  std::memcpy(&bits, &a, sizeof(bits));
  const uint32_t a19 = std::min<uint32_t>((bits + 0x800u) >> 12, 0x7ffffu);
  return k | (flag ? 1u << 12 : 0u) | (a19 << 13);
}

void PackNormals(const std::vector<float>& n4, const std::vector<float>& areas, std::vector<uint32_t>& out)
{
  const size_t n = n4.size() / 4;
  out.resize(2 * n);
  auto snorm = [](float v) {
    const float c = std::max(-1.0f, std::min(1.0f, v));
    return static_cast<uint32_t>(static_cast<uint16_t>(static_cast<int16_t>(std::lround(c * 32767.0f))));
  };
  for (size_t i = 0; i < n; ++i)
  {
    const float* v = &n4[4 * i];
    const float l1 = std::fabs(v[0]) + std::fabs(v[1]) + std::fabs(v[2]);
    const float len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    uint32_t word = 0x80008000u;
    if (len2 >= 0.25f && std::isfinite(l1))
    {
      float x = v[0] / l1, y = v[1] / l1;
      if (v[2] < 0.0f)
      {
        const float ox = (1.0f - std::fabs(y)) * (x >= 0.0f ? 1.0f : -1.0f);
        const float oy = (1.0f - std::fabs(x)) * (y >= 0.0f ? 1.0f : -1.0f);
        x = ox;
        y = oy;
      }
      word = snorm(x) | (snorm(y) << 16);
    }
    out[2 * i] = word;
    out[2 * i + 1] = PackKsArea(v[3], i < areas.size() ? areas[i] : 0.0f);
  }
}

void DecodeNormal(uint32_t word, float n[3])
{
  n[0] = n[1] = n[2] = 0.0f;
  if (word == 0x80008000u)
  {
    return;
  }
  const glm::vec2 e = glm::unpackSnorm2x16(word);
  float v[3] = { e.x, e.y, 1.0f - std::fabs(e.x) - std::fabs(e.y) };
  if (v[2] < 0.0f)
  {
    const float x = (1.0f - std::fabs(v[1])) * (v[0] >= 0.0f ? 1.0f : -1.0f);
    const float y = (1.0f - std::fabs(v[0])) * (v[1] >= 0.0f ? 1.0f : -1.0f);
    v[0] = x;
    v[1] = y;
  }
  const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; ++c)
  {
    n[c] = len > 0.0f ? v[c] / len : 0.0f;
  }
}

// Albedo and shininess as four half floats (shininess at most 65504, half's largest).
void PackMaterials(const std::vector<float>& m4, std::vector<uint32_t>& out)
{
  const size_t n = m4.size() / 4;
  out.resize(2 * n);
  for (size_t i = 0; i < n; ++i)
  {
    const float* m = &m4[4 * i];
    out[2 * i] = glm::packHalf2x16(glm::vec2(m[0], m[1]));
    out[2 * i + 1] = glm::packHalf2x16(glm::vec2(m[2], std::min(m[3], 65504.0f)));
  }
}
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::Upload(vtkOpenGLRenderWindow* win)
{
  Internals& im = *this->Impl;
  if (im.Context && im.Context != win)
  {
    this->ReleaseGraphicsResources(im.Context);
  }
  im.Context = win;
  if (im.Buffers[0] == 0)
  {
    glGenBuffers(6, im.Buffers);
    im.CPUChanged = true;
    im.ClipChanged = true;
  }
  static const float zero[4] = { 0, 0, 0, 0 };
  if (im.CPUChanged)
  {
    const auto t0 = std::chrono::steady_clock::now();
    // Normals and materials packed to 8 bytes a point each (Shaders/pointgi_point_buffer.glsl).
    std::vector<uint32_t> normals, materials;
    // The areas go in the normals' second word (PackKsArea).
    if (im.PackedNormals.size() == 2 * im.Positions.size() / 4)
    {
      normals = im.PackedNormals;
    }
    else
    {
      PackNormals(im.Normals, im.Areas, normals);
    }
    if (im.PackedMaterials.size() == 2 * im.Positions.size() / 4)
    {
      materials = im.PackedMaterials;
    }
    else
    {
      PackMaterials(im.Materials, materials);
    }
    const void* data[3] = { im.Positions.data(), normals.data(), materials.data() };
    const size_t bytes[3] = { im.Positions.size() * sizeof(float), normals.size() * sizeof(uint32_t),
      materials.size() * sizeof(uint32_t) };
    double uploaded = 0.0;
    for (int b = 0; b < 3; ++b)
    {
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Buffers[b]);
      // An empty buffer still gets 16 bytes so that binding it is valid.
      glBufferData(GL_SHADER_STORAGE_BUFFER,
        bytes[b] == 0 ? sizeof(zero) : static_cast<GLsizeiptr>(bytes[b]),
        bytes[b] == 0 ? zero : data[b], GL_STATIC_DRAW);
      uploaded += static_cast<double>(bytes[b]);
    }
    im.PointBytes = uploaded;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Buffers[5]);
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      im.Own.empty() ? sizeof(zero) : static_cast<GLsizeiptr>(im.Own.size() * sizeof(uint32_t)),
      im.Own.empty() ? static_cast<const void*>(zero) : im.Own.data(), GL_STATIC_DRAW);
    glFinish(); // the copy done, for the timing (once per data change)
    this->LastUploadSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    im.CPUChanged = false;
  }
  if (im.ClipChanged)
  {
    // Until UpdateClipPlanes ran: one zero entry (the shaders read it only with HasClipPlanes).
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Buffers[4]);
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      im.Clip.empty() ? sizeof(zero) : static_cast<GLsizeiptr>(im.Clip.size() * sizeof(uint32_t)),
      im.Clip.empty() ? static_cast<const void*>(zero) : im.Clip.data(), GL_STATIC_DRAW);
    im.ClipChanged = false;
  }
  im.UploadedBytes =
    im.PointBytes + 4.0 * static_cast<double>(im.Own.size() + im.Clip.size());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

//------------------------------------------------------------------------------
double vtkPointGIPointBuffer::GetGPUBytes() const
{
  return this->Impl->Buffers[0] != 0 ? this->Impl->UploadedBytes : 0.0;
}

//------------------------------------------------------------------------------
double vtkPointGIPointBuffer::GetHostBytes() const
{
  const Internals& im = *this->Impl;
  return 4.0 * static_cast<double>(im.Positions.capacity() + im.Normals.capacity() + im.PackedNormals.capacity() +
           im.Materials.capacity() + im.PackedMaterials.capacity() + im.Areas.capacity() + im.Levels.capacity() + im.Clip.capacity() + im.Own.capacity() +
           im.Groups.capacity());
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::Bind()
{
  for (int b = 0; b < 3; ++b)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, this->Impl->Buffers[b]);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, this->Impl->Buffers[4]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 10, this->Impl->Buffers[5]);
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::GetNormalKsArea(vtkIdType i, float normal[3], float* ks, float* area) const
{
  const Internals& im = *this->Impl;
  if (i < 0 || static_cast<size_t>(2 * i + 2) > im.PackedNormals.size())
  {
    return false;
  }
  const uint32_t w = im.PackedNormals[2 * static_cast<size_t>(i) + 1];
  if (normal)
  {
    DecodeNormal(im.PackedNormals[2 * static_cast<size_t>(i)], normal);
  }
  *ks = static_cast<float>(w & 0xfffu) / 4095.0f; // pgiNormalKsAt
  const uint32_t bits = (w >> 13) << 12;          // pgiAreaAt
  std::memcpy(area, &bits, sizeof(bits));
  return true;
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::GetAlbedoShininess(vtkIdType i, float m[4]) const
{
  const Internals& im = *this->Impl;
  if (i < 0 || static_cast<size_t>(2 * i + 2) > im.PackedMaterials.size())
  {
    return false;
  }
  const glm::vec2 a = glm::unpackHalf2x16(im.PackedMaterials[2 * static_cast<size_t>(i)]);
  const glm::vec2 b = glm::unpackHalf2x16(im.PackedMaterials[2 * static_cast<size_t>(i) + 1]);
  m[0] = a.x;
  m[1] = a.y;
  m[2] = b.x;
  m[3] = b.y;
  return true;
}

//------------------------------------------------------------------------------
const float* vtkPointGIPointBuffer::GetLevels() const
{
  const Internals& im = *this->Impl;
  return im.Levels.size() == static_cast<size_t>(this->GetNumberOfPoints()) && !im.Levels.empty()
    ? im.Levels.data()
    : nullptr;
}

//------------------------------------------------------------------------------
const uint32_t* vtkPointGIPointBuffer::GetOwnPointList() const
{
  return this->HasOwnPointList() ? this->Impl->Own.data() : nullptr;
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::HasOwnPointList() const
{
  return this->LocalCount >= 0 && !this->Impl->Own.empty();
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::EstimateGroupSpacings(const std::vector<Input>& inputs, double diagonal)
{
  Internals& im = *this->Impl;
  const size_t n = im.Areas.size();
  if (im.Groups.size() != n)
  {
    return;
  }
  int groups = 0;
  for (float g : im.Groups)
  {
    groups = std::max(groups, static_cast<int>(g) + 1);
  }
  std::vector<std::vector<size_t>> byGroup(static_cast<size_t>(groups));
  for (size_t i = 0; i < n; ++i)
  {
    if (im.Groups[i] >= 0.0f)
    {
      byGroup[static_cast<size_t>(im.Groups[i])].push_back(i);
    }
  }
  for (int k = 0; k < groups; ++k)
  {
    // The group's points in the canonical order (world units, relative to the origin).
    const std::vector<size_t>& members = byGroup[static_cast<size_t>(k)];
    if (members.empty())
    {
      continue;
    }
    vtkNew<vtkPoints> p;
    p->SetDataTypeToFloat();
    p->SetNumberOfPoints(static_cast<vtkIdType>(members.size()));
    for (size_t m = 0; m < members.size(); ++m)
    {
      const size_t i = members[m];
      p->SetPoint(static_cast<vtkIdType>(m), im.Positions[4 * i], im.Positions[4 * i + 1],
        im.Positions[4 * i + 2]);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(p);
    double spacing = EstimateMeanSpacing(pd);
    if (spacing <= 0.0)
    {
      // one point, or all points coincide: a splat 1/1000 of the bounds' size
      spacing = diagonal > 0.0 ? diagonal * 1e-3 : 1.0;
    }
    const double area = EstimateAreaPerPoint(pd, spacing);
    const double splatScale = static_cast<size_t>(k) < inputs.size() ? inputs[k].SplatScale : 1.0;
    const float r = static_cast<float>(1.3 * spacing * splatScale);
    for (size_t i : members)
    {
      im.Positions[4 * i + 3] = r;
      im.Areas[i] = static_cast<float>(area);
    }
    this->LastMeanSpacing = spacing;
  }
  this->MaximumRadius = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    this->MaximumRadius = std::max(this->MaximumRadius, static_cast<double>(im.Positions[4 * i + 3]));
  }
  std::vector<float>().swap(im.Groups);
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::SortCanonical()
{
  Internals& im = *this->Impl;
  const size_t n = im.Areas.size();
  // Morton code of the position on a 2^21 grid over the bounds, ties broken by the
  // entries themselves: the order depends on the set of points only.
  double lo[3], ext[3];
  for (int c = 0; c < 3; ++c)
  {
    lo[c] = this->Bounds[2 * c] - this->Origin[c];
    ext[c] = std::max(this->Bounds[2 * c + 1] - this->Bounds[2 * c], 1e-30);
  }
  auto spread = [](uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::vector<uint64_t> key(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      uint64_t m = 0;
      for (int c = 0; c < 3; ++c)
      {
        double t = (im.Positions[4 * i + c] - lo[c]) / ext[c];
        t = std::min(std::max(t, 0.0), 1.0);
        m |= spread(static_cast<uint64_t>(t * 2097151.0)) << c;
      }
      key[i] = m;
    }
  });
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i)
  {
    order[i] = static_cast<uint32_t>(i);
  }
  auto entries = [&](uint32_t i) {
    return std::make_tuple(im.Positions[4 * i], im.Positions[4 * i + 1], im.Positions[4 * i + 2],
      im.Positions[4 * i + 3], im.Normals[4 * i], im.Normals[4 * i + 1], im.Normals[4 * i + 2],
      im.Normals[4 * i + 3], im.Materials[4 * i], im.Materials[4 * i + 1], im.Materials[4 * i + 2],
      im.Materials[4 * i + 3]);
  };
  vtkSMPTools::Sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (key[a] != key[b])
    {
      return key[a] < key[b];
    }
    return entries(a) < entries(b);
  });
  auto permute = [&](std::vector<float>& v, int width) {
    std::vector<float> out(v.size());
    for (size_t k = 0; k < n; ++k)
    {
      std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(order[k]) * width, width,
        out.begin() + static_cast<std::ptrdiff_t>(k) * width);
    }
    v.swap(out);
  };
  permute(im.Positions, 4);
  permute(im.Normals, 4);
  permute(im.Materials, 4);
  permute(im.Areas, 1);
  if (im.Levels.size() == n)
  {
    permute(im.Levels, 1);
  }
  if (im.Groups.size() == n)
  {
    permute(im.Groups, 1);
  }
  if (!im.Own.empty())
  {
    // The own points' new indices, ascending (spatially coherent).
    std::vector<uint32_t> where(n);
    for (size_t k = 0; k < n; ++k)
    {
      where[order[k]] = static_cast<uint32_t>(k);
    }
    for (uint32_t& i : im.Own)
    {
      i = where[i];
    }
    std::sort(im.Own.begin(), im.Own.end());
  }
}

//------------------------------------------------------------------------------
unsigned int vtkPointGIPointBuffer::GetBufferObject(int which) const
{
  return (which >= 0 && which < 5) ? this->Impl->Buffers[which] : 0u;
}

//------------------------------------------------------------------------------
const float* vtkPointGIPointBuffer::GetHostArray(int which) const
{
  const Internals& im = *this->Impl;
  const std::vector<float>* arrays[4] = { &im.Positions, &im.Normals, &im.Materials, &im.Areas };
  if ((which == 2 && im.Materials.empty()) || (which == 1 && im.Normals.empty()) ||
    (which == 3 && im.Areas.empty()))
  {
    return nullptr; // packed after the build: GetAlbedoShininess, GetNormalKsArea
  }
  return (which >= 0 && which < 4 && !arrays[which]->empty()) ? arrays[which]->data() : nullptr;
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::ReleaseGraphicsResources(vtkWindow* win)
{
  Internals& im = *this->Impl;
  if (im.Buffers[0] != 0)
  {
    vtkOpenGLRenderWindow* glw = vtkOpenGLRenderWindow::SafeDownCast(win);
    if (glw)
    {
      glw->MakeCurrent();
    }
    glDeleteBuffers(6, im.Buffers);
    std::fill(im.Buffers, im.Buffers + 6, 0u);
  }
  im.CPUChanged = true;
  im.ClipChanged = true;
  im.Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << this->GetNumberOfPoints() << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "NumberOfDroppedPoints: " << this->NumberOfDroppedPoints << "\n";
  os << indent << "NumberOfClippedPoints: " << this->NumberOfClippedPoints << "\n";
}
