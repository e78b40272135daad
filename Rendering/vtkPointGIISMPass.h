/**
 * @class   vtkPointGIISMPass
 * @brief   PointGI stage "ism".
 *
 * Splats every GI point into the imperfect shadow map of one VPL (paraboloid projection into a tile of the shared atlas; see Shaders/pointgi_ism_vs.glsl for the splat size).
 *
 * Two implementations of the same splats (the same texels and distances, up to
 * float rounding and the point-sprite coverage rule at the square's edges):
 * - raster: GL_POINTS with gl_PointSize, per-fragment tangent-plane distance,
 *   depth test (Shaders/pointgi_ism_vs.glsl, pointgi_ism_fs.glsl);
 * - compute: one compute invocation per point loops over its footprint and
 *   keeps the nearest distance by a 32-bit atomic max on the atlas viewed as
 *   r32ui (Shaders/pointgi_ism_cs.glsl; Schutz et al. 2021).
 * On llvmpipe (README, Speed) compute is faster while the splats are small
 * (few texels: many points per VPL map) and slower once they reach the size
 * cap (few points per map: raster's per-fragment work is cheaper than the
 * compute loop's per-texel work). SPLAT_AUTOMATIC (the default) therefore
 * picks compute when the points per map are at least a quarter of the tile's
 * texels (points / stride / VPLs >= R^2 / 4, about 6 texels per splat or fewer),
 * else raster. The environment variable POINTGI_ISM_SPLATTING=
 * raster|compute|auto overrides the default when the pass is created (for
 * side-by-side timing).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIISMPass_h
#define vtkPointGIISMPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIFrameResources.h" // for SlotRange
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIISMPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIISMPass* New();
  vtkTypeMacro(vtkPointGIISMPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "ism"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  enum SplatModes
  {
    SPLAT_AUTOMATIC = 0, ///< compute when the splats are small (see above)
    SPLAT_RASTER = 1,    ///< GL_POINTS
    SPLAT_COMPUTE = 2    ///< compute shader
  };

  //@{
  /// How the ISM splats are drawn (see above). Default: SPLAT_AUTOMATIC.
  vtkSetClampMacro(SplatMode, int, SPLAT_AUTOMATIC, SPLAT_COMPUTE);
  vtkGetMacro(SplatMode, int);
  //@}

  /// Whether the last Render() used the compute path.
  vtkGetMacro(LastUsedCompute, bool);

protected:
  vtkPointGIISMPass();
  ~vtkPointGIISMPass() override = default;

  /// The compute path; false when its program is unavailable (then raster runs).
  bool SplatCompute(int tiles, int res, int atlas, double maxDistance,
    const vtkPointGIFrameResources::SlotRange& range);

  int SplatMode = SPLAT_AUTOMATIC;
  bool LastUsedCompute = false;

private:
  vtkPointGIISMPass(const vtkPointGIISMPass&) = delete;
  void operator=(const vtkPointGIISMPass&) = delete;
};

#endif
