#include "vtkPointGIPointBuffer.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkPointGIPointBuffer);

struct vtkPointGIPointBuffer::Internals
{
  std::vector<float> Positions; // 4 per point
  std::vector<float> Normals;   // 4 per point
  std::vector<float> Materials; // 4 per point
  std::vector<float> Areas;     // 1 per point: surface area it stands for
  std::vector<double> Signature;
  bool CPUChanged = false;
  GLuint Buffers[4] = { 0, 0, 0, 0 };
  vtkOpenGLRenderWindow* Context = nullptr;
};

namespace
{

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
  if (this->Impl->Buffers[0] != 0)
  {
    vtkWarningMacro("vtkPointGIPointBuffer destroyed before ReleaseGraphicsResources().");
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkPointGIPointBuffer::GetNumberOfPoints() const
{
  return static_cast<vtkIdType>(this->Impl->Positions.size() / 4);
}

//------------------------------------------------------------------------------
bool vtkPointGIPointBuffer::Update(const std::vector<Input>& inputs)
{
  std::vector<double> sig;
  sig.reserve(inputs.size() * 32);
  for (const Input& in : inputs)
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
  }
  if (sig == this->Impl->Signature && this->NumberOfBuilds > 0)
  {
    return false;
  }
  this->Impl->Signature = sig;
  this->Build(inputs);
  return true;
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

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::Build(const std::vector<Input>& inputs)
{
  ++this->NumberOfBuilds;
  Internals& im = *this->Impl;
  im.Positions.clear();
  im.Normals.clear();
  im.Materials.clear();
  im.Areas.clear();
  im.CPUChanged = true;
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
  if (total == 0)
  {
    std::fill(this->Bounds, this->Bounds + 6, 0.0);
    this->Bounds[1] = this->Bounds[3] = this->Bounds[5] = -1.0;
    std::fill(this->Origin, this->Origin + 3, 0.0);
    for (const Input& in : inputs)
    {
      this->NumberOfDroppedPoints += in.Data ? in.Data->GetNumberOfPoints() : 0;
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

  im.Positions.reserve(4 * total);
  im.Normals.reserve(4 * total);
  im.Materials.reserve(4 * total);
  im.Areas.reserve(total);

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
    vtkDataArray* albedo = in.AlbedoArray.empty() ? nullptr : pd->GetArray(in.AlbedoArray.c_str());
    if (albedo && albedo->GetNumberOfComponents() < 3)
    {
      albedo = nullptr;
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
    if (!radius)
    {
      spacing = EstimateMeanSpacing(data) * scale;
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
    const double areaPerPoint =
      radius ? 0.0 : EstimateAreaPerPoint(data, spacing / scale) * scale * scale;
    const double defaultRadius = 1.3 * spacing * in.SplatScale;
    const float ks = static_cast<float>(Clamp01(in.Specular));
    const float shininess = static_cast<float>(std::max(0.0, std::min(in.SpecularPower, 1.0e4)));
    auto scalarArray = [pd](const std::string& name) -> vtkDataArray* {
      vtkDataArray* a = name.empty() ? nullptr : pd->GetArray(name.c_str());
      return (a && a->GetNumberOfComponents() == 1) ? a : nullptr;
    };
    vtkDataArray* ksArray = scalarArray(in.SpecularArray);
    vtkDataArray* shininessArray = scalarArray(in.ShininessArray);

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
      const double h = r / (1.3 * in.SplatScale);
      im.Areas.push_back(static_cast<float>(radius ? h * h : areaPerPoint));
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
    glGenBuffers(4, im.Buffers);
    im.CPUChanged = true;
  }
  if (!im.CPUChanged)
  {
    return;
  }
  const std::vector<float>* arrays[4] = { &im.Positions, &im.Normals, &im.Materials, &im.Areas };
  for (int b = 0; b < 4; ++b)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Buffers[b]);
    // An empty buffer still gets 16 bytes so that binding it is valid.
    const std::vector<float>& a = *arrays[b];
    static const float zero[4] = { 0, 0, 0, 0 };
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      a.empty() ? sizeof(zero) : static_cast<GLsizeiptr>(a.size() * sizeof(float)),
      a.empty() ? zero : a.data(), GL_STATIC_DRAW);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  im.CPUChanged = false;
}

//------------------------------------------------------------------------------
void vtkPointGIPointBuffer::Bind()
{
  for (int b = 0; b < 4; ++b)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, this->Impl->Buffers[b]);
  }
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
    glDeleteBuffers(4, im.Buffers);
    im.Buffers[0] = im.Buffers[1] = im.Buffers[2] = im.Buffers[3] = 0;
  }
  im.CPUChanged = true;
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
}
