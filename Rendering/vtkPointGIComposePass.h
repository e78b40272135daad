/**
 * @class   vtkPointGIComposePass
 * @brief   PointGI stage "compose".
 *
 * Applies exposure and tone mapping to the Radiance target and writes the result, with the camera G-buffer depth, into the framebuffer the renderer draws to; pixels without a GI point are left untouched.
 * While progressive still frames accumulate (vtkPointGIAccumulatePass) it shows their
 * mean instead, edge pixels blended by the fraction of the frames that covered them.
 *
 * Automatic exposure (the frame's Exposure 0, the default): a compute pass
 * (Shaders/pointgi_exposure_cs.glsl) bins the luminance of every pixel a GI
 * point covers (the background never counts) into a histogram of 256 bins
 * (6 per octave), read back (1 KiB), and ExposureFromHistogram turns it into the exposure: the
 * log-average luminance of the lit pixels, leaving out the darkest 5% and the
 * brightest 2% of them (a few highlights or specks do not move it), is mapped
 * to the key value 0.18 (middle grey). Only the displayed image changes: the
 * HDR radiance (ReadHDRImage, --hdr) stays physical. GetLastExposure() is the
 * exposure the last frame applied, automatic or not. A tiled render (VTK's
 * tile scale above 1: ParaView's screenshots larger than the view) keeps the
 * exposure of the last whole frame, or of its first tile, for every tile.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGIComposePass_h
#define vtkPointGIComposePass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"
class vtkTextureObject;

class POINTGIRENDERING_EXPORT vtkPointGIComposePass : public vtkPointGIStagePass
{
public:
  static vtkPointGIComposePass* New();
  vtkTypeMacro(vtkPointGIComposePass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "compose"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /// The exposure the last frame applied (the setting, or the automatic one).
  double GetLastExposure() const { return this->LastExposure; }
  /// Bytes this rank all-reduced for the last frame's exposure (the histogram on several ranks; 0: none).
  double GetLastReduceBytes() const { return this->LastReduceBytes; }

  /// Middle grey: the log-average luminance of the lit pixels maps to it.
  static constexpr double ExposureKey = 0.18;

  /**
   * The automatic exposure for a luminance histogram (256 bins: bin 0 black,
   * bins 1..255 log2 Y from -20 at 6 bins per octave; see
   * Shaders/pointgi_exposure_cs.glsl): ExposureKey over the log-average of the
   * lit pixels between their 5th and 98th percentiles; 1 when no pixel is lit.
   * Within [2^-20, 2^20].
   */
  static double ExposureFromHistogram(const unsigned int bins[256]);

protected:
  vtkPointGIComposePass() = default;
  ~vtkPointGIComposePass() override = default;

  /// Run the histogram pass and return the automatic exposure (1 when it cannot run).
  double ComputeAutomaticExposure();
  /// The radiance and depth to show: the progressive mean (true) or this frame's.
  bool Inputs(vtkTextureObject*& radiance, vtkTextureObject*& depth);

  double LastExposure = 1.0;
  double LastReduceBytes = 0.0;
  double LastAutomaticExposure = 1.0; ///< kept for the tiles of a tiled render
  bool HaveAutomaticExposure = false;
  unsigned int HistogramBuffer = 0; ///< SSBO, binding 9, 256 uints

private:
  vtkPointGIComposePass(const vtkPointGIComposePass&) = delete;
  void operator=(const vtkPointGIComposePass&) = delete;
};

#endif
