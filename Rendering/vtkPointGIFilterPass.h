/**
 * @class   vtkPointGIFilterPass
 * @brief   PointGI stage "merge-filter".
 *
 * Merges the interleaved sub-images with the geometry-aware filter and adds the result to the Radiance target (Shaders/pointgi_filter_fs.glsl).
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIFilterPass_h
#define vtkPointGIFilterPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIFilterPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIFilterPass* New();
  vtkTypeMacro(vtkPointGIFilterPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "merge-filter"; }

protected:
  vtkPointGIFilterPass() = default;
  ~vtkPointGIFilterPass() override = default;

private:
  vtkPointGIFilterPass(const vtkPointGIFilterPass&) = delete;
  void operator=(const vtkPointGIFilterPass&) = delete;
};

#endif
