#include "vtkPointGILightRecord.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <cmath>

void vtkPointGILightRecord::SetUniforms(vtkShaderProgram* p) const
{
  p->SetUniformi("uLightType", this->Type);
  p->SetUniform3f("uLightPos", this->Position);
  p->SetUniform3f("uSpotDir", this->Direction);
  p->SetUniform3f("uIntensity", this->Intensity);
  p->SetUniformf("uBeamAngle", this->BeamAngle);
  p->SetUniformf("uCutoffAngle", this->CutoffAngle);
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
