// CPU reference of the one-bounce VPL estimator (paper 4.3-4.4).
//
// Cornell scene (40k points), 64 VPLs, interleave 1, filter off, direct light
// off. The VPLs the GPU chose, the camera G-buffer and the unfiltered
// "indirect" target are read back; at ~200 sample pixels the CPU sums
//     L(x) = sum_j pgiVPLRadiance(x, VPL j) * V_j(x)
// with the formula header the shader uses (vtkPointGIFormulas.h).
//  1. Visibility forced to 1 (SetIndirectVisibility(false)): every channel of
//     the GPU value within 0.5% of the CPU sum, plus an absolute floor of
//     1e-4 x the mean sample luminance for near-black pixels.
//  2. Visibility on: V_j exact, by casting the segment pixel -> VPL against the
//     scene's analytic rectangles (vtkPointGISceneSource's JSON description;
//     hits within 2 cm of either end ignored). The ISM result's error against
//     that sum is reported: the mean relative luminance error over the sample
//     pixels (|GPU - CPU| / max(CPU, floor)) must stay under MeanErrorBound, and
//     the signed mean (bias) is printed as well.
#include "PointGITestGeometry.h"
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointGIFormulas.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const double MeanErrorBound = 0.15; // measured 0.077 (40k points, 64 VPLs, default ISM settings)

struct Frame
{
  std::vector<float> alb, nrm, pos, ind, vp, vn, va, vf, vi;
  int w = 0, h = 0, nv = 0;
};

bool ReadFrame(vtkPointGIPass* gi, vtkRenderer* ren, Frame& f)
{
  int w, h;
  bool ok = gi->ReadResource(ren, "camera-albedo", f.alb, f.w, f.h) &&
    gi->ReadResource(ren, "camera-normal", f.nrm, w, h) &&
    gi->ReadResource(ren, "camera-position", f.pos, w, h) &&
    gi->ReadResource(ren, "indirect", f.ind, w, h) && w == f.w && h == f.h &&
    gi->ReadResource(ren, "vpl-position", f.vp, f.nv, h) &&
    gi->ReadResource(ren, "vpl-normal", f.vn, w, h) &&
    gi->ReadResource(ren, "vpl-albedo", f.va, w, h) &&
    gi->ReadResource(ren, "vpl-flux", f.vf, w, h) &&
    gi->ReadResource(ren, "vpl-incident", f.vi, w, h);
  return ok;
}

glm::vec3 V3(const std::vector<float>& a, int i)
{
  return glm::vec3(a[4 * i], a[4 * i + 1], a[4 * i + 2]);
}
}

int TestPointGIVPLReference(int, char*[])
{
  const int W = 128, H = 128, NV = 64;
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 40000, W, H);
  vtkPointGISceneSource* scene = view.Scene;
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(NV);
  gi->SetInterleave(1);
  gi->SetFilter(false);
  gi->SetDirectLighting(false);
  gi->SetIndirectVisibility(false);
  win->Render();

  Frame f;
  if (!ReadFrame(gi, ren, f) || f.nv != NV)
  {
    std::cerr << "could not read the G-buffer, VPLs or indirect target (VPLs " << f.nv << ")\n";
    return EXIT_FAILURE;
  }
  const double* o = gi->GetPointBuffer()->GetOrigin();
  const glm::dvec3 origin(o[0], o[1], o[2]);
  double cp[3];
  ren->GetActiveCamera()->GetPosition(cp);
  const glm::vec3 eye(cp[0] - o[0], cp[1] - o[1], cp[2] - o[2]);
  const double spacing = gi->GetPointBuffer()->GetLastMeanSpacing();
  const float dMin = static_cast<float>(gi->GetGeometryClamp() * spacing);
  const float dMin2 = dMin * dMin;

  // ~200 sample pixels: every k-th covered pixel.
  std::vector<int> covered, samples;
  for (int i = 0; i < f.w * f.h; ++i)
  {
    if (f.pos[4 * i + 3] > 0.0f)
    {
      covered.push_back(i);
    }
  }
  const size_t stride = std::max<size_t>(1, covered.size() / 200);
  for (size_t i = stride / 2; i < covered.size(); i += stride)
  {
    samples.push_back(covered[i]);
  }
  int valid = 0;
  for (int j = 0; j < f.nv; ++j)
  {
    valid += f.vp[4 * j + 3] > 0.0f ? 1 : 0;
  }

  const std::vector<PointGITestRect> rects = PointGITestSceneRects(scene);
  auto cpuSum = [&](const Frame& fr, int p, bool exact) {
    glm::vec3 X = V3(fr.pos, p), N = glm::normalize(V3(fr.nrm, p));
    glm::vec3 V = glm::normalize(eye - X);
    glm::vec3 L(0.0f);
    for (int j = 0; j < fr.nv; ++j)
    {
      if (fr.vp[4 * j + 3] <= 0.0f)
      {
        continue;
      }
      glm::vec3 Y = V3(fr.vp, j);
      glm::vec3 c = pointgi::pgiVPLRadiance(X, N, V, V3(fr.alb, p), fr.alb[4 * p + 3],
        fr.nrm[4 * p + 3], Y, V3(fr.vn, j), V3(fr.va, j), fr.vn[4 * j + 3], fr.va[4 * j + 3],
        V3(fr.vi, j), V3(fr.vf, j), dMin2);
      if (exact && (c.x + c.y + c.z) > 0.0f &&
        PointGITestSegmentBlocked(rects, glm::dvec3(X) + origin, glm::dvec3(Y) + origin, 0.02))
      {
        continue;
      }
      L += c;
    }
    return L; // interleave 1: the scale N / count is 1
  };

  // 1. Visibility 1.
  double meanLum = 0.0;
  std::vector<glm::vec3> ref(samples.size());
  for (size_t s = 0; s < samples.size(); ++s)
  {
    ref[s] = cpuSum(f, samples[s], false);
    meanLum += pointgi::pgiLuminance(ref[s]) / samples.size();
  }
  const double floorAbs = 1e-4 * meanLum;
  double worst = 0.0;
  int bad = 0, dark = 0;
  for (size_t s = 0; s < samples.size(); ++s)
  {
    glm::vec3 g = V3(f.ind, samples[s]);
    for (int c = 0; c < 3; ++c)
    {
      double err = std::fabs(g[c] - ref[s][c]);
      double tol = 0.005 * std::fabs(ref[s][c]) + floorAbs;
      if (std::fabs(ref[s][c]) > floorAbs)
      {
        worst = std::max(worst, err / std::fabs(ref[s][c]));
      }
      if (!std::isfinite(g[c]) || err > tol)
      {
        if (bad < 5)
        {
          std::printf("V=1: pixel %d channel %d: GPU %g CPU %g\n", samples[s], c, g[c], ref[s][c]);
        }
        ++bad;
      }
    }
    dark += pointgi::pgiLuminance(ref[s]) <= floorAbs ? 1 : 0;
  }
  std::printf("V=1: %zu sample pixels (%d near-black), %d/%d valid VPLs, mean luminance %g, "
              "absolute floor %g, worst relative error %.5f%%, %d failures\n",
    samples.size(), dark, valid, f.nv, meanLum, floorAbs, 100.0 * worst, bad);

  // 2. Visibility from the ISMs against exact visibility.
  gi->SetIndirectVisibility(true);
  win->Render();
  Frame g;
  if (!ReadFrame(gi, ren, g) || g.nv != NV)
  {
    std::cerr << "could not read the second frame\n";
    return EXIT_FAILURE;
  }
  double sumRel = 0.0, sumSigned = 0.0, occluded = 0.0;
  double sumGPU = 0.0, sumCPU = 0.0;
  for (size_t s = 0; s < samples.size(); ++s)
  {
    const int p = samples[s];
    double exact = pointgi::pgiLuminance(cpuSum(g, p, true));
    double noVis = pointgi::pgiLuminance(cpuSum(g, p, false));
    double gpu = pointgi::pgiLuminance(V3(g.ind, p));
    double den = std::max(exact, 0.05 * meanLum);
    sumRel += std::fabs(gpu - exact) / den / samples.size();
    sumSigned += (gpu - exact) / den / samples.size();
    occluded += (noVis > 0.0 ? 1.0 - exact / noVis : 0.0) / samples.size();
    sumGPU += gpu;
    sumCPU += exact;
  }
  std::printf("ISM vs exact visibility: mean relative error %.4f (bound %.2f), mean signed %.4f, "
              "ratio of sums GPU/CPU %.4f, mean occluded fraction of the V=1 sum %.4f "
              "(relative error denominators floored at 0.05 x mean luminance)\n",
    sumRel, MeanErrorBound, sumSigned, sumGPU / sumCPU, occluded);
  gi->ReleaseGraphicsResources(win);
  const bool enough = samples.size() >= 150 && valid > NV / 2;
  if (!enough)
  {
    std::cerr << "too few sample pixels or VPLs\n";
  }
  return (bad == 0 && enough && sumRel <= MeanErrorBound) ? EXIT_SUCCESS : EXIT_FAILURE;
}
