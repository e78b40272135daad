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
 * Types:
 * - SPOT: Mitsuba's spot (full intensity inside the beam half-angle, linear in
 *   angle to 0 at the cutoff); a perspective light view; Intensity in W/sr.
 * - SUN: a directional light (Mitsuba's `directional`); an orthographic light
 *   view fitted to the points' bounds; Intensity is the direct normal
 *   irradiance (DNI) in W/m^2 on a surface facing the sun, times the colour.
 * - POINT: one of the six faces of an isotropic point light (MakePointFaces):
 *   a perspective 90-degree square view along one axis; it lights the
 *   directions whose major axis is its own (the faces partition the sphere);
 *   Intensity in W/sr.
 * For all, Position is the light view's eye and Direction its axis (the
 * direction the light travels), so the shadow-map depth is the distance from
 * the eye (SPOT) or along the axis from the eye's plane (SUN).
 */
#ifndef vtkPointGILightRecord_h
#define vtkPointGILightRecord_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIView.h"

#include <vector> // for AppendKey

class vtkShaderProgram;

struct POINTGIRENDERING_EXPORT vtkPointGILightRecord
{
  enum Types
  {
    SPOT = 0,
    SUN = 1,
    POINT = 2 ///< one face of a point light's cube (MakePointFaces)
  };
  int Type = SPOT;
  vtkPointGIView LightView;  ///< the light G-buffer's (and shadow map's) view
  float Position[3] = { 0.0f, 0.0f, 0.0f };  ///< the light view's eye
  float Direction[3] = { 0.0f, 0.0f, -1.0f }; ///< unit axis: the direction the light travels
  float Intensity[3] = { 0.0f, 0.0f, 0.0f };  ///< SPOT: W/sr; SUN: W/m^2 (DNI); times the colour
  float BeamAngle = 0.0f;   ///< SPOT: radians, half-angle
  float CutoffAngle = 0.0f; ///< SPOT: radians, half-angle
  float ViewExtent[2] = { 0.0f, 0.0f }; ///< SUN: the orthographic view's width and height (world)
  float ViewRight[3] = { 1.0f, 0.0f, 0.0f }; ///< SUN: the view's unit axes across its width
  float ViewUp[3] = { 0.0f, 1.0f, 0.0f };    ///< ... and its height
  float AngularDiameter = 0.0f; ///< SUN: radians (soft shadows; 0: hard)

  /// uLightType, uLightPos, uLightAxis, uIntensity, uBeamAngle, uCutoffAngle, uSunPenumbra (Shaders/pointgi_light.glsl).
  void SetUniforms(vtkShaderProgram* program) const;
  /// The same uniforms on a raw GL program (the compute stages), which must be in use.
  void SetUniforms(unsigned int program) const;

  /// The light G-buffer's depth mode (Shaders/pointgi_gbuffer_outputs.glsl): 1, the distance to the eye (SPOT); 0, along the axis (SUN).
  int GetDepthMode() const { return this->Type == SUN ? 0 : 1; }

  /**
   * The area of one texel of a res x res light G-buffer that the importance
   * weighs (Shaders/pointgi_gbuffer_outputs.glsl, uTexelArea): SPOT, on the
   * image plane at unit distance, (2 tan(cutoff) / res)^2; SUN, in the world,
   * (width / res) (height / res).
   */
  double GetTexelArea(int res) const;

  /**
   * The shadow map's texel size (Shaders/pointgi_visibility.glsl,
   * uShadowTexelSize): SPOT, its angle 2 tan(cutoff) / res (times the distance
   * there); SUN, its world size sqrt(width x height) / res (the view's
   * rectangle fills the square map, so texels are width / res by height / res).
   */
  double GetShadowTexelSize(int res) const;

  /**
   * SUN: one shadow-map texel's edges as world vectors, ViewRight x width /
   * res and ViewUp x height / res (the slope-scaled bias of
   * Shaders/pointgi_visibility.glsl: the depth a receiver's plane changes by
   * across one texel); zero vectors for a SPOT.
   */
  void GetShadowTexelEdges(int res, float edgeU[3], float edgeV[3]) const;

  /// SUN: the penumbra's width per unit of occluder-to-receiver distance, 2 tan(AngularDiameter / 2); 0 otherwise.
  double GetSunPenumbra() const;

  /// What the light side depends on (type, view, intensity, angles), for the light-side cache key.
  void AppendKey(std::vector<double>& key) const;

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

  /**
   * A sun shining from `towardSun` (world, need not be unit; a zero vector
   * shines straight down -z), with
   * direct normal irradiance `irradiance` [W/m^2] times a linear RGB colour.
   * Its view: orthographic along -towardSun, fitted to the rectangle that the
   * corners of `bounds` project to (a 1% margin), the eye in front of them all.
   * `angularDiameterDeg`: the sun's angular diameter (soft shadows; 0: hard).
   */
  static vtkPointGILightRecord MakeSun(const double towardSun[3], double irradiance,
    const double color[3], const double bounds[6], const double origin[3],
    double angularDiameterDeg = 0.0);

  /**
   * The six faces of an isotropic point light at `position` (world) with
   * radiant intensity `intensity` [W/sr] times a linear RGB colour: face k
   * looks along +x, -x, +y, -y, +z, -z, a square perspective view of 90
   * degrees whose far plane lies just past the farthest corner of `bounds`.
   */
  static void MakePointFaces(const double position[3], double intensity, const double color[3],
    const double bounds[6], const double origin[3], std::vector<vtkPointGILightRecord>& faces);
};

#endif
