/**
 * @class   vtkPointGIDirectLightingPass
 * @brief   PointGI stage "direct-lighting".
 *
 * Shades every camera G-buffer texel with the frame's light (pgiLightRadiance
 * in Shaders/pointgi_light.glsl) and the shadow map, plus the sky's light where
 * the sky is on (each point's sky irradiance, vtkPointGISkyPass, carried by
 * the camera G-buffer), writing linear radiance into the Radiance target.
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
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIDirectLightingPass() = default;
  ~vtkPointGIDirectLightingPass() override = default;

private:
  vtkPointGIDirectLightingPass(const vtkPointGIDirectLightingPass&) = delete;
  void operator=(const vtkPointGIDirectLightingPass&) = delete;
};

#endif
