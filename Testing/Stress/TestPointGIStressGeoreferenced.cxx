// Georeferenced coordinates and scale: the Cornell scene translated by
// (636000, 849000, 400) and by (5e6, 5e6, 0) (as point coordinates, and once
// through the actor's matrix), and scaled by 1e-3 and 1e3 (light intensity
// times s^2), camera and light moved with it, must render the same linear HDR
// image as the scene at the origin:
//   direct light only:  relative RMSE <= 1e-3;
//   with one bounce:    relative RMSE <= the run-to-run noise measured here,
//                       the difference between two samplings (seeds) of the
//                       same scene, and <= 1e-2.
// `--mode translate` or `--mode scale` picks the cases.
#include "PointGIStressUtilities.h"

#include <cstring>

namespace
{
struct Case
{
  const char* Name;
  double Scale;
  double T[3];
  bool ActorMatrix;
};

bool RenderCase(vtkPolyData* base, const Case& c, int bounces, std::vector<float>& hdr)
{
  PointGIStressRig rig(160, 120);
  rig.GI->SetBounces(bounces);
  rig.GI->SetNumberOfVPLs(128);
  vtkSmartPointer<vtkPolyData> data;
  if (c.ActorMatrix)
  {
    data = base;
    rig.Actor->SetScale(c.Scale);
    rig.Actor->SetPosition(c.T[0], c.T[1], c.T[2]);
  }
  else
  {
    data = PointGIStressTransformed(base, c.Scale, c.T);
  }
  rig.SetData(data);
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, c.Scale, c.T);
  return rig.Render(hdr);
}
}

int TestPointGIStressGeoreferenced(int argc, char* argv[])
{
  std::string mode = "translate";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--mode"))
    {
      mode = argv[i + 1];
    }
  }
  int failures = 0;
  PointGIStressCatch caught;
  vtkSmartPointer<vtkPolyData> base = PointGIStressScene(vtkPointGISceneSource::CORNELL, 40000, 1);
  vtkSmartPointer<vtkPolyData> other = PointGIStressScene(vtkPointGISceneSource::CORNELL, 40000, 2);
  const Case origin = { "origin", 1.0, { 0, 0, 0 }, false };

  std::vector<float> refDirect, refGI, refGI2, otherGI;
  POINTGI_STRESS_CHECK(RenderCase(base, origin, 0, refDirect), "reference direct render");
  POINTGI_STRESS_CHECK(RenderCase(base, origin, 1, refGI), "reference GI render");
  POINTGI_STRESS_CHECK(RenderCase(base, origin, 1, refGI2), "reference GI render (again)");
  POINTGI_STRESS_CHECK(RenderCase(other, origin, 1, otherGI), "GI render, seed 2");
  const double repeat = PointGIStressRelRMSE(refGI2, refGI);
  const double noise = PointGIStressRelRMSE(otherGI, refGI);
  std::cout << "GI run-to-run: same input twice relRMSE " << repeat
            << "; another sampling (seed 2) relRMSE " << noise << " (the noise bound)\n";
  POINTGI_STRESS_CHECK(repeat <= 1e-6, "the same frame twice differs");
  const double giBound = std::min(noise, 1e-2);
  // Lower bounds, so that two black images (relative RMSE 0) fail: every image
  // has a lit fraction and a mean of at least about half the measured ones
  // (llvmpipe, 160 x 120: direct lit 0.509, mean 0.245; one bounce lit 0.998,
  // mean 0.309, the same in every case to 1e-5).
  const double minLitDirect = 0.25, minMeanDirect = 0.12, minLitGI = 0.5, minMeanGI = 0.15;
  auto lower = [&](const std::vector<float>& img, bool gi, const std::string& what) {
    const PointGIStressStats st = PointGIStressImageStats(img);
    const double lit = img.empty() ? 0.0 : static_cast<double>(st.Lit) / (img.size() / 3);
    const double minLit = gi ? minLitGI : minLitDirect, minMean = gi ? minMeanGI : minMeanDirect;
    std::cout << "  " << what << ": lit fraction " << lit << " (at least " << minLit << "), mean "
              << st.Mean << " (at least " << minMean << ")\n";
    POINTGI_STRESS_CHECK(lit >= minLit, what << ": too few lit pixels");
    POINTGI_STRESS_CHECK(st.Mean >= minMean, what << ": too dark");
  };
  lower(refDirect, false, "origin direct");
  lower(refGI, true, "origin GI");
  // The bounce adds light: the GI image is brighter than the direct one
  // (measured 1.26 x; at least 1.1 x).
  {
    const double ratio = PointGIStressImageStats(refGI).Mean /
      std::max(PointGIStressImageStats(refDirect).Mean, 1e-300);
    std::cout << "  origin: GI mean / direct mean " << ratio << " (at least 1.1)\n";
    POINTGI_STRESS_CHECK(ratio >= 1.1, "the bounce adds no light: GI / direct mean " << ratio);
  }

  std::vector<Case> cases;
  if (mode == "translate")
  {
    cases = { { "translate(636000,849000,400)", 1.0, { 636000.0, 849000.0, 400.0 }, false },
      { "translate(5e6,5e6,0)", 1.0, { 5.0e6, 5.0e6, 0.0 }, false },
      { "actor-matrix translate(5e6,5e6,0)", 1.0, { 5.0e6, 5.0e6, 0.0 }, true } };
  }
  else
  {
    cases = { { "scale 1e-3", 1.0e-3, { 0, 0, 0 }, false }, { "scale 1e3", 1.0e3, { 0, 0, 0 }, false },
      { "actor-matrix scale 1e3", 1.0e3, { 0, 0, 0 }, true },
      { "scale 1e-3 + translate(636000,849000,400)", 1.0e-3, { 636000.0, 849000.0, 400.0 },
        false } };
  }
  for (const Case& c : cases)
  {
    std::vector<float> direct, gi;
    POINTGI_STRESS_CHECK(RenderCase(base, c, 0, direct), c.Name << ": direct render");
    POINTGI_STRESS_CHECK(RenderCase(base, c, 1, gi), c.Name << ": GI render");
    const double eD = PointGIStressRelRMSE(direct, refDirect);
    const double eG = PointGIStressRelRMSE(gi, refGI);
    PointGIStressStats sD = PointGIStressImageStats(direct), sG = PointGIStressImageStats(gi);
    std::cout << c.Name << ": direct relRMSE " << eD << " (bound 1e-3), GI relRMSE " << eG
              << " (bound " << giBound << "); lit pixels " << sD.Lit << " / "
              << PointGIStressImageStats(refDirect).Lit << "\n";
    POINTGI_STRESS_CHECK(sD.NonFinite == 0 && sG.NonFinite == 0, c.Name << ": non-finite HDR");
    lower(direct, false, std::string(c.Name) + " direct");
    lower(gi, true, std::string(c.Name) + " GI");
    POINTGI_STRESS_CHECK(eD <= 1e-3, c.Name << ": direct image differs, relRMSE " << eD);
    POINTGI_STRESS_CHECK(eG <= giBound, c.Name << ": GI image differs, relRMSE " << eG);
  }
  caught.Dump(mode.c_str());
  POINTGI_STRESS_CHECK(caught.Messages->Errors == 0, "errors were reported");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
