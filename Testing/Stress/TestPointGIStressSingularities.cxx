// VPL singularities and dynamic range.
//
// Firefly bound. With the geometry clamp on (GeometryClamp c > 0, mean spacing
// h, dMin = c h), one VPL j adds to a receiver at most
//     Phi_j * fmax_Y * fmax_X / dMin^2                       (pgiVPLRadiance)
// times N / |subset| (interleaving: a pixel sums |subset| VPLs and scales by
// N / |subset|), where fmax = 1 / pi + ks (n + 2) / (2 pi) bounds the BRDF
// (diffuse albedo <= 1 plus the normalized Phong lobe, n the shininess). So
// every pixel of the indirect image (DirectLighting off), and the filtered
// image (a mean of such pixels), stays under
//     B = N * max_j |Phi_j| * fmax^2 / (c h)^2,
// computed here with the VPL fluxes read back from the GPU. With the default
// c = 3 and diffuse surfaces this is about 0.011 N max Phi / h^2.
//
// Cases:
//  corner         spot right in a corner of the room: VPLs next to receivers
//  corner-noclamp the same with GeometryClamp 0 (no bound; the output must stay finite)
//  glossy         shininess 1000, specular albedo 0.95 (paper, figure 14)
//  range          a narrow bright spot next to dark walls (>= 1e4 dynamic range); the
//                 image at 1e4 x the intensity is exactly 1e4 x the image (no overflow,
//                 no clamping, no half-float saturation), and at 1e30 W/sr it stays finite
#include "PointGIStressUtilities.h"

#include <algorithm>
#include <limits>

namespace
{
struct Result
{
  std::vector<float> HDR;
  std::vector<float> Flux; // RGBA per VPL
  double Spacing = 0.0;
  PointGIStressStats Stats;
  bool Ran = false;
};

Result Run(vtkPolyData* pd, const double lp[3], const double lf[3], double cutoff, double beam,
  double intensity, double clamp, double ks, double shininess, bool direct, int interleave,
  int vpls = 256)
{
  Result r;
  PointGIStressRig rig(128, 96);
  const double t[3] = { 0, 0, 0 };
  rig.SetData(pd);
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
  rig.GI->SetBounces(1);
  rig.GI->SetNumberOfVPLs(vpls);
  rig.GI->SetInterleave(interleave);
  rig.GI->SetGeometryClamp(clamp);
  rig.GI->SetDirectLighting(direct);
  rig.GI->SetLightPosition(const_cast<double*>(lp));
  rig.GI->SetLightFocalPoint(const_cast<double*>(lf));
  rig.GI->SetLightCutoffAngle(cutoff);
  rig.GI->SetLightBeamAngle(beam);
  rig.GI->SetLightIntensity(intensity);
  rig.Actor->GetProperty()->SetSpecular(ks);
  rig.Actor->GetProperty()->SetSpecularPower(shininess);
  r.Ran = rig.Render(r.HDR);
  int w, h;
  rig.GI->ReadResource(rig.Renderer, "vpl-flux", r.Flux, w, h);
  r.Spacing = rig.GI->GetPointBuffer()->GetLastMeanSpacing();
  r.Stats = PointGIStressImageStats(r.HDR);
  return r;
}

double LitFraction(const Result& r)
{
  return r.HDR.empty() ? 0.0 : static_cast<double>(r.Stats.Lit) / (r.HDR.size() / 3);
}

// Lower bounds (a black or nearly black image fails): the lit fraction and the
// mean radiance at least `minLit` and `minMean` (about half of what was
// measured on llvmpipe, printed next to them); the mean in a band: at most
// 4 x minMean (twice the measured).
#define POINTGI_STRESS_LOWER(r, minLit, minMean, what)                                            \
  do                                                                                               \
  {                                                                                                \
    std::cout << "  " << what << ": lit fraction " << LitFraction(r) << " (at least " << (minLit)  \
              << "), mean " << (r).Stats.Mean << " (band [" << (minMean) << ", " << 4 * (minMean)  \
              << "])\n";                                                                          \
    POINTGI_STRESS_CHECK(LitFraction(r) >= (minLit), what << ": too few lit pixels");             \
    POINTGI_STRESS_CHECK((r).Stats.Mean >= (minMean), what << ": too dark");                      \
    POINTGI_STRESS_CHECK((r).Stats.Mean <= 4 * (minMean), what << ": too bright");                \
  } while (0)

double FireflyBound(const Result& r, double clamp, double ks, double shininess, int interleave, int n)
{
  double maxPhi = 0.0;
  for (size_t j = 0; j + 3 < r.Flux.size(); j += 4)
  {
    maxPhi = std::max(maxPhi, static_cast<double>(std::max({ r.Flux[j], r.Flux[j + 1], r.Flux[j + 2] })));
  }
  const double pi = 3.14159265358979;
  const double fmax = 1.0 / pi + ks * (shininess + 2.0) / (2.0 * pi);
  const double dMin = clamp * r.Spacing;
  (void)interleave;
  return static_cast<double>(n) * maxPhi * fmax * fmax / (dMin * dMin);
}
}

// Lower bounds: about half of the measured lit fraction and mean (llvmpipe,
// 128 x 96, 40000 points); the mean must also stay under twice the measured.
//   corner, clamp 3: lit 0.771, mean 0.00693; clamp 0: lit 0.771, mean 0.0111
//   glossy indirect: lit 0.987, mean 0.227; with direct light: lit 0.998, mean 0.472
//   glossy, 16 VPLs, no interleave: lit 0.973, mean 0.1975
//   range (10 W/sr, direct + indirect): lit 0.794, mean 0.00248
#define CORNER_LIT 0.38
#define CORNER_MEAN 0.0035
#define CORNER0_MEAN 0.0055
#define GLOSSY_LIT 0.49
#define GLOSSY_MEAN 0.11
#define GLOSSYD_LIT 0.5
#define GLOSSYD_MEAN 0.24
#define GLOSSY16_LIT 0.49
#define GLOSSY16_MEAN 0.099
#define RANGE_LIT 0.4
#define RANGE_MEAN 0.0012

int TestPointGIStressSingularities(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;
  vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::CORNELL, 40000, 1);

  // Spot at the back right bottom corner (1, 0, -1.5) of the room (in view),
  // aiming into it: its VPLs sit on three walls within a few spacings of the
  // receivers the camera sees there.
  const double cornerPos[3] = { 0.93, 0.07, -1.43 };
  const double cornerAim[3] = { 1.0, 0.0, -1.5 };
  {
    Result r = Run(pd, cornerPos, cornerAim, 60, 50, 1.0, 3.0, 0.0, 1.0, false, 4);
    const double B = FireflyBound(r, 3.0, 0.0, 1.0, 4, 256);
    std::cout << "corner (clamp 3): indirect max " << r.Stats.Max << ", mean " << r.Stats.Mean
              << ", bound " << B << ", spacing " << r.Spacing << "\n";
    POINTGI_STRESS_CHECK(r.Ran && r.Stats.NonFinite == 0, "corner: non-finite output");
    POINTGI_STRESS_CHECK(r.Stats.Max <= B, "corner: firefly above the bound");
    POINTGI_STRESS_LOWER(r, CORNER_LIT, CORNER_MEAN, "corner (clamp 3) indirect");
    Result r0 = Run(pd, cornerPos, cornerAim, 60, 50, 1.0, 0.0, 0.0, 1.0, false, 4);
    std::cout << "corner (clamp 0): indirect max " << r0.Stats.Max << " ("
              << r0.Stats.Max / std::max(r.Stats.Max, 1e-30) << " x the clamped max), mean "
              << r0.Stats.Mean << ", relRMSE to the clamped image "
              << PointGIStressRelRMSE(r0.HDR, r.HDR) << "\n";
    POINTGI_STRESS_CHECK(r0.Ran && r0.Stats.NonFinite == 0, "corner without clamp: non-finite output");
    POINTGI_STRESS_LOWER(r0, CORNER_LIT, CORNER0_MEAN, "corner (clamp 0) indirect");
    // The clamp only lowers 1/d^2: without it no pixel is darker, so the mean
    // and the max are at least the clamped ones.
    POINTGI_STRESS_CHECK(r0.Stats.Mean >= r.Stats.Mean && r0.Stats.Max >= r.Stats.Max,
      "corner: the unclamped image is darker than the clamped one");
  }

  // Glossy: shininess 1000, specular albedo 0.95, the scene's own spot.
  {
    vtkNew<vtkPointGISceneSource> src;
    double lp[3], lf[3], cutoff, beam, intensity;
    src->GetDefaultLight(lp, lf, cutoff, beam, intensity);
    Result r = Run(pd, lp, lf, cutoff, beam, intensity, 3.0, 0.95, 1000.0, false, 4);
    const double B = FireflyBound(r, 3.0, 0.95, 1000.0, 4, 256);
    std::cout << "glossy (ks 0.95, n 1000): indirect max " << r.Stats.Max << ", mean "
              << r.Stats.Mean << ", bound " << B << "\n";
    POINTGI_STRESS_CHECK(r.Ran && r.Stats.NonFinite == 0, "glossy: non-finite output");
    POINTGI_STRESS_CHECK(r.Stats.Max <= B, "glossy: firefly above the bound");
    POINTGI_STRESS_LOWER(r, GLOSSY_LIT, GLOSSY_MEAN, "glossy indirect");
    Result rd = Run(pd, lp, lf, cutoff, beam, intensity, 3.0, 0.95, 1000.0, true, 4);
    std::cout << "glossy with direct light: max " << rd.Stats.Max << ", mean " << rd.Stats.Mean
              << "\n";
    POINTGI_STRESS_CHECK(rd.Ran && rd.Stats.NonFinite == 0, "glossy + direct: non-finite output");
    POINTGI_STRESS_LOWER(rd, GLOSSYD_LIT, GLOSSYD_MEAN, "glossy direct + indirect");
    // Direct light adds to the indirect image: its mean is larger.
    POINTGI_STRESS_CHECK(rd.Stats.Mean > r.Stats.Mean, "glossy: direct light adds nothing");
    Result r1 = Run(pd, lp, lf, cutoff, beam, intensity, 3.0, 0.95, 1000.0, false, 1, 16);
    POINTGI_STRESS_CHECK(r1.Ran && r1.Stats.NonFinite == 0, "glossy, 16 VPLs, no interleave: non-finite");
    POINTGI_STRESS_CHECK(r1.Stats.Max <= FireflyBound(r1, 3.0, 0.95, 1000.0, 1, 16),
      "glossy, 16 VPLs: firefly above the bound");
    POINTGI_STRESS_LOWER(r1, GLOSSY16_LIT, GLOSSY16_MEAN, "glossy 16 VPLs indirect");
  }

  // Dynamic range: a 3-degree spot on the floor of the dark (albedo 0.7) room.
  {
    const double lp[3] = { 0.0, 1.95, 0.0 };
    const double lf[3] = { 0.0, 0.0, 0.0 };
    Result a = Run(pd, lp, lf, 3.0, 2.0, 10.0, 3.0, 0.0, 1.0, true, 4);
    Result b = Run(pd, lp, lf, 3.0, 2.0, 10.0 * 1e4, 3.0, 0.0, 1.0, true, 4);
    Result c = Run(pd, lp, lf, 3.0, 2.0, 1e30, 3.0, 0.0, 1.0, true, 4);
    std::vector<float> scaled(a.HDR);
    for (float& v : scaled)
    {
      v *= 1e4f;
    }
    const double e = PointGIStressRelRMSE(b.HDR, scaled);
    std::cout << "range: max " << a.Stats.Max << ", smallest lit " << a.Stats.MinLit
              << ", dynamic range " << a.Stats.Max / std::max(a.Stats.MinLit, 1e-30)
              << "; 1e4 x intensity vs 1e4 x image relRMSE " << e << "; at 1e30 W/sr max "
              << c.Stats.Max << ", non-finite " << c.Stats.NonFinite << "\n";
    POINTGI_STRESS_CHECK(a.Ran && a.Stats.NonFinite == 0, "range: non-finite");
    POINTGI_STRESS_CHECK(a.Stats.Max / std::max(a.Stats.MinLit, 1e-30) >= 1e4,
      "range: the scene does not span 1e4");
    POINTGI_STRESS_CHECK(e <= 1e-5, "range: the image is not linear in the intensity");
    POINTGI_STRESS_CHECK(c.Ran && c.Stats.NonFinite == 0, "range: 1e30 W/sr gives non-finite values");
    POINTGI_STRESS_LOWER(a, RANGE_LIT, RANGE_MEAN, "range 10 W/sr");
    // The image scales with the intensity: at 1e4 x and at 1e30 / 10 = 1e29 x
    // the mean is that multiple of a's (within 1%), not black, not clamped.
    const double k4 = b.Stats.Mean / std::max(a.Stats.Mean, 1e-300);
    const double k29 = c.Stats.Mean / std::max(a.Stats.Mean, 1e-300);
    std::cout << "  range: mean ratio at 1e4 x intensity " << k4 << ", at 1e29 x " << k29
              << " (each within 1% of the intensity ratio)\n";
    POINTGI_STRESS_CHECK(std::abs(k4 / 1e4 - 1.0) <= 0.01, "range: 1e4 x intensity, mean ratio " << k4);
    POINTGI_STRESS_CHECK(std::abs(k29 / 1e29 - 1.0) <= 0.01, "range: 1e29 x intensity, mean ratio " << k29);
  }
  caught.Dump("singularities");
  POINTGI_STRESS_CHECK(caught.Messages->Errors == 0, "errors were reported");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
