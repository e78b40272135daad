/**
 * @class   vtkPointGICameraGBufferPass
 * @brief   PointGI stage "camera-gbuffer".
 *
 * Rasterizes the GI points as oriented splats seen from the camera into the camera G-buffer (albedo + ks, normal + shininess, position + linear depth, depth).
 *
 * Run by vtkPointGIPass, only on frames whose camera, viewport, points or
 * splat settings changed (vtkPointGIPass::CacheCameraGBuffer; the G-buffer is
 * kept otherwise); see vtkPointGIFrameResources for the resources it reads
 * and writes.
 */
#ifndef vtkPointGICameraGBufferPass_h
#define vtkPointGICameraGBufferPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGICameraGBufferPass : public vtkPointGIStagePass
{
public:
  static vtkPointGICameraGBufferPass* New();
  vtkTypeMacro(vtkPointGICameraGBufferPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "camera-gbuffer"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGICameraGBufferPass() = default;
  ~vtkPointGICameraGBufferPass() override = default;

private:
  vtkPointGICameraGBufferPass(const vtkPointGICameraGBufferPass&) = delete;
  void operator=(const vtkPointGICameraGBufferPass&) = delete;
};

#endif
