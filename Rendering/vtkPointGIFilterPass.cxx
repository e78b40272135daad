#include "vtkPointGIFilterPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFaults.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_filter_fs.h"
#include "pointgi_fullscreen_vs.h"

vtkStandardNewMacro(vtkPointGIFilterPass);

//------------------------------------------------------------------------------
bool vtkPointGIFilterPass::BeginFrame()
{
  vtkPointGIFrameResources* r = this->Resources;
  r->CompositedPosition = nullptr;
  r->CompositedNormal = nullptr;
  r->CompositedDepth = nullptr;
  // PGI_FAULT_DISTRIBUTED_FILTER: a planted fault (vtkPointGIFaults.h) filters each
  // rank's own image.
  const bool distributed = r->Points && r->Points->IsDistributed() && r->GetFrame().Filter &&
    r->GetFrame().Interleave > 1 && !vtkPointGIFaultActive("distributed-filter");
  this->Compositor->SetController(distributed ? r->Points->GetController() : nullptr);
  if (!distributed)
  {
    return false;
  }
  // Every rank takes part, with or without an image of its own.
  r->BeginStage("depth-composite");
  const bool done = this->Compositor->ReduceDepth(
    r->Context, r->CameraGBuffer.Depth, r->ViewportSize[0], r->ViewportSize[1]);
  r->EndStage("depth-composite");
  if (!done)
  {
    vtkErrorMacro("PointGI: reducing the view depth across the ranks failed; each rank "
                  "filters its own image.");
    return false;
  }
  r->CompositedDepth = this->Compositor->GetDepth();
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIFilterPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
  vtkTextureObject* ind = r->Indirect.Textures.empty() ? nullptr : r->Indirect.Textures[0];
  vtkTextureObject* normal = r->CameraGBuffer.Normal;
  vtkTextureObject* position = r->CameraGBuffer.Position;
  if (r->CompositedDepth && this->Compositor->HasDepth())
  {
    // Distributed (BeginFrame reduced the depth): the inputs composited across the ranks.
    r->BeginStage("filter-composite");
    // What the filter and the cache's spread read: the indirect light and its depth (rgba),
    // the normal (rgb) and the position's view depth (a).
    const bool done =
      this->Compositor->CompositeTextures(r->Context, { ind, normal, position }, { 0xf, 0x7, 0x8 });
    r->EndStage("filter-composite");
    if (done && ind)
    {
      ind = this->Compositor->GetOutput(0);
      normal = r->CompositedNormal = this->Compositor->GetOutput(1);
      position = r->CompositedPosition = this->Compositor->GetOutput(2);
    }
    else if (!done)
    {
      vtkErrorMacro("PointGI: compositing the filter's inputs across the ranks failed; each "
                    "rank filters its own image.");
    }
  }
  if (!ind || !normal || !position)
  {
    return;
  }
  r->BeginStage(this->GetStageName());
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  const int cacheMode = r->GetFrame().IndirectCacheMode;
  if (cacheMode > 0)
  {
    // The indirect-light cache (vtkPointGIIndirectCachePass) stores these
    // values at the points, then adds its own to the radiance.
    ostate->vtkglDisable(GL_BLEND);
    r->EnsureTarget(r->FilteredIndirect, w, h, 1, GL_RGBA32F, false);
    r->BindTarget(r->FilteredIndirect);
  }
  else
  {
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFunc(GL_ONE, GL_ONE); // added to the direct light
    r->RadianceFBO->Bind();
    r->RadianceFBO->ActivateDrawBuffers(1);
    ostate->vtkglViewport(0, 0, w, h);
  }
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_filter_fs);
  if (p)
  {
    p->SetUniformi("uCacheMode", cacheMode);
    ind->Activate();
    normal->Activate();
    position->Activate();
    p->SetUniformi("uIndirect", ind->GetTextureUnit());
    p->SetUniformi("uNormal", normal->GetTextureUnit());
    p->SetUniformi("uPosition", position->GetTextureUnit());
    p->SetUniformi("uInterleave", r->GetFrame().Interleave);
    p->SetUniformi("uFilter", r->GetFrame().Filter ? 1 : 0);
    p->SetUniformf("uDepthTolerance", DepthTolerance);
    p->SetUniformf("uNormalTolerance", NormalTolerance);
    float size[2] = { static_cast<float>(w), static_cast<float>(h) };
    p->SetUniform2f("uSize", size);
    r->DrawFullScreen();
    position->Deactivate();
    normal->Deactivate();
    ind->Deactivate();
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
vtkPointGIFilterPass::~vtkPointGIFilterPass()
{
  this->Compositor->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIFilterPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Compositor->ReleaseGraphicsResources(w); // CompositedPosition, CompositedNormal: reset by Render
  this->Superclass::ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPointGIFilterPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The geometry-aware merge of the interleaved indirect light, added to the radiance.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("indirect");
  b.Read("camera-gbuffer");
  b.Read("radiance");
  b.Settings(PGI_INDIRECT);
  b.Key(f.Filter ? 1.0 : 0.0);
  b.Key(f.Interleave);
  b.Write("filtered-indirect");
}
