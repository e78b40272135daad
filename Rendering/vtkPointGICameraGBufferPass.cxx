#include "vtkPointGICameraGBufferPass.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"

vtkStandardNewMacro(vtkPointGICameraGBufferPass);

//------------------------------------------------------------------------------
void vtkPointGICameraGBufferPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  // With the sky on, target 3 carries each point's sky irradiance (vtkPointGISkyPass).
  r->EnsureGBuffer(r->CameraGBuffer, r->ViewportSize[0], r->ViewportSize[1], false, r->GetFrame().Sky);
  // Distributed: this rank's own points (IceT composites the ranks' images).
  // Interactive renders of large clouds: a stratified subset (Settings::CameraStride).
  r->RasterizeGBuffer(r->CameraGBuffer, r->Camera, 0, r->GetFrame().TwoSided, nullptr, true,
    r->GetFrame().CameraStride, true);
  r->EndStage(this->GetStageName());
}
