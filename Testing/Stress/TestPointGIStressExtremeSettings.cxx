// Settings at their extremes: each must give a working GI frame (finite HDR
// values, no VTK error), with a lit fraction and a mean radiance above a lower
// bound (half of what was measured on llvmpipe), and the setting must be seen
// to take effect (a getter, a GPU resource's size or content, or the image
// against the same scene at the rig's default settings):
//   VPLs 1 and 1024; ISM tile 8 and 512 (with 1024 VPLs: the atlas would be
//   16384 wide and the tile shrinks to fit 8192); interleave 8 (also with 1
//   VPL, where most sub-images get none); pull-push 0 and 8; shadow map 64 and
//   2048; 8 bounces; splat scale 1e-3 and 100; images of 1 x 1 and 4096 x 4096
//   (or the context's limit if smaller), the large one off-screen; progressive
//   frames 1024 (the mean of 3 renders); RefinePoints 1 (refined to the
//   RefinePoints-0 image); interactive point budgets 1 and 0.
// A case may instead expect a clear error: then Setting::ExpectError names the
// message and the case must end with no GI frame and that error. No case does
// today: every extreme here is supported (out-of-range values are clamped by
// the setters, which their own tests cover).
#include "PointGIStressUtilities.h"

#include <chrono>
#include <functional>
#include <map>
#include <sstream>

namespace
{
// One rendered frame and what was read back from it.
struct Frame
{
  bool Ran = false;
  std::vector<float> HDR;
  int W = 0, H = 0;
  PointGIStressStats Stats;
  double LitFraction = 0.0;
};

struct Setting;
using Effect = std::function<bool(PointGIStressRig&, const Frame&, const Frame& ref, std::ostream&)>;

struct Setting
{
  const char* Name;
  std::function<void(PointGIStressRig&)> Apply;
  // Lower bounds: about half of the measured lit fraction and mean (the
  // measured values are in the comments of the table below).
  double MinLitFraction;
  double MinMean;
  Effect TookEffect;
  int Width = 96, Height = 72;
  bool Offscreen = false;
  vtkIdType Points = 20000;
  bool NeedsReference = true;      ///< render the same scene at default settings first
  const char* ExpectError = nullptr; ///< a documented clear error instead of a frame
};

void Setup(PointGIStressRig& rig, vtkIdType points)
{
  vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::CORNELL, points, 1);
  rig.SetData(pd);
  const double t[3] = { 0, 0, 0 };
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
  rig.GI->SetBounces(1);
}

Frame RenderFrame(PointGIStressRig& rig)
{
  Frame f;
  rig.Window->Render();
  f.Ran = rig.GI->GetLastFrameRanGI() && rig.GI->ReadHDRImage(rig.Renderer, f.HDR, f.W, f.H);
  f.Stats = PointGIStressImageStats(f.HDR);
  f.LitFraction = f.HDR.empty() ? 0.0 : static_cast<double>(f.Stats.Lit) / (f.HDR.size() / 3);
  return f;
}

std::vector<float> Resource(PointGIStressRig& rig, const char* name, int& w, int& h)
{
  std::vector<float> v;
  w = h = 0;
  if (!rig.GI->ReadResource(rig.Renderer, name, v, w, h))
  {
    v.clear();
  }
  return v;
}

// Texels of an R32F-in-RGBA resource with a non-zero first channel.
size_t NonZeroTexels(const std::vector<float>& rgba)
{
  size_t n = 0;
  for (size_t i = 0; i + 3 < rgba.size(); i += 4)
  {
    n += rgba[i] != 0.0f ? 1 : 0;
  }
  return n;
}

// VPLs with some flux (the vpl-flux texture is N x 1).
size_t LitVPLs(PointGIStressRig& rig)
{
  int w, h;
  std::vector<float> flux = Resource(rig, "vpl-flux", w, h);
  size_t n = 0;
  for (size_t i = 0; i + 3 < flux.size(); i += 4)
  {
    n += (flux[i] > 0.0f || flux[i + 1] > 0.0f || flux[i + 2] > 0.0f) ? 1 : 0;
  }
  return n;
}

// Of the pixels the indirect shading covered (a > 0: a view depth), the
// fraction that received indirect light (unfiltered, before the merge).
double IndirectShadedFraction(PointGIStressRig& rig)
{
  int w, h;
  std::vector<float> ind = Resource(rig, "indirect", w, h);
  size_t covered = 0, lit = 0;
  for (size_t i = 0; i + 3 < ind.size(); i += 4)
  {
    if (ind[i + 3] != 0.0f)
    {
      ++covered;
      lit += (ind[i] > 0.0f || ind[i + 1] > 0.0f || ind[i + 2] > 0.0f) ? 1 : 0;
    }
  }
  return covered ? static_cast<double>(lit) / covered : 0.0;
}
}

int TestPointGIStressExtremeSettings(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;

  GLint maxTex = 0, maxView[2] = { 0, 0 };
  {
    PointGIStressRig probe(8, 8);
    vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::PLANE, 100, 1);
    probe.SetData(pd);
    probe.Window->Render();
    probe.Window->MakeCurrent();
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxView);
  }
  const int big = std::min({ 4096, static_cast<int>(maxTex), static_cast<int>(maxView[0]),
    static_cast<int>(maxView[1]) });
  std::cout << "GL_MAX_TEXTURE_SIZE " << maxTex << ", GL_MAX_VIEWPORT_DIMS " << maxView[0] << " x "
            << maxView[1] << "; large image " << big << " x " << big << "\n";

  // Effects, each printing what it measured next to its bound.
  auto vplCount = [](int want, size_t minLit) -> Effect {
    return [want, minLit](PointGIStressRig& r, const Frame&, const Frame&, std::ostream& os) {
      int w, h;
      Resource(r, "vpl-flux", w, h);
      const size_t lit = LitVPLs(r);
      os << "NumberOfVPLs " << r.GI->GetNumberOfVPLs() << " (want " << want << "), vpl-flux " << w
         << " x " << h << ", VPLs with flux " << lit << " (at least " << minLit << ")";
      return r.GI->GetNumberOfVPLs() == want && w * h == want && lit >= minLit;
    };
  };
  auto ismTile = [](int tile, int tilesPerRow) -> Effect {
    return [tile, tilesPerRow](PointGIStressRig& r, const Frame&, const Frame&, std::ostream& os) {
      int w, h;
      std::vector<float> ism = Resource(r, "ism", w, h);
      os << "ISM atlas " << w << " x " << h << " (want " << tile * tilesPerRow << ": " << tilesPerRow
         << " tiles of " << tile << "), GetEffectiveISMResolution " << r.GI->GetEffectiveISMResolution()
         << ", written texels " << NonZeroTexels(ism);
      return w == tile * tilesPerRow && h == w && NonZeroTexels(ism) > 0;
    };
  };
  // The default rig: 64 VPLs, automatic tile (1024 / 8 = 128), interleave 4,
  // pull-push 2, shadow map 512.
  std::vector<Setting> settings = {
    // Measured lit fraction and mean (llvmpipe) in the comment of each case; the
    // bounds are about half. The default frame: lit 0.998, mean 0.307.
    // vpls-1: lit 0.732, mean 0.247 (the one VPL lights 2% of the pixels).
    { "vpls-1", [](PointGIStressRig& r) { r.GI->SetNumberOfVPLs(1); }, 0.36, 0.12,
      [&](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        std::ostringstream s;
        const bool ok = vplCount(1, 1)(r, f, ref, s);
        const double sh = IndirectShadedFraction(r);
        os << s.str() << "; indirect pixels lit " << sh << " (at most 0.2: 1 of 16 sub-images)";
        return ok && sh <= 0.2;
      } },
    // lit 0.998, mean 0.317
    { "vpls-1024", [](PointGIStressRig& r) { r.GI->SetNumberOfVPLs(1024); }, 0.5, 0.16,
      vplCount(1024, 512) },
    // lit 0.998, mean 0.298
    { "ism-8", [](PointGIStressRig& r) { r.GI->SetISMResolution(8); }, 0.5, 0.15, ismTile(8, 8) },
    // 32 x 32 tiles of 512 would be 16384 wide: the tile shrinks to 256. lit 0.998, mean 0.318
    { "ism-512-vpls-1024",
      [](PointGIStressRig& r) {
        r.GI->SetISMResolution(512);
        r.GI->SetNumberOfVPLs(1024);
      },
      0.5, 0.16, ismTile(256, 32) },
    // lit 0.997, mean 0.307; relRMSE to interleave 4 measured 0.037
    { "interleave-8", [](PointGIStressRig& r) { r.GI->SetInterleave(8); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        os << "Interleave " << r.GI->GetInterleave() << ", relRMSE to interleave 4 " << e
           << " (at least 0.01)";
        return r.GI->GetInterleave() == 8 && e >= 0.01;
      } },
    { "interleave-8-vpls-1",
      [](PointGIStressRig& r) {
        r.GI->SetInterleave(8);
        r.GI->SetNumberOfVPLs(1);
      },
      // lit 0.667, mean 0.244; indirect pixels lit 0.0052 (at interleave 4: 0.023)
      0.33, 0.12,
      [](PointGIStressRig& r, const Frame&, const Frame&, std::ostream& os) {
        const double sh = IndirectShadedFraction(r);
        os << "Interleave " << r.GI->GetInterleave() << ", indirect pixels lit " << sh
           << " (at most 0.012: 1 of 64 sub-images; 0.023 at interleave 4)";
        return r.GI->GetInterleave() == 8 && sh <= 0.012;
      } },
    // lit 0.998, mean 0.3075; ISM texels filled 27009 of 65536 (none filled by pull-push)
    { "pull-push-0", [](PointGIStressRig& r) { r.GI->SetPullPushIterations(0); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame&, const Frame&, std::ostream& os) {
        int w, h, w0, h0;
        std::vector<float> ism = Resource(r, "ism", w, h), raw = Resource(r, "ism-raw", w0, h0);
        os << "PullPushIterations " << r.GI->GetPullPushIterations() << ", filled texels "
           << NonZeroTexels(ism) << ", raw " << NonZeroTexels(raw);
        return r.GI->GetPullPushIterations() == 0 && NonZeroTexels(ism) == NonZeroTexels(raw);
      } },
    // lit 0.998, mean 0.3075; ISM texels filled 65536 of 65536 (raw 27009; 48048 after
    // the default 2 iterations)
    { "pull-push-8", [](PointGIStressRig& r) { r.GI->SetPullPushIterations(8); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame&, const Frame&, std::ostream& os) {
        int w, h, w0, h0;
        std::vector<float> ism = Resource(r, "ism", w, h), raw = Resource(r, "ism-raw", w0, h0);
        os << "PullPushIterations " << r.GI->GetPullPushIterations() << ", filled texels "
           << NonZeroTexels(ism) << ", raw " << NonZeroTexels(raw);
        os << " of " << w * h << " (at least 99% filled)";
        return r.GI->GetPullPushIterations() == 8 && NonZeroTexels(ism) > NonZeroTexels(raw) &&
          NonZeroTexels(ism) >= 0.99 * w * h;
      } },
    // lit 0.998, mean 0.309; relRMSE to the 512 shadow map 0.043
    { "shadow-map-64", [](PointGIStressRig& r) { r.GI->SetShadowMapResolution(64); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        int w, h;
        Resource(r, "light-position", w, h);
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        os << "light G-buffer " << w << " x " << h << " (want 64 x 64), relRMSE to 512 " << e
           << " (at least 0.01)";
        return w == 64 && h == 64 && e >= 0.01;
      } },
    // 8192 (the maximum) needs a 2.5 GB light G-buffer on llvmpipe; 2048 is the largest run here.
    // lit 0.998, mean 0.307; relRMSE to the 512 shadow map 0.032
    { "shadow-map-2048", [](PointGIStressRig& r) { r.GI->SetShadowMapResolution(2048); }, 0.5,
      0.15,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        int w, h;
        Resource(r, "light-position", w, h);
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        os << "light G-buffer " << w << " x " << h << " (want 2048 x 2048), relRMSE to 512 " << e
           << " (at least 0.01)";
        return w == 2048 && h == 2048 && e >= 0.01;
      } },
    // 8 bounces, the adaptive stop off: all 8 run and add light. lit 1.0, mean 0.405
    // (1.316 x the 1-bounce mean)
    { "bounces-8",
      [](PointGIStressRig& r) {
        r.GI->SetBounces(8);
        r.GI->SetBounceThreshold(0.0);
      },
      0.5, 0.2,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        const double ratio = f.Stats.Mean / std::max(ref.Stats.Mean, 1e-30);
        os << "bounces " << r.GI->GetBounces() << ", run " << r.GI->GetLastBouncesRun()
           << ", mean / 1-bounce mean " << ratio << " (at least 1.15)";
        return r.GI->GetBounces() == 8 && r.GI->GetLastBouncesRun() == 8 && ratio >= 1.15;
      } },
    { "splat-scale-0.001",
      [](PointGIStressRig& r) { r.Actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), 1e-3); },
      // 2000 points: lit 0.130 (0.130 x the default's 0.998), mean 0.027
      0.065, 0.013,
      [](PointGIStressRig&, const Frame& f, const Frame& ref, std::ostream& os) {
        const double ratio = f.LitFraction / std::max(ref.LitFraction, 1e-30);
        os << "lit fraction / default's " << ratio << " (at most 0.5)";
        return ratio <= 0.5;
      },
      96, 72, false, 2000 },
    { "splat-scale-100",
      [](PointGIStressRig& r) { r.Actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), 100.0); },
      // 1000 points: the splats 100 times wider cover the view with the room's
      // unlit outsides and front rims: lit 0.173 (default 0.998), mean 0.00206
      // (0.0075 x the default's 0.2735), relRMSE to the default image 0.998.
      0.086, 0.001,
      [](PointGIStressRig&, const Frame& f, const Frame& ref, std::ostream& os) {
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        const double ratio = f.Stats.Mean / std::max(ref.Stats.Mean, 1e-30);
        os << "lit fraction " << f.LitFraction << " (default " << ref.LitFraction
           << "), mean / default's " << ratio << " (at most 0.5), relRMSE to default " << e
           << " (at least 0.5)";
        return e >= 0.5 && ratio <= 0.5;
      },
      64, 48, false, 1000 },
    // the one pixel lit, 0.0388
    { "image-1x1", [](PointGIStressRig&) {}, 1.0, 0.019,
      [](PointGIStressRig&, const Frame& f, const Frame&, std::ostream& os) {
        os << "HDR image " << f.W << " x " << f.H << " (want 1 x 1)";
        return f.W == 1 && f.H == 1;
      },
      1, 1, false, 20000, false },
    // lit 0.494, mean 0.256
    { "image-large-direct", [](PointGIStressRig& r) { r.GI->SetBounces(0); }, 0.25, 0.13,
      [big](PointGIStressRig& r, const Frame& f, const Frame&, std::ostream& os) {
        os << "HDR image " << f.W << " x " << f.H << " (want " << big << " x " << big
           << "), bounces run " << r.GI->GetLastBouncesRun();
        return f.W == big && f.H == big && r.GI->GetLastBouncesRun() == 0;
      },
      big, big, true, 20000, false },
    { "image-large-gi",
      [](PointGIStressRig& r) {
        r.GI->SetNumberOfVPLs(4);
        r.GI->SetInterleave(1);
      },
      // lit 0.876, mean 0.292
      0.44, 0.15,
      [big](PointGIStressRig& r, const Frame& f, const Frame&, std::ostream& os) {
        os << "HDR image " << f.W << " x " << f.H << " (want " << big << " x " << big
           << "), bounces run " << r.GI->GetLastBouncesRun() << ", VPLs with flux " << LitVPLs(r);
        return f.W == big && f.H == big && r.GI->GetLastBouncesRun() == 1 && LitVPLs(r) == 4;
      },
      big, big, true, 20000, false },
    // Progressive frames at their maximum: frames accumulate, the mean stays finite and lit.
    { "progressive-1024", [](PointGIStressRig& r) { r.GI->SetProgressiveFrames(1024); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame&, const Frame& ref, std::ostream& os) {
        r.Window->Render();
        r.Window->Render();
        Frame g;
        g.Ran = r.GI->ReadHDRImage(r.Renderer, g.HDR, g.W, g.H);
        g.Stats = PointGIStressImageStats(g.HDR);
        const double e = PointGIStressRelRMSE(g.HDR, ref.HDR);
        os << "frames in the mean " << r.GI->GetAccumulatedFrames() << " (want 3), pending "
           << r.GI->GetAccumulationPending() << " (want 1), non-finite " << g.Stats.NonFinite
           << ", relRMSE of the 3-frame mean to the single frame " << e << " (above 0, under 0.5)";
        return r.GI->GetAccumulatedFrames() == 3 && r.GI->GetAccumulationPending() && g.Ran &&
          g.Stats.NonFinite == 0 && e > 0.0 && e < 0.5;
      } },
    // Every cloud refined (RefinePoints 1): the first picture without the edge clip planes,
    // which come in the background; once they are there the picture is the one a
    // RefinePoints-0 pass draws in its first frame (the default rig: 20,000 < 500,000).
    { "refine-points-1", [](PointGIStressRig& r) { r.GI->SetRefinePoints(1); }, 0.5, 0.15,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        const double first = PointGIStressRelRMSE(f.HDR, ref.HDR);
        r.GI->WaitForBackgroundWork();
        int renders = 0;
        do
        {
          r.Window->Render();
          r.GI->WaitForBackgroundWork();
        } while (r.GI->GetAccumulationPending() && ++renders < 12);
        Frame g;
        g.Ran = r.GI->ReadHDRImage(r.Renderer, g.HDR, g.W, g.H);
        const double refined = PointGIStressRelRMSE(g.HDR, ref.HDR);
        os << "first picture's relRMSE to the refined one " << first << " (above 0), after "
           << renders + 1 << " more render(s) " << refined << " (at most 1e-5)";
        return g.Ran && first > 0.0 && refined <= 1e-5;
      } },
    // Interactive renders with a budget of one point: one enlarged splat; with 0 (no
    // budget): every point, the still frame's image.
    { "interactive-budget-1",
      [](PointGIStressRig& r) {
        r.GI->SetInteractiveMode(vtkPointGIPass::INTERACTIVE_ALWAYS);
        r.GI->SetInteractivePointBudget(1);
      },
      // lit 0.311, mean 0.0731
      0.15, 0.036,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        os << "interactive " << r.GI->GetLastFrameInteractive() << ", lit fraction "
           << f.LitFraction << " (default " << ref.LitFraction << "), relRMSE to the still frame "
           << e << " (at least 0.3)";
        return r.GI->GetLastFrameInteractive() && e >= 0.3;
      } },
    { "interactive-budget-0",
      [](PointGIStressRig& r) {
        r.GI->SetInteractiveMode(vtkPointGIPass::INTERACTIVE_ALWAYS);
        r.GI->SetInteractivePointBudget(0);
      },
      0.5, 0.15,
      [](PointGIStressRig& r, const Frame& f, const Frame& ref, std::ostream& os) {
        const double e = PointGIStressRelRMSE(f.HDR, ref.HDR);
        os << "interactive " << r.GI->GetLastFrameInteractive() << ", relRMSE to the still frame "
           << e << " (at most 1e-6)";
        return r.GI->GetLastFrameInteractive() && e <= 1e-6;
      } },
  };

  // The same scene at the rig's defaults (bounces 1), per image size and point count.
  std::map<std::string, Frame> refs;
  for (const Setting& st : settings)
  {
    const std::string key = std::to_string(st.Width) + "x" + std::to_string(st.Height) + "/" +
      std::to_string(st.Points);
    if (!st.NeedsReference || refs.count(key))
    {
      continue;
    }
    caught.Messages->Reset();
    PointGIStressRig rig(st.Width, st.Height, st.Offscreen);
    Setup(rig, st.Points);
    refs[key] = RenderFrame(rig);
    const Frame& f = refs[key];
    std::cout << "default " << key << ": GI frame " << (f.Ran ? "yes" : "no") << ", lit fraction "
              << f.LitFraction << ", mean " << f.Stats.Mean << "\n";
    caught.Dump(("default " + key).c_str());
    POINTGI_STRESS_CHECK(f.Ran && caught.Messages->Errors == 0, "the default frame " << key << " failed");
  }

  for (const Setting& st : settings)
  {
    caught.Messages->Reset();
    auto t0 = std::chrono::steady_clock::now();
    PointGIStressRig rig(st.Width, st.Height, st.Offscreen);
    Setup(rig, st.Points);
    st.Apply(rig);
    const Frame f = RenderFrame(rig);
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::cout << st.Name << ": " << st.Width << "x" << st.Height << ", bounces "
              << rig.GI->GetBounces() << ", GI frame " << (f.Ran ? "yes" : "no") << ", lit pixels "
              << f.Stats.Lit << ", lit fraction " << f.LitFraction << " (at least "
              << st.MinLitFraction << "), mean " << f.Stats.Mean << " (at least " << st.MinMean
              << "), max " << f.Stats.Max << ", non-finite " << f.Stats.NonFinite << ", " << ms
              << " ms\n";
    caught.Dump(st.Name);
    if (st.ExpectError)
    {
      POINTGI_STRESS_CHECK(!f.Ran && caught.Messages->Errors > 0 && caught.Messages->Contains(st.ExpectError),
        st.Name << ": expected no frame and the error '" << st.ExpectError << "'");
      continue;
    }
    POINTGI_STRESS_CHECK(f.Ran, st.Name << ": no GI frame");
    POINTGI_STRESS_CHECK(caught.Messages->Errors == 0, st.Name << ": VTK reported an error");
    POINTGI_STRESS_CHECK(f.Stats.NonFinite == 0 && std::isfinite(f.Stats.Mean),
      st.Name << ": non-finite HDR values");
    POINTGI_STRESS_CHECK(f.LitFraction >= st.MinLitFraction,
      st.Name << ": lit fraction " << f.LitFraction << " under " << st.MinLitFraction);
    POINTGI_STRESS_CHECK(f.Stats.Mean >= st.MinMean,
      st.Name << ": mean radiance " << f.Stats.Mean << " under " << st.MinMean);
    const std::string key = std::to_string(st.Width) + "x" + std::to_string(st.Height) + "/" +
      std::to_string(st.Points);
    const Frame none;
    const Frame& ref = st.NeedsReference ? refs[key] : none;
    std::ostringstream os;
    const bool took = st.TookEffect(rig, f, ref, os);
    std::cout << "  effect: " << os.str() << (took ? "" : "  <- not seen") << "\n";
    POINTGI_STRESS_CHECK(took, st.Name << ": the setting did not take effect: " << os.str());
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
