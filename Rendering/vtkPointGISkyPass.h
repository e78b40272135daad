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
 * frames (PlanBatches): the directions are taken in a progressive order
 * (ProgressiveOrder: bit-reversed indices, so that every prefix of 2^j
 * directions is a stratified share of the hemisphere, every K/2^j-th one), a
 * batch at a time; the first batch is small for very large clouds (its cost
 * bounds the first picture), later ones double up to an eighth of the
 * directions. In between, the buffer holds an estimate that is exact for an
 * open horizontal surface: with S the directions taken so far and
 * F = sum_S w_k cos(theta_k) / DHI, it holds sum_S w_k V_k max(0, n . d_k) / F
 * (each batch rescales what is there by F_before / F_after and adds its own
 * directions over F_after); after the last batch it is the full sum.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGISkyPass_h
#define vtkPointGISkyPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

#include <vector> // for PlanBatches

class POINTGIRENDERING_EXPORT vtkPointGISkyPass : public vtkPointGIStagePass
{
public:
  static vtkPointGISkyPass* New();
  vtkTypeMacro(vtkPointGISkyPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "sky"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

  /**
   * The next Render takes the directions at positions [first, end) of
   * ProgressiveOrder (0, K or end <= 0: every direction; first 0 starts anew).
   */
  void SetBatch(int first, int end)
  {
    this->First = first;
    this->End = end;
  }

  /**
   * The sky's batches for a cloud of `points` points, RefinePoints `refinePoints`
   * and K = `directions` directions: the number of directions of each batch, in
   * order (their sum is K). One batch of K when refinePoints <= 0 or points <=
   * refinePoints. Otherwise the first batch takes
   *   D = clamp(floor(24 refinePoints / points), 1, ceil(K / 8))
   * directions (K/8 = 8 with the defaults up to 1.5M points; one direction from
   * 12M points on), and each later batch min(what is done, max(D, ceil(K / 8))):
   * the directions done double (a stratified prefix of ProgressiveOrder) up to batches
   * of an eighth.
   */
  static std::vector<int> PlanBatches(long long points, long long refinePoints, int directions);

  /// The order in which batches take the K directions: k in bit-reversed order (those < K).
  static std::vector<int> ProgressiveOrder(int directions);

protected:
  vtkPointGISkyPass() = default;
  /// The sky's emitters for the first VPL set (vtkPointGIFrameResources::SkyEmitters).
  void BuildEmitters();
  ~vtkPointGISkyPass() override = default;
  int First = 0;
  int End = 0;

private:
  vtkPointGISkyPass(const vtkPointGISkyPass&) = delete;
  void operator=(const vtkPointGISkyPass&) = delete;
};

#endif
