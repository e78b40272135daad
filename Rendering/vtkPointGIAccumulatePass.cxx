#include "vtkPointGIAccumulatePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFaults.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_accumulate_fs.h"
#include "pointgi_fullscreen_vs.h"


vtkStandardNewMacro(vtkPointGIAccumulatePass);

//------------------------------------------------------------------------------
vtkPointGIAccumulatePass::~vtkPointGIAccumulatePass()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIAccumulatePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Compositor->ReleaseGraphicsResources(w);
  if (w)
  {
    this->Superclass::ReleaseGraphicsResources(w);
  }
}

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
  this->LastReduceBytes = 0.0;
  vtkTextureObject* radiance = r->Radiance;
  vtkTextureObject* depth = r->CameraGBuffer.Depth;
  // PGI_FAULT_DISTRIBUTED_ACCUMULATE: a planted fault (vtkPointGIFaults.h): each rank adds
  // its own image.
  if (this->Compositor->IsActive() && !vtkPointGIFaultActive("distributed-accumulate"))
  {
    if (!this->Compositor->Composite(r->Context, depth, { radiance }, w, h, { 0x7 })) // rgb
    {
      vtkErrorMacro("PointGI: compositing a progressive frame across the ranks failed; each "
                    "rank adds its own image.");
    }
    else
    {
      radiance = this->Compositor->GetOutput(0);
      depth = this->Compositor->GetDepth();
      this->LastReduceBytes = this->Compositor->GetLastBytes();
    }
  }
  r->BindTarget(r->Accumulation[next]);
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_accumulate_fs);
  if (p)
  {
    vtkTextureObject* prev = r->Accumulation[previous].Textures[0];
    vtkTextureObject* prevDepth = r->Accumulation[previous].Textures[1];
    radiance->Activate();
    depth->Activate();
    prev->Activate();
    prevDepth->Activate();
    p->SetUniformi("uRadiance", radiance->GetTextureUnit());
    p->SetUniformi("uDepth", depth->GetTextureUnit());
    p->SetUniformi("uPrevious", prev->GetTextureUnit());
    p->SetUniformi("uPreviousDepth", prevDepth->GetTextureUnit());
    p->SetUniformi("uFrame", frame);
    r->DrawFullScreen();
    prevDepth->Deactivate();
    prev->Deactivate();
    depth->Deactivate();
    radiance->Deactivate();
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
