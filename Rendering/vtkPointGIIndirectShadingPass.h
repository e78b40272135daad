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
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  /**
   * Off (the first shading pass of a frame): write the Indirect target. On:
   * add to it (later bounces).
   */
  void SetAccumulate(bool on) { this->Accumulate = on; }
  bool GetAccumulate() const { return this->Accumulate; }

protected:
  vtkPointGIIndirectShadingPass() = default;
  ~vtkPointGIIndirectShadingPass() override = default;

  bool Accumulate = false;

private:
  vtkPointGIIndirectShadingPass(const vtkPointGIIndirectShadingPass&) = delete;
  void operator=(const vtkPointGIIndirectShadingPass&) = delete;
};

#endif
