/**
 * @class   vtkPointGISkyPass
 * @brief   PointGI stage "sky": each point's irradiance from the sky dome, with its occlusion.
 *
 * The sky (vtkPointGIPass::SkyIrradiance, SkyModel) lights a point through the
 * directions it can see: its irradiance
 *   E_sky = sum_k w_k V_k max(0, n . d_k)
 * over K directions d_k of the upper hemisphere with weights w_k
 * (vtkPointGISkyModel: stratified, normalised so that an open horizontal
 * surface receives the DHI exactly). V_k, the point's visibility along d_k,
 * comes from an orthographic depth map of the GI points along d_k (the sun's
 * light view, vtkPointGILightRecord::MakeSun; one map at a time in
 * SkyGBuffer), tested with the sun's shadow test (pgiShadowVisibility) by a
 * compute pass over the points (Shaders/pointgi_sky_cs.glsl) that accumulates
 * E_sky in the sky buffer. This is the per-point sky visibility of
 * CloudCompare's PCV (orthographic views over the hemisphere), computed as
 * light rather than as a darkening factor.
 *
 * It runs once per change of the points or the sky (vtkPointGIPass keeps it
 * while its key stands), so camera moves cost nothing: the camera G-buffer
 * carries each pixel's point's E_sky (target 3) and direct lighting adds
 * albedo / pi x E_sky (the sky's light is reflected diffusely). The sky-lit
 * points also become light sources of the bounces: the first VPL set draws
 * part of its VPLs from them, in proportion to lum(E_sky) x area x
 * reflectivity (vtkPointGIFrameResources::SkyEmitters, drawn by
 * vtkPointGIVPLSeedingPass), the budget split between the sun and the sky by
 * their flux on the points. Cost: K
 * rasterizations of the points at SkyMapResolution^2 plus K passes over the
 * points. A point without a normal counts as facing up; with TwoSided the
 * normal's sign is ignored.
 *
 * Large clouds (vtkPointGIPass::RefinePoints) get their sky over several
 * frames: SetBatch(b, B) takes the directions k with k mod B = b (a
 * stratified share of the hemisphere) and keeps the estimate unbiased in
 * between: with S the directions taken so far and F = sum_S w_k / sum_all w_k,
 * the buffer holds sum_S w_k V_k max(0, n . d_k) / F (each batch rescales what
 * is there by F_before / F_after and adds its own directions over F_after);
 * after the last batch it is the full sum.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGISkyPass_h
#define vtkPointGISkyPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGISkyPass : public vtkPointGIStagePass
{
public:
  static vtkPointGISkyPass* New();
  vtkTypeMacro(vtkPointGISkyPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "sky"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  /// The next Render computes batch `batch` of `batches` (0 of 1: every direction; batch 0 starts anew).
  void SetBatch(int batch, int batches)
  {
    this->Batch = batch;
    this->Batches = batches < 1 ? 1 : batches;
  }

protected:
  vtkPointGISkyPass() = default;
  /// The sky's emitters for the first VPL set (vtkPointGIFrameResources::SkyEmitters).
  void BuildEmitters();
  ~vtkPointGISkyPass() override = default;
  int Batch = 0;
  int Batches = 1;

private:
  vtkPointGISkyPass(const vtkPointGISkyPass&) = delete;
  void operator=(const vtkPointGISkyPass&) = delete;
};

#endif
