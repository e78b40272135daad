/**
 * @class   vtkPointGIPointBuffer
 * @brief   The GPU copy of every GI point: positions, normals, materials, splat radii.
 *
 * All GI stages draw points from this one buffer with their own shader
 * programs (vertex pulling from three std430 SSBOs, bindings 0-2, see
 * Shaders/pointgi_splat_vs.glsl):
 *
 *   0  vec4 position.xyz (float32, world, relative to GetOrigin()), w = splat radius
 *   1  vec4 normal.xyz (unit, or 0 when the point has none), w = specular albedo ks
 *   2  vec4 albedo.rgb (linear, [0,1]), w = shininess
 *
 * Positions are converted in double precision: world = actor matrix * point,
 * then the origin (the centre of the world bounds) is subtracted before the
 * cast to float, so georeferenced data (coordinates ~1e6) keeps its precision.
 *
 * Inputs are vtkPointSet objects (vtkPolyData, vtkUnstructuredGrid, ...): their
 * points are used whatever cells they have. Points with NaN or Inf coordinates
 * are dropped (GetNumberOfDroppedPoints()). Normals are the active normals or
 * an array named "Normals"; zero-length or non-finite normals are stored as 0
 * (the splat then faces the eye). Albedo: a float RGB array (linear, clamped to
 * [0,1]); an unsigned char RGB(A) array is read as sRGB and linearised; without
 * one, the input's solid colour. Splat radius: a per-point radius array when
 * present (times the splat scale), else 1.3 x the cloud's mean spacing (times
 * the splat scale); the spacing is estimated once per data change from the
 * distance to the 8th nearest neighbour of up to 2000 sample points
 * (h = r8 sqrt(pi / 8), the side of the mean area per point). Specular
 * albedo ks and shininess n of the normalized Phong lobe: per-point float
 * arrays named by Input::SpecularArray / ShininessArray ("specular",
 * "shininess", 1 component, e.g. the cornell-glossy scene's) where present,
 * else the prop's Specular and SpecularPower.
 *
 * The user's data is never modified.
 */
#ifndef vtkPointGIPointBuffer_h
#define vtkPointGIPointBuffer_h

#include "vtkObject.h"
#include "PointGIRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkPointSet;
class vtkWindow;

class POINTGIRENDERING_EXPORT vtkPointGIPointBuffer : public vtkObject
{
public:
  static vtkPointGIPointBuffer* New();
  vtkTypeMacro(vtkPointGIPointBuffer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// One GI point set with its per-prop settings.
  struct Input
  {
    vtkPointSet* Data = nullptr;
    vtkMatrix4x4* Matrix = nullptr; ///< model matrix (actor); nullptr = identity
    std::string AlbedoArray = "albedo";
    std::string RadiusArray = "radius";
    double Color[3] = { 0.7, 0.7, 0.7 }; ///< solid albedo (linear) when no albedo array
    double Specular = 0.0;               ///< specular albedo ks
    double SpecularPower = 1.0;          ///< shininess
    /// Per-point specular albedo ks (1 component, [0,1]); replaces Specular where present.
    std::string SpecularArray = "specular";
    /// Per-point shininess (1 component, >= 0); replaces SpecularPower where present.
    std::string ShininessArray = "shininess";
    double SplatScale = 1.0;
  };

  /**
   * Rebuild the CPU-side arrays from the inputs if anything they depend on
   * changed since the last call (data, arrays, matrices, settings). Returns true
   * when the buffer changed (and must be uploaded again).
   */
  bool Update(const std::vector<Input>& inputs);

  /// Upload to the GPU if the CPU copy is newer than the GPU copy.
  void Upload(vtkOpenGLRenderWindow* win);

  /// Bind the SSBOs: 0 position + radius, 1 normal + ks, 2 albedo + shininess, 3 area per point.
  void Bind();

  /// Number of points in the buffer (after dropping non-finite ones).
  vtkIdType GetNumberOfPoints() const;

  /// Origin (double precision) the float positions are relative to.
  const double* GetOrigin() const { return this->Origin; }

  /// World-space bounds of the points (double precision, including the origin).
  const double* GetBounds() const { return this->Bounds; }

  /// Largest splat radius in the buffer (world units).
  double GetMaximumRadius() const { return this->MaximumRadius; }

  /// Largest specular albedo ks of any point (0: the cloud is purely diffuse).
  double GetMaximumSpecular() const { return this->MaximumSpecular; }

  /// Mean point spacing estimated for the last input (world units, 0 if unknown).
  double GetLastMeanSpacing() const { return this->LastMeanSpacing; }

  vtkIdType GetNumberOfDroppedPoints() const { return this->NumberOfDroppedPoints; }
  vtkIdType GetNumberOfPointsWithoutNormals() const { return this->NumberOfPointsWithoutNormals; }

  /// Number of times the CPU arrays were rebuilt (for tests of caching).
  int GetNumberOfBuilds() const { return this->NumberOfBuilds; }

  /**
   * Estimate the mean spacing of a point set (see class documentation). Static
   * so that tests and filters can use the same estimate.
   */
  static double EstimateMeanSpacing(vtkPointSet* data);

  /**
   * Estimate the surface area each point of a point set stands for: the median
   * over up to 2000 sample points of pi R^2 / (n - 1/2), n the number of points
   * within R = 5 x spacing (the point itself included; the 1/2 splits the
   * difference between lattices, which count it, and random samplings, which
   * do not). Unlike spacing^2 from a k-th neighbour distance, it hardly depends
   * on the sampling pattern (regular, hexagonal, random: within about 2%).
   * The VPL redistribution weighs each point by this area.
   */
  static double EstimateAreaPerPoint(vtkPointSet* data, double spacing);

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkPointGIPointBuffer();
  ~vtkPointGIPointBuffer() override;

  void Build(const std::vector<Input>& inputs);

  double Origin[3] = { 0, 0, 0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  double MaximumRadius = 0.0;
  double MaximumSpecular = 0.0;
  double LastMeanSpacing = 0.0;
  vtkIdType NumberOfDroppedPoints = 0;
  vtkIdType NumberOfPointsWithoutNormals = 0;
  int NumberOfBuilds = 0;

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkPointGIPointBuffer(const vtkPointGIPointBuffer&) = delete;
  void operator=(const vtkPointGIPointBuffer&) = delete;
};

#endif
