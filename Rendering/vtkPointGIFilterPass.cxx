#include "vtkPointGIFilterPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_filter_fs.h"
#include "pointgi_fullscreen_vs.h"

vtkStandardNewMacro(vtkPointGIFilterPass);

//------------------------------------------------------------------------------
void vtkPointGIFilterPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  if (r->Indirect.Textures.empty())
  {
    return;
  }
  r->BeginStage(this->GetStageName());
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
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
    vtkTextureObject* ind = r->Indirect.Textures[0];
    ind->Activate();
    r->CameraGBuffer.Normal->Activate();
    r->CameraGBuffer.Position->Activate();
    p->SetUniformi("uIndirect", ind->GetTextureUnit());
    p->SetUniformi("uNormal", r->CameraGBuffer.Normal->GetTextureUnit());
    p->SetUniformi("uPosition", r->CameraGBuffer.Position->GetTextureUnit());
    p->SetUniformi("uInterleave", r->GetFrame().Interleave);
    p->SetUniformi("uFilter", r->GetFrame().Filter ? 1 : 0);
    p->SetUniformf("uDepthTolerance", DepthTolerance);
    p->SetUniformf("uNormalTolerance", NormalTolerance);
    float size[2] = { static_cast<float>(w), static_cast<float>(h) };
    p->SetUniform2f("uSize", size);
    r->DrawFullScreen();
    r->CameraGBuffer.Position->Deactivate();
    r->CameraGBuffer.Normal->Deactivate();
    ind->Deactivate();
  }
  r->EndStage(this->GetStageName());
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
