/**
 * @class   vtkPointGILevelOfDetail
 * @brief   Interactive frames of a cloud in octree levels (COPC): the points the view needs.
 *
 * A COPC file's points carry their octree level (vtkPointGILASReader's
 * COPCLevel array; level 0 a few points over the whole cloud, each level about
 * four times more, so the levels 0 .. L together are spaced about
 * 2^(Lmax - L) times the whole cloud's spacing). While the camera moves
 * (vtkPointGIPass::InteractiveMode) the camera G-buffer draws only what the
 * view needs: the points in the view, each at the coarsest level whose
 * spacing projects to at most PixelSpacing pixels at its depth, so that near
 * points come at full detail and far ones from the coarse levels; and at most
 * Budget points (then the spacing target grows until that many remain). A
 * point kept at level cut Lc is drawn with its radius times 2^(Lmax - Lc), so
 * the coarser levels still cover the surface.
 *
 * Select is linear in the points (one pass with vtkSMPTools, then a
 * selection of the Budget-th smallest threshold, std::nth_element). Its list
 * holds, per kept point, its index in the lower IdBits bits and the radius
 * exponent Lmax - Lc above them (Shaders/pointgi_splat_vs.glsl, uLODList).
 */
#ifndef vtkPointGILevelOfDetail_h
#define vtkPointGILevelOfDetail_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIView.h"         // for the camera
#include "vtkType.h"                // for vtkIdType

#include <cstdint> // for uint32_t
#include <vector>  // for the list

class POINTGIRENDERING_EXPORT vtkPointGILevelOfDetail
{
public:
  /// Bits of a list entry that hold the point's index (the rest: the radius exponent).
  static constexpr int IdBits = 27;

  struct Options
  {
    double PixelSpacing = 1.5;   ///< the largest projected spacing of the kept points, pixels
    vtkIdType Budget = 1000000;  ///< at most this many points (0: no limit)
    int ViewportHeight = 0;      ///< pixels
    double Spacing = 0.0;        ///< the whole cloud's point spacing (world units)
  };

  struct Selection
  {
    std::vector<uint32_t> List; ///< the kept points: index | (radius exponent << IdBits)
    vtkIdType Visible = 0;      ///< candidates in the view
    int MaxLevel = 0;           ///< the deepest level among the candidates
    double PixelSpacing = 0.0;  ///< the target the budget allowed (>= Options::PixelSpacing)
    /// Work arrays (a threshold per candidate, a copy for the budget's cut): kept by a caller
    /// that keeps the Selection, so that interactive frames allocate nothing per point.
    std::vector<float> Thresholds, Sorted;
  };

  /**
   * The points of `count` candidates (indices `ids`, or 0 .. count-1 when null)
   * that the view needs; positions 4 floats a point (xyz in the view's space),
   * levels one float a point (by index). False, with an empty list, when the
   * input cannot be selected (no spacing or viewport, an index beyond IdBits).
   */
  static bool Select(const float* positions, const float* levels, const uint32_t* ids,
    vtkIdType count, const vtkPointGIView& view, const Options& options, Selection& out);
};

#endif
