#include "vtkPointGIRedistributionPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIStageState.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_redistribute.h"
#include "pointgi_redistribute_finalize_fs.h"
#include "pointgi_redistribute_fs.h"
#include "pointgi_redistribute_vs.h"
#include "pointgi_vpl_outputs.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPointGIRedistributionPass);

namespace
{
// The uniforms of pgiEvaluate (Shaders/pointgi_redistribute.glsl). Returns the
// textures it activated.
std::vector<vtkTextureObject*> SetCandidateUniforms(
  vtkPointGIFrameResources* r, vtkShaderProgram* p, int bounce, bool carryDirect)
{
  static const char* names[vtkPointGIFrameResources::NumberOfVPLTextures] = { "uVPLPosition",
    "uVPLNormal", "uVPLAlbedo", "uVPLFlux", "uVPLIncident", "uVPLDirect",
    "uVPLDirectIncident" };
  std::vector<vtkTextureObject*> active;
  for (int t = 0; t < vtkPointGIFrameResources::NumberOfVPLTextures; ++t)
  {
    vtkTextureObject* tex = r->VPLs.Textures[t];
    tex->Activate();
    p->SetUniformi(names[t], tex->GetTextureUnit());
    active.push_back(tex);
  }
  if (vtkTextureObject* ism = r->SetISMUniforms(p))
  {
    active.push_back(ism);
  }
  if (vtkTextureObject* sm = r->SetShadowUniforms(p))
  {
    active.push_back(sm);
  }
  const int n = r->GetFrame().NumberOfVPLs;
  const double dmin = r->GetFrame().GeometryClamp * r->GetFrame().MeanSpacing;
  p->SetUniformi("uNumberOfVPLs", n);
  // A different dealing each bounce decorrelates a VPL's subset from its ISM's.
  // Progressive frame s: another dealing and another hash (a new VPL set per bounce).
  const long long s = r->GetFrame().SampleIndex;
  p->SetUniformi("uOffset", static_cast<int>((bounce * 7919 + s * 104729) % n));
  p->SetUniformi("uBounce", static_cast<int>(bounce + 16 * s));
  p->SetUniformi("uStride", std::max(1, r->GetFrame().LightSideStride));
  p->SetUniformi("uCarryDirect", carryDirect ? 1 : 0);
  p->SetUniformi("uVisibility", r->GetFrame().IndirectVisibility ? 1 : 0);
  p->SetUniformf("uMinDistance2", static_cast<float>(dmin * dmin));
  p->SetUniformi("uShadows", r->GetFrame().Shadows ? 1 : 0);
  r->LightSource.SetUniforms(p);
  return active;
}

// Points drawn: the light-side subset.
vtkIdType Subset(vtkPointGIFrameResources* r)
{
  const vtkIdType stride = std::max(1, r->GetFrame().LightSideStride);
  return (r->Points->GetNumberOfPoints() + stride - 1) / stride;
}

void Deactivate(std::vector<vtkTextureObject*>& textures)
{
  for (vtkTextureObject* t : textures)
  {
    t->Deactivate();
  }
  textures.clear();
}
}

//------------------------------------------------------------------------------
void vtkPointGIRedistributionPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  const int n = r->GetFrame().NumberOfVPLs;
  if (!r->Points || r->Points->GetNumberOfPoints() <= 0 ||
    static_cast<int>(r->VPLs.Textures.size()) != vtkPointGIFrameResources::NumberOfVPLTextures)
  {
    return;
  }
  r->BeginStage(this->GetStageName());
  r->EnsureTarget(r->RedistributionWeights, n, 1, 1, GL_RGBA32F, false);
  r->EnsureTarget(r->RedistributionChoice, n, 1, 1, GL_RGBA32F, true);
  r->EnsureTarget(
    r->NextVPLs, n, 1, vtkPointGIFrameResources::NumberOfVPLTextures, GL_RGBA32F, false);

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);

  // A partial update (vtkPointGIFrameResources::Partial): the kept next set, and only
  // the slots of its ranges chosen anew (their points drawn, in the whole draw's order).
  const vtkPointGIFrameResources::PartialUpdate& partial = r->Partial;
  const bool part = partial.Active && partial.BaseVPLs && partial.BaseVPLs->Size[0] == n &&
    !this->MeasureOnly;
  std::vector<vtkPointGIFrameResources::SlotRange> ranges(1);
  if (part)
  {
    ranges = partial.Ranges;
    r->CopyTarget(*partial.BaseVPLs, r->NextVPLs, GL_RGBA32F);
  }
  const vtkIdType subset = Subset(r);
  auto drawRanges = [&](vtkShaderProgram* prog) {
    for (const auto& range : ranges)
    {
      prog->SetUniformi("uRangeFirst", range.First);
      prog->SetUniformi("uRangeCount", range.Count);
      r->DrawPoints(vtkPointGIFrameResources::SlotRangeInvocations(range, subset, n));
    }
  };

  vtkShaderProgram* p =
    r->ReadyProgram(pointgi_redistribute_vs, pointgi_redistribute_fs, pointgi_redistribute);
  if (p)
  {
    std::vector<vtkTextureObject*> active =
      SetCandidateUniforms(r, p, this->Bounce, this->CarryDirect);
    p->SetUniformi("uSubsetPoints", static_cast<int>(subset));
    // Weights: W_j = sum of w_i over VPL j's points.
    r->BindTarget(r->RedistributionWeights);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    p->SetUniformi("uPass", 0);
    glEnable(GL_PROGRAM_POINT_SIZE); // one texel per point (gl_PointSize = 1)
    const bool measure = this->AreaCalibration <= 0.0;
    if (measure && part)
    {
      // The calibration sums over every point: a whole draw first, then the ranges'.
      const std::vector<vtkPointGIFrameResources::SlotRange> own = ranges;
      ranges.assign(1, vtkPointGIFrameResources::SlotRange());
      drawRanges(p);
      ranges = own;
    }
    else
    {
      drawRanges(p);
    }
    if (measure)
    {
      // The spot's flux on the surfaces as the points see it (b, summed over all VPLs).
      std::vector<float> texels(static_cast<size_t>(n) * 4, 0.0f);
      r->RedistributionWeights.Textures[0]->Bind();
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
      double points = 0.0;
      for (int j = 0; j < n; ++j)
      {
        points += std::isfinite(texels[4 * j + 2]) ? texels[4 * j + 2] : 0.0;
      }
      // Bounded: a wildly different estimate means the lit area is not typical
      // of the cloud (or nothing is lit); keep the density estimate then.
      // Rounded to CalibrationStep (several light views: 1/128, at most 0.4% off): a light
      // change that barely moves it (the first light view moved a little) keeps the value,
      // and so the other lights' kept ranges (vtkPointGIPass::PartialLightUpdates).
      const double k = (points > 0.0 && this->SeededFlux > 0.0) ? this->SeededFlux / points : 1.0;
      const double step = this->CalibrationStep;
      this->AreaCalibration = (k >= 0.5 && k <= 2.0)
        ? (step > 0.0 ? std::round(k / step) * step : k)
        : 1.0;
      if (this->MeasureOnly)
      {
        glDisable(GL_PROGRAM_POINT_SIZE);
        Deactivate(active);
        r->EndStage(this->GetStageName());
        return;
      }
      if (part)
      {
        ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
        drawRanges(p);
      }
    }

    // Choice: the exponential race on the depth test.
    r->VertexFetchBarrier(); // the vertex shader reads W_j
    vtkTextureObject* weights = r->RedistributionWeights.Textures[0];
    weights->Activate();
    active.push_back(weights);
    p->SetUniformi("uWeights", weights->GetTextureUnit());
    r->BindTarget(r->RedistributionChoice);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglDepthFunc(GL_GREATER);
    ostate->vtkglClearDepth(0.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ostate->vtkglClearDepth(1.0);
    p->SetUniformi("uPass", 1);
    drawRanges(p);
    glDisable(GL_PROGRAM_POINT_SIZE);
    Deactivate(active);
  }

  vtkShaderProgram* f = r->ReadyProgram(pointgi_fullscreen_vs, pointgi_redistribute_finalize_fs,
    pointgi_redistribute, pointgi_vpl_outputs);
  if (f)
  {
    std::vector<vtkTextureObject*> active =
      SetCandidateUniforms(r, f, this->Bounce, this->CarryDirect);
    vtkTextureObject* weights = r->RedistributionWeights.Textures[0];
    vtkTextureObject* choice = r->RedistributionChoice.Textures[0];
    weights->Activate();
    choice->Activate();
    active.push_back(weights);
    active.push_back(choice);
    f->SetUniformi("uWeights", weights->GetTextureUnit());
    f->SetUniformi("uChoice", choice->GetTextureUnit());
    f->SetUniformf("uAreaCalibration", static_cast<float>(this->AreaCalibration));
    r->BindTarget(r->NextVPLs);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_BLEND);
    r->Points->Bind();
    for (const auto& range : ranges)
    {
      if (range.Count > 0)
      {
        ostate->vtkglViewport(range.First, 0, range.Count, 1); // only these slots' texels
      }
      r->DrawFullScreen();
    }
    ostate->vtkglViewport(0, 0, n, 1);
    Deactivate(active);
    r->VertexFetchBarrier(); // the next ISM and redistribution read the set in vertex shaders
  }
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
double vtkPointGIRedistributionPass::MeasureAreaCalibration(const vtkRenderState* s)
{
  if (this->AreaCalibration <= 0.0)
  {
    this->MeasureOnly = true;
    this->Render(s);
    this->MeasureOnly = false;
  }
  return this->AreaCalibration;
}

//------------------------------------------------------------------------------
void vtkPointGIRedistributionPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The next VPL set, chosen from the points the current set lights (depth test).
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("vpl-set");
  b.Read("ism-filled");
  b.ReadAll("light-gbuffer/");
  b.Read("points");
  b.Settings(PGI_LIGHT_SIDE | PGI_EXCEPT_LIGHT_VIEWS); // the lights: through their views
  b.Key(f.MeanSpacing);
  b.Key(f.LightSideStride);
  b.Key(f.DiffuseOnly ? 1.0 : 0.0);
  b.Sample(f.SampleIndex);
  b.Write("vpl-set-next", { static_cast<double>(f.NumberOfVPLs) });
}
