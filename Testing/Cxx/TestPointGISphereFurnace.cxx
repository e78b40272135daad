// The sphere furnace: inside a closed sphere of radius R with uniform albedo rho
// and a spot at its centre emitting the flux Phi (I times the cone's effective
// solid angle), every wall point receives the same one-bounce radiance
//     L1 = rho^2 Phi / (4 pi^2 R^2)
// (the geometry term between two points of a sphere is 1 / (4 R^2)). Indirect
// light only (direct off); pixels outside the lit cap (beyond the cutoff plus a
// margin) are checked: the mean within 2% of L1 and the pixel-to-pixel spread
// (standard deviation / mean) under 5%.
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

int TestPointGISphereFurnace(int argc, char* argv[])
{
  int vpls = 256, interleave = 4;
  double clamp = 1.0, ismBias = 0.03;
  int pullPush = 2, ismRes = 64;
  bool visibility = true;
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--no-visibility")
      visibility = false;
  }
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--pull-push")
      pullPush = std::atoi(argv[i + 1]);
    if (std::string(argv[i]) == "--ism-resolution")
      ismRes = std::atoi(argv[i + 1]);
    if (std::string(argv[i]) == "--ism-bias")
      ismBias = std::atof(argv[i + 1]);
    if (std::string(argv[i]) == "--clamp")
      clamp = std::atof(argv[i + 1]);
    if (std::string(argv[i]) == "--vpls")
      vpls = std::atoi(argv[i + 1]);
    if (std::string(argv[i]) == "--interleave")
      interleave = std::atoi(argv[i + 1]);
  }
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::SPHERE);
  scene->SetNumberOfPoints(100000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(vpls);
  gi->SetInterleave(interleave);
  gi->SetDirectLighting(false);
  gi->SetGeometryClamp(clamp);
  gi->SetIndirectVisibility(visibility);
  gi->SetPullPushIterations(pullPush);
  gi->SetISMResolution(ismRes);
  gi->SetISMBias(ismBias);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  PointGIUseSceneCamera(scene, ren->GetActiveCamera());
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(160, 160);
  win->AddRenderer(ren);
  win->Render();

  std::vector<float> hdr, pos;
  int w, h, pw, ph;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || !gi->ReadResource(ren, "camera-position", pos, pw, ph))
  {
    std::cerr << "no HDR image\n";
    return EXIT_FAILURE;
  }
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const double rho = 0.5, R = 1.0;
  const double phi = intensity * PointGISpotSolidAngle(beam * M_PI / 180, cutoff * M_PI / 180);
  const double L1 = rho * rho * phi / (4 * M_PI * M_PI * R * R);
  const double* origin = gi->GetPointBuffer()->GetOrigin();
  double axis[3] = { lf[0] - lp[0], lf[1] - lp[1], lf[2] - lp[2] };
  double an = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  double sum = 0, sum2 = 0;
  int n = 0, nonfinite = 0;
  for (int i = 0; i < w * h; ++i)
  {
    const float* p = &pos[4 * i];
    if (p[3] <= 0.0f)
    {
      continue;
    }
    double d[3] = { p[0] + origin[0] - lp[0], p[1] + origin[1] - lp[1], p[2] + origin[2] - lp[2] };
    double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double c = (d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2]) / (dn * an);
    double theta = std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / M_PI;
    if (theta < cutoff + 10.0)
    {
      continue; // the lit cap and a margin around it
    }
    double v = hdr[3 * i];
    if (!std::isfinite(v))
    {
      ++nonfinite;
      continue;
    }
    sum += v;
    sum2 += v * v;
    ++n;
  }
  const double mean = n ? sum / n : 0.0;
  const double sd = n ? std::sqrt(std::max(0.0, sum2 / n - mean * mean)) : 0.0;
  std::printf("furnace: Phi %.6f W, L1 analytic %.6g, measured mean %.6g over %d pixels "
              "(%.2f%% off), spread sd/mean %.2f%%, %d non-finite\n",
    phi, L1, mean, n, 100 * (mean / L1 - 1), 100 * sd / mean, nonfinite);
  {
    std::vector<float> imp, flux;
    int iw, ih, fw, fh;
    if (gi->ReadResource(ren, "light-importance", imp, iw, ih) &&
      gi->ReadResource(ren, "vpl-flux", flux, fw, fh))
    {
      double g = 0, f = 0;
      for (int i = 0; i < iw * ih; ++i)
        g += imp[4 * i + 1];
      for (int i = 0; i < fw * fh; ++i)
        f += flux[4 * i];
      std::printf("diagnostics: sum of texel flux weights %.6f (expected %.6f), sum of VPL flux %.6f\n",
        g, phi / intensity, f);
    }
  }
  gi->ReleaseGraphicsResources(win);
  bool ok = n > 2000 && nonfinite == 0 && std::fabs(mean / L1 - 1) <= 0.02 && sd / mean <= 0.05;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
