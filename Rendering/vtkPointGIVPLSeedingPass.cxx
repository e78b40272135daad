#include "vtkPointGIVPLSeedingPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFaults.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIFormulas.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGIStageState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_fullscreen_vs.h"
#include "pointgi_vpl_outputs.h"
#include "pointgi_vpl_seed_fs.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPointGIVPLSeedingPass);

namespace
{
// The flux [W, luminance] the light delivers to the surfaces its light G-buffer
// sees: lum(I) x the sum of the flux weights g (importance target, g; its top
// mip level is their mean).
double LightFlux(vtkPointGIFrameResources* r, int levels)
{
  vtkTextureObject* imp = r->LightGBuffer.Importance;
  if (!imp)
  {
    return 0.0;
  }
  float top[4] = { 0, 0, 0, 0 };
  // Direct state access: binding it would take over the active texture unit,
  // which holds one of the seeding shader's inputs.
  glGetTextureImage(imp->GetHandle(), levels, GL_RGBA, GL_FLOAT, sizeof(top), top);
  const float* I = r->LightSource.Intensity;
  const double lum = 0.2126 * I[0] + 0.7152 * I[1] + 0.0722 * I[2];
  const double texels = static_cast<double>(r->LightGBuffer.Size[0]) * r->LightGBuffer.Size[1];
  const double g = std::isfinite(top[1]) ? top[1] : 0.0;
  return lum * g * texels;
}

// The sky's VPLs: `count` points drawn from the sky's emitters in proportion to
// their weight (stratified: u_j = (j + 1/2) / count on the cumulative weight, the 1/2
// shifted for progressive frames),
// each carrying E_sky a / (count p) (the incident flux, as the light's VPLs),
// written at texels first .. first + count - 1 of the VPL set. Incident
// direction: up (the sky's light is spread over the hemisphere; a glossy VPL
// reflects it as if it came from the zenith).
double WriteSkyVPLs(vtkPointGIFrameResources* r, int first, int count)
{
  const vtkPointGIFrameResources::SkyEmitterSet& em = r->SkyEmitters;
  const double total = em.Total();
  if (count <= 0 || !(total > 0.0))
  {
    return 0.0;
  }
  const auto& samples = r->GetFrame().SkySamples;
  float up[3] = { 0.0f, 0.0f, 1.0f };
  if (!samples.empty())
  {
    for (int i = 0; i < 3; ++i)
    {
      up[i] = static_cast<float>(samples.front().Direction[i]); // the sample nearest the zenith
    }
  }
  std::vector<float> t[vtkPointGIFrameResources::NumberOfVPLTextures];
  for (auto& v : t)
  {
    v.assign(static_cast<size_t>(count) * 4, 0.0f);
  }
  double seeded = 0.0;
  // Where in its stratum each sample lies: the middle, or for progressive frame s a
  // shift by the golden ratio's fraction (another stratified set each frame).
  const int s = r->GetFrame().SampleIndex;
  const double shift = s == 0 ? 0.5 : std::fmod(0.5 + s * 0.6180339887498949, 1.0);
  for (int j = 0; j < count; ++j)
  {
    const double u = (j + shift) / count * total;
    double w = 0.0;
    const size_t k = em.Find(u, &w);
    const vtkIdType id = em.Ids[k];
    // The point's entries from the CPU copies (the point buffer's, the sky irradiance
    // kept by vtkPointGISkyPass): no GPU read-back per VPL.
    float pr[4], nk[4], am[4], sky[3];
    if (!r->Points->GetPointEntries(id, pr, nk, am) || static_cast<size_t>(id) >= em.Irradiance.size() ||
      !(w > 0.0))
    {
      continue;
    }
    for (int q = 0; q < 3; ++q)
    {
      // The sky buffer holds a white sky's irradiance (pgiSkyAt).
      sky[q] = static_cast<float>(r->GetFrame().SkyColor[q] * em.Irradiance[static_cast<size_t>(id)]);
    }
    const double p = w / total;
    const float ks = nk[3] >= 1.5f ? nk[3] - 2.0f : nk[3];
    float n[3] = { nk[0], nk[1], nk[2] };
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; ++i)
    {
      n[i] = len > 0.5f ? n[i] / len : up[i];
    }
    // The point's area: the emitter weight is lum(E) a reflectivity; flux = E a / (count p).
    const double lum = 0.2126 * sky[0] + 0.7152 * sky[1] + 0.0722 * sky[2];
    const double reflectivity =
      pointgi::pgiReflectivity(glm::vec3(am[0], am[1], am[2]), ks, am[3]);
    const double a = (lum > 0.0 && reflectivity > 0.0) ? w / (lum * reflectivity) : 0.0;
    // A planted fault (vtkPointGIFaults.h) leaves the sky's light out of the bounces.
    const double scale = vtkPointGIFaultActive("sky-vpls") ? 0.0 : a / (count * p);
    float* o[vtkPointGIFrameResources::NumberOfVPLTextures];
    for (int q = 0; q < vtkPointGIFrameResources::NumberOfVPLTextures; ++q)
    {
      o[q] = &t[q][4 * static_cast<size_t>(j)];
    }
    const float flux[3] = { static_cast<float>(sky[0] * scale), static_cast<float>(sky[1] * scale),
      static_cast<float>(sky[2] * scale) };
    const float fluxLum = 0.2126f * flux[0] + 0.7152f * flux[1] + 0.0722f * flux[2];
    for (int i = 0; i < 3; ++i)
    {
      o[0][i] = pr[i];
      o[1][i] = n[i];
      o[2][i] = am[i];
      o[3][i] = flux[i];
      o[4][i] = up[i];
      o[5][i] = 0.0f;
      o[6][i] = up[i];
    }
    o[0][3] = 1.0f;
    o[1][3] = ks;
    o[2][3] = am[3];
    o[3][3] = static_cast<float>(p);
    o[4][3] = 0.0f;
    o[5][3] = fluxLum; // the newest order of reflection: all of it
    o[6][3] = 0.0f;
    seeded += fluxLum;
  }
  for (int q = 0; q < vtkPointGIFrameResources::NumberOfVPLTextures; ++q)
  {
    // Direct state access: no texture unit changes hands.
    glTextureSubImage2D(
      r->VPLs.Textures[q]->GetHandle(), 0, first, 0, count, 1, GL_RGBA, GL_FLOAT, t[q].data());
  }
  return seeded;
}
}

//------------------------------------------------------------------------------
namespace
{
int LevelsOf(const vtkPointGIFrameResources::GBuffer& g)
{
  int levels = 0;
  while ((1 << levels) < g.Size[0])
  {
    ++levels;
  }
  return levels;
}
}

//------------------------------------------------------------------------------
void vtkPointGIVPLSeedingPass::PlanRanges(bool sticky)
{
  vtkPointGIFrameResources* r = this->Resources;
  const int n = r->GetFrame().NumberOfVPLs;
  const int views = std::max(1, r->GetNumberOfLights());
  // The budget split between the light views and the sky by the flux each
  // delivers to the surfaces (paper, 7: several lights): view k's VPLs at
  // texels start_k .. start_k + n_k - 1, the sky's after them.
  const double skyFlux = r->GetFrame().Sky ? r->SkyEmitters.Flux : 0.0;
  std::vector<double> flux(static_cast<size_t>(views), 1.0);
  double total = skyFlux;
  if (views > 1 || skyFlux > 0.0)
  {
    total = skyFlux;
    for (int k = 0; k < views; ++k)
    {
      r->SelectLight(k);
      flux[k] = r->LightGBuffer.Importance ? LightFlux(r, LevelsOf(r->LightGBuffer)) : 0.0;
      total += flux[k];
    }
    r->SelectLight(0);
  }
  else
  {
    total = 1.0;
  }
  std::vector<int> counts(static_cast<size_t>(views) + 1, 0);
  int used = 0;
  double cumulative = 0.0;
  for (int k = 0; k < views; ++k)
  {
    // Largest-remainder rounding of the cumulative share: the counts add up.
    cumulative += flux[k];
    const int upTo = total > 0.0 ? static_cast<int>(std::lround(n * cumulative / total)) : 0;
    counts[k] = std::max(0, upTo - used);
    if (flux[k] > 0.0 && counts[k] == 0 && used < n)
    {
      counts[k] = 1; // a view that delivers anything keeps one VPL
    }
    counts[k] = std::min(counts[k], n - used);
    used += counts[k];
  }
  counts[views] = skyFlux > 0.0 ? n - used : 0;
  // Sticky: the last split while it stays near this one (see the header).
  const std::vector<vtkPointGIFrameResources::SlotRange>& last = r->SlotRanges;
  if (sticky && last.size() == counts.size())
  {
    bool keep = true;
    int sum = 0;
    for (size_t k = 0; k < counts.size() && keep; ++k)
    {
      const double ideal = counts[k];
      const double kept = last[k].Count;
      sum += last[k].Count;
      // A range whose light delivers nothing any more gives its slots back.
      const double delivers = k < flux.size() ? flux[k] : skyFlux;
      keep = (delivers > 0.0 || kept == 0) && kept <= 1.5 * ideal + 1.0 && ideal <= 1.5 * kept + 1.0;
    }
    if (keep && sum == n)
    {
      for (size_t k = 0; k < counts.size(); ++k)
      {
        counts[k] = last[k].Count;
      }
    }
  }
  r->SlotRanges.assign(counts.size(), vtkPointGIFrameResources::SlotRange());
  int start = 0;
  for (size_t k = 0; k < counts.size(); ++k)
  {
    r->SlotRanges[k].First = start;
    r->SlotRanges[k].Count = counts[k];
    start += counts[k];
  }
  r->SeededLightFlux.assign(flux.begin(), flux.end());
}

//------------------------------------------------------------------------------
void vtkPointGIVPLSeedingPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  r->BeginStage(this->GetStageName());
  const int n = r->GetFrame().NumberOfVPLs;
  const int views = std::max(1, r->GetNumberOfLights());
  if (r->SlotRanges.size() != static_cast<size_t>(views) + 1)
  {
    this->PlanRanges(false);
  }
  r->EnsureTarget(
    r->VPLs, n, 1, vtkPointGIFrameResources::NumberOfVPLTextures, GL_RGBA32F, false);
  const vtkPointGIFrameResources::PartialUpdate& partial = r->Partial;
  const bool part = partial.Active && partial.BaseVPLs && partial.BaseVPLs->Size[0] == n;
  auto seeds = [&](size_t k) {
    return !part ||
      (k < static_cast<size_t>(views) ? (k < partial.Views.size() && partial.Views[k]) : partial.Sky);
  };

  vtkOpenGLState* ostate = r->Context->GetState();
  vtkPointGIStageState guard(ostate);
  if (part)
  {
    // The kept set, then the ranges seeded anew (each cleared first).
    r->CopyTarget(*partial.BaseVPLs, r->VPLs, GL_RGBA32F);
  }
  r->BindTarget(r->VPLs);
  {
    // Every texel empty first (a partial update: the texels of its ranges): a light
    // view or the sky fills its range below.
    vtkOpenGLState::ScopedglClearColor ccSaver(ostate);
    ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    if (!part)
    {
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    }
    else
    {
      vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
      ostate->vtkglEnable(GL_SCISSOR_TEST);
      for (size_t k = 0; k < r->SlotRanges.size(); ++k)
      {
        if (seeds(k) && r->SlotRanges[k].Count > 0)
        {
          ostate->vtkglScissor(r->SlotRanges[k].First, 0, r->SlotRanges[k].Count, 1);
          ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
        }
      }
    }
  }
  vtkShaderProgram* p = r->ReadyProgram(
    pointgi_fullscreen_vs, pointgi_vpl_seed_fs, nullptr, pointgi_vpl_outputs);
  for (int k = 0; k < views && p; ++k)
  {
    const int start = r->SlotRanges[k].First;
    const int count = r->SlotRanges[k].Count;
    r->SelectLight(k);
    vtkPointGIFrameResources::GBuffer& light = r->LightGBuffer;
    if (!light.Importance || count <= 0 || !seeds(static_cast<size_t>(k)))
    {
      continue;
    }
    light.Importance->Activate();
    light.Albedo->Activate();
    light.Normal->Activate();
    light.Position->Activate();
    p->SetUniformi("uImportance", light.Importance->GetTextureUnit());
    p->SetUniformi("uLightAlbedo", light.Albedo->GetTextureUnit());
    p->SetUniformi("uLightNormal", light.Normal->GetTextureUnit());
    p->SetUniformi("uLightPosition", light.Position->GetTextureUnit());
    p->SetUniformi("uLevels", LevelsOf(light));
    p->SetUniformi("uNumberOfVPLs", count);
    p->SetUniformi("uFirstVPL", start);
    // Progressive frame s continues the Halton sequence: points s n + 1 .. (s + 1) n.
    p->SetUniformi("uHaltonOffset", r->GetFrame().SampleIndex * count);
    r->LightSource.SetUniforms(p);
    // Only this view's texels.
    ostate->vtkglViewport(start, 0, count, 1);
    r->DrawFullScreen();
    light.Position->Deactivate();
    light.Normal->Deactivate();
    light.Albedo->Deactivate();
    light.Importance->Deactivate();
  }
  r->SelectLight(0);
  ostate->vtkglViewport(0, 0, n, 1);
  const vtkPointGIFrameResources::SlotRange& sky = r->SlotRanges.back();
  if (seeds(r->SlotRanges.size() - 1))
  {
    r->SkyEmitters.SeededVPLs = sky.Count;
    r->SkyEmitters.SeededFlux = WriteSkyVPLs(r, sky.First, sky.Count);
  }
  r->VertexFetchBarrier(); // the ISM stage reads the VPLs in its vertex shader
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGIVPLSeedingPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // The first VPL set: Halton points warped over every light view's G-buffer, and the sky's VPLs.
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.ReadAll("light-gbuffer/");
  b.Read("sky-irradiance");
  b.Read("points");
  b.Settings(PGI_LIGHT_SIDE | PGI_EXCEPT_LIGHT_VIEWS); // the lights: through their views
  b.Key(f.Sky ? 1.0 : 0.0);
  b.Key(static_cast<double>(f.SkySamples.size()));
  b.Key(f.DiffuseOnly ? 1.0 : 0.0);
  b.Key(f.LightSideStride);
  b.Sample(f.SampleIndex);
  b.Write("vpl-set", { static_cast<double>(f.NumberOfVPLs) });
}
