#include "vtkPointGIISMPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_ism_fs.h"
#include "pointgi_ism_vs.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPointGIISMPass);

//------------------------------------------------------------------------------
void vtkPointGIISMPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int n = r->Frame.NumberOfVPLs;
  const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  int res = r->Frame.ISMResolution;
  while (tiles * res > 8192 && res > 8)
  {
    res /= 2; // keep the atlas within 8192^2
  }
  r->Frame.ISMResolution = res;
  r->ISMTilesPerRow = tiles;
  const int atlas = tiles * res;
  if (r->ISMLevels.empty())
  {
    r->ISMLevels.resize(1);
  }
  r->EnsureTarget(r->ISMLevels[0], atlas, atlas, 1, GL_R32F, true);

  vtkOpenGLState* ostate = r->Context->GetState();
  ostate->PushFramebufferBindings();
  vtkOpenGLState::ScopedglViewport vsaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask dmSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc dfSaver(ostate);
  vtkOpenGLState::ScopedglClearColor ccSaver(ostate);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LESS);
  ostate->vtkglDepthMask(GL_TRUE);
  r->BindTarget(r->ISMLevels[0]);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  vtkShaderProgram* p = r->ReadyProgram(pointgi_ism_vs, pointgi_ism_fs);
  vtkIdType count = r->Points ? r->Points->GetNumberOfPoints() : 0;
  if (p && count > 0)
  {
    const double* b = r->Points->GetBounds();
    const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
    vtkTextureObject* vpos = r->VPLs.Textures[0];
    vtkTextureObject* vnrm = r->VPLs.Textures[1];
    vpos->Activate();
    vnrm->Activate();
    p->SetUniformi("uVPLPosition", vpos->GetTextureUnit());
    p->SetUniformi("uVPLNormal", vnrm->GetTextureUnit());
    p->SetUniformi("uNumberOfVPLs", n);
    p->SetUniformi("uOffset", 0);
    const int stride = std::max(1, r->Frame.LightSideStride);
    p->SetUniformi("uStride", stride);
    p->SetUniformi("uTilesPerRow", tiles);
    p->SetUniformf("uTileResolution", static_cast<float>(res));
    p->SetUniformf("uAtlasResolution", static_cast<float>(atlas));
    p->SetUniformf("uMaxDistance", static_cast<float>(1.01 * diag + 1e-6));
    p->SetUniformf("uMaxPointSize", static_cast<float>(std::max(2, res / 16)));
    glEnable(GL_PROGRAM_POINT_SIZE);
    r->Points->Bind();
    r->DrawPoints((count + stride - 1) / stride);
    glDisable(GL_PROGRAM_POINT_SIZE);
    vnrm->Deactivate();
    vpos->Deactivate();
  }
  ostate->PopFramebufferBindings();
  r->EndStage(this->GetStageName());
}
