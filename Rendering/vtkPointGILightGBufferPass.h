/**
 * @class   vtkPointGILightGBufferPass
 * @brief   PointGI stage "light-gbuffer".
 *
 * Rasterizes the GI points seen from the spot light (square perspective frustum, field of view 2 x cutoff angle) into the light G-buffer; its target 2 stores the radial distance to the light and is the shadow map.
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
