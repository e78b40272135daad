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
 * - compute (ComputeSplatting): one compute invocation per point loops over
 *   its footprint and keeps the nearest distance by a 32-bit atomic max on the
 *   atlas viewed as r32ui (Shaders/pointgi_ism_cs.glsl; Schutz et al. 2021).
 * The environment variable POINTGI_ISM_SPLATTING=raster|compute overrides the
 * default when the pass is created (for side-by-side timing).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIISMPass_h
#define vtkPointGIISMPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIISMPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIISMPass* New();
  vtkTypeMacro(vtkPointGIISMPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "ism"; }

  //@{
  /// Splat with a compute shader instead of GL_POINTS (see above). Default: on (measured faster on llvmpipe, README Speed).
  vtkSetMacro(ComputeSplatting, bool);
  vtkGetMacro(ComputeSplatting, bool);
  vtkBooleanMacro(ComputeSplatting, bool);
  //@}

protected:
  vtkPointGIISMPass();
  ~vtkPointGIISMPass() override = default;

  /// The compute path; false when its program is unavailable (then raster runs).
  bool SplatCompute(int tiles, int res, int atlas, double maxDistance);

  bool ComputeSplatting = true;

private:
  vtkPointGIISMPass(const vtkPointGIISMPass&) = delete;
  void operator=(const vtkPointGIISMPass&) = delete;
};

#endif
