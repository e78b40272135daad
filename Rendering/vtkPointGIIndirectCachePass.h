/**
 * @class   vtkPointGIIndirectCachePass
 * @brief   PointGI stage "indirect-cache".
 *
 * On a diffuse scene (no point has specular albedo) the indirect light a point
 * reflects does not depend on where the camera is. The merge-filter stage
 * writes its filtered indirect light to FilteredIndirect, Spread() stores at
 * every point the light of the pixel its centre falls on (when that pixel is on
 * its surface and its filter window complete) and Display() adds each pixel's
 * point's light to the radiance (vtkPointGIFrameResources::EnsureIndirectCache
 * holds it); on a frame whose light side
 * is replayed (a camera-only change), this stage marks, in the block mask
 * IndirectNeed, the S x S blocks (S = interleave) that show points not cached
 * yet (Shaders/pointgi_indirect_cache_mask_fs.glsl). Indirect shading then
 * shades only the pixels that the filter windows of those points' pixels read,
 * and the filter takes the cached light everywhere else: the pixels of newly
 * visible points get the light a frame without the cache gives them, the
 * others the light their point got when it was first seen. A splat's pixels
 * all show its point's light (the filtered light at its centre pixel), on
 * the frame that fills the cache and on every frame that reuses it: the same
 * view gives the same image.
 *
 * The frame graph's indirect-cache-validity node (vtkPointGIPass::BuildFrameGraph)
 * clears the cache whenever what it reads changes (the light side's kept sets, the
 * points) or a setting the indirect light depends on changes, and does not
 * use it for scenes with specular points (view-dependent) or without the
 * camera G-buffer's point ids (POINTGI_GBUFFER=direct).
 * vtkPointGIPass::CacheIndirectLight turns it off.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIIndirectCachePass_h
#define vtkPointGIIndirectCachePass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIIndirectCachePass : public vtkPointGIStagePass
{
public:
  static vtkPointGIIndirectCachePass* New();
  vtkTypeMacro(vtkPointGIIndirectCachePass, vtkPointGIStagePass);

  /**
   * Builds the block mask of uncached points (frames that reuse the cache). On several
   * ranks (FrameResources::CompositedDepth set) each rank looks at the pixels where its
   * point is the nearest, and the ranks' masks are combined (MPI all-reduce, maximum:
   * 4 bytes a block), so every rank shades the blocks one process would.
   */
  void Render(const vtkRenderState* s) override;
  /// Bytes this rank all-reduced for the last mask (0: none).
  double GetLastReduceBytes() const { return this->LastReduceBytes; }

  /**
   * After the merge-filter (which then writes FilteredIndirect): every
   * uncached point whose centre falls on a pixel of its own surface with a
   * complete filter window stores that pixel's light
   * (Shaders/pointgi_indirect_cache_spread_cs.glsl).
   */
  void Spread();

  /**
   * Adds to the radiance each pixel's point's cached light, or the filter's
   * value where the point has none (Shaders/pointgi_indirect_cache_display_fs.glsl).
   */
  void Display();
  const char* GetStageName() const override { return "indirect-cache"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIIndirectCachePass() = default;
  ~vtkPointGIIndirectCachePass() override = default;
  double LastReduceBytes = 0.0;

private:
  vtkPointGIIndirectCachePass(const vtkPointGIIndirectCachePass&) = delete;
  void operator=(const vtkPointGIIndirectCachePass&) = delete;
};

#endif
