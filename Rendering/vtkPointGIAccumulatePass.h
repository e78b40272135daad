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
 * On several ranks (SetController, the distributed pass's controller) each
 * frame is composited across the ranks before it is added (vtkPointGIDepthComposite:
 * 4 + 12 + 4 bytes a pixel all-reduced per progressive frame: depth, rgb, a count). Every rank then holds the same mean and nearest
 * depth, so IceT's depth composite of the means is the mean of the composited
 * frames, as in one process. Without this a jittered edge pixel whose nearest
 * rank changes from frame to frame would average in that rank's background.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIAccumulatePass_h
#define vtkPointGIAccumulatePass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkNew.h"                    // for vtkNew
#include "vtkPointGIDepthComposite.h" // for the compositor
#include "vtkPointGIStagePass.h"

class vtkMultiProcessController;

class POINTGIRENDERING_EXPORT vtkPointGIAccumulatePass : public vtkPointGIStagePass
{
public:
  static vtkPointGIAccumulatePass* New();
  vtkTypeMacro(vtkPointGIAccumulatePass, vtkPointGIStagePass);

  /// Adds the frame's radiance as frame `frame` (1-based; 1 starts a new mean).
  void SetFrame(int frame) { this->Frame = frame; }
  /// Distributed rendering: the ranks' controller (nullptr or one rank: no compositing).
  void SetController(vtkMultiProcessController* c) { this->Compositor->SetController(c); }
  /// Bytes each rank sent in the last frame's compositing (0: none).
  double GetLastReduceBytes() const { return this->LastReduceBytes; }
  /// Wall-clock seconds of that compositing (0: none).
  double GetLastReduceSeconds() const { return this->LastReduceBytes > 0.0 ? this->Compositor->GetLastSeconds() : 0.0; }
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  const char* GetStageName() const override { return "accumulate"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGIAccumulatePass() = default;
  ~vtkPointGIAccumulatePass() override;
  int Frame = 1;
  double LastReduceBytes = 0.0;
  vtkNew<vtkPointGIDepthComposite> Compositor; // this frame composited across the ranks

private:
  vtkPointGIAccumulatePass(const vtkPointGIAccumulatePass&) = delete;
  void operator=(const vtkPointGIAccumulatePass&) = delete;
};

#endif
