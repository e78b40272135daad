/**
 * @class   vtkPointGIAccumulatePass
 * @brief   PointGI stage "accumulate": the running mean of progressive still frames.
 *
 * With vtkPointGIPass::ProgressiveFrames above 1, every still frame whose
 * inputs did not change since the last adds its Radiance to the running mean
 * in the Accumulation targets (Shaders/pointgi_accumulate_fs.glsl: mean
 * radiance with uncovered frames as 0, the covered fraction, the nearest
 * depth). Each such frame has its own sample (vtkPointGIFrameResources::
 * Settings::SampleIndex: new VPLs, interleave pattern, ISM dealing and a
 * sub-pixel offset), so the mean converges towards the method's expected
 * image and edges are anti-aliased. Compose then shows the mean.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIAccumulatePass_h
#define vtkPointGIAccumulatePass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIAccumulatePass : public vtkPointGIStagePass
{
public:
  static vtkPointGIAccumulatePass* New();
  vtkTypeMacro(vtkPointGIAccumulatePass, vtkPointGIStagePass);

  /// Adds the frame's radiance as frame `frame` (1-based; 1 starts a new mean).
  void SetFrame(int frame) { this->Frame = frame; }
  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "accumulate"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIAccumulatePass() = default;
  ~vtkPointGIAccumulatePass() override = default;
  int Frame = 1;

private:
  vtkPointGIAccumulatePass(const vtkPointGIAccumulatePass&) = delete;
  void operator=(const vtkPointGIAccumulatePass&) = delete;
};

#endif
