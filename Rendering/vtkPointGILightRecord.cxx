#include "vtkPointGILightRecord.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointGIFaults.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

void vtkPointGILightRecord::SetUniforms(vtkShaderProgram* p) const
{
  p->SetUniformi("uLightType", this->Type);
  p->SetUniform3f("uLightPos", this->Position);
  p->SetUniform3f("uLightAxis", this->Direction);
  p->SetUniform3f("uIntensity", this->Intensity);
  p->SetUniformf("uBeamAngle", this->BeamAngle);
  p->SetUniformf("uCutoffAngle", this->CutoffAngle);
  p->SetUniformf("uSunPenumbra", this->GetSunPenumbra());
}

vtkPointGILightRecord vtkPointGILightRecord::MakeSpot(const double position[3],
  const double focalPoint[3], double cutoffDeg, double beamDeg, double intensity,
  const double color[3], const double bounds[6], const double origin[3])
{
  vtkPointGILightRecord l;
  l.Type = SPOT;
  double fp[3] = { focalPoint[0], focalPoint[1], focalPoint[2] };
  double dir[3] = { fp[0] - position[0], fp[1] - position[1], fp[2] - position[2] };
  if (vtkMath::Normalize(dir) <= 0.0)
  {
    dir[0] = 0.0;
    dir[1] = 0.0;
    dir[2] = -1.0;
    fp[0] = position[0];
    fp[1] = position[1];
    fp[2] = position[2] - 1.0;
  }
  // Square frustum with field of view 2 x cutoff, near/far from the bounds.
  double farDist = 0.0;
  for (int i = 0; i < 8; ++i)
  {
    double corner[3] = { bounds[i & 1], bounds[2 + ((i >> 1) & 1)], bounds[4 + ((i >> 2) & 1)] };
    farDist = std::max(farDist, std::sqrt(vtkMath::Distance2BetweenPoints(corner, position)));
  }
  farDist = farDist * 1.01 + 1e-6;
  vtkNew<vtkCamera> lc;
  lc->SetPosition(position[0], position[1], position[2]);
  lc->SetFocalPoint(fp);
  double upHint[3] = { 0, 0, 1 };
  if (std::fabs(dir[2]) > 0.9)
  {
    upHint[1] = 1;
    upHint[2] = 0;
  }
  lc->SetViewUp(upHint);
  lc->SetViewAngle(2.0 * cutoffDeg);
  lc->SetClippingRange(farDist * 1e-4, farDist);
  l.LightView.SetFromCamera(lc, 1.0, origin);
  l.LightView.Near = static_cast<float>(farDist * 1e-4);
  for (int i = 0; i < 3; ++i)
  {
    l.Position[i] = static_cast<float>(position[i] - origin[i]);
    l.Direction[i] = static_cast<float>(dir[i]);
    l.LightView.ViewDirection[i] = static_cast<float>(dir[i]);
    l.Intensity[i] = static_cast<float>(intensity * std::max(0.0, color[i]));
  }
  l.LightView.Orthographic = 0;
  l.CutoffAngle = static_cast<float>(vtkMath::RadiansFromDegrees(cutoffDeg));
  l.BeamAngle = static_cast<float>(vtkMath::RadiansFromDegrees(beamDeg));
  return l;
}

void vtkPointGILightRecord::SetUniforms(unsigned int program) const
{
  auto loc = [program](const char* name) { return glGetUniformLocation(program, name); };
  glUniform1i(loc("uLightType"), this->Type);
  glUniform3fv(loc("uLightPos"), 1, this->Position);
  glUniform3fv(loc("uLightAxis"), 1, this->Direction);
  glUniform3fv(loc("uIntensity"), 1, this->Intensity);
  glUniform1f(loc("uBeamAngle"), this->BeamAngle);
  glUniform1f(loc("uCutoffAngle"), this->CutoffAngle);
  glUniform1f(loc("uSunPenumbra"), this->GetSunPenumbra());
}

double vtkPointGILightRecord::GetTexelArea(int res) const
{
  res = std::max(res, 1);
  if (this->Type == SUN)
  {
    return (static_cast<double>(this->ViewExtent[0]) / res) * (static_cast<double>(this->ViewExtent[1]) / res);
  }
  const double w = 2.0 * std::tan(static_cast<double>(this->CutoffAngle)) / res;
  return w * w;
}

double vtkPointGILightRecord::GetShadowTexelSize(int res) const
{
  res = std::max(res, 1);
  if (this->Type == SUN)
  {
    // The view's rectangle fills the square map: texels are ViewExtent / res, not
    // square for an elongated scene; their geometric mean sizes the bias.
    return std::sqrt(static_cast<double>(this->ViewExtent[0]) * this->ViewExtent[1]) / res;
  }
  return 2.0 * std::tan(static_cast<double>(this->CutoffAngle)) / res;
}

void vtkPointGILightRecord::GetShadowTexelEdges(int res, float edgeU[3], float edgeV[3]) const
{
  res = std::max(res, 1);
  const bool sun = this->Type == SUN;
  for (int i = 0; i < 3; ++i)
  {
    edgeU[i] = sun ? this->ViewRight[i] * this->ViewExtent[0] / res : 0.0f;
    edgeV[i] = sun ? this->ViewUp[i] * this->ViewExtent[1] / res : 0.0f;
  }
}

void vtkPointGILightRecord::AppendKey(std::vector<double>& key) const
{
  key.push_back(this->Type);
  key.insert(key.end(), this->Position, this->Position + 3);
  key.insert(key.end(), this->Direction, this->Direction + 3);
  key.push_back(this->BeamAngle);
  key.push_back(this->CutoffAngle);
  key.insert(key.end(), this->ViewExtent, this->ViewExtent + 2);
  key.insert(key.end(), this->LightView.WorldToClip, this->LightView.WorldToClip + 16);
  // A planted fault leaves the intensity out (Rendering/vtkPointGIFaults.h, "cache-key").
  if (!vtkPointGIFaultActive("cache-key"))
  {
    key.insert(key.end(), this->Intensity, this->Intensity + 3);
  }
}

double vtkPointGILightRecord::GetSunPenumbra() const
{
  if (vtkPointGIFaultActive("sun-hard")) // planted fault: hard shadows
  {
    return 0.0;
  }
  return this->Type == SUN ? 2.0 * std::tan(0.5 * static_cast<double>(this->AngularDiameter)) : 0.0;
}

vtkPointGILightRecord vtkPointGILightRecord::MakeSun(const double towardSun[3], double irradiance,
  const double color[3], const double bounds[6], const double origin[3], double angularDiameterDeg)
{
  vtkPointGILightRecord l;
  l.Type = SUN;
  l.AngularDiameter = static_cast<float>(
    vtkMath::RadiansFromDegrees(std::isfinite(angularDiameterDeg) ? std::max(0.0, std::min(10.0, angularDiameterDeg)) : 0.0));
  double s[3] = { towardSun[0], towardSun[1], towardSun[2] };
  if (!(vtkMath::Normalize(s) > 0.0))
  {
    s[0] = 0.0;
    s[1] = 0.0;
    s[2] = 1.0;
  }
  const double axis[3] = { -s[0], -s[1], -s[2] };
  // An orthonormal basis (u, v) of the plane normal to the axis.
  double hint[3] = { 0.0, 0.0, 1.0 };
  if (std::fabs(axis[2]) > 0.9)
  {
    hint[1] = 1.0;
    hint[2] = 0.0;
  }
  double u[3], v[3];
  vtkMath::Cross(axis, hint, u);
  vtkMath::Normalize(u);
  vtkMath::Cross(u, axis, v); // v: the view-up
  // The corners' extent in (u, v, axis), relative to the bounds' centre.
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (int i = 0; i < 8; ++i)
  {
    const double d[3] = { bounds[i & 1] - c[0], bounds[2 + ((i >> 1) & 1)] - c[1],
      bounds[4 + ((i >> 2) & 1)] - c[2] };
    const double q[3] = { vtkMath::Dot(d, u), vtkMath::Dot(d, v), vtkMath::Dot(d, axis) };
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  }
  const double diag = std::max(hi[0] - lo[0], std::max(hi[1] - lo[1], hi[2] - lo[2]));
  const double pad = 0.01 * diag + 1e-6 * (1.0 + std::fabs(c[0]) + std::fabs(c[1]) + std::fabs(c[2]));
  const double width = (hi[0] - lo[0]) + 2.0 * pad;
  const double height = (hi[1] - lo[1]) + 2.0 * pad;
  const double mu = 0.5 * (lo[0] + hi[0]), mv = 0.5 * (lo[1] + hi[1]);
  // The eye: on the rectangle's centre line, `pad` before the nearest corner.
  const double back = lo[2] - pad;
  const double depth = (hi[2] - lo[2]) + 2.0 * pad;
  double eye[3], fp[3];
  for (int i = 0; i < 3; ++i)
  {
    eye[i] = c[i] + mu * u[i] + mv * v[i] + back * axis[i];
    fp[i] = eye[i] + axis[i];
  }
  vtkNew<vtkCamera> lc;
  lc->SetPosition(eye);
  lc->SetFocalPoint(fp);
  lc->SetViewUp(v);
  lc->ParallelProjectionOn();
  lc->SetParallelScale(0.5 * height);
  lc->SetClippingRange(0.0, depth);
  l.LightView.SetFromCamera(lc, width / height, origin);
  l.LightView.Near = 0.0f;
  for (int i = 0; i < 3; ++i)
  {
    l.Position[i] = static_cast<float>(eye[i] - origin[i]);
    l.Direction[i] = static_cast<float>(axis[i]);
    l.LightView.ViewDirection[i] = static_cast<float>(axis[i]);
    l.Intensity[i] = static_cast<float>(irradiance * std::max(0.0, color[i]));
    l.ViewRight[i] = static_cast<float>(u[i]);
    l.ViewUp[i] = static_cast<float>(v[i]);
  }
  l.LightView.Orthographic = 1;
  l.ViewExtent[0] = static_cast<float>(width);
  l.ViewExtent[1] = static_cast<float>(height);
  return l;
}

void vtkPointGILightRecord::MakePointFaces(const double position[3], double intensity,
  const double color[3], const double bounds[6], const double origin[3],
  std::vector<vtkPointGILightRecord>& faces)
{
  faces.clear();
  for (int k = 0; k < 6; ++k)
  {
    double axis[3] = { 0.0, 0.0, 0.0 };
    axis[k / 2] = (k % 2) ? -1.0 : 1.0;
    const double focal[3] = { position[0] + axis[0], position[1] + axis[1], position[2] + axis[2] };
    // A spot of cutoff 45 degrees has the face's square frustum (2 x 45 = 90 degrees).
    vtkPointGILightRecord f = MakeSpot(position, focal, 45.0, 45.0, intensity, color, bounds, origin);
    f.Type = POINT;
    faces.push_back(f);
  }
}
