#include "vtkPointGIVPLSeedingPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_vpl_outputs.h"
#include "pointgi_vpl_seed_fs.h"

vtkStandardNewMacro(vtkPointGIVPLSeedingPass);

//------------------------------------------------------------------------------
void vtkPointGIVPLSeedingPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int n = r->GetFrame().NumberOfVPLs;
  r->EnsureTarget(
    r->VPLs, n, 1, vtkPointGIFrameResources::NumberOfVPLTextures, GL_RGBA32F, false);
  vtkPointGIFrameResources::GBuffer& light = r->LightGBuffer;

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  r->BindTarget(r->VPLs);
  vtkShaderProgram* p = r->ReadyProgram(
    pointgi_fullscreen_vs, pointgi_vpl_seed_fs, nullptr, pointgi_vpl_outputs);
  if (p && light.Importance)
  {
    int levels = 0;
    while ((1 << levels) < light.Size[0])
    {
      ++levels;
    }
    light.Importance->Activate();
    light.Albedo->Activate();
    light.Normal->Activate();
    light.Position->Activate();
    p->SetUniformi("uImportance", light.Importance->GetTextureUnit());
    p->SetUniformi("uLightAlbedo", light.Albedo->GetTextureUnit());
    p->SetUniformi("uLightNormal", light.Normal->GetTextureUnit());
    p->SetUniformi("uLightPosition", light.Position->GetTextureUnit());
    p->SetUniformi("uLevels", levels);
    p->SetUniformi("uNumberOfVPLs", n);
    r->LightSource.SetUniforms(p);
    r->DrawFullScreen();
    r->VertexFetchBarrier(); // the ISM stage reads the VPLs in its vertex shader
    light.Position->Deactivate();
    light.Normal->Deactivate();
    light.Albedo->Deactivate();
    light.Importance->Deactivate();
  }
  r->EndStage(this->GetStageName());
}
