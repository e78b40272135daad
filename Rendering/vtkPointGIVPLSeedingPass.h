/**
 * @class   vtkPointGIVPLSeedingPass
 * @brief   PointGI stage "vpl-seeding".
 *
 * Places the VPLs: 2D Halton points warped hierarchically on the mip pyramid of the light G-buffer's importance (Clarberg et al. 2005); writes the VPL buffer (position, normal, material, flux, incident direction). See Shaders/pointgi_vpl_seed_fs.glsl for the estimator.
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

protected:
  vtkPointGIVPLSeedingPass() = default;
  ~vtkPointGIVPLSeedingPass() override = default;

private:
  vtkPointGIVPLSeedingPass(const vtkPointGIVPLSeedingPass&) = delete;
  void operator=(const vtkPointGIVPLSeedingPass&) = delete;
};

#endif
