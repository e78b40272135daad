/**
 * @class   vtkPointGILightGBufferPass
 * @brief   PointGI stage "light-gbuffer".
 *
 * Rasterizes the GI points seen from the spot light (square perspective frustum, field of view 2 x cutoff angle) into the light G-buffer; its target 2 stores the radial distance to the light and is the shadow map.
 *
 * A cloud of more than two points per shadow-map texel (4M points at the
 * default 1024^2) gains nothing from its extra points here but pays for each
 * splat: the stage then draws every s-th point, s = ceil(points / (2 R^2)),
 * with radius sqrt(s) times larger so the subset covers the same surface
 * (Settings::LightGBufferStride; LightSidePointBudget 0 turns it off). The
 * importance and flux weight are per texel, so VPL seeding stays unbiased.
 * Measured (Cornell, 256 x 192 against Mitsuba, `./pointgi bench accuracy
 * --points 4000000 --bounces 0 --light-side-budget 0 1000000`): at 4M points
 * (stride 2) direct-light relMSE 0.0363 against 0.0364 with every point, RMSE
 * 0.0523 against 0.0518, the stage 855 ms against 1506 at 1280 x 720. At 1M
 * points stride 2 (one point per texel) raised RMSE from 0.057 to 0.062,
 * hence the threshold of two points per texel.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGILightGBufferPass_h
#define vtkPointGILightGBufferPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGILightGBufferPass : public vtkPointGIStagePass
{
public:
  static vtkPointGILightGBufferPass* New();
  vtkTypeMacro(vtkPointGILightGBufferPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "light-gbuffer"; }

protected:
  vtkPointGILightGBufferPass() = default;
  ~vtkPointGILightGBufferPass() override = default;

private:
  vtkPointGILightGBufferPass(const vtkPointGILightGBufferPass&) = delete;
  void operator=(const vtkPointGILightGBufferPass&) = delete;
};

#endif
