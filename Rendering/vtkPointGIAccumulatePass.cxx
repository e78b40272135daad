#include "vtkPointGIAccumulatePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_accumulate_fs.h"
#include "pointgi_fullscreen_vs.h"

vtkStandardNewMacro(vtkPointGIAccumulatePass);

//------------------------------------------------------------------------------
void vtkPointGIAccumulatePass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  if (!r->Radiance || !r->CameraGBuffer.Depth)
  {
    return;
  }
  r->BeginStage(this->GetStageName());
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  const int previous = r->AccumulationCurrent;
  const int next = 1 - previous;
  for (auto& t : r->Accumulation)
  {
    r->EnsureTarget(t, w, h, 2, GL_RGBA32F, false);
  }
  const int frame = (this->Frame > 1 && r->AccumulatedFrames > 0) ? this->Frame : 1;
  r->BindTarget(r->Accumulation[next]);
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_accumulate_fs);
  if (p)
  {
    vtkTextureObject* prev = r->Accumulation[previous].Textures[0];
    vtkTextureObject* prevDepth = r->Accumulation[previous].Textures[1];
    r->Radiance->Activate();
    r->CameraGBuffer.Depth->Activate();
    prev->Activate();
    prevDepth->Activate();
    p->SetUniformi("uRadiance", r->Radiance->GetTextureUnit());
    p->SetUniformi("uDepth", r->CameraGBuffer.Depth->GetTextureUnit());
    p->SetUniformi("uPrevious", prev->GetTextureUnit());
    p->SetUniformi("uPreviousDepth", prevDepth->GetTextureUnit());
    p->SetUniformi("uFrame", frame);
    r->DrawFullScreen();
    prevDepth->Deactivate();
    prev->Deactivate();
    r->CameraGBuffer.Depth->Deactivate();
    r->Radiance->Deactivate();
    r->AccumulationCurrent = next;
    r->AccumulatedFrames = frame;
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIAccumulatePass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The running mean of the progressive still frames.
  b.Read("radiance");
  b.Read("camera-gbuffer");
  b.Write("accumulation");
}
