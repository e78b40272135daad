#include "vtkPointGIDirectLightingPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_direct_fs.h"
#include "pointgi_fullscreen_vs.h"

#include <cmath>

vtkStandardNewMacro(vtkPointGIDirectLightingPass);

//------------------------------------------------------------------------------
void vtkPointGIDirectLightingPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int w = r->ViewportSize[0];
  const int h = r->ViewportSize[1];
  r->EnsureRadiance(w, h);

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  r->RadianceFBO->Bind();
  r->RadianceFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, w, h);

  if (!r->GetFrame().Direct)
  {
    // Indirect light only: the radiance starts at zero.
    vtkOpenGLState::ScopedglClearColor ccSaver(ostate);
    ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    r->EndStage(this->GetStageName());
    return;
  }
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_direct_fs);
  if (p)
  {
    vtkPointGIFrameResources::GBuffer& cam = r->CameraGBuffer;
    cam.Albedo->Activate();
    cam.Normal->Activate();
    cam.Position->Activate();
    p->SetUniformi("uAlbedo", cam.Albedo->GetTextureUnit());
    p->SetUniformi("uNormal", cam.Normal->GetTextureUnit());
    p->SetUniformi("uPosition", cam.Position->GetTextureUnit());
    p->SetUniform3f("uEye", r->Camera.Eye);
    p->SetUniform3f("uViewDir", r->Camera.ViewDirection);
    p->SetUniformi("uOrtho", r->Camera.Orthographic);
    const bool sky = r->GetFrame().Sky && cam.Sky;
    if (sky)
    {
      cam.Sky->Activate();
      p->SetUniformi("uSkyIrradiance", cam.Sky->GetTextureUnit());
    }
    // One pass per light view (six per point light), each with its own shadow
    // map; the views after the first add to the radiance (the alpha, coverage,
    // stays 1). The sky comes with the first.
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglBlendFuncSeparate bfSaver(ostate);
    const int views = std::max(1, r->GetNumberOfLights());
    for (int k = 0; k < views; ++k)
    {
      r->SelectLight(k);
      if (k == 1)
      {
        ostate->vtkglEnable(GL_BLEND);
        ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
      }
      vtkTextureObject* shadowMap = r->SetShadowUniforms(p);
      r->LightSource.SetUniforms(p);
      p->SetUniformi("uShadows", (r->GetFrame().Shadows && shadowMap) ? 1 : 0);
      p->SetUniformi("uSky", (sky && k == 0) ? 1 : 0);
      r->DrawFullScreen();
      if (shadowMap)
      {
        shadowMap->Deactivate();
      }
    }
    r->SelectLight(0);
    if (sky)
    {
      cam.Sky->Deactivate();
    }
    cam.Position->Deactivate();
    cam.Normal->Deactivate();
    cam.Albedo->Deactivate();
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIDirectLightingPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // Direct light from every light view (with its shadow map) and the sky, into the radiance.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("camera-gbuffer");
  b.Read("view");
  b.ReadAll("light-gbuffer/");
  b.Read("sky-irradiance");
  b.Settings(PGI_SHADING);
  b.Key(f.Direct ? 1.0 : 0.0);
  b.Key(f.Shadows ? 1.0 : 0.0);
  b.Key(f.Sky ? 1.0 : 0.0);
  b.Key(f.ShadowBias);
  b.Write("radiance",
    { static_cast<double>(this->Resources->ViewportSize[0]),
      static_cast<double>(this->Resources->ViewportSize[1]) });
}
