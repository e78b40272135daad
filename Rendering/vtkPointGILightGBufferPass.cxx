#include "vtkPointGILightGBufferPass.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFrameResources.h"

vtkStandardNewMacro(vtkPointGILightGBufferPass);

//------------------------------------------------------------------------------
void vtkPointGILightGBufferPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int res = r->Frame.ShadowMapResolution;
  const bool importance = r->Frame.Bounces > 0;
  r->EnsureGBuffer(r->LightGBuffer, res, res, importance);
  r->RasterizeGBuffer(r->LightGBuffer, r->Spot.LightView, 1, true, importance ? &r->Spot : nullptr,
    false, r->Frame.LightGBufferStride);
  r->EndStage(this->GetStageName());
}
