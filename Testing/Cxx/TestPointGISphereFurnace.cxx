// The sphere furnace: inside a closed sphere of radius R with uniform albedo rho
// and a spot at its centre emitting the flux Phi (I times the cone's effective
// solid angle), every wall point receives the same one-bounce radiance
//     L1 = rho^2 Phi / (4 pi^2 R^2)
// (the geometry term between two points of a sphere is 1 / (4 R^2)). Indirect
// light only (direct off); pixels outside the lit cap (beyond the cutoff plus a
// margin) are checked: the mean within 2% of L1 and the pixel-to-pixel spread
// (standard deviation / mean) under 5%.
#include "PointGITestUtilities.h"
#include "PointGIPathCheck.h"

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
  PointGISceneView view =
    PointGIMakeSceneView(vtkPointGISceneSource::SPHERE, 100000, 160, 160);
  vtkPointGISceneSource* scene = view.Scene;
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(vpls);
  gi->SetInterleave(interleave);
  gi->SetDirectLighting(false);
  gi->SetGeometryClamp(clamp);
  gi->SetIndirectVisibility(visibility);
  gi->SetPullPushIterations(pullPush);
  gi->SetISMResolution(ismRes);
  gi->SetISMBias(ismBias);
  win->Render();

  const PointGIFurnaceWall wall = PointGIMeasureFurnaceWall(gi, ren, scene);
  if (!wall.Valid)
  {
    std::cerr << "no HDR image\n";
    return EXIT_FAILURE;
  }
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const double rho = 0.5, R = 1.0;
  const double phi = intensity * PointGISpotSolidAngle(beam * M_PI / 180, cutoff * M_PI / 180);
  const double L1 = rho * rho * phi / (4 * M_PI * M_PI * R * R);
  const double mean = wall.Mean, sd = wall.Deviation;
  const int n = wall.Pixels, nonfinite = wall.NonFinite;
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
  const bool paths = PointGICheckForcedPaths(gi, "furnace");
  gi->ReleaseGraphicsResources(win);
  bool ok = paths && n > 2000 && nonfinite == 0 && std::fabs(mean / L1 - 1) <= 0.02 && sd / mean <= 0.05;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
