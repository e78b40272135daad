/**
 * @class   vtkPointGIDirectLightingPass
 * @brief   PointGI stage "direct-lighting".
 *
 * Shades every camera G-buffer texel with the spot light (pgiSpotRadiance in Shaders/pointgi_formulas.glsl) and the shadow map, writing linear radiance into the Radiance target.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIDirectLightingPass_h
#define vtkPointGIDirectLightingPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIDirectLightingPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIDirectLightingPass* New();
  vtkTypeMacro(vtkPointGIDirectLightingPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "direct-lighting"; }

protected:
  vtkPointGIDirectLightingPass() = default;
  ~vtkPointGIDirectLightingPass() override = default;

private:
  vtkPointGIDirectLightingPass(const vtkPointGIDirectLightingPass&) = delete;
  void operator=(const vtkPointGIDirectLightingPass&) = delete;
};

#endif
