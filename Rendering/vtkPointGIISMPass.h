/**
 * @class   vtkPointGIISMPass
 * @brief   PointGI stage "ism".
 *
 * Splats every GI point into the imperfect shadow map of one VPL (paraboloid projection into a tile of the shared atlas; see Shaders/pointgi_ism_vs.glsl for the splat size).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIISMPass_h
#define vtkPointGIISMPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIISMPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIISMPass* New();
  vtkTypeMacro(vtkPointGIISMPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "ism"; }

protected:
  vtkPointGIISMPass() = default;
  ~vtkPointGIISMPass() override = default;

private:
  vtkPointGIISMPass(const vtkPointGIISMPass&) = delete;
  void operator=(const vtkPointGIISMPass&) = delete;
};

#endif
