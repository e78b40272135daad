#include "vtkPointGIAccumulatePass.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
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

#include <algorithm>

vtkStandardNewMacro(vtkPointGIAccumulatePass);

//------------------------------------------------------------------------------
vtkPointGIAccumulatePass::~vtkPointGIAccumulatePass()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIAccumulatePass::ReleaseGraphicsResources(vtkWindow* w)
{
  for (vtkTextureObject** t : { &this->CompositedRadiance, &this->CompositedDepth })
  {
    if (*t)
    {
      if (w)
      {
        (*t)->ReleaseGraphicsResources(w);
      }
      (*t)->Delete();
      *t = nullptr;
    }
  }
  this->Radiance = std::vector<float>();
  this->Depth = std::vector<float>();
  this->Reduced = std::vector<float>();
  if (w)
  {
    this->Superclass::ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
bool vtkPointGIAccumulatePass::Composite(int w, int h)
{
  // The depth composite IceT does, done here per frame so that every rank adds the same
  // frame: the nearest depth over the ranks, then each rank's radiance where its point is
  // that nearest one (0 elsewhere), summed over the ranks.
  vtkPointGIFrameResources* r = this->Resources;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  this->Radiance.resize(4 * n);
  this->Depth.resize(n);
  this->Reduced.resize(4 * n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  r->Radiance->Bind();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, this->Radiance.data());
  r->CameraGBuffer.Depth->Bind();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, this->Depth.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  vtkMultiProcessController* c = this->Controller;
  if (!c->AllReduce(this->Depth.data(), this->Reduced.data(), static_cast<vtkIdType>(n),
        vtkCommunicator::MIN_OP))
  {
    return false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    const bool nearest = this->Depth[i] < 1.0f && this->Depth[i] <= this->Reduced[i];
    this->Depth[i] = this->Reduced[i];
    for (int k = 0; k < 4; ++k)
    {
      float& v = this->Radiance[4 * i + k];
      v = nearest ? (k < 3 ? std::max(v, 0.0f) : 1.0f) : 0.0f;
    }
  }
  if (!c->AllReduce(this->Radiance.data(), this->Reduced.data(), static_cast<vtkIdType>(4 * n),
        vtkCommunicator::SUM_OP))
  {
    return false;
  }
  this->LastReduceBytes = 20.0 * static_cast<double>(n);
  for (size_t i = 0; i < n; ++i)
  {
    // Two ranks at exactly the same depth (a point on both): their mean.
    const float count = this->Reduced[4 * i + 3];
    if (count > 1.0f)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Reduced[4 * i + k] /= count;
      }
    }
  }
  auto upload = [&](vtkTextureObject*& t, int comps, float* data) {
    if (!t)
    {
      t = vtkTextureObject::New();
      t->SetContext(r->Context);
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
    }
    if (static_cast<int>(t->GetWidth()) == w && static_cast<int>(t->GetHeight()) == h &&
      t->GetComponents() == comps && t->GetHandle() != 0)
    {
      t->Bind();
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, comps == 4 ? GL_RGBA : GL_RED, GL_FLOAT, data);
      glBindTexture(GL_TEXTURE_2D, 0);
      return true;
    }
    return t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), comps,
      VTK_FLOAT, data);
  };
  return upload(this->CompositedRadiance, 4, this->Reduced.data()) &&
    upload(this->CompositedDepth, 1, this->Depth.data());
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
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    !vtkPointGIFaultActive("distributed-accumulate"))
  {
    if (!this->Composite(w, h))
    {
      vtkErrorMacro("PointGI: compositing a progressive frame across the ranks failed; each "
                    "rank adds its own image.");
    }
    else
    {
      radiance = this->CompositedRadiance;
      depth = this->CompositedDepth;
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
