#include "vtkPointGIISMPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_ism_cs.h"
#include "pointgi_ism_fs.h"
#include "pointgi_ism_splat.h"
#include "pointgi_ism_vs.h"

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>
#include <cstdlib>
#include <cstring>

vtkStandardNewMacro(vtkPointGIISMPass);

namespace
{
// Which VPL's map point i goes to: (i + offset) mod N. Progressive frame s deals the
// points anew (each map gets another subset), so the ISMs' imperfections average out.
int OwnerOffset(int sample, int n)
{
  return n > 0 ? static_cast<int>((static_cast<long long>(sample) * 7877) % n) : 0;
}

// The atlas rectangles (texels: x, y, width, height) of the tiles of slots
// first .. first + count - 1, row-major with `perRow` tiles of side `res` a row.
std::vector<std::array<int, 4>> TileRects(int first, int count, int perRow, int res)
{
  std::vector<std::array<int, 4>> rects;
  int j = first;
  const int end = first + count;
  while (j < end)
  {
    const int row = j / perRow;
    const int col = j % perRow;
    const int run = std::min(end - j, perRow - col);
    rects.push_back({ col * res, row * res, run * res, res });
    j += run;
  }
  return rects;
}
}

//------------------------------------------------------------------------------
vtkPointGIISMPass::vtkPointGIISMPass()
{
  const char* env = std::getenv("POINTGI_ISM_SPLATTING");
  if (env && std::strcmp(env, "compute") == 0)
  {
    this->SplatMode = SPLAT_COMPUTE;
  }
  else if (env && std::strcmp(env, "raster") == 0)
  {
    this->SplatMode = SPLAT_RASTER;
  }
}

//------------------------------------------------------------------------------
bool vtkPointGIISMPass::SplatCompute(
  int tiles, int res, int atlas, double maxDistance, const vtkPointGIFrameResources::SlotRange& range)
{
  vtkPointGIFrameResources* r = this->Resources;
  const GLuint prog = r->ReadyComputeProgram(pointgi_ism_cs, pointgi_ism_splat);
  if (!prog)
  {
    return false;
  }
  auto loc = [prog](const char* name) { return glGetUniformLocation(prog, name); };
  const int n = r->GetFrame().NumberOfVPLs;
  const vtkIdType count = r->Points->GetNumberOfPoints();
  const int stride = std::max(1, r->GetFrame().LightSideStride);
  const vtkIdType invocations = (count + stride - 1) / stride;
  vtkTextureObject* vpos = r->VPLs.Textures[0];
  vtkTextureObject* vnrm = r->VPLs.Textures[1];
  vpos->Activate();
  vnrm->Activate();
  glUniform1i(loc("uVPLPosition"), vpos->GetTextureUnit());
  glUniform1i(loc("uVPLNormal"), vnrm->GetTextureUnit());
  glUniform1i(loc("uNumberOfVPLs"), n);
  glUniform1i(loc("uOffset"), OwnerOffset(r->GetFrame().SampleIndex, n));
  glUniform1i(loc("uStride"), stride);
  glUniform1i(loc("uCount"), static_cast<GLint>(invocations));
  glUniform1i(loc("uRangeFirst"), range.First);
  glUniform1i(loc("uRangeCount"), range.Count);
  glUniform1i(loc("uTilesPerRow"), tiles);
  glUniform1f(loc("uTileResolution"), static_cast<float>(res));
  glUniform1f(loc("uAtlasResolution"), static_cast<float>(atlas));
  glUniform1f(loc("uMaxDistance"), static_cast<float>(maxDistance));
  glUniform1f(loc("uMaxPointSize"), static_cast<float>(std::max(2, res / 16)));
  // The R32F atlas as 32-bit unsigned integers (same size class: the GL allows it).
  vtkTextureObject* atlasTex = r->ISMLevels[0].Textures[0];
  glBindImageTexture(0, atlasTex->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  r->Points->Bind();
  // llvmpipe defers clears and draws to its binner but runs a dispatch at once:
  // without this barrier (which makes it finish) the atlas clear above, or the
  // previous bounce's pull-push reads, land after the splats.
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  // 64 invocations per group, at most 65535 groups per dimension (the shader
  // linearises x and y).
  auto dispatch = [](vtkIdType invocationCount) {
    const vtkIdType groups = std::max<vtkIdType>(1, (invocationCount + 63) / 64);
    const GLuint gx = static_cast<GLuint>(std::min<vtkIdType>(groups, 65535));
    const GLuint gy = static_cast<GLuint>((groups + gx - 1) / gx);
    glDispatchCompute(gx, gy, 1);
  };
  glUniform1i(loc("uMode"), 0);
  dispatch(vtkPointGIFrameResources::SlotRangeInvocations(range, invocations, n));
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  // Decode in place: the rows of the range's tiles (every row for the whole set).
  int firstRow = 0, rows = atlas;
  if (range.Count > 0)
  {
    firstRow = (range.First / tiles) * res;
    rows = std::min(atlas - firstRow, ((range.First + range.Count - 1) / tiles + 1) * res - firstRow);
  }
  glUniform1i(loc("uMode"), 1);
  glUniform1i(loc("uDecodeFirstRow"), firstRow);
  dispatch(static_cast<vtkIdType>(atlas) * rows);
  // Pull-push samples the atlas; tests read it back.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
    GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glUseProgram(0);
  vnrm->Deactivate();
  vpos->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIISMPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int n = r->GetFrame().NumberOfVPLs;
  const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  // The tile as vtkPointGIPass::GetEffectiveISMResolution gives it (already
  // within the 8192-texel atlas limit); this stage only reads it.
  const int res = r->GetFrame().ISMResolution;
  r->ISMLayout.TilesPerRow = tiles;
  r->ISMLayout.TileResolution = res;
  const int atlas = tiles * res;
  if (r->ISMLevels.empty())
  {
    r->ISMLevels.resize(1);
  }
  r->EnsureTarget(r->ISMLevels[0], atlas, atlas, 1, GL_R32F, true);

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LESS);
  ostate->vtkglDepthMask(GL_TRUE);
  // A partial update (vtkPointGIFrameResources::Partial): the kept, filled atlas, and
  // only its ranges' tiles cleared and splatted anew. Pull-push fills an atlas again
  // exactly as it filled it (its filled texels are negative, and read as empty), so the
  // kept tiles come out as they were.
  const vtkPointGIFrameResources::PartialUpdate& partial = r->Partial;
  const bool part = partial.Active && partial.BaseISM && partial.BaseISM->Textures.size() == 1 &&
    partial.BaseISM->Size[0] == atlas && partial.BaseISM->Size[1] == atlas;
  std::vector<vtkPointGIFrameResources::SlotRange> ranges(1);
  if (part)
  {
    ranges = partial.Ranges;
    glCopyImageSubData(partial.BaseISM->Textures[0]->GetHandle(), GL_TEXTURE_2D, 0, 0, 0, 0,
      r->ISMLevels[0].Textures[0]->GetHandle(), GL_TEXTURE_2D, 0, 0, 0, 0, atlas, atlas, 1);
  }
  r->BindTarget(r->ISMLevels[0]);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClearDepth(1.0);
  if (!part)
  {
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  else
  {
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    for (const auto& range : ranges)
    {
      for (const auto& rect : TileRects(range.First, range.Count, tiles, res))
      {
        ostate->vtkglScissor(rect[0], rect[1], rect[2], rect[3]);
        ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      }
    }
  }

  vtkIdType count = r->Points ? r->Points->GetNumberOfPoints() : 0;
  double diag = 0.0;
  if (count > 0)
  {
    const double* b = r->Points->GetBounds();
    diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  }
  bool compute = this->SplatMode == SPLAT_COMPUTE;
  if (this->SplatMode == SPLAT_AUTOMATIC && count > 0)
  {
    // Points per VPL map against the tile's texels (see the class comment).
    const double stride = std::max(1, r->GetFrame().LightSideStride);
    const double perMap = std::ceil(count / stride) / std::max(1, n);
    compute = perMap >= 0.25 * res * res;
  }
  this->LastUsedCompute = false;
  if (count > 0 && compute)
  {
    bool done = true;
    for (const auto& range : ranges)
    {
      done = done && this->SplatCompute(tiles, res, atlas, 1.01 * diag + 1e-6, range);
    }
    if (done)
    {
      this->LastUsedCompute = true;
      // Which path ran, for tests (GetStageRuns(): "ism-compute" against "ism").
      r->StageRuns["ism-compute"]++;
      count = 0; // done
    }
  }
  vtkShaderProgram* p = count > 0 ? r->ReadyProgram(pointgi_ism_vs, pointgi_ism_fs, pointgi_ism_splat) : nullptr;
  if (p && count > 0)
  {
    vtkTextureObject* vpos = r->VPLs.Textures[0];
    vtkTextureObject* vnrm = r->VPLs.Textures[1];
    vpos->Activate();
    vnrm->Activate();
    p->SetUniformi("uVPLPosition", vpos->GetTextureUnit());
    p->SetUniformi("uVPLNormal", vnrm->GetTextureUnit());
    p->SetUniformi("uNumberOfVPLs", n);
    p->SetUniformi("uOffset", OwnerOffset(r->GetFrame().SampleIndex, n));
    const int stride = std::max(1, r->GetFrame().LightSideStride);
    p->SetUniformi("uStride", stride);
    p->SetUniformi("uTilesPerRow", tiles);
    p->SetUniformf("uTileResolution", static_cast<float>(res));
    p->SetUniformf("uAtlasResolution", static_cast<float>(atlas));
    p->SetUniformf("uMaxDistance", static_cast<float>(1.01 * diag + 1e-6));
    p->SetUniformf("uMaxPointSize", static_cast<float>(std::max(2, res / 16)));
    const vtkIdType subset = (count + stride - 1) / stride;
    p->SetUniformi("uCount", static_cast<int>(subset));
    glEnable(GL_PROGRAM_POINT_SIZE);
    r->Points->Bind();
    for (const auto& range : ranges)
    {
      p->SetUniformi("uRangeFirst", range.First);
      p->SetUniformi("uRangeCount", range.Count);
      r->DrawPoints(vtkPointGIFrameResources::SlotRangeInvocations(range, subset, n));
    }
    glDisable(GL_PROGRAM_POINT_SIZE);
    vnrm->Deactivate();
    vpos->Deactivate();
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIISMPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The ISM atlas of the current set: its descriptor holds the tile (the effective ISM
  // resolution, clamped to the atlas), so whoever reads it reads it with its own layout.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("vpl-set");
  b.Read("points");
  b.Key(f.LightSideStride);
  b.Key(f.MeanSpacing);
  b.Key(f.ISMBias);
  b.Sample(f.SampleIndex);
  const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(f.NumberOfVPLs))));
  b.Write("ism-levels", { static_cast<double>(tiles), static_cast<double>(f.ISMResolution) });
}
