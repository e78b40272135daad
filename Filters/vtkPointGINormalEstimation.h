/**
 * @class   vtkPointGINormalEstimation
 * @brief   Normals, per-point splat radius and albedo for raw point clouds (LiDAR).
 *
 * One pass over each point's neighbourhood (k nearest neighbours, or all
 * neighbours within SearchRadius) gives
 * - "Normals" (float x3, active normals): PCA of the neighbourhood with PCL's
 *   pcl::NormalEstimationOMP (Backend PCL, the default when built with PCL),
 *   or VTK's vtkPCANormalEstimation (Backend VTK);
 * - "radius" (float): the splat radius RadiusScale x h, where h = r sqrt(pi / m)
 *   is the side of the mean area per point, r the distance to the farthest of
 *   the m neighbours (self excluded). PointGI's G-buffer and ISM stages read it
 *   (GIRadiusArray), so sparse and dense regions are both covered;
 * - "albedo" (float x3, linear RGB) from AlbedoFrom: RGB, Intensity or
 *   Classification (vtkPointGIAttributeAlbedo).
 *
 * Orientation: UP (default, aerial scans) flips normals to n.up >= 0 (UpDirection,
 * default +z); with WallOrientation OUTWARD or INWARD the near-vertical ones
 * (|n.up| < 0.25: walls) instead face away from, or towards, the vertical axis
 * through the centre of the bounds (a building seen from outside, a room seen
 * from inside); VIEWPOINT flips them towards ViewPoint (scanner position); NONE
 * keeps PCA's sign. Coordinates are centred in double precision before PCL's float
 * clouds, so georeferenced data (~1e6) keeps its precision. Progress is
 * reported during the neighbourhood pass.
 */
#ifndef vtkPointGINormalEstimation_h
#define vtkPointGINormalEstimation_h

#include "PointGIFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

class POINTGIFILTERS_EXPORT vtkPointGINormalEstimation : public vtkPolyDataAlgorithm
{
public:
  static vtkPointGINormalEstimation* New();
  vtkTypeMacro(vtkPointGINormalEstimation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Backends
  {
    PCL = 0,
    VTK = 1
  };
  enum Orientations
  {
    UP = 0,
    VIEWPOINT = 1,
    NONE = 2
  };

  /// 1 when built with PCL.
  static int HasPCL();

  /**
   * Normals and splat radii for a point cloud that has no normals, as the
   * "Point Cloud GI" representation and `pointgi render` estimate them: PCA of
   * 16 neighbours (PCL where built with it), oriented UP along `up`, walls
   * facing inwards for an enclosed scene (a room) and outwards otherwise, a
   * per-point "radius" unless the cloud has one. Returns the cloud's points
   * with its point data plus "Normals" (and "radius"), or nullptr when the
   * estimate failed. `progressTarget`, when given, receives the progress.
   */
  static vtkSmartPointer<vtkPolyData> EstimateMissing(
    vtkPolyData* cloud, const double up[3], bool enclosed, vtkAlgorithm* progressTarget = nullptr);

  vtkSetClampMacro(ComputeNormals, vtkTypeBool, 0, 1);
  vtkGetMacro(ComputeNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeNormals, vtkTypeBool);

  /// Neighbours per point (k, default 16) for the k-NN search.
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 1000);
  vtkGetMacro(NumberOfNeighbors, int);

  /// > 0: neighbours within this radius instead of k-NN (PCL backend only).
  vtkSetClampMacro(SearchRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SearchRadius, double);

  vtkSetClampMacro(Backend, int, PCL, VTK);
  vtkGetMacro(Backend, int);

  vtkSetClampMacro(Orientation, int, UP, NONE);
  vtkGetMacro(Orientation, int);
  vtkSetVector3Macro(ViewPoint, double);
  vtkGetVector3Macro(ViewPoint, double);
  /// Orientation UP: the up direction (default (0,0,1)).
  vtkSetVector3Macro(UpDirection, double);
  vtkGetVector3Macro(UpDirection, double);
  enum WallOrientations
  {
    WALLS_BY_UP = 0,
    WALLS_OUTWARD = 1,
    WALLS_INWARD = 2
  };
  /// Orientation UP: how walls (|n.up| < 0.25) are oriented. Default WALLS_BY_UP (as the rest).
  vtkSetClampMacro(WallOrientation, int, WALLS_BY_UP, WALLS_INWARD);
  vtkGetMacro(WallOrientation, int);

  /// Splat radius = RadiusScale x local spacing h (default 1.3, as PointGI's default).
  vtkSetClampMacro(RadiusScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RadiusScale, double);
  vtkSetClampMacro(ComputeRadius, vtkTypeBool, 0, 1);
  vtkGetMacro(ComputeRadius, vtkTypeBool);

  /// vtkPointGIAttributeAlbedo::Source: 0 none, 1 RGB, 2 Intensity, 3 Classification.
  vtkSetClampMacro(AlbedoFrom, int, 0, 3);
  vtkGetMacro(AlbedoFrom, int);
  vtkSetStringMacro(RGBArrayName);
  vtkGetStringMacro(RGBArrayName);
  vtkSetStringMacro(IntensityArrayName);
  vtkGetStringMacro(IntensityArrayName);
  vtkSetStringMacro(ClassificationArrayName);
  vtkGetStringMacro(ClassificationArrayName);

  /// Threads of the PCL backend (0 = OpenMP's default).
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);

  /// Seconds spent on normals (+ radius) in the last execution.
  vtkGetMacro(LastNormalSeconds, double);

protected:
  vtkPointGINormalEstimation();
  ~vtkPointGINormalEstimation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool ComputeNormals = 1;
  int NumberOfNeighbors = 16;
  double SearchRadius = 0.0;
  int Backend = PCL;
  int Orientation = UP;
  double ViewPoint[3] = { 0, 0, 0 };
  double UpDirection[3] = { 0, 0, 1 };
  int WallOrientation = WALLS_BY_UP;
  double RadiusScale = 1.3;
  vtkTypeBool ComputeRadius = 1;
  int AlbedoFrom = 0;
  char* RGBArrayName = nullptr;
  char* IntensityArrayName = nullptr;
  char* ClassificationArrayName = nullptr;
  int NumberOfThreads = 0;
  double LastNormalSeconds = 0.0;

private:
  vtkPointGINormalEstimation(const vtkPointGINormalEstimation&) = delete;
  void operator=(const vtkPointGINormalEstimation&) = delete;
};

#endif
