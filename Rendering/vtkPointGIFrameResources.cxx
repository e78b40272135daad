#include "vtkPointGIFrameResources.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_formulas.h"
#include "pointgi_gbuffer_fs.h"
#include "pointgi_splat_vs.h"

#include <vector>

vtkStandardNewMacro(vtkPointGIFrameResources);

struct vtkPointGIFrameResources::Internals
{
  GLuint EmptyVAO = 0;
  struct Timer
  {
    vtkOpenGLRenderTimer* Query = nullptr;
    bool Pending = false;
  };
  std::map<std::string, Timer> Timers;
};

//------------------------------------------------------------------------------
vtkPointGIFrameResources::vtkPointGIFrameResources()
  : Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkPointGIFrameResources::~vtkPointGIFrameResources()
{
  if (this->CameraGBuffer.FBO || this->LightGBuffer.FBO || this->RadianceFBO ||
    this->Impl->EmptyVAO)
  {
    vtkWarningMacro("vtkPointGIFrameResources destroyed before ReleaseGraphicsResources().");
  }
  for (auto& t : this->Impl->Timers)
  {
    delete t.second.Query;
  }
}

namespace
{
vtkTextureObject* MakeTarget(vtkOpenGLRenderWindow* ctx, int w, int h, unsigned int internal)
{
  vtkTextureObject* t = vtkTextureObject::New();
  t->SetContext(ctx);
  t->SetInternalFormat(internal);
  t->SetFormat(GL_RGBA);
  t->SetDataType(GL_FLOAT);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Allocate2D(w, h, 4, VTK_FLOAT);
  return t;
}
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureGBuffer(GBuffer& g, int width, int height)
{
  if (g.FBO && g.Size[0] == width && g.Size[1] == height)
  {
    return;
  }
  this->ReleaseGBuffer(g, this->Context);
  vtkOpenGLRenderWindow* ctx = this->Context;
  g.Albedo = MakeTarget(ctx, width, height, GL_RGBA16F);
  g.Normal = MakeTarget(ctx, width, height, GL_RGBA16F);
  g.Position = MakeTarget(ctx, width, height, GL_RGBA32F);
  g.Depth = vtkTextureObject::New();
  g.Depth->SetContext(ctx);
  g.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
  g.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
  g.Depth->SetWrapS(vtkTextureObject::ClampToEdge);
  g.Depth->SetWrapT(vtkTextureObject::ClampToEdge);
  g.Depth->AllocateDepth(width, height, vtkTextureObject::Float32);

  g.FBO = vtkOpenGLFramebufferObject::New();
  g.FBO->SetContext(ctx);
  vtkOpenGLState* ostate = ctx->GetState();
  ostate->PushFramebufferBindings();
  g.FBO->Bind();
  g.FBO->AddColorAttachment(0, g.Albedo);
  g.FBO->AddColorAttachment(1, g.Normal);
  g.FBO->AddColorAttachment(2, g.Position);
  g.FBO->AddDepthAttachment(g.Depth);
  g.FBO->ActivateDrawBuffers(3);
  if (!g.FBO->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    vtkErrorMacro("PointGI G-buffer framebuffer is incomplete (" << width << "x" << height << ").");
  }
  ostate->PopFramebufferBindings();
  g.Size[0] = width;
  g.Size[1] = height;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureRadiance(int width, int height)
{
  if (this->RadianceFBO && this->Radiance && this->Radiance->GetWidth() == (unsigned)width &&
    this->Radiance->GetHeight() == (unsigned)height)
  {
    return;
  }
  if (this->RadianceFBO)
  {
    this->RadianceFBO->ReleaseGraphicsResources(this->Context);
    this->RadianceFBO->Delete();
    this->RadianceFBO = nullptr;
  }
  if (this->Radiance)
  {
    this->Radiance->ReleaseGraphicsResources(this->Context);
    this->Radiance->Delete();
    this->Radiance = nullptr;
  }
  this->Radiance = MakeTarget(this->Context, width, height, GL_RGBA32F);
  this->RadianceFBO = vtkOpenGLFramebufferObject::New();
  this->RadianceFBO->SetContext(this->Context);
  vtkOpenGLState* ostate = this->Context->GetState();
  ostate->PushFramebufferBindings();
  this->RadianceFBO->Bind();
  this->RadianceFBO->AddColorAttachment(0, this->Radiance);
  this->RadianceFBO->ActivateDrawBuffers(1);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPointGIFrameResources::ReadyProgram(const char* vs, const char* fs)
{
  std::string header = "#version 450 core\n";
  header += pointgi_formulas;
  header += "\n#line 1\n";
  std::string v = header + vs;
  std::string f = header + fs;
  vtkShaderProgram* p = this->Context->GetShaderCache()->ReadyShaderProgram(v.c_str(), f.c_str(), "");
  if (!p)
  {
    vtkErrorMacro("A PointGI shader failed to compile or link; see the messages above.");
  }
  return p;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SetViewUniforms(vtkShaderProgram* program, const View& view)
{
  program->SetUniformMatrix4x4("uWorldToClip", const_cast<float*>(view.WorldToClip));
  program->SetUniform3f("uEye", view.Eye);
  program->SetUniform3f("uViewDir", view.ViewDirection);
  program->SetUniformi("uOrtho", view.Orthographic);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::DrawSplats()
{
  if (!this->Impl->EmptyVAO)
  {
    glGenVertexArrays(1, &this->Impl->EmptyVAO);
  }
  vtkIdType n = this->Points ? this->Points->GetNumberOfPoints() : 0;
  if (n <= 0)
  {
    return;
  }
  this->Points->Bind();
  glBindVertexArray(this->Impl->EmptyVAO);
  // Draw in chunks so that 6 * n never overflows a GLsizei.
  const vtkIdType chunk = 1 << 24;
  for (vtkIdType first = 0; first < n; first += chunk)
  {
    vtkIdType count = std::min(chunk, n - first);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(6 * first), static_cast<GLsizei>(6 * count));
  }
  glBindVertexArray(0);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::RasterizeGBuffer(
  GBuffer& g, const View& view, int depthMode, bool twoSided)
{
  vtkOpenGLState* ostate = this->Context->GetState();
  ostate->PushFramebufferBindings();
  g.FBO->Bind();
  g.FBO->ActivateDrawBuffers(3);
  vtkOpenGLState::ScopedglViewport vsaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask dmSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc dfSaver(ostate);
  vtkOpenGLState::ScopedglColorMask cmSaver(ostate);
  vtkOpenGLState::ScopedglClearColor ccSaver(ostate);
  ostate->vtkglViewport(0, 0, g.Size[0], g.Size[1]);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LESS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  vtkShaderProgram* program = this->ReadyProgram(pointgi_splat_vs, pointgi_gbuffer_fs);
  if (program)
  {
    SetViewUniforms(program, view);
    program->SetUniformf("uRadiusScale", depthMode == 1 ? 0.7f : 1.0f);
    program->SetUniformi("uDepthMode", depthMode);
    program->SetUniformi("uTwoSided", twoSided ? 1 : 0);
    this->DrawSplats();
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::DrawFullScreen()
{
  if (!this->Impl->EmptyVAO)
  {
    glGenVertexArrays(1, &this->Impl->EmptyVAO);
  }
  glBindVertexArray(this->Impl->EmptyVAO);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BeginStage(const char* name)
{
  this->StageRuns[name]++;
  if (!this->CollectTimings || !vtkOpenGLRenderTimer::IsSupported())
  {
    return;
  }
  Internals::Timer& t = this->Impl->Timers[name];
  if (!t.Query)
  {
    t.Query = new vtkOpenGLRenderTimer;
  }
  t.Query->Reset();
  t.Query->Start();
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EndStage(const char* name)
{
  if (!this->CollectTimings || !vtkOpenGLRenderTimer::IsSupported())
  {
    return;
  }
  Internals::Timer& t = this->Impl->Timers[name];
  if (t.Query && t.Query->Started())
  {
    t.Query->Stop();
    t.Pending = true;
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::GatherTimings()
{
  this->StageTimes.clear();
  for (auto& it : this->Impl->Timers)
  {
    Internals::Timer& t = it.second;
    if (t.Pending && t.Query)
    {
      this->StageTimes[it.first] = t.Query->GetElapsedMilliseconds(); // waits for the query
      t.Pending = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ReleaseGBuffer(GBuffer& g, vtkWindow* win)
{
  vtkTextureObject** texs[4] = { &g.Albedo, &g.Normal, &g.Position, &g.Depth };
  for (vtkTextureObject** t : texs)
  {
    if (*t)
    {
      if (win)
      {
        (*t)->ReleaseGraphicsResources(win);
      }
      (*t)->Delete();
      *t = nullptr;
    }
  }
  if (g.FBO)
  {
    if (win)
    {
      g.FBO->ReleaseGraphicsResources(win);
    }
    g.FBO->Delete();
    g.FBO = nullptr;
  }
  g.Size[0] = g.Size[1] = 0;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ReleaseGraphicsResources(vtkWindow* win)
{
  this->ReleaseGBuffer(this->CameraGBuffer, win);
  this->ReleaseGBuffer(this->LightGBuffer, win);
  if (this->RadianceFBO)
  {
    this->RadianceFBO->ReleaseGraphicsResources(win);
    this->RadianceFBO->Delete();
    this->RadianceFBO = nullptr;
  }
  if (this->Radiance)
  {
    this->Radiance->ReleaseGraphicsResources(win);
    this->Radiance->Delete();
    this->Radiance = nullptr;
  }
  if (this->Impl->EmptyVAO)
  {
    glDeleteVertexArrays(1, &this->Impl->EmptyVAO);
    this->Impl->EmptyVAO = 0;
  }
  for (auto& t : this->Impl->Timers)
  {
    if (t.second.Query)
    {
      t.second.Query->ReleaseGraphicsResources();
      delete t.second.Query;
    }
  }
  this->Impl->Timers.clear();
  if (this->Points)
  {
    this->Points->ReleaseGraphicsResources(win);
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Viewport: " << this->ViewportSize[0] << "x" << this->ViewportSize[1] << "\n";
}
