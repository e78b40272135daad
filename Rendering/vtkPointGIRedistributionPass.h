/**
 * @class   vtkPointGIRedistributionPass
 * @brief   PointGI stage "redistribution": the next bounce's VPL set.
 *
 * Deals every point out to the current VPLs and draws, per VPL, one point as
 * its successor with probability proportional to the flux it would pass on
 * (exponential race on the GPU depth test); writes vtkPointGIFrameResources'
 * NextVPLs, which the root pass then swaps with VPLs. Three passes: weights
 * (additive blending), choice (depth test), finalize (N fragments). See
 * Shaders/pointgi_redistribute.glsl for the estimator.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIRedistributionPass_h
#define vtkPointGIRedistributionPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGIRedistributionPass : public vtkPointGIStagePass
{
public:
  static vtkPointGIRedistributionPass* New();
  vtkTypeMacro(vtkPointGIRedistributionPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "redistribution"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  /// Which bounce's set is being drawn (1: the first set -> the second); seeds the hash.
  void SetBounce(int b) { this->Bounce = b; }

  /// Full transport (VPLs pass on their direct light too) or previous VPL only.
  void SetCarryDirect(bool on) { this->CarryDirect = on; }

  /**
   * Start a frame: the first Render() after this measures the area calibration
   * (see Shaders/pointgi_redistribute.glsl) against `seededFlux`, the luminance
   * flux of the first VPL set (the spot's flux on the surfaces, from the light
   * G-buffer); later bounces of the frame reuse it.
   */
  void BeginFrame(double seededFlux)
  {
    this->SeededFlux = seededFlux;
    this->AreaCalibration = 0.0;
  }
  /// The calibration factor of this frame (0 before the first Render()).
  double GetAreaCalibration() const { return this->AreaCalibration; }
  /**
   * A calibration measured before (a partial light-side update whose first light
   * view, which the calibration compares against, is unchanged): the frame uses it
   * instead of measuring.
   */
  void SetAreaCalibration(double k) { this->AreaCalibration = k; }
  /**
   * Measures this frame's calibration now, from the current set (the first) and all
   * points, without drawing the next set (the light side compares it with the kept
   * one before a partial update); returns it. Render() then reuses it.
   */
  double MeasureAreaCalibration(const vtkRenderState* s);
  /// The calibration's rounding step (0, the default: exact; the light side sets 1/128 with
  /// several light views, so a small change of the first keeps it).
  void SetCalibrationStep(double step) { this->CalibrationStep = step; }

protected:
  vtkPointGIRedistributionPass() = default;
  ~vtkPointGIRedistributionPass() override = default;

  int Bounce = 1;
  bool CarryDirect = true;
  double SeededFlux = 0.0;
  double AreaCalibration = 0.0;
  bool MeasureOnly = false;
  double CalibrationStep = 0.0;

private:
  vtkPointGIRedistributionPass(const vtkPointGIRedistributionPass&) = delete;
  void operator=(const vtkPointGIRedistributionPass&) = delete;
};

#endif
