/**
 * @file   vtkPointGILightRecord.h
 * @brief  A light of the frame as the GI stages see it: one typed record.
 *
 * vtkPointGIPass resolves its light settings (the light mode, a followed
 * vtkLight, the automatic placement) into one record per frame; every stage
 * that lights something reads the record, never the settings:
 * - SetUniforms() sets the light's uniforms of Shaders/pointgi_light.glsl,
 *   whose pgiLightIrradiance / pgiLightRadiance give the light a point receives
 *   (the only GLSL that knows the light's type);
 * - the light's view for its light G-buffer and shadow map (LightView) comes
 *   from one builder per type (MakeSpot).
 * Positions are relative to the point buffer's origin.
 *
 * Types today: SPOT (Mitsuba's spot: full intensity inside the beam half-angle,
 * linear in angle to 0 at the cutoff). Sun, sky and point lights are next.
 */
#ifndef vtkPointGILightRecord_h
#define vtkPointGILightRecord_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIView.h"

class vtkShaderProgram;

struct POINTGIRENDERING_EXPORT vtkPointGILightRecord
{
  enum Types
  {
    SPOT = 0
  };
  int Type = SPOT;
  vtkPointGIView LightView;  ///< the light G-buffer's (and shadow map's) view
  float Position[3] = { 0.0f, 0.0f, 0.0f };
  float Direction[3] = { 0.0f, 0.0f, -1.0f }; ///< unit axis
  float Intensity[3] = { 0.0f, 0.0f, 0.0f };  ///< W/sr, intensity x colour
  float BeamAngle = 0.0f;   ///< radians, half-angle
  float CutoffAngle = 0.0f; ///< radians, half-angle

  /// uLightType, uLightPos, uSpotDir, uIntensity, uBeamAngle, uCutoffAngle (Shaders/pointgi_light.glsl).
  void SetUniforms(vtkShaderProgram* program) const;

  /**
   * A spot at `position` aimed at `focalPoint` (world coordinates), cutoff and
   * beam half-angles in degrees, radiant intensity [W/sr] times a linear RGB
   * colour (negative components count as 0). Its view: a square perspective
   * frustum of 2 x cutoff, far plane just past the farthest corner of
   * `bounds`, near at 1e-4 of it. A zero-length aim points it down -z.
   */
  static vtkPointGILightRecord MakeSpot(const double position[3], const double focalPoint[3],
    double cutoffDeg, double beamDeg, double intensity, const double color[3],
    const double bounds[6], const double origin[3]);
};

#endif
