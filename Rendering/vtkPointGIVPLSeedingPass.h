/**
 * @class   vtkPointGIVPLSeedingPass
 * @brief   PointGI stage "vpl-seeding".
 *
 * Places the first VPL set: the budget of N VPLs is split between the light
 * views (vtkPointGIFrameResources::SetLights) and the sky by the flux each
 * delivers to the points (largest-remainder rounding; a view that delivers
 * anything keeps one). A view's VPLs, in their own range of the set, are 2D
 * Halton points warped hierarchically on the mip pyramid of its light
 * G-buffer's importance (Clarberg et al. 2005; see
 * Shaders/pointgi_vpl_seed_fs.glsl for the estimator); the sky's are points
 * drawn from vtkPointGIFrameResources::SkyEmitters. Writes the VPL buffer
 * (position, normal, material, flux, incident direction).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIVPLSeedingPass_h
#define vtkPointGIVPLSeedingPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIVPLSeedingPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIVPLSeedingPass* New();
  vtkTypeMacro(vtkPointGIVPLSeedingPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "vpl-seeding"; }

  /**
   * The budget split (vtkPointGIFrameResources::SlotRanges, SeededLightFlux),
   * before Render. Sticky (the light side keeps its sets per range): the last
   * split stays while every range's count is within a factor 1.5 (plus one VPL)
   * of the split by this frame's fluxes and no range's light stopped
   * delivering light, so a change of one light does not move the other lights' ranges.
   * Otherwise, and when not sticky, the split by flux.
   */
  void PlanRanges(bool sticky);
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIVPLSeedingPass() = default;
  ~vtkPointGIVPLSeedingPass() override = default;

private:
  vtkPointGIVPLSeedingPass(const vtkPointGIVPLSeedingPass&) = delete;
  void operator=(const vtkPointGIVPLSeedingPass&) = delete;
};

#endif
