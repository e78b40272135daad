#include "vtkPointGICameraGBufferPass.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFrameResources.h"

vtkStandardNewMacro(vtkPointGICameraGBufferPass);

//------------------------------------------------------------------------------
void vtkPointGICameraGBufferPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  // With the sky on, target 3 carries each point's sky irradiance (vtkPointGISkyPass).
  r->EnsureGBuffer(r->CameraGBuffer, r->ViewportSize[0], r->ViewportSize[1], false, r->GetFrame().Sky);
  r->RasterizeGBuffer(r->CameraGBuffer, r->Camera, 0, r->GetFrame().TwoSided, nullptr, true);
  r->EndStage(this->GetStageName());
}
