#include "vtkPointGIPullPushPass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_pullpush_fs.h"

vtkStandardNewMacro(vtkPointGIPullPushPass);

//------------------------------------------------------------------------------
void vtkPointGIPullPushPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  // Levels below one texel per tile would mix the maps of neighbouring VPLs.
  int iterations = r->GetFrame().PullPushIterations;
  while (iterations > 0 && (r->ISMLayout.TileResolution >> iterations) < 1)
  {
    --iterations;
  }
  r->ISMLayout.FilledLevels = r->ISMLevels.empty() ? 0 : iterations;
  if (iterations == 0 || r->ISMLevels.empty())
  {
    for (auto& t : r->ISMFilled)
    {
      r->ReleaseTarget(t, r->Context);
    }
    r->ISMFilled.clear();
    return;
  }
  r->BeginStage(this->GetStageName());
  const int atlas = r->ISMLevels[0].Size[0];
  r->ISMLevels.resize(iterations + 1);
  r->ISMFilled.resize(iterations);
  for (int k = 1; k <= iterations; ++k)
  {
    r->EnsureTarget(r->ISMLevels[k], atlas >> k, atlas >> k, 1, GL_R32F, false);
  }
  for (int k = 0; k < iterations; ++k)
  {
    r->EnsureTarget(r->ISMFilled[k], atlas >> k, atlas >> k, 1, GL_R32F, false);
  }

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  vtkShaderProgram* p = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_pullpush_fs);
  if (p)
  {
    // pull
    p->SetUniformi("uMode", 0);
    for (int k = 1; k <= iterations; ++k)
    {
      r->BindTarget(r->ISMLevels[k]);
      vtkTextureObject* fine = r->ISMLevels[k - 1].Textures[0];
      fine->Activate();
      p->SetUniformi("uFine", fine->GetTextureUnit());
      p->SetUniformi("uCoarse", fine->GetTextureUnit());
      r->DrawFullScreen();
      fine->Deactivate();
    }
    // push
    p->SetUniformi("uMode", 1);
    for (int k = iterations; k >= 1; --k)
    {
      r->BindTarget(r->ISMFilled[k - 1]);
      vtkTextureObject* fine = r->ISMLevels[k - 1].Textures[0];
      vtkTextureObject* coarse =
        (k == iterations) ? r->ISMLevels[k].Textures[0] : r->ISMFilled[k].Textures[0];
      fine->Activate();
      coarse->Activate();
      p->SetUniformi("uFine", fine->GetTextureUnit());
      p->SetUniformi("uCoarse", coarse->GetTextureUnit());
      r->DrawFullScreen();
      coarse->Deactivate();
      fine->Deactivate();
    }
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIPullPushPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The ISM atlas with its holes filled (levels as ISMLayout.FilledLevels records).
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("ism-levels");
  b.Key(f.PullPushIterations);
  b.Write("ism-filled");
}
