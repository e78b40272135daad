#include "vtkPointGISkyPass.h"
#include "vtkPointGISettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkPointGIFormulas.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_sky_cs.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPointGISkyPass);

//------------------------------------------------------------------------------
void vtkPointGISkyPass::BuildEmitters()
{
  // The sky's light as VPL sources: every point of the light-side subset with
  // weight lum(E_sky) a reflectivity (vtkPointGIVPLSeedingPass draws from it).
  vtkPointGIFrameResources* r = this->Resources;
  vtkPointGIFrameResources::SkyEmitterSet& em = r->SkyEmitters;
  em = vtkPointGIFrameResources::SkyEmitterSet();
  const vtkIdType count = r->Points ? r->Points->GetNumberOfPoints() : 0;
  // The points' areas, ks and materials from the point buffer's CPU copies (packed, as
  // the GPU reads them).
  float probe[4], pks, parea;
  if (count <= 0 || !r->Points->GetAlbedoShininess(0, probe) ||
    !r->Points->GetNormalKsArea(0, nullptr, &pks, &parea))
  {
    return;
  }
  std::vector<float> sky(static_cast<size_t>(count)); // white-sky irradiance, W/m^2
  if (!r->ReadSkyBuffer(0, count, sky.data()))
  {
    return;
  }
  const double* c = r->GetFrame().SkyColor;
  const double colourLum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  const int stride = std::max(1, r->GetFrame().LightSideStride);
  em.Stride = stride;
  for (vtkIdType i = 0; i < count; i += stride)
  {
    const double lum = colourLum * sky[static_cast<size_t>(i)];
    float m[4], ks, area;
    r->Points->GetNormalKsArea(i, nullptr, &ks, &area); // the normal is not needed here
    const double a = static_cast<double>(area) * stride;
    if (!(lum > 0.0) || !(a > 0.0) || !std::isfinite(lum * a))
    {
      continue;
    }
    r->Points->GetAlbedoShininess(i, m);
    const double reflectivity = pointgi::pgiReflectivity(glm::vec3(m[0], m[1], m[2]), ks, m[3]);
    if (!(reflectivity > 0.0))
    {
      continue;
    }
    em.Flux += lum * a;
    em.Add(static_cast<uint32_t>(i), lum * a * reflectivity);
  }
  em.Irradiance.swap(sky); // for the sky's VPLs (vtkPointGIVPLSeedingPass): no per-VPL read-back
}

//------------------------------------------------------------------------------
std::vector<int> vtkPointGISkyPass::PlanBatches(long long points, long long refinePoints, int directions)
{
  directions = std::max(1, directions);
  if (refinePoints <= 0 || points <= refinePoints)
  {
    return { directions };
  }
  const int eighth = (directions + 7) / 8;
  const double share = std::floor(24.0 * static_cast<double>(refinePoints) / static_cast<double>(points));
  const int d = static_cast<int>(std::min(static_cast<double>(eighth), std::max(1.0, share)));
  const int most = std::max(d, eighth);
  std::vector<int> plan;
  int done = 0;
  while (done < directions)
  {
    const int next = std::min(directions - done, done == 0 ? d : std::min(done, most));
    plan.push_back(next);
    done += next;
  }
  return plan;
}

//------------------------------------------------------------------------------
std::vector<int> vtkPointGISkyPass::ProgressiveOrder(int directions)
{
  int bits = 0;
  while ((1 << bits) < directions)
  {
    ++bits;
  }
  std::vector<int> order;
  order.reserve(static_cast<size_t>(std::max(0, directions)));
  for (int i = 0; i < (1 << bits); ++i)
  {
    int r = 0;
    for (int b = 0; b < bits; ++b)
    {
      r |= ((i >> b) & 1) << (bits - 1 - b);
    }
    if (r < directions)
    {
      order.push_back(r);
    }
  }
  return order;
}

//------------------------------------------------------------------------------
void vtkPointGISkyPass::Render(const vtkRenderState*)
{
  vtkPointGIFrameResources* r = this->Resources;
  const vtkPointGIFrameResources::Settings& f = r->GetFrame();
  const vtkIdType count = r->Points ? r->Points->GetNumberOfPoints() : 0;
  r->BeginStage(this->GetStageName());
  const int directions = static_cast<int>(f.SkySamples.size());
  const int first = std::min(std::max(0, this->First), directions);
  const int end = (this->End <= 0 || this->End > directions) ? directions : std::max(first, this->End);
  if (first == 0 || !r->HasSkyBuffer(count))
  {
    r->EnsureSkyBuffer(count); // cleared: a new sum
  }
  if (!f.Sky || count <= 0 || f.SkySamples.empty())
  {
    r->EndStage(this->GetStageName());
    return;
  }
  const int res = std::max(16, f.SkyMapResolution);
  r->EnsureGBuffer(r->SkyGBuffer, res, res);
  const double* bounds = r->Points->GetSplatBounds();
  const double* origin = r->Points->GetOrigin();
  const double white[3] = { 1.0, 1.0, 1.0 };
  const int stride = std::max(1, f.SkyMapStride); // at most two points per map texel
  // Batches: the fraction F of an open horizontal surface's irradiance (sum w_k cos) in
  // the directions taken before this batch and after it (positions of the progressive order).
  const std::vector<int> order = ProgressiveOrder(directions);
  double all = 0.0, before = 0.0, after = 0.0;
  for (int i = 0; i < directions; ++i)
  {
    const vtkPointGISkyModel::Sample& sample = f.SkySamples[static_cast<size_t>(order[i])];
    const double w = std::max(0.0, sample.Weight) * std::max(0.0, sample.Cosine);
    all += w;
    before += i < first ? w : 0.0;
    after += i < end ? w : 0.0;
  }
  if (!(after > 0.0))
  {
    r->EndStage(this->GetStageName());
    return;
  }
  const double scale = all / after;            // this batch's directions over F_after
  float rescale = before > 0.0 ? static_cast<float>(before / after) : 1.0f; // F_before / F_after, once
  for (int i = first; i < end; ++i)
  {
    const vtkPointGISkyModel::Sample& sample = f.SkySamples[static_cast<size_t>(order[i])];
    if (!(sample.Weight > 0.0))
    {
      continue;
    }
    // The direction's depth map: the sun's orthographic view along -d (quads: small maps).
    const vtkPointGILightRecord view =
      vtkPointGILightRecord::MakeSun(sample.Direction, 1.0, white, bounds, origin);
    r->RasterizeGBuffer(r->SkyGBuffer, view.LightView, view.GetDepthMode(), true, nullptr, true, stride);
    const GLuint prog = r->ReadyComputeProgram(pointgi_sky_cs, nullptr);
    if (!prog)
    {
      break;
    }
    auto loc = [prog](const char* name) { return glGetUniformLocation(prog, name); };
    view.SetUniforms(prog);
    vtkTextureObject* map = r->SkyGBuffer.Position;
    map->Activate();
    glUniform1i(loc("uShadowMap"), map->GetTextureUnit());
    glUniformMatrix4fv(loc("uLightWorldToClip"), 1, GL_FALSE, view.LightView.WorldToClip);
    glUniform1f(loc("uShadowTexelSize"), static_cast<float>(view.GetShadowTexelSize(res)));
    glUniform1f(loc("uShadowBias"), static_cast<float>(f.ShadowBias));
    float eu[3], ev[3];
    view.GetShadowTexelEdges(res, eu, ev);
    glUniform3fv(loc("uShadowTexelU"), 1, eu);
    glUniform3fv(loc("uShadowTexelV"), 1, ev);
    glUniform2f(loc("uShadowMapSize"), static_cast<float>(res), static_cast<float>(res));
    const float d[3] = { static_cast<float>(sample.Direction[0]),
      static_cast<float>(sample.Direction[1]), static_cast<float>(sample.Direction[2]) };
    glUniform3fv(loc("uSkyDirection"), 1, d);
    // A white sky's weight: the buffer's readers multiply by the colour (pgiSkyAt).
    glUniform1f(loc("uSkyWeight"), static_cast<float>(scale * sample.Weight));
    glUniform1f(loc("uRescale"), rescale); // the first direction of a later batch rescales the sum
    rescale = 1.0f;
    const float up[3] = { static_cast<float>(f.SkySamples.front().Direction[0]),
      static_cast<float>(f.SkySamples.front().Direction[1]),
      static_cast<float>(f.SkySamples.front().Direction[2]) };
    glUniform3fv(loc("uSkyUp"), 1, up); // the first sample is the one nearest the zenith
    glUniform1i(loc("uTwoSided"), f.TwoSided ? 1 : 0);
    glUniform1i(loc("uCount"), static_cast<GLint>(count));
    r->Points->Bind();
    r->BindSkyBuffer();
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    const vtkIdType groups = std::max<vtkIdType>(1, (count + 63) / 64);
    const GLuint gx = static_cast<GLuint>(std::min<vtkIdType>(groups, 65535));
    const GLuint gy = static_cast<GLuint>((groups + gx - 1) / gx);
    glDispatchCompute(gx, gy, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(0);
    map->Deactivate();
  }
  r->StageRuns["sky-directions"] += end - first;
  this->BuildEmitters();
  r->EndStage(this->GetStageName());
}

//------------------------------------------------------------------------------
void vtkPointGISkyPass::Declare(vtkPointGIFrameGraph::Builder& b)
{
  // Each point's sky irradiance: the points, the sky's directions and weights, its maps;
  // nothing else. So moving the sun leaves it (and the camera G-buffer that carries it)
  // as it is, unless the sky's weights follow the sun (the CIE clear sky).
  const vtkPointGIFrameResources::Settings& f = this->Resources->GetFrame();
  b.Read("points");
  b.Key(f.Sky ? 1.0 : 0.0);
  if (f.Sky)
  {
    b.Key(f.SkyMapStride);
    b.Key(f.SkyMapResolution);
    b.Key(f.ShadowBias);
    b.Key(f.LightSideStride);
    b.Key(f.TwoSided ? 1.0 : 0.0);
    b.Key(f.ClipSplats ? 1.0 : 0.0);
    b.Key(f.PointSprites ? 1.0 : 0.0);
    for (const vtkPointGISkyModel::Sample& k : f.SkySamples)
    {
      b.Key(k.Direction, 3);
      b.Key(k.Weight);
    }
    b.Key(f.SkyColor, 3);
  }
  b.Write("sky-irradiance");
}
