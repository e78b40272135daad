#include "vtkPointGIIndirectCachePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_indirect_cache.h"
#include "pointgi_indirect_cache_mask_fs.h"
#include "pointgi_indirect_cache_spread_cs.h"
#include "pointgi_indirect_cache_display_fs.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkPointGIFilterPass.h"
#include "vtkPointGIPointBuffer.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkPointGIIndirectCachePass);

//------------------------------------------------------------------------------
void vtkPointGIIndirectCachePass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  vtkPointGIFrameResources::GBuffer& cam = r->CameraGBuffer;
  if (!cam.Ids || !cam.IdsValid)
  {
    return;
  }
  r->BeginStage(this->GetStageName());
  const int S = std::max(1, r->GetFrame().Interleave);
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
  r->EnsureTarget(r->IndirectNeed, (w + S - 1) / S, (h + S - 1) / S, 1, GL_R32F, false);
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglDisable(GL_BLEND);
  r->BindTarget(r->IndirectNeed);
  vtkShaderProgram* p =
    r->ReadyProgram(pointgi_fullscreen_vs, pointgi_indirect_cache_mask_fs, nullptr, pointgi_indirect_cache);
  if (p)
  {
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT); // the previous frame's filter wrote the cache
    cam.Ids->Activate();
    p->SetUniformi("uIds", cam.Ids->GetTextureUnit());
    p->SetUniformi("uInterleave", S);
    const int size[2] = { w, h };
    p->SetUniform2i("uImageSize", size);
    // Several ranks (the depth composited by vtkPointGIFilterPass::BeginFrame): only the
    // pixels where this rank's point is the nearest, then the blocks any rank needs.
    vtkTextureObject* nearest = r->CompositedDepth;
    if (nearest)
    {
      cam.Depth->Activate();
      nearest->Activate();
      p->SetUniformi("uDepth", cam.Depth->GetTextureUnit());
      p->SetUniformi("uNearest", nearest->GetTextureUnit());
    }
    p->SetUniformi("uUseNearest", nearest ? 1 : 0);
    r->BindIndirectCache();
    r->DrawFullScreen();
    if (nearest)
    {
      nearest->Deactivate();
      cam.Depth->Deactivate();
    }
    cam.Ids->Deactivate();
  }
  this->LastReduceBytes = 0.0;
  if (r->CompositedDepth && r->Points && r->Points->IsDistributed() && !r->IndirectNeed.Textures.empty())
  {
    // One process's mask: a block is shaded wherever any rank's nearest pixel needs it.
    vtkTextureObject* need = r->IndirectNeed.Textures[0];
    const int bw = static_cast<int>(need->GetWidth());
    const int bh = static_cast<int>(need->GetHeight());
    std::vector<float> local(static_cast<size_t>(bw) * bh), global(local.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    need->Bind();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, local.data());
    if (r->Points->GetController()->AllReduce(
          local.data(), global.data(), static_cast<vtkIdType>(local.size()), vtkCommunicator::MAX_OP))
    {
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, bw, bh, GL_RED, GL_FLOAT, global.data());
      this->LastReduceBytes = 4.0 * static_cast<double>(local.size());
    }
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIIndirectCachePass::Spread()
{
  vtkPointGIFrameResources* r = this->Resources;
  vtkPointGIFrameResources::GBuffer& cam = r->CameraGBuffer;
  const vtkIdType count = r->Points ? r->Points->GetNumberOfPoints() : 0;
  if (!cam.Ids || !cam.IdsValid || count <= 0 || r->FilteredIndirect.Textures.empty())
  {
    return;
  }
  r->BeginStage("indirect-cache-spread");
  const GLuint prog = r->ReadyComputeProgram(pointgi_indirect_cache_spread_cs, pointgi_indirect_cache);
  if (prog)
  {
    auto loc = [prog](const char* name) { return glGetUniformLocation(prog, name); };
    vtkTextureObject* filtered = r->FilteredIndirect.Textures[0];
    // What the filter read: on several ranks the G-buffer composited across them, so a
    // point hidden by another rank's takes no light from that rank's surface.
    vtkTextureObject* position = r->CompositedPosition ? r->CompositedPosition : cam.Position;
    vtkTextureObject* normal = r->CompositedNormal ? r->CompositedNormal : cam.Normal;
    filtered->Activate();
    position->Activate();
    normal->Activate();
    glUniform1i(loc("uFiltered"), filtered->GetTextureUnit());
    glUniform1i(loc("uPosition"), position->GetTextureUnit());
    glUniform1i(loc("uNormal"), normal->GetTextureUnit());
    glUniformMatrix4fv(loc("uWorldToClip"), 1, GL_FALSE, r->Camera.WorldToClip);
    glUniform3fv(loc("uEye"), 1, r->Camera.Eye);
    glUniform3fv(loc("uViewDir"), 1, r->Camera.ViewDirection);
    glUniform1i(loc("uOrtho"), r->Camera.Orthographic);
    glUniform1i(loc("uTwoSided"), r->GetFrame().TwoSided ? 1 : 0);
    glUniform1i(loc("uCount"), static_cast<GLint>(count));
    glUniform1f(loc("uDepthTolerance"), vtkPointGIFilterPass::DepthTolerance);
    glUniform1f(loc("uNormalTolerance"), vtkPointGIFilterPass::NormalTolerance);
    glUniform1f(loc("uIndirectCacheScale"), static_cast<float>(r->GetIndirectCacheScale()));
    r->Points->Bind();
    r->BindIndirectCache();
    glMemoryBarrier(GL_ALL_BARRIER_BITS); // the filter's stores and the G-buffer
    const vtkIdType groups = std::max<vtkIdType>(1, (count + 63) / 64);
    const GLuint gx = static_cast<GLuint>(std::min<vtkIdType>(groups, 65535));
    const GLuint gy = static_cast<GLuint>((groups + gx - 1) / gx);
    glDispatchCompute(gx, gy, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(0);
    normal->Deactivate();
    position->Deactivate();
    filtered->Deactivate();
  }
  r->EndStage("indirect-cache-spread");
}

//------------------------------------------------------------------------------
void vtkPointGIIndirectCachePass::Display()
{
  vtkPointGIFrameResources* r = this->Resources;
  vtkPointGIFrameResources::GBuffer& cam = r->CameraGBuffer;
  if (!cam.Ids || !cam.IdsValid || r->FilteredIndirect.Textures.empty())
  {
    return;
  }
  r->BeginStage("indirect-cache-display");
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFunc(GL_ONE, GL_ONE); // added to the direct light
  r->RadianceFBO->Bind();
  r->RadianceFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, r->ViewportSize[0], r->ViewportSize[1]);
  vtkShaderProgram* p = r->ReadyProgram(
    pointgi_fullscreen_vs, pointgi_indirect_cache_display_fs, nullptr, pointgi_indirect_cache);
  if (p)
  {
    vtkTextureObject* filtered = r->FilteredIndirect.Textures[0];
    filtered->Activate();
    cam.Ids->Activate();
    p->SetUniformi("uFiltered", filtered->GetTextureUnit());
    p->SetUniformi("uIds", cam.Ids->GetTextureUnit());
    p->SetUniformf("uIndirectCacheScale", static_cast<float>(r->GetIndirectCacheScale()));
    r->BindIndirectCache();
    r->DrawFullScreen();
    cam.Ids->Deactivate();
    filtered->Deactivate();
  }
  r->EndStage("indirect-cache-display");
}

//------------------------------------------------------------------------------
void vtkPointGIIndirectCachePass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The block mask of pixels whose points have no cached indirect light; the spread and
  // display refine the per-point cache (its meaning, and so its key, stays).
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("camera-gbuffer");
  b.Read("view");
  b.Read("indirect-cache");
  b.Key(f.Interleave);
  b.Key(f.TwoSided ? 1.0 : 0.0);
  b.Write("indirect-need");
}
