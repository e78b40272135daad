/**
 * @file   vtkPointGISceneAnalysis.h
 * @brief  What the data say about themselves: their up direction, and whether
 *         they enclose the camera (a room) or lie open under the sky.
 *
 * Automatic lighting (vtkPointGIPass LightMode LIGHT_AUTOMATIC) and the
 * automatic up direction (UpDirection (0,0,0)) come from here, and so do the
 * CLI's default camera for files and the ParaView representation's normal
 * orientation. Everything works on a stratified subset of at most
 * SampleBudget points, so it is cheap at any size, and runs once per data
 * change.
 *
 * **Up direction** (EstimateUp), the first rule that applies:
 *  1. a field-data array named "UpDirection" with 3 components (the built-in
 *     scenes of vtkPointGISceneSource carry one; a user can add one): "field";
 *  2. georeferenced data, a field-data string array "CRS" (LAS/LAZ through
 *     vtkPointGILASReader): +z, "crs";
 *  3. the normals, where at least half of the points have one: for each world
 *     axis a, the fractions f+ and f- of the normals within 30 degrees of +a and
 *     -a. Surfaces facing up (ground, roofs, floors, table tops) are scanned,
 *     surfaces facing down rarely are (only ceilings), while walls come in
 *     opposite pairs; so the score f+ (1 - f-/f+)^2 of the signed axis with the
 *     larger fraction is highest for up. Taken when the best score is at least
 *     0.05 and 1.3 times the next axis's: "normals";
 *  4. the shape: a flat cloud (a LiDAR tile, a terrain, a floor plan), whose
 *     smallest principal axis has under a quarter of the variance of the
 *     middle one, has that axis as up, snapped to the nearest world axis
 *     within 15 degrees, signed positive (+z rather than -z), or by the
 *     normals' mean where they give a sign: "shape";
 *  5. otherwise +z, the convention of scanners and GIS data: "default".
 *
 * **Enclosure** (Analyse): the points are binned in a 24 x 24 grid over the
 * ground plane (normal to up). A column is roofed when it holds points within
 * the lowest quarter of the data's height range and a ceiling within the
 * highest quarter: a point there whose normal faces down (n.up < -0.25), or
 * any point there without a normal. A room has floor and ceiling over nearly
 * every column; a terrain, a city, a building's exterior or a single object
 * (whose top faces up) have them only under trees and overhangs. The scene is
 * enclosed when at least 60% of the occupied columns are roofed
 * (RoofedFraction).
 *
 * The normals' orientation (Outwardness): the mean sign of n.(p - c) over the
 * points with a normal, c the centre of the bounds; below -0.2 the normals face
 * inwards (InwardNormals: a room scanned from inside).
 *
 * **The light that fits** (vtkPointGIPass LIGHT_AUTOMATIC, the rule documented
 * there): open scenes get the sun and the sky; enclosed scenes with the camera
 * inside the data's bounds, or with inward normals (the camera outside sees
 * the inside through the back-facing walls), the spot under the ceiling;
 * enclosed scenes with outward normals seen from outside (a closed shell
 * without normals' help, e.g. normals estimated outward) a spot at the camera.
 */
#ifndef vtkPointGISceneAnalysis_h
#define vtkPointGISceneAnalysis_h

#include "PointGIRenderingModule.h" // for export macro

#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkPointSet;

class POINTGIRENDERING_EXPORT vtkPointGISceneAnalysis
{
public:
  /// One point set and its actor's matrix (nullptr: identity).
  struct Input
  {
    vtkPointSet* Data = nullptr;
    vtkMatrix4x4* Matrix = nullptr;
  };

  struct Result
  {
    bool Valid = false;           ///< false: no finite point
    double Up[3] = { 0, 0, 1 };   ///< unit, world
    std::string UpSource;         ///< "field", "crs", "normals", "shape", "default"
    bool Enclosed = false;        ///< RoofedFraction >= 0.6
    double RoofedFraction = 0.0;  ///< roofed / occupied ground-plane columns
    /// Mean sign of n.(p - centre) over the points with normals: below -0.2 they face
    /// inwards (a room scan, whose inside a camera outside sees through the culled walls).
    double Outwardness = 0.0;
    bool InwardNormals = false;
    double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< world bounds of the finite points
    /// Fractions of the sampled points with a normal within 30 degrees of +x, -x, +y, -y, +z, -z.
    double AxisFractions[6] = { 0, 0, 0, 0, 0, 0 };
  };

  /// Points sampled (stratified by index) from all inputs together.
  static constexpr int SampleBudget = 20000;

  /// The up direction (rules 1-5 above); the same as Analyse(inputs).
  static Result EstimateUp(const std::vector<Input>& inputs);

  /// The up direction (or `up` when it is not null and not zero) and the enclosure.
  static Result Analyse(const std::vector<Input>& inputs, const double* up = nullptr);

  /// True when `eye` lies strictly inside the bounds.
  static bool Inside(const Result& r, const double eye[3]);
};

#endif
