// Shared set-up of the C++ tests: a built-in scene's spot light on a
// vtkPointGIPass and its camera on a vtkCamera.
#ifndef PointGITestUtilities_h
#define PointGITestUtilities_h

#include "vtkCamera.h"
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

#endif
