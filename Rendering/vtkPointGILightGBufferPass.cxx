#include "vtkPointGILightGBufferPass.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"

#include <algorithm>
#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkPointGILightGBufferPass);

namespace
{
// Light G-buffer path (env POINTGI_LIGHT_GBUFFER=quads|auto|visibility, for measurements).
// "quads"; "auto" (default): the visibility buffer where at least 0.15 drawn points fall on a shadow-map texel,
// quads below, the measured faster one on each side.
bool LightVisibilityWanted(vtkIdType drawnPoints, int resolution)
{
  const char* e = std::getenv("POINTGI_LIGHT_GBUFFER");
  const std::string mode = e ? e : "auto";
  if (mode != "auto")
  {
    return mode == "visibility";
  }
  const double texels = static_cast<double>(resolution) * resolution;
  return drawnPoints >= 0.15 * texels;
}
}

//------------------------------------------------------------------------------
void vtkPointGILightGBufferPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int res = r->GetFrame().ShadowMapResolution;
  const bool importance = r->GetFrame().Bounces > 0;
  r->EnsureGBuffer(r->LightGBuffer, res, res, importance);
  const int stride = std::max(1, r->GetFrame().LightGBufferStride);
  const vtkIdType points = r->Points ? r->Points->GetNumberOfPoints() : 0;
  const vtkIdType drawn = (points + stride - 1) / stride;
  r->RasterizeGBuffer(r->LightGBuffer, r->LightSource.LightView, r->LightSource.GetDepthMode(), true, importance ? &r->LightSource : nullptr,
    LightVisibilityWanted(drawn, res), stride);
  if (r->LightGBuffer.IdsValid)
  {
    // Which path ran, for tests (GetStageRuns(): "light-gbuffer-visibility" against "light-gbuffer").
    r->StageRuns["light-gbuffer-visibility"]++;
  }
  r->EndStage(this->GetStageName());
}
