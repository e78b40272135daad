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
  ~vtkPointGIFilterPass() override = default;

private:
  vtkPointGIFilterPass(const vtkPointGIFilterPass&) = delete;
  void operator=(const vtkPointGIFilterPass&) = delete;
};

#endif
