/**
 * @class   vtkPointGIPullPushPass
 * @brief   PointGI stage "pull-push".
 *
 * Fills the holes of the ISM atlas by pull-push over PullPushIterations levels (Shaders/pointgi_pullpush_fs.glsl).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIPullPushPass_h
#define vtkPointGIPullPushPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIPullPushPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIPullPushPass* New();
  vtkTypeMacro(vtkPointGIPullPushPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "pull-push"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIPullPushPass() = default;
  ~vtkPointGIPullPushPass() override = default;

private:
  vtkPointGIPullPushPass(const vtkPointGIPullPushPass&) = delete;
  void operator=(const vtkPointGIPullPushPass&) = delete;
};

#endif
