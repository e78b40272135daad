/**
 * @class   vtkPointGIComposePass
 * @brief   PointGI stage "compose".
 *
 * Applies exposure and tone mapping to the Radiance target and writes the result, with the camera G-buffer depth, into the framebuffer the renderer draws to; pixels without a GI point are left untouched.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIComposePass_h
#define vtkPointGIComposePass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIComposePass : public vtkPointGIStagePass
{
public:
  static vtkPointGIComposePass* New();
  vtkTypeMacro(vtkPointGIComposePass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "compose"; }

protected:
  vtkPointGIComposePass() = default;
  ~vtkPointGIComposePass() override = default;

private:
  vtkPointGIComposePass(const vtkPointGIComposePass&) = delete;
  void operator=(const vtkPointGIComposePass&) = delete;
};

#endif
