#include "vtkPointGICameraGBufferPass.h"
#include "vtkPointGISettings.h"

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

//------------------------------------------------------------------------------
void vtkPointGICameraGBufferPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The camera's G-buffer: the points seen from the view (jittered by the sample), with their sky.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("points");
  b.Read("view");
  b.Read("sky-irradiance");
  b.Settings(PGI_CAMERA);
  b.Key(f.Sky ? 1.0 : 0.0);
  b.Key(f.CameraStride);
  b.Key(static_cast<double>(f.CameraLOD));
  b.Key(f.PointSprites ? 1.0 : 0.0);
  b.Key(f.ClipSplats ? 1.0 : 0.0);
  b.Key(f.TwoSided ? 1.0 : 0.0);
  b.Key(f.MeanSpacing);
  b.Sample(f.SampleIndex);
  b.Write("camera-gbuffer",
    { static_cast<double>(this->Resources->ViewportSize[0]),
      static_cast<double>(this->Resources->ViewportSize[1]) });
}
