/**
 * @class   vtkPointGIIndirectShadingPass
 * @brief   PointGI stage "indirect-shading".
 *
 * Shades every camera G-buffer texel with its interleaved subset of the VPLs and ISM visibility into the Indirect target (Shaders/pointgi_indirect_fs.glsl).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIIndirectShadingPass_h
#define vtkPointGIIndirectShadingPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIIndirectShadingPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIIndirectShadingPass* New();
  vtkTypeMacro(vtkPointGIIndirectShadingPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "indirect-shading"; }

protected:
  vtkPointGIIndirectShadingPass() = default;
  ~vtkPointGIIndirectShadingPass() override = default;

private:
  vtkPointGIIndirectShadingPass(const vtkPointGIIndirectShadingPass&) = delete;
  void operator=(const vtkPointGIIndirectShadingPass&) = delete;
};

#endif
