// Shared set-up of the C++ tests: a built-in scene's spot light on a
// vtkPointGIPass and its camera on a vtkCamera.
#ifndef PointGITestUtilities_h
#define PointGITestUtilities_h

#include "vtkCamera.h"

#include <cmath>
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"

inline void PointGIUseSceneLight(vtkPointGISceneSource* scene, vtkPointGIPass* gi)
{
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  gi->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  gi->SetLightPosition(lp);
  gi->SetLightFocalPoint(lf);
  gi->SetLightCutoffAngle(cutoff);
  gi->SetLightBeamAngle(beam);
  gi->SetLightIntensity(intensity);
}

inline void PointGIUseSceneCamera(vtkPointGISceneSource* scene, vtkCamera* cam)
{
  double cp[3], cf[3], up[3], angle;
  scene->GetDefaultCamera(cp, cf, up, angle);
  cam->SetPosition(cp);
  cam->SetFocalPoint(cf);
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);
}

// Flux of a spot per unit intensity [sr]: 2 pi int_0^cutoff falloff(theta)
// sin(theta) dtheta, with the linear-in-angle profile of pgiSpotFalloff
// (angles in radians).
inline double PointGISpotSolidAngle(double beam, double cutoff)
{
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    double t = (i + 0.5) * cutoff / n;
    double f = t <= beam ? 1.0 : (cutoff - t) / (cutoff - beam);
    sum += f * std::sin(t) * cutoff / n;
  }
  return 2.0 * 3.14159265358979323846 * sum;
}

#endif
