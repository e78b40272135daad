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
  r->EnsureGBuffer(r->LightGBuffer, res, res);
  r->RasterizeGBuffer(r->LightGBuffer, r->Spot.LightView, 1, true);
  r->EndStage(this->GetStageName());
}
