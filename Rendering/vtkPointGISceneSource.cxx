#include "vtkPointGISceneSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPointGISceneSource);

namespace
{
struct Rect
{
  double Origin[3]; // a corner
  double U[3];      // first edge
  double V[3];      // second edge
  double Normal[3]; // unit, into the room
  double Albedo[3];
  double Specular = 0.0;  // ks of the normalized Phong lobe (0: diffuse only)
  double Shininess = 0.0; // its exponent n
  double Area() const
  {
    double c[3];
    vtkMath::Cross(U, V, c);
    return vtkMath::Norm(c);
  }
};

Rect MakeRect(const double o[3], const double u[3], const double v[3], const double n[3],
  const double a[3])
{
  Rect r;
  for (int i = 0; i < 3; ++i)
  {
    r.Origin[i] = o[i];
    r.U[i] = u[i];
    r.V[i] = v[i];
    r.Normal[i] = n[i];
    r.Albedo[i] = a[i];
  }
  return r;
}

// Five faces (no bottom) of a box standing on y = 0, turned by angle (degrees) about y.
void AddBox(std::vector<Rect>& rects, double cx, double cz, double sx, double sy, double sz,
  double angle, const double albedo[3], double specular = 0.0, double shininess = 0.0)
{
  const size_t first = rects.size();
  const double t = vtkMath::RadiansFromDegrees(angle);
  const double ex[3] = { std::cos(t), 0, -std::sin(t) };
  const double ez[3] = { std::sin(t), 0, std::cos(t) };
  const double ey[3] = { 0, 1, 0 };
  auto at = [&](double a, double b, double c, double out[3]) {
    for (int i = 0; i < 3; ++i)
    {
      out[i] = (i == 0 ? cx : (i == 2 ? cz : 0.0)) + a * ex[i] + b * ey[i] + c * ez[i];
    }
  };
  const double hx = 0.5 * sx, hz = 0.5 * sz;
  double o[3], u[3], v[3], n[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = sx * ex[i];
    v[i] = sy * ey[i];
  }
  // +z face and -z face
  at(-hx, 0, hz, o);
  rects.push_back(MakeRect(o, u, v, ez, albedo));
  at(-hx, 0, -hz, o);
  for (int i = 0; i < 3; ++i)
  {
    n[i] = -ez[i];
  }
  rects.push_back(MakeRect(o, u, v, n, albedo));
  // +x face and -x face
  for (int i = 0; i < 3; ++i)
  {
    u[i] = sz * ez[i];
  }
  at(hx, 0, -hz, o);
  rects.push_back(MakeRect(o, u, v, ex, albedo));
  at(-hx, 0, -hz, o);
  for (int i = 0; i < 3; ++i)
  {
    n[i] = -ex[i];
  }
  rects.push_back(MakeRect(o, u, v, n, albedo));
  // top
  for (int i = 0; i < 3; ++i)
  {
    u[i] = sx * ex[i];
    v[i] = sz * ez[i];
  }
  at(-hx, sy, -hz, o);
  rects.push_back(MakeRect(o, u, v, ey, albedo));
  for (size_t i = first; i < rects.size(); ++i)
  {
    rects[i].Specular = specular;
    rects[i].Shininess = shininess;
  }
}

// The rectangles of a rectangle scene (PLANE, CORNELL): the one description that
// both the point sampler and the analytic scene description (JSON) use.
std::vector<Rect> BuildRects(int scene, bool occluder)
{
  std::vector<Rect> rects;
  if (scene == vtkPointGISceneSource::STREET)
  {
    // Open ground and two buildings with a street between them (the outdoor case: sun and sky).
    const double ground[3] = { 0.5, 0.5, 0.5 };
    const double brick[3] = { 0.7, 0.35, 0.25 };
    const double moss[3] = { 0.3, 0.6, 0.35 };
    const double o[3] = { -4, 0, -4 }, u[3] = { 8, 0, 0 }, v[3] = { 0, 0, 8 }, n[3] = { 0, 1, 0 };
    rects.push_back(MakeRect(o, u, v, n, ground));
    AddBox(rects, -1.2, 0.0, 1.2, 1.6, 3.0, 0.0, brick);
    AddBox(rects, 1.0, 0.3, 1.0, 1.0, 2.0, 0.0, moss);
    return rects;
  }
  if (scene == vtkPointGISceneSource::PLANE)
  {
    const double pa = vtkPointGISceneSource::PlaneAlbedo;
    const double a[3] = { pa, pa, pa };
    const double o[3] = { -2, 0, -2 }, u[3] = { 4, 0, 0 }, v[3] = { 0, 0, 4 }, n[3] = { 0, 1, 0 };
    rects.push_back(MakeRect(o, u, v, n, a));
    if (occluder)
    {
      const double o2[3] = { 0.4, vtkPointGISceneSource::PlaneOccluderHeight, -0.2 },
                   u2[3] = { 0.4, 0, 0 }, v2[3] = { 0, 0, 0.4 };
      rects.push_back(MakeRect(o2, u2, v2, n, a));
    }
  }
  else
  {
    const double white[3] = { 0.7, 0.7, 0.7 };
    const double red[3] = { 0.7, 0.1, 0.1 };
    const double green[3] = { 0.1, 0.7, 0.1 };
    {
      const double o[3] = { -1, 0, -1.5 }, u[3] = { 2, 0, 0 }, v[3] = { 0, 0, 3 }, n[3] = { 0, 1, 0 };
      rects.push_back(MakeRect(o, u, v, n, white)); // floor
    }
    {
      const double o[3] = { -1, 2, -1.5 }, u[3] = { 2, 0, 0 }, v[3] = { 0, 0, 3 }, n[3] = { 0, -1, 0 };
      rects.push_back(MakeRect(o, u, v, n, white)); // ceiling
    }
    {
      const double o[3] = { -1, 0, -1.5 }, u[3] = { 2, 0, 0 }, v[3] = { 0, 2, 0 }, n[3] = { 0, 0, 1 };
      rects.push_back(MakeRect(o, u, v, n, white)); // back
    }
    {
      const double o[3] = { -1, 0, 1.5 }, u[3] = { 2, 0, 0 }, v[3] = { 0, 2, 0 }, n[3] = { 0, 0, -1 };
      rects.push_back(MakeRect(o, u, v, n, white)); // front
    }
    {
      const double o[3] = { -1, 0, -1.5 }, u[3] = { 0, 0, 3 }, v[3] = { 0, 2, 0 }, n[3] = { 1, 0, 0 };
      rects.push_back(MakeRect(o, u, v, n, red)); // left
    }
    {
      const double o[3] = { 1, 0, -1.5 }, u[3] = { 0, 0, 3 }, v[3] = { 0, 2, 0 }, n[3] = { -1, 0, 0 };
      rects.push_back(MakeRect(o, u, v, n, green)); // right
    }
    if (scene == vtkPointGISceneSource::CORNELL_GLOSSY)
    {
      const double kd = vtkPointGISceneSource::GlossyDiffuse;
      const double grey[3] = { kd, kd, kd };
      AddBox(rects, -0.4, -0.55, 0.6, 1.2, 0.6, 20.0, grey, vtkPointGISceneSource::GlossySpecular,
        vtkPointGISceneSource::GlossyShininess);
    }
    else
    {
      AddBox(rects, -0.4, -0.55, 0.6, 1.2, 0.6, 20.0, white);
    }
    AddBox(rects, 0.45, 0.15, 0.6, 0.6, 0.6, -18.0, white);
  }
  return rects;
}
}

//------------------------------------------------------------------------------
vtkPointGISceneSource::vtkPointGISceneSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkPointGISceneSource::GetSceneName(int scene)
{
  switch (scene)
  {
    case CORNELL:
      return "cornell";
    case SPHERE:
      return "sphere";
    case PLANE:
      return "plane";
    case CORNELL_GLOSSY:
      return "cornell-glossy";
    case STREET:
      return "street";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkPointGISceneSource::GetSceneNames()
{
  return "cornell, sphere, plane, cornell-glossy, street";
}

//------------------------------------------------------------------------------
bool vtkPointGISceneSource::SetSceneByName(const char* name)
{
  for (int s = CORNELL; s <= STREET; ++s)
  {
    if (name && std::string(name) == GetSceneName(s))
    {
      this->SetScene(s);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPointGISceneSource::GetDefaultCamera(
  double position[3], double focalPoint[3], double viewUp[3], double& viewAngle) const
{
  viewUp[0] = 0;
  viewUp[1] = 1;
  viewUp[2] = 0;
  switch (this->Scene)
  {
    case SPHERE:
      position[0] = 0;
      position[1] = 0.2;
      position[2] = 0.6;
      focalPoint[0] = 0;
      focalPoint[1] = -0.6;
      focalPoint[2] = -0.6;
      viewAngle = 70;
      break;
    case STREET:
      position[0] = 0.2;
      position[1] = 1.5;
      position[2] = 4.2;
      focalPoint[0] = -0.1;
      focalPoint[1] = 0.4;
      focalPoint[2] = 0;
      viewAngle = 50;
      break;
    case PLANE:
      position[0] = 0;
      position[1] = 6;
      position[2] = 0.001;
      focalPoint[0] = focalPoint[1] = focalPoint[2] = 0;
      viewUp[1] = 0;
      viewUp[2] = -1;
      viewAngle = 45;
      break;
    default:
      position[0] = 0;
      position[1] = 1.6;
      position[2] = 1.45;
      focalPoint[0] = 0;
      focalPoint[1] = 0.6;
      focalPoint[2] = -1;
      viewAngle = 55;
      break;
  }
}

//------------------------------------------------------------------------------
void vtkPointGISceneSource::GetDefaultLight(double position[3], double focalPoint[3],
  double& cutoffDeg, double& beamDeg, double& intensity) const
{
  focalPoint[0] = focalPoint[2] = 0;
  position[0] = position[2] = 0;
  switch (this->Scene)
  {
    case SPHERE:
      position[1] = 0;
      focalPoint[1] = -1;
      cutoffDeg = 30;
      beamDeg = 20;
      intensity = 1;
      break;
    case STREET:
      position[1] = 6;
      focalPoint[1] = 0;
      cutoffDeg = 45;
      beamDeg = 35;
      intensity = 100;
      break;
    case PLANE:
      position[1] = 2;
      focalPoint[1] = 0;
      cutoffDeg = 40;
      beamDeg = 25;
      intensity = 5;
      break;
    default:
      position[1] = 1.95;
      focalPoint[1] = 0;
      cutoffDeg = 50;
      beamDeg = 40;
      intensity = 10;
      break;
  }
}

//------------------------------------------------------------------------------
int vtkPointGISceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  std::mt19937 rng(this->Seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> albedo;
  albedo->SetName("albedo");
  albedo->SetNumberOfComponents(3);
  // Glossy scenes: per-point ks and shininess (read by vtkPointGIPointBuffer).
  const bool glossy = this->Scene == CORNELL_GLOSSY;
  vtkNew<vtkFloatArray> specular;
  specular->SetName("specular");
  vtkNew<vtkFloatArray> shininess;
  shininess->SetName("shininess");
  double ks = 0.0, ns = 0.0;
  auto add = [&](const double p[3], const double n[3], const double a[3]) {
    points->InsertNextPoint(p);
    normals->InsertNextTuple(n);
    albedo->InsertNextTuple(a);
    if (glossy)
    {
      specular->InsertNextValue(static_cast<float>(ks));
      shininess->InsertNextValue(static_cast<float>(ns));
    }
  };

  if (this->Scene == SPHERE)
  {
    // Jittered Fibonacci lattice on the unit sphere: uniform density.
    const vtkIdType n = this->NumberOfPoints;
    const double golden = vtkMath::Pi() * (3.0 - std::sqrt(5.0));
    const double a[3] = { 0.5, 0.5, 0.5 };
    for (vtkIdType i = 0; i < n; ++i)
    {
      double y = 1.0 - 2.0 * (i + 0.25 + 0.5 * uni(rng)) / static_cast<double>(n);
      double r = std::sqrt(std::max(0.0, 1.0 - y * y));
      double phi = golden * i + 0.3 * (uni(rng) - 0.5) * golden;
      double p[3] = { r * std::cos(phi), y, r * std::sin(phi) };
      double nin[3] = { -p[0], -p[1], -p[2] };
      add(p, nin, a);
    }
  }
  else
  {
    const std::vector<Rect> rects = BuildRects(this->Scene, this->Occluder);
    double total = 0.0;
    for (const Rect& r : rects)
    {
      total += r.Area();
    }
    const double density = static_cast<double>(this->NumberOfPoints) / total;
    for (const Rect& r : rects)
    {
      const double lu = vtkMath::Norm(r.U), lv = vtkMath::Norm(r.V);
      const double cell = 1.0 / std::sqrt(density);
      const int nu = std::max(1, static_cast<int>(std::lround(lu / cell)));
      const int nv = std::max(1, static_cast<int>(std::lround(lv / cell)));
      for (int j = 0; j < nv; ++j)
      {
        for (int i = 0; i < nu; ++i)
        {
          const double s = (i + uni(rng)) / nu;
          const double t = (j + uni(rng)) / nv;
          double p[3];
          for (int c = 0; c < 3; ++c)
          {
            p[c] = r.Origin[c] + s * r.U[c] + t * r.V[c];
          }
          ks = r.Specular;
          ns = r.Shininess;
          add(p, r.Normal, r.Albedo);
        }
      }
    }
  }

  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->SetNormals(normals);
  output->GetPointData()->AddArray(albedo);
  if (glossy)
  {
    output->GetPointData()->AddArray(specular);
    output->GetPointData()->AddArray(shininess);
  }
  // Every scene stands on +y: the field data say so (vtkPointGISceneAnalysis reads it).
  vtkNew<vtkDoubleArray> up;
  up->SetName("UpDirection");
  up->SetNumberOfComponents(3);
  up->InsertNextTuple3(0.0, 1.0, 0.0);
  output->GetFieldData()->AddArray(up);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPointGISceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << GetSceneName(this->Scene) << "\n";
  os << indent << "NumberOfPoints: " << this->NumberOfPoints << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}

//------------------------------------------------------------------------------
namespace
{
void JsonVec(std::ostream& os, const double v[3])
{
  os << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
}
}

//------------------------------------------------------------------------------
std::string vtkPointGISceneSource::GetSceneDescriptionJSON(int width, int height) const
{
  double cp[3], cf[3], cu[3], angle;
  this->GetDefaultCamera(cp, cf, cu, angle);
  double lp[3], lf[3], cutoff, beam, intensity;
  this->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const double color[3] = { 1, 1, 1 };
  return this->GetSceneDescriptionJSON(
    width, height, cp, cf, cu, angle, lp, lf, cutoff, beam, intensity, color);
}

//------------------------------------------------------------------------------
std::string vtkPointGISceneSource::GetSceneDescriptionJSON(int width, int height,
  const double cameraPosition[3], const double cameraFocalPoint[3], const double cameraViewUp[3],
  double viewAngle, const double lightPosition[3], const double lightFocalPoint[3],
  double cutoffDeg, double beamDeg, double intensity, const double lightColor[3]) const
{
  std::ostringstream os;
  os << std::setprecision(17);
  os << "{\n  \"format\": \"pointgi-scene\",\n  \"version\": 1,\n";
  os << "  \"scene\": \"" << GetSceneName(this->Scene) << "\",\n";
  os << "  \"units\": {\"length\": \"m\", \"intensity\": \"W/sr\", \"angles\": \"degrees\"},\n";
  os << "  \"occluder\": " << (this->Occluder ? "true" : "false") << ",\n";
  os << "  \"rectangles\": [";
  const std::vector<Rect> rects =
    this->Scene == SPHERE ? std::vector<Rect>() : BuildRects(this->Scene, this->Occluder);
  for (size_t i = 0; i < rects.size(); ++i)
  {
    const Rect& r = rects[i];
    os << (i ? ",\n" : "\n") << "    {\"origin\": ";
    JsonVec(os, r.Origin);
    os << ", \"u\": ";
    JsonVec(os, r.U);
    os << ", \"v\": ";
    JsonVec(os, r.V);
    os << ", \"normal\": ";
    JsonVec(os, r.Normal);
    os << ", \"albedo\": ";
    JsonVec(os, r.Albedo);
    if (r.Specular > 0.0)
    {
      os << ", \"specular\": " << r.Specular << ", \"shininess\": " << r.Shininess;
    }
    os << "}";
  }
  os << (rects.empty() ? "],\n" : "\n  ],\n");
  if (std::any_of(rects.begin(), rects.end(), [](const Rect& r) { return r.Specular > 0.0; }))
  {
    os << "  \"specular_lobe\": \"normalized Phong (Lafortune): f = albedo / pi + specular "
          "(shininess + 2) / (2 pi) max(0, cos(angle between the mirror direction of the "
          "view and the light))^shininess\",\n";
  }
  os << "  \"spheres\": [";
  if (this->Scene == SPHERE)
  {
    const double c[3] = { 0, 0, 0 };
    const double a[3] = { SphereAlbedo, SphereAlbedo, SphereAlbedo };
    os << "\n    {\"center\": ";
    JsonVec(os, c);
    os << ", \"radius\": " << SphereRadius << ", \"inward\": true, \"albedo\": ";
    JsonVec(os, a);
    os << "}\n  ],\n";
  }
  else
  {
    os << "],\n";
  }
  os << "  \"light\": {\"type\": \"spot\", \"position\": ";
  JsonVec(os, lightPosition);
  os << ", \"focal_point\": ";
  JsonVec(os, lightFocalPoint);
  os << ",\n    \"cutoff_angle\": " << cutoffDeg << ", \"beam_angle\": " << std::min(beamDeg, cutoffDeg)
     << ", \"intensity\": " << intensity << ", \"color\": ";
  JsonVec(os, lightColor);
  os << ",\n    \"falloff\": \"linear in angle from beam_angle (full) to cutoff_angle (zero)\"},\n";
  os << "  \"camera\": {\"position\": ";
  JsonVec(os, cameraPosition);
  os << ", \"focal_point\": ";
  JsonVec(os, cameraFocalPoint);
  os << ", \"view_up\": ";
  JsonVec(os, cameraViewUp);
  os << ",\n    \"view_angle\": " << viewAngle << ", \"view_angle_axis\": \"vertical\"";
  if (width > 0 && height > 0)
  {
    os << ", \"width\": " << width << ", \"height\": " << height;
  }
  os << "},\n";
  os << "  \"image\": {\"origin\": \"top row first\", \"radiance\": \"linear RGB\"}\n}\n";
  return os.str();
}

//------------------------------------------------------------------------------
bool vtkPointGISceneSource::WriteSceneDescriptionJSON(const char* fileName, int width, int height) const
{
  if (!fileName)
  {
    return false;
  }
  std::ofstream f(fileName);
  if (!f)
  {
    return false;
  }
  f << this->GetSceneDescriptionJSON(width, height);
  return static_cast<bool>(f);
}
