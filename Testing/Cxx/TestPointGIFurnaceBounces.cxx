// The sphere furnace, bounce by bounce: inside a closed sphere of radius R with
// uniform albedo rho and a spot of flux Phi, the k-th indirect bounce adds the
// same radiance everywhere on the wall,
//     L_k = rho^(k+1) Phi / (4 pi^2 R^2),
// (each reflection inside a sphere multiplies the radiance by rho: the form
// factor from any wall point to the whole sphere is 1). Direct light off; the
// mean radiance over the pixels away from the lit cap (as in
// TestPointGISphereFurnace) is measured with Bounces = 1 .. 4 (no early stop),
// for both VPL transports; the k-th bounce's mean is the increase from
// Bounces = k - 1 to k. Previous-VPL-only (the default): each bounce within 3%
// of L_k. Full transport (direct + previous): there the k-th bounce is the
// difference of two independent estimates (the last set's flux, which holds
// bounces 2..k, minus the previous frame's), so its noise is that of both;
// it is held to 12% per bounce. Both: the sum within 3% of the geometric series.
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
#include <string>
#include <vector>

int TestPointGIFurnaceBounces(int argc, char* argv[])
{
  // --light-side-budget B: the ISM and redistribution stages on a subset of B points.
  vtkIdType budget = 1000000;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--light-side-budget")
    {
      budget = std::atoi(argv[i + 1]);
    }
  }
  PointGISceneView view =
    PointGIMakeSceneView(vtkPointGISceneSource::SPHERE, 100000, 160, 160);
  vtkPointGISceneSource* scene = view.Scene;
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetNumberOfVPLs(256);
  gi->SetDirectLighting(false);
  gi->SetBounceThreshold(0.0);
  gi->SetLightSidePointBudget(budget);

  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const double rho = 0.5, R = 1.0;
  const double phi = intensity * PointGISpotSolidAngle(beam * M_PI / 180, cutoff * M_PI / 180);
  const double L1 = rho * rho * phi / (4 * M_PI * M_PI * R * R);

  bool ok = true;
  for (int chain = 0; chain <= 1; ++chain)
  {
    gi->SetPreviousVPLOnly(chain == 1);
    double previous = 0.0, sum = 0.0, series = 0.0;
    for (int k = 1; k <= 4; ++k)
    {
      gi->SetBounces(k);
      win->Render();
      const PointGIFurnaceWall wall = PointGIMeasureFurnaceWall(gi, ren, scene);
      const double mean = wall.Mean;
      const int count = wall.Pixels, nonfinite = wall.NonFinite;
      const double added = mean - previous;
      const double Lk = L1 * std::pow(rho, k - 1);
      previous = mean;
      sum += added;
      series += Lk;
      const bool good = count > 2000 && nonfinite == 0 && gi->GetLastBouncesRun() == k &&
        std::fabs(added / Lk - 1.0) <= (chain ? 0.03 : 0.12);
      std::printf("%s bounce %d: added %.6g, analytic %.6g (%+.2f%%), %d pixels, %d non-finite%s\n",
        chain ? "previous-VPL-only" : "full", k, added, Lk, 100.0 * (added / Lk - 1.0), count,
        nonfinite, good ? "" : "  <- FAIL");
      ok = ok && good;
    }
    const bool good = std::fabs(sum / series - 1.0) <= 0.03;
    std::printf("%s: bounces 1-4 sum %.6g, geometric series %.6g (%+.2f%%)%s\n",
      chain ? "previous-VPL-only" : "full", sum, series, 100.0 * (sum / series - 1.0),
      good ? "" : "  <- FAIL");
    ok = ok && good;
  }
  ok = PointGICheckForcedPaths(gi, "furnace bounces") && ok;
  gi->ReleaseGraphicsResources(win);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
