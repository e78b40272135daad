/**
 * @class   vtkPointGIFilterPass
 * @brief   PointGI stage "merge-filter".
 *
 * Merges the interleaved sub-images with the geometry-aware filter and adds the result to the Radiance target (Shaders/pointgi_filter_fs.glsl).
 *
 * Distributed rendering (the point buffer's controller has several ranks): the filter
 * reads neighbouring pixels, which may belong to another rank's points, so its inputs
 * (the interleaved indirect light, the camera G-buffer's normal and position) are first
 * composited across the ranks by depth (vtkPointGIDepthComposite: 40 bytes a pixel
 * all-reduced per frame; the depth first, in BeginFrame). Every rank then filters the image one process would have, and
 * keeps the result where its own point is the nearest (IceT's composite drops the rest).
 * Only with the filter on and an interleave above 1 (otherwise it reads one pixel).
 * GetLastCompositeBytes reports the bytes.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIFilterPass_h
#define vtkPointGIFilterPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkNew.h"                    // for vtkNew
#include "vtkPointGIDepthComposite.h" // for the compositor
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIFilterPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIFilterPass* New();
  vtkTypeMacro(vtkPointGIFilterPass, vtkPointGIStagePass);

  /**
   * Called before the frame's indirect stages: on several ranks (with the filter on
   * and an interleave above 1) reduces the view depth across them, so that the
   * indirect cache's block mask (vtkPointGIIndirectCachePass) and the exposure count
   * this rank's nearest pixels only (FrameResources::CompositedDepth). True when it did.
   * Every rank must call it in the same frames.
   */
  bool BeginFrame();
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  const char* GetStageName() const override { return "merge-filter"; }
  /// Bytes this rank all-reduced to composite the last frame's filter inputs (0: none).
  double GetLastCompositeBytes() const { return this->Compositor->GetLastBytes(); }
  /// Wall-clock seconds of that composite (vtkPointGIDepthComposite::GetLastSeconds).
  double GetLastCompositeSeconds() const { return this->Compositor->GetLastSeconds(); }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  //@{
  /**
   * The geometry test of the filter (and of the indirect cache's spread): a
   * neighbour is on the pixel's surface when its view depth differs by at most
   * DepthTolerance x the pixel's and its normal is within acos(NormalTolerance).
   */
  static constexpr float DepthTolerance = 0.05f;
  static constexpr float NormalTolerance = 0.9f;
  //@}

protected:
  vtkPointGIFilterPass() = default;
  ~vtkPointGIFilterPass() override;
  vtkNew<vtkPointGIDepthComposite> Compositor;

private:
  vtkPointGIFilterPass(const vtkPointGIFilterPass&) = delete;
  void operator=(const vtkPointGIFilterPass&) = delete;
};

#endif
