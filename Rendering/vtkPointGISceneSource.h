/**
 * @class   vtkPointGISceneSource
 * @brief   Built-in point-cloud scenes with known geometry, materials, light and camera.
 *
 * Every surface is a rectangle sampled with uniform density (stratified
 * jittered samples, count proportional to area) or, for the sphere, a jittered
 * Fibonacci lattice; the sampler is seeded (Seed, default 1) so the same
 * settings give the same points. Output: vtkPolyData with double-precision
 * points, one vertex cell per point, active normals "Normals" (float, unit, facing
 * into the room) and a linear float RGB array "albedo".
 *
 * Scenes (all lengths in metres, y is up):
 * - CORNELL: closed room x in [-1, 1], y in [0, 2], z in [-1.5, 1.5]
 *   (2 x 2 x 3); left wall (x = -1) red (0.7, 0.1, 0.1), right wall (x = 1)
 *   green (0.1, 0.7, 0.1), floor, ceiling, back and front walls white 0.7; a
 *   tall box 0.6 x 1.2 x 0.6 centred at (-0.4, 0.6, -0.55) turned 20 degrees
 *   about y and a short box 0.6 x 0.6 x 0.6 centred at (0.45, 0.3, 0.15) turned
 *   -18 degrees, both white 0.7, without bottom faces. Spot at (0, 1.95, 0)
 *   aiming at (0, 0, 0), cutoff 50, beam 40 degrees, 10 W/sr. Camera inside at
 *   (0, 1.6, 1.45) looking at (0, 0.6, -1), view angle 55 degrees.
 * - SPHERE: closed sphere of radius 1 about the origin, normals facing in,
 *   albedo 0.5 (grey); spot at the centre aiming down -y, cutoff 30, beam 20
 *   degrees, 1 W/sr. Camera at (0, 0.2, 0.6) looking at (0, -0.6, -0.6), view
 *   angle 70 degrees.
 * - CORNELL_GLOSSY ("cornell-glossy"): CORNELL with a glossy tall box: diffuse
 *   albedo GlossyDiffuse (0.3 grey) plus a normalized Phong (Lafortune) lobe
 *   f_s = ks (n + 2) / (2 pi) cos^n(angle to the mirror direction) with
 *   ks = GlossySpecular (0.5) and n = GlossyShininess (30); every point also
 *   carries float arrays "specular" (ks) and "shininess" (n), 0 and 0 on the
 *   diffuse surfaces, which vtkPointGIPointBuffer reads per point. Same light
 *   and camera as CORNELL.
 * - PLANE: a 4 x 4 floor (y = 0, normal +y, albedo 0.5) and, when Occluder is
 *   on, a 0.4 x 0.4 occluder square at y = 0.5 centred at (0.6, 0.5, 0); spot
 *   at (0, 2, 0) aiming down, cutoff 40, beam 25 degrees, 5 W/sr. Camera at
 *   (0, 6, 0.001) looking down at the origin, view angle 45 degrees. The
 *   analytic test case.
 * - STREET: the outdoor case (for the sun and the sky): an 8 x 8 ground (y = 0,
 *   albedo 0.5) and two buildings (five faces each, outward normals) with a
 *   street between them: 1.2 x 1.6 x 3.0 m at x = -1.2 (brick, 0.7 0.35 0.25)
 *   and 1.0 x 1.0 x 2.0 m at (1.0, 0.3) (moss, 0.3 0.6 0.35). Camera down the
 *   street from (0.2, 1.5, 4.2); its spot (for the CLI's default light) 6 above
 *   the origin aiming down, cutoff 45, beam 35 degrees, 100 W/sr.
 */
#ifndef vtkPointGISceneSource_h
#define vtkPointGISceneSource_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class POINTGIRENDERING_EXPORT vtkPointGISceneSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPointGISceneSource* New();
  vtkTypeMacro(vtkPointGISceneSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenes
  {
    CORNELL = 0,
    SPHERE = 1,
    PLANE = 2,
    CORNELL_GLOSSY = 3,
    STREET = 4
  };

  //@{
  /// Which scene. Default CORNELL.
  vtkSetClampMacro(Scene, int, CORNELL, STREET);
  vtkGetMacro(Scene, int);
  /// Scene by name ("cornell", "sphere", "plane", "cornell-glossy", "street"); false if unknown.
  bool SetSceneByName(const char* name);
  static const char* GetSceneName(int scene);
  //@}

  //@{
  /// Approximate number of points, [1, 1e8]. Default 100000.
  vtkSetClampMacro(NumberOfPoints, vtkIdType, 1, 100000000);
  vtkGetMacro(NumberOfPoints, vtkIdType);
  //@}

  //@{
  /// Seed of the jitter. Default 1.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  //@}

  //@{
  /// PLANE only: add the occluder square. Default on.
  vtkSetMacro(Occluder, bool);
  vtkGetMacro(Occluder, bool);
  vtkBooleanMacro(Occluder, bool);
  //@}

  /// The scene's camera: position, focal point, view up, vertical view angle (degrees).
  void GetDefaultCamera(double position[3], double focalPoint[3], double viewUp[3], double& viewAngle) const;

  /// The scene's spot: position, focal point, cutoff and beam half-angles (degrees), W/sr.
  void GetDefaultLight(double position[3], double focalPoint[3], double& cutoffDeg, double& beamDeg,
    double& intensity) const;

  /// The PLANE scene's albedo, and the y of its floor and occluder (for analytic tests).
  static constexpr double PlaneAlbedo = 0.5;
  static constexpr double PlaneOccluderHeight = 0.5;
  /// The SPHERE scene's radius and albedo (centre at the origin).
  static constexpr double SphereRadius = 1.0;
  static constexpr double SphereAlbedo = 0.5;
  /// The CORNELL_GLOSSY tall box: diffuse albedo, specular albedo ks, Phong shininess n.
  static constexpr double GlossyDiffuse = 0.3;
  static constexpr double GlossySpecular = 0.5;
  static constexpr double GlossyShininess = 30.0;
  /// Names of the built-in scenes, "cornell, sphere, plane, cornell-glossy, street" (for messages).
  static const char* GetSceneNames();

  //@{
  /**
   * The analytic description of the scene as JSON: the one source of truth that
   * path-traced references (pointgi_accuracy/) are built from. Holds every
   * rectangle (origin corner, edge vectors u and v, unit normal facing the lit
   * side, linear RGB albedo; glossy ones also "specular" ks and "shininess" n
   * of the normalized Phong lobe, see "specular_lobe"), the spheres (centre, radius, inward normals,
   * albedo), the spot (position, focal point, cutoff and beam half-angles in
   * degrees, W/sr, colour) and the camera (position, focal point, view up, VTK
   * vertical view angle in degrees; width and height when given, > 0). The
   * first form uses the scene's default camera and light; the second takes
   * them explicitly (e.g. the CLI's overrides). Geometry follows Scene and
   * Occluder; the sampler's NumberOfPoints and Seed do not enter.
   */
  std::string GetSceneDescriptionJSON(int width = 0, int height = 0) const;
  std::string GetSceneDescriptionJSON(int width, int height, const double cameraPosition[3],
    const double cameraFocalPoint[3], const double cameraViewUp[3], double viewAngle,
    const double lightPosition[3], const double lightFocalPoint[3], double cutoffDeg,
    double beamDeg, double intensity, const double lightColor[3]) const;
  /// Writes GetSceneDescriptionJSON(width, height) to a file; false on failure.
  bool WriteSceneDescriptionJSON(const char* fileName, int width = 0, int height = 0) const;
  //@}

protected:
  vtkPointGISceneSource();
  ~vtkPointGISceneSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scene = CORNELL;
  vtkIdType NumberOfPoints = 100000;
  unsigned int Seed = 1;
  bool Occluder = true;

private:
  vtkPointGISceneSource(const vtkPointGISceneSource&) = delete;
  void operator=(const vtkPointGISceneSource&) = delete;
};

#endif
