#include "vtkPointGIComposePass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkPointGIFaults.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

#include "pointgi_compose_fs.h"
#include "pointgi_exposure_cs.h"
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

  this->LastReduceBytes = 0.0;
  double exposure = r->GetFrame().Exposure;
  if (!(exposure > 0.0))
  {
    // A tiled render (a screenshot larger than the window: VTK's tile scale) shows
    // the whole image one tile at a time: every tile takes the exposure of the last
    // whole frame (or of the first tile), so that the tiles match.
    int tileScale[2] = { 1, 1 };
    r->Context->GetTileScale(tileScale);
    const bool tiled = tileScale[0] > 1 || tileScale[1] > 1;
    if (tiled && this->HaveAutomaticExposure)
    {
      exposure = this->LastAutomaticExposure;
    }
    else
    {
      exposure = this->ComputeAutomaticExposure();
      exposure = vtkPointGIFaultActive("auto-exposure") ? 1.0 : exposure; // planted fault
      this->LastAutomaticExposure = exposure;
      this->HaveAutomaticExposure = true;
      ostate->vtkglViewport(o[0], o[1], sz[0], sz[1]);
    }
  }
  // PGI_FAULT_EXPOSURE: a planted fault (vtkPointGIFaults.h): the exposure squared.
  this->LastExposure = exposure;
  if (vtkPointGIFaultActive("exposure"))
  {
    exposure *= exposure;
  }

  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_compose_fs);
  vtkTextureObject* radiance = nullptr;
  vtkTextureObject* depth = nullptr;
  const bool accumulated = this->Inputs(radiance, depth);
  if (p && radiance && depth)
  {
    if (accumulated)
    {
      // Edge pixels a part of the frames covered: blended by that fraction.
      ostate->vtkglEnable(GL_BLEND);
      ostate->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE);
    }
    radiance->Activate();
    depth->Activate();
    p->SetUniformi("uAccumulated", accumulated ? 1 : 0);
    p->SetUniformi("uRadiance", radiance->GetTextureUnit());
    p->SetUniformi("uDepth", depth->GetTextureUnit());
    p->SetUniformf("uExposure", static_cast<float>(exposure));
    p->SetUniformi("uToneMapping", r->GetFrame().ToneMapping);
    float origin[2] = { static_cast<float>(o[0]), static_cast<float>(o[1]) };
    p->SetUniform2f("uViewportOrigin", origin);
    r->DrawFullScreen();
    depth->Deactivate();
    radiance->Deactivate();
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
bool vtkPointGIComposePass::Inputs(vtkTextureObject*& radiance, vtkTextureObject*& depth)
{
  vtkPointGIFrameResources* r = this->Resources;
  const vtkPointGIFrameResources::Target& a = r->Accumulation[r->AccumulationCurrent];
  if (r->ComposeAccumulated && a.Textures.size() == 2)
  {
    radiance = a.Textures[0];
    depth = a.Textures[1];
    return true;
  }
  radiance = r->Radiance;
  depth = r->CameraGBuffer.Depth;
  return false;
}

//------------------------------------------------------------------------------
double vtkPointGIComposePass::ComputeAutomaticExposure()
{
  vtkPointGIFrameResources* r = this->Resources;
  vtkTextureObject* radiance = nullptr;
  vtkTextureObject* depth = nullptr;
  const bool accumulated = this->Inputs(radiance, depth);
  if (!radiance || !depth)
  {
    return 1.0;
  }
  r->BeginStage("exposure");
  this->LastReduceBytes = 0.0;
  const GLuint prog = r->ReadyComputeProgram(pointgi_exposure_cs, nullptr);
  double exposure = 1.0;
  if (prog)
  {
    unsigned int zero[256] = { 0 };
    if (!this->HistogramBuffer)
    {
      glGenBuffers(1, &this->HistogramBuffer);
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->HistogramBuffer);
      glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(zero), zero, GL_DYNAMIC_READ);
    }
    else
    {
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->HistogramBuffer);
      glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), zero);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, this->HistogramBuffer);
    radiance->Activate();
    depth->Activate();
    glUniform1i(glGetUniformLocation(prog, "uRadiance"), radiance->GetTextureUnit());
    glUniform1i(glGetUniformLocation(prog, "uDepth"), depth->GetTextureUnit());
    glUniform1i(glGetUniformLocation(prog, "uAccumulated"), accumulated ? 1 : 0);
    // Several ranks, the filter's inputs composited: this rank's nearest pixels only.
    vtkTextureObject* nearest = !accumulated ? r->CompositedDepth : nullptr;
    if (nearest)
    {
      nearest->Activate();
      glUniform1i(glGetUniformLocation(prog, "uNearest"), nearest->GetTextureUnit());
    }
    glUniform1i(glGetUniformLocation(prog, "uUseNearest"), nearest ? 1 : 0);
    const int* sz = r->ViewportSize;
    glUniform2i(glGetUniformLocation(prog, "uSize"), sz[0], sz[1]);
    glMemoryBarrier(GL_ALL_BARRIER_BITS); // the radiance and depth just written
    glDispatchCompute(static_cast<GLuint>((sz[0] + 15) / 16), static_cast<GLuint>((sz[1] + 15) / 16), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    unsigned int bins[256] = { 0 };
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->HistogramBuffer);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(bins), bins);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glUseProgram(0);
    if (nearest)
    {
      nearest->Deactivate();
    }
    depth->Deactivate();
    radiance->Deactivate();
    if (r->Points && r->Points->IsDistributed())
    {
      // Distributed: the histogram of every rank's pixels, so that all ranks tone-map
      // with one exposure (2 KB per frame; a fixed exposure needs none).
      double local[256], global[256];
      std::copy(bins, bins + 256, local);
      r->Points->GetController()->AllReduce(local, global, 256, vtkCommunicator::SUM_OP);
      this->LastReduceBytes = sizeof(local);
      for (int b = 0; b < 256; ++b)
      {
        bins[b] = static_cast<unsigned int>(std::min(global[b], 4.0e9));
      }
    }
    exposure = ExposureFromHistogram(bins);
  }
  r->EndStage("exposure");
  return exposure;
}

//------------------------------------------------------------------------------
double vtkPointGIComposePass::ExposureFromHistogram(const unsigned int bins[256])
{
  double lit = 0.0;
  for (int b = 1; b < 256; ++b)
  {
    lit += bins[b];
  }
  if (!(lit > 0.0))
  {
    return 1.0;
  }
  // The log-average of the lit pixels between their 5th and 98th percentiles.
  const double lo = 0.05 * lit, hi = 0.98 * lit;
  double below = 0.0, sum = 0.0, weight = 0.0;
  for (int b = 1; b < 256; ++b)
  {
    const double n = bins[b];
    const double take = std::max(0.0, std::min(below + n, hi) - std::max(below, lo));
    below += n;
    if (take > 0.0)
    {
      const double log2Y = (b - 0.5) / 6.0 - 20.0; // the bin's centre
      sum += take * log2Y;
      weight += take;
    }
  }
  if (!(weight > 0.0))
  {
    return 1.0;
  }
  const double average = std::exp2(sum / weight);
  return std::max(std::exp2(-20.0), std::min(std::exp2(20.0), ExposureKey / average));
}

//------------------------------------------------------------------------------
void vtkPointGIComposePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->HaveAutomaticExposure = false;
  if (this->HistogramBuffer)
  {
    glDeleteBuffers(1, &this->HistogramBuffer);
    this->HistogramBuffer = 0;
  }
  this->Superclass::ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPointGIComposePass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The displayed image: exposure, tone mapping, depth for the other props.
  b.Read("radiance");
  b.Read("accumulation");
  b.Read("camera-gbuffer");
  b.Settings(PGI_DISPLAY);
  b.Write("display");
}
