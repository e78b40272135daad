#include "vtkPointGIComposePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkPointGIFaults.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_compose_fs.h"
#include "pointgi_fullscreen_vs.h"

vtkStandardNewMacro(vtkPointGIComposePass);

//------------------------------------------------------------------------------
// Draws into whatever framebuffer is bound (the renderer's), restricted to the
// renderer's viewport.
void vtkPointGIComposePass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  const int* o = r->ViewportOrigin;
  const int* sz = r->ViewportSize;
  ostate->vtkglViewport(o[0], o[1], sz[0], sz[1]);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglScissor(o[0], o[1], sz[0], sz[1]);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_compose_fs);
  if (p)
  {
    r->Radiance->Activate();
    r->CameraGBuffer.Depth->Activate();
    p->SetUniformi("uRadiance", r->Radiance->GetTextureUnit());
    p->SetUniformi("uDepth", r->CameraGBuffer.Depth->GetTextureUnit());
    // PGI_FAULT_EXPOSURE: a planted fault (vtkPointGIFaults.h).
    const double exposure = r->GetFrame().Exposure * (vtkPointGIFaultActive("exposure") ? r->GetFrame().Exposure : 1.0);
    p->SetUniformf("uExposure", static_cast<float>(exposure));
    p->SetUniformi("uToneMapping", r->GetFrame().ToneMapping);
    float origin[2] = { static_cast<float>(o[0]), static_cast<float>(o[1]) };
    p->SetUniform2f("uViewportOrigin", origin);
    r->DrawFullScreen();
    r->CameraGBuffer.Depth->Deactivate();
    r->Radiance->Deactivate();
  }
  r->EndStage(this->GetStageName());
}
