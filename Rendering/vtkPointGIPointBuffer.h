/**
 * @class   vtkPointGIPointBuffer
 * @brief   The GPU copy of every GI point: positions, normals, materials, splat radii.
 *
 * All GI stages draw points from this one buffer with their own shader
 * programs (vertex pulling from three std430 SSBOs, bindings 0-2, see
 * Shaders/pointgi_splat_vs.glsl):
 *
 *   0  vec4 position.xyz (float32, world, relative to GetOrigin()), w = splat radius
 *   1  normal.xyz (unit, or 0 when the point has none), specular albedo ks
 *      (+ ClipFlagOffset where the point has edge clip planes) and the point's area
 *   2  albedo.rgb (linear, [0,1]), shininess
 * Both copies hold 1 and 2 packed into 8 bytes a point each
 * (Shaders/pointgi_point_buffer.glsl; the CPU copy holds them as 4 floats while a
 * build lasts): 32 bytes a point, plus the edge clip planes of the points that have
 * them (16 bytes each).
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
 * Edge clip planes (UpdateClipPlanes, used when vtkPointGIPass::ClipSplatsAtEdges
 * is on; SSBO binding 7, Shaders/pointgi_splat_clip.glsl): a disk of radius r
 * centred on a point within r of a sharp edge overhangs the edge (wavy
 * silhouettes, and shadow-map scallops below lit edges). For every point p
 * with normal n and radius r > 0, the neighbours within ClipSearchRadius x r
 * (a vtkStaticPointLocator over the buffer's points, queries in parallel with
 * vtkSMPTools) split into p's own surface (normal within ClipNormalAngle of n)
 * and others; the others are grouped by normal (members within
 * ClipGroupAngle of their group's mean normal), and each group of at least
 * ClipMinimumGroup points is another surface: its plane is the members' mean
 * position and mean normal. The plane clips p's splat (kept: the half-space on
 * p's side) when all of these hold, so that noisy normals (LiDAR, PCA
 * estimates) do not punch holes:
 *  - the group is planar: RMS distance of its members to the plane at most
 *    ClipPlanarity x r (a random set of noisy normals on p's own surface
 *    spreads across the tilted plane it would fit);
 *  - it is another surface than p's: its mean normal differs by more than
 *    ClipNormalAngle from the normal of p's surface's plane (the principal
 *    axes of the positions of p and its same-surface neighbours; their mean
 *    normal where those are collinear), so that p's own normal being an
 *    outlier does not count, and its centroid lies more than
 *    ClipSeparationTolerance x r off that plane (noisy normals on a flat
 *    surface tilted up to 60 degrees at random: no plane, TestPointGIEdgeClip);
 *  - p's own surface ends there: at least ClipSeparation of p and its
 *    same-surface neighbours (at least ClipMinimumSameSurface of them) lie on
 *    p's side, within ClipSeparationTolerance x r (a surface that continues
 *    past the plane, e.g. a wall next to a pole, has points on both sides);
 *  - the side is that of the centroid of p and its same-surface neighbours
 *    (robust when p itself lies on the plane or, by noise, just past it); a
 *    centroid within ClipSeparationTolerance x r of the plane: no clip;
 *  - the plane's line in the splat's plane lies within ClipSearchRadius x r of
 *    p (farther it cannot cut the splat; parallel surfaces never clip), and
 *    the centre stays inside: the kept half-space reaches at least
 *    ClipMinimumOffset x r past p.
 * Open boundaries (a sheet's rim, the border of a scan: no other surface
 * found): where the centroid of p's surface lies at least ClipBoundaryOffset x
 * r from p, the outward direction u (centroid to p, in the surface's plane)
 * gets a line ClipBoundaryReach x r past the surface's outermost point along u
 * (p's same-surface neighbours and the others lying in its plane), kept only
 * when that is within r of p: only the outermost points of a surface are cut,
 * about half a spacing past them, where the sampled surface ends; inside a
 * surface the farthest neighbour along any u is 1.5-2 r away, so centroid
 * noise adds no line (TestPointGIEdgeClip: a noisy square clips none of its
 * inner points and its rim's overhang shrinks 1.5 to 4 times).
 * The kept half-space reaches ClipMargin x r past the plane, so a pixel centre
 * on the edge line itself is kept from both sides (without it, 3 pixels on the
 * ceiling's edge along the Cornell room's right wall, seen from (0, 1, 1.45),
 * stayed empty at the image border, where only the wall's splats reach: point
 * sprites centred outside the view are culled).
 * At most two planes per point (box corners: three faces), the two nearest.
 * Points without normals, isolated points (fewer same-surface neighbours) and
 * points on smooth surfaces get none (they draw full disks on the fast path).
 * Stored per point as 6 half floats (uvec4; w = number of planes): plane k as
 * l = m r0 / o (m: unit normal pointing out of the kept side, o: distance from
 * p to the plane, r0: the stored radius), so the splat's point x is kept iff
 * dot(l, x - p) <= r0 (Shaders/pointgi_splat_clip.glsl). Computed once per
 * geometry change (a rebuild that leaves positions, radii and normals as they
 * were, e.g. a new colour or material, keeps them); Cornell on 2 cores:
 * 0.12-0.14 s at 100k points (9% get a plane), 1.15-1.3 s at 1M (3%;
 * GetLastClipPlaneSeconds).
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
#include <cstdint> // for uint32_t

class vtkMatrix4x4;
class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkPointSet;
class vtkScalarsToColors;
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
    /**
     * The prop's colour mapping (what the plain mapper shows when it colours by
     * an array): its lookup table, colour mode (vtkMapper::GetColorMode) and
     * the point array (empty: the active scalars). Where AlbedoArray is absent
     * and the array exists, the albedo is the array mapped through the table
     * (opacity ignored), read as sRGB; an unsigned char array of 3 or 4
     * components is the data's own colours and is used directly (sRGB), even
     * where the view maps it (unless at least 90% of its points are black: an
     * empty colour field, then mapped like any array). ColorMapMTime joins the buffer's signature, so a
     * colour-map edit rebuilds it.
     */
    vtkScalarsToColors* ColorMap = nullptr;
    std::string ColorArray;
    int ColorMode = 0;
    vtkMTimeType ColorMapMTime = 0;
    /**
     * Without AlbedoArray or a colour mapping: an unsigned char array of 3 or 4
     * components (LAS/LAZ RGB, PLY red/green/blue), read as sRGB: "RGB",
     * "RGBA", "Colors", "colors", "Color", "rgb", else the first such array;
     * one whose points are at least 90% black (an empty colour field) is skipped.
     */
    bool AutomaticColorArray = true;
  };

  /**
   * Rebuild the CPU-side arrays from the inputs if anything they depend on
   * changed since the last call (data, arrays, matrices, settings). Returns true
   * when the buffer changed (and must be uploaded again).
   */
  bool Update(const std::vector<Input>& inputs);

  /**
   * Whether Update(inputs) would rebuild (the inputs differ from the last build's).
   * Distributed (SetController with several processes), every rank calls
   * Update(inputs, true) when any rank needs a rebuild.
   */
  bool NeedsBuild(const std::vector<Input>& inputs) const;
  bool Update(const std::vector<Input>& inputs, bool force);

  //@{
  /**
   * Distributed rendering (MPI ranks, ParaView's pvserver / pvbatch under IceT).
   * With a controller of several processes a build is collective: every rank
   * converts its own points (its piece) as above, with the origin and the bounds
   * of the whole cloud, and the ranks then gather everyone's points (AllGatherV,
   * rank order), so that every rank holds the
   * whole cloud and the light side (light views, VPLs, ISMs, the sky) sees every
   * point, with identical matrices and seeds on every rank. Its own points are
   * [GetLocalFirst(), GetLocalFirst() + GetLocalCount()): the camera G-buffer
   * draws only those, and IceT composites the ranks' images by depth.
   * With a controller (one process or several) the splat spacing and area per point
   * are estimated on the whole cloud, and the points are put in one canonical order (Morton order of their positions over the bounds, ties by their
   * entries), which depends on the set of points only: the VPL assignments and the
   * light-side subsets, chosen by index, are then the same whether the cloud came
   * in one piece or in many, in whatever order. Its own points are then listed
   * (HasOwnPointList).
   * Without a controller: the local cloud in its input order, first 0, count all
   * points. nullptr by default.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const;
  bool IsDistributed() const;
  vtkIdType GetLocalFirst() const { return this->LocalFirst; }
  vtkIdType GetLocalCount() const;
  /**
   * Distributed: the buffer indices of this rank's own points are an SSBO (binding
   * 10, bound by Bind()), which the camera G-buffer draws through (GetLocalCount()
   * of them).
   */
  bool HasOwnPointList() const;
  /// The own points' indices (GetLocalCount() of them), nullptr without a list.
  const uint32_t* GetOwnPointList() const;

  /**
   * Each point's COPC octree level (one float a point, by index), when an input has a
   * COPCLevel point array (vtkPointGILASReader; other inputs' points: 0); nullptr
   * otherwise. Interactive frames draw by it (vtkPointGILevelOfDetail).
   */
  const float* GetLevels() const;
  /// Bytes this rank received in the last build's gather (0 single-process).
  double GetLastGatherBytes() const { return this->LastGatherBytes; }
  /// Wall-clock seconds of the last build's collective steps (reductions and gather).
  double GetLastGatherSeconds() const { return this->LastGatherSeconds; }
  /**
   * Distributed: each rank computes the edge clip planes of its share of the points (a
   * range of the canonical order, the whole cloud as neighbours) and the ranks exchange
   * their shares (5 words a clipped point) once all are done; the bytes this rank received
   * in that exchange (0 single-process or before it).
   */
  double GetLastClipGatherBytes() const { return this->LastClipGatherBytes; }
  //@}

  /// Upload to the GPU if the CPU copy is newer than the GPU copy.
  void Upload(vtkOpenGLRenderWindow* win);

  /**
   * Bind the SSBOs: 0 position + radius, 1 normal, ks and area (packed), 2 albedo + shininess
   * (packed), 7 edge clip planes (their table; one zero entry until UpdateClipPlanes ran), 10
   * the rank's own points.
   */
  void Bind();

  /// The OpenGL buffer object of SSBO `which` (0-2 as in Bind, 4 the clip planes); 0 before Upload.
  unsigned int GetBufferObject(int which) const;
  /**
   * The CPU copy of buffer `which` (0 positions and radii: 4 floats a point), or nullptr
   * before a build. The normals, areas (1, 3) and materials (2) are kept packed after a
   * build, as the GPU holds them: read them through GetNormalKsArea and
   * GetAlbedoShininess (GetHostArray(1), (2) and (3) are nullptr then).
   */
  const float* GetHostArray(int which) const;
  /// Point i's unit normal (0 where it has none), specular albedo ks and area, from the
  /// packed copy (octahedral snorm16, a 12-bit ks, the area to 0.02%: what the GPU reads);
  /// false before a build or for an index out of range. `normal` may be nullptr (not decoded).
  bool GetNormalKsArea(vtkIdType i, float normal[3], float* ks, float* area) const;
  /// Point i's linear albedo (rgb) and shininess, from the packed copy (half floats); false
  /// before a build or for an index out of range.
  bool GetAlbedoShininess(vtkIdType i, float m[4]) const;

  /**
   * Point `id`'s entries of SSBOs 0-2 from the CPU copy (what the GPU holds:
   * position xyz + radius, normal + ks (+ ClipFlagOffset), albedo + shininess);
   * false for an id out of range. No GPU read-back.
   */
  bool GetPointEntries(vtkIdType id, float position[4], float normal[4], float material[4]) const;

  //@{
  /**
   * Edge clip planes (see the class documentation). UpdateClipPlanes computes
   * them unless they are current (computed since the last rebuild); the next
   * Upload sends them to the GPU. HasClipPlanes: computed for the current
   * points (the shaders read binding 7 only then).
   */
  void UpdateClipPlanes(bool background = false);
  bool HasClipPlanes() const;
  /**
   * UpdateClipPlanes(true) (large clouds, vtkPointGIPass::RefinePoints):
   * the planes are computed by a background task on a thread of its own; each
   * call returns at once, and the call after the task finished takes its
   * result (HasClipPlanes then true). IsComputingClipPlanes: a task is under
   * way; WaitForClipPlanes blocks until it is done. A rebuild or a change of
   * SetClipIgnoresNormalSign waits for the task and drops its result.
   */
  bool IsComputingClipPlanes() const;
  void WaitForClipPlanes();
  //@}

  /**
   * Compare neighbours' normals up to their sign when finding edges (for
   * clouds whose normals are not consistently oriented, drawn two-sided:
   * vtkPointGIPass::TwoSided). Off (default), a neighbour whose normal points
   * the other way belongs to another surface; on, neighbours on one flat
   * surface with mixed orientations are one surface and their splats are not
   * cut. Changing it recomputes the clip planes on the next UpdateClipPlanes.
   */
  void SetClipIgnoresNormalSign(bool ignore);
  bool GetClipIgnoresNormalSign() const;

  /// Points with at least one clip plane (0 before UpdateClipPlanes).
  vtkIdType GetNumberOfClippedPoints() const { return this->NumberOfClippedPoints; }

  /// Wall-clock seconds the last UpdateClipPlanes computation took (locator + queries).
  double GetLastClipPlaneSeconds() const { return this->LastClipPlaneSeconds; }
  /// Wall-clock seconds of the last build (Update that rebuilt: the inputs' arrays into the
  /// buffer's layout, radii, areas) and of the last Upload that sent the points to the GPU.
  double GetLastBuildSeconds() const { return this->LastBuildSeconds; }
  double GetLastUploadSeconds() const { return this->LastUploadSeconds; }

  //@{
  /**
   * Memory: the bytes of the GPU buffers the last Upload made (positions,
   * normals, materials: 16 each per point, area 4, clip planes 16 once
   * computed, the own-point list 4 per own point when distributed), and of
   * the CPU copies the buffer keeps (the same arrays, for re-uploads, the
   * clip planes and the sky's VPLs).
   */
  double GetGPUBytes() const;
  double GetHostBytes() const;
  //@}

  /**
   * The clip planes of point i as decoded from the stored half floats: returns
   * their number (0-2) and fills planes[k] = (m.x, m.y, m.z, o): world unit
   * normal pointing out of the kept side and the distance from the point to the
   * plane (kept: dot(m, x - p) <= o). For tests.
   */
  int GetClipPlanes(vtkIdType i, double planes[2][4]) const;

  //@{
  /// Thresholds of the edge clip planes (class documentation); radii are the point's splat radius.
  static constexpr double ClipSearchRadius = 2.0;       ///< neighbours within this x r
  static constexpr double ClipNormalAngle = 40.0;       ///< degrees: another surface beyond this
  static constexpr double ClipGroupAngle = 25.0;        ///< degrees: members of one other surface
  static constexpr int ClipMinimumGroup = 4;            ///< points another surface needs
  static constexpr int ClipMinimumSameSurface = 3;      ///< same-surface neighbours p needs
  static constexpr double ClipPlanarity = 0.2;          ///< RMS distance to the plane, x r
  static constexpr double ClipSeparation = 0.9;         ///< share of p's surface on its side
  static constexpr double ClipSeparationTolerance = 0.25; ///< x r
  static constexpr double ClipMinimumOffset = 0.1;      ///< x r: the centre stays this far inside
  static constexpr double ClipMargin = 0.02;            ///< x r: kept past the plane
  /// Open boundaries (no other surface): the own surface's centroid at least this far (x r)
  /// from p marks a possible boundary; the line is kept ClipBoundaryReach r past the
  /// surface's outermost point along the outward direction (about half a spacing for
  /// r = 1.3 spacings, where the sampled surface ends), and only if that is within r.
  static constexpr double ClipBoundaryOffset = 0.15;
  /// Added to ks (w of the normal buffer, binding 1) where a point has clip planes, so the
  /// splat shaders fetch the clip buffer only for those (Shaders/pointgi_point_buffer.glsl).
  static constexpr float ClipFlagOffset = 2.0f;
  static constexpr double ClipBoundaryReach = 0.4;
  //@}

  /// Number of points in the buffer (after dropping non-finite ones).
  vtkIdType GetNumberOfPoints() const;

  /// Origin (double precision) the float positions are relative to.
  const double* GetOrigin() const { return this->Origin; }

  /// World-space bounds of the points (double precision, including the origin).
  const double* GetBounds() const { return this->Bounds; }

  /**
   * The bounds the light views are fitted to: GetBounds(), each axis at least
   * 2 x GetMaximumRadius() wide (about its centre), so that a degenerate cloud
   * (all points at one place, or a thin line) still gets views its splats fit
   * in, rather than views that one splat fills.
   */
  const double* GetSplatBounds() const { return this->SplatBounds; }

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
  /// Put the points in the canonical order (SetController), the own-point list along.
  void SortCanonical();
  /// With a controller: each input's spacing and area per point estimated on its points of
  /// the whole cloud in canonical order, and the radii of the points without a radius array.
  void EstimateGroupSpacings(const std::vector<Input>& inputs, double diagonal);
  /// Sets the ClipFlagOffset of the normal buffer's w from the clip planes.
  void MarkClippedNormals();

  double Origin[3] = { 0, 0, 0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  double SplatBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double MaximumRadius = 0.0;
  double MaximumSpecular = 0.0;
  double LastMeanSpacing = 0.0;
  vtkIdType NumberOfDroppedPoints = 0;
  vtkIdType NumberOfPointsWithoutNormals = 0;
  vtkIdType NumberOfClippedPoints = 0;
  double LastClipPlaneSeconds = 0.0;
  double LastBuildSeconds = 0.0;
  double LastUploadSeconds = 0.0;
  int NumberOfBuilds = 0;
  vtkIdType LocalFirst = 0;
  vtkIdType LocalCount = -1; ///< -1: every point (single-process)
  double LastGatherBytes = 0.0;
  double LastGatherSeconds = 0.0;
  double LastClipGatherBytes = 0.0;

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkPointGIPointBuffer(const vtkPointGIPointBuffer&) = delete;
  void operator=(const vtkPointGIPointBuffer&) = delete;
};

#endif
