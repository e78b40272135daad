/**
 * @class   vtkPointGIRedistributionPass
 * @brief   PointGI stage "redistribution": the next bounce's VPL set.
 *
 * Deals every point out to the current VPLs and draws, per VPL, one point as
 * its successor with probability proportional to the flux it would pass on
 * (exponential race on the GPU depth test); writes vtkPointGIFrameResources'
 * NextVPLs, which the root pass then swaps with VPLs. Three passes: weights
 * (additive blending), choice (depth test), finalize (N fragments). See
 * Shaders/pointgi_redistribute.glsl for the estimator.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIRedistributionPass_h
#define vtkPointGIRedistributionPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIRedistributionPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIRedistributionPass* New();
  vtkTypeMacro(vtkPointGIRedistributionPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "redistribution"; }

  /// Which bounce's set is being drawn (1: the first set -> the second); seeds the hash.
  void SetBounce(int b) { this->Bounce = b; }

  /// Full transport (VPLs pass on their direct light too; default) or previous VPL only.
  void SetCarryDirect(bool on) { this->CarryDirect = on; }

protected:
  vtkPointGIRedistributionPass() = default;
  ~vtkPointGIRedistributionPass() override = default;

  int Bounce = 1;
  bool CarryDirect = true;

private:
  vtkPointGIRedistributionPass(const vtkPointGIRedistributionPass&) = delete;
  void operator=(const vtkPointGIRedistributionPass&) = delete;
};

#endif
