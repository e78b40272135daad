#include "vtkPointGIIndirectShadingPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_indirect_fs.h"
#include "pointgi_vpl_pack_fs.h"

#include <vector>

vtkStandardNewMacro(vtkPointGIIndirectShadingPass);

//------------------------------------------------------------------------------
namespace
{
// Diffuse frames: pack the shading set into r->PackedVPLs, two texels per VPL
// (Shaders/pointgi_vpl_pack_fs.glsl). False when it cannot (the caller then
// reads the set itself).
bool PackVPLs(vtkPointGIFrameResources* r, vtkPointGIFrameResources::Target& vpls)
{
  if (vpls.Textures.size() != vtkPointGIFrameResources::NumberOfVPLTextures || vpls.Size[0] <= 0)
  {
    return false;
  }
  r->EnsureTarget(r->PackedVPLs, vpls.Size[0], 2, 1, GL_RGBA32F, false);
  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglDisable(GL_BLEND);
  r->BindTarget(r->PackedVPLs);
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_vpl_pack_fs);
  if (!p)
  {
    return false;
  }
  const char* names[4] = { "uVPLPosition", "uVPLNormal", "uVPLAlbedo", "uVPLFlux" };
  for (int i = 0; i < 4; ++i)
  {
    vpls.Textures[i]->Activate();
    p->SetUniformi(names[i], vpls.Textures[i]->GetTextureUnit());
  }
  r->DrawFullScreen();
  for (int i = 0; i < 4; ++i)
  {
    vpls.Textures[i]->Deactivate();
  }
  return true;
}
}

//------------------------------------------------------------------------------
void vtkPointGIIndirectShadingPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
  if (!this->Accumulate)
  {
    r->EnsureTarget(r->Indirect, w, h, 1, GL_RGBA32F, false);
  }

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  if (this->Accumulate)
  {
    // a later bounce adds its light to what the earlier ones left
    ostate->vtkglEnable(GL_BLEND);
    // rgb adds up; alpha (the pixel's depth, Shaders/pointgi_indirect_fs.glsl) is kept
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ZERO);
  }
  else
  {
    ostate->vtkglDisable(GL_BLEND);
  }
  vtkPointGIFrameResources::Target& vpls = r->ShadingVPLs ? *r->ShadingVPLs : r->VPLs;
  // Diffuse frames read each VPL packed into two texels (five otherwise).
  const bool packed = r->GetFrame().DiffuseOnly && PackVPLs(r, vpls);
  r->BindTarget(r->Indirect);
  vtkShaderProgram* p = r->ReadyProgram(
    pointgi_fullscreen_vs, pointgi_indirect_fs, packed ? "#define PGI_PACKED_VPLS\n" : nullptr);
  vtkTextureObject* ism = p ? r->SetISMUniforms(p) : nullptr;
  if (p && ism && vpls.Textures.size() == vtkPointGIFrameResources::NumberOfVPLTextures)
  {
    vtkPointGIFrameResources::GBuffer& cam = r->CameraGBuffer;
    std::vector<std::pair<const char*, vtkTextureObject*>> textures = { { "uAlbedo", cam.Albedo },
      { "uNormal", cam.Normal }, { "uPosition", cam.Position },
      { "uVPLPosition", vpls.Textures[0] }, { "uVPLNormal", vpls.Textures[1] },
      { "uVPLAlbedo", vpls.Textures[2] }, { "uVPLFlux", vpls.Textures[3] },
      { "uVPLIncident", vpls.Textures[4] } };
    if (packed)
    {
      textures.emplace_back("uVPLPacked", r->PackedVPLs.Textures[0]);
    }
    for (auto& t : textures)
    {
      t.second->Activate();
      p->SetUniformi(t.first, t.second->GetTextureUnit());
    }
    const double spacing = r->GetFrame().MeanSpacing;
    const double dmin = r->GetFrame().GeometryClamp * spacing;
    p->SetUniformi("uNumberOfVPLs", r->GetFrame().NumberOfVPLs);
    p->SetUniformi("uInterleave", r->GetFrame().Interleave);
    {
      const int K = std::max(1, r->GetFrame().Interleave * r->GetFrame().Interleave);
      p->SetUniformi("uInterleaveShift", r->GetFrame().SampleIndex % K);
    }
    p->SetUniformi("uVisibility", r->GetFrame().IndirectVisibility ? 1 : 0);
    p->SetUniformf("uMinDistance2", static_cast<float>(dmin * dmin));
    p->SetUniform3f("uEye", r->Camera.Eye);
    p->SetUniform3f("uViewDir", r->Camera.ViewDirection);
    p->SetUniformi("uOrtho", r->Camera.Orthographic);
    // Indirect-light cache (vtkPointGIIndirectCachePass): shade only what the
    // filter windows of uncached points' pixels read.
    vtkTextureObject* need = (r->GetFrame().IndirectCacheMode == 2 && !r->IndirectNeed.Textures.empty())
      ? r->IndirectNeed.Textures[0]
      : nullptr;
    p->SetUniformi("uCacheMask", need ? 1 : 0);
    p->SetUniformi("uFilterWindow", (r->GetFrame().Filter && r->GetFrame().Interleave > 1) ? r->GetFrame().Interleave : 1);
    if (need)
    {
      need->Activate();
      p->SetUniformi("uNeed", need->GetTextureUnit());
    }
    else
    {
      p->SetUniformi("uNeed", r->CameraGBuffer.Albedo->GetTextureUnit()); // unused
    }
    r->DrawFullScreen();
    if (need)
    {
      need->Deactivate();
    }
    for (auto& t : textures)
    {
      t.second->Deactivate();
    }
  }
  if (ism)
  {
    ism->Deactivate();
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIIndirectShadingPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // Indirect light at each (interleaved) pixel from every shading VPL set, with ISM visibility.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("camera-gbuffer");
  b.Read("view");
  b.Read("vpl-sets");
  b.Read("ism-atlases");
  b.Read("indirect-need");
  b.Read("indirect-cache");
  b.Settings(PGI_INDIRECT | PGI_SHADING);
  b.Key(f.DiffuseOnly ? 1.0 : 0.0);
  b.Key(f.GeometryClamp);
  b.Key(f.IndirectVisibility ? 1.0 : 0.0);
  b.Key(f.Interleave);
  b.Key(f.MeanSpacing);
  b.Key(f.NumberOfVPLs);
  b.Sample(f.SampleIndex);
  b.Write("indirect",
    { static_cast<double>(this->Resources->ViewportSize[0]),
      static_cast<double>(this->Resources->ViewportSize[1]) });
}
