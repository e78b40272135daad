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

//------------------------------------------------------------------------------
void vtkPointGILightGBufferPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // Light view k's G-buffer and shadow map: the points seen from that view.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  const std::string k = std::to_string(b.GetInstance());
  b.Read("points");
  b.Read("light/" + k);
  b.Key(f.Bounces > 0 ? 1.0 : 0.0); // the importance and albedo targets only with bounces
  b.Key(f.LightGBufferStride);
  b.Key(f.TwoSided ? 1.0 : 0.0);
  b.Key(f.ClipSplats ? 1.0 : 0.0);
  b.Key(f.DiffuseOnly ? 1.0 : 0.0);
  b.Key(f.ShadowBias);
  b.Key(f.PointSprites ? 1.0 : 0.0);
  b.Key(f.MeanSpacing);
  b.Write("light-gbuffer/" + k,
    { static_cast<double>(f.ShadowMapResolution), static_cast<double>(f.ShadowMapResolution) });
}
