// Indirect shadow (paper figure 6): a directly lit wall, the floor, and a box
// between them.
// CORNELL scene, indirect light only. The spot stands at (0.2, 1.4, -0.2) and
// aims along +x at the right (green) wall, cutoff 20 / beam 15 degrees, so it
// lights only a disk of radius ~0.3 on that wall (centre (1, 1.4, -0.2)); all
// VPLs lie there. Two floor regions at the same distance from the wall,
// x in [-0.97, -0.82], mirrored about the lit disk's plane z = -0.2:
//   shadowed: z in [-0.70, -0.40], behind the tall box as seen from the disk;
//   open:     z in [ 0.00,  0.30], nothing between it and the disk.
// (Checked analytically: the segments from the regions' sample points to the
// disk's centre are blocked / unblocked by the scene's rectangles.) The camera
// looks down on both from above x = -0.85, so the box hides neither.
// Ratio = mean radiance(shadowed) / mean radiance(open): < ShadowBound with
// the ISM visibility, > 0.9 with visibility forced to 1 (by symmetry ~1).
#include "PointGITestGeometry.h"
#include "PointGITestUtilities.h"
#include "PointGIPathCheck.h"

#include "vtkActor.h"
#include "vtkCamera.h"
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

namespace
{
const double ShadowBound = 0.25; // measured 0.073 (60k points, 256 VPLs)
}

int TestPointGIIndirectShadow(int, char*[])
{
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 128, 128);
  vtkPointGISceneSource* scene = view.Scene;
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  const double zc = -0.2;
  gi->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  gi->SetLightPosition(0.2, 1.4, zc);
  gi->SetLightFocalPoint(1.0, 1.4, zc);
  gi->SetLightCutoffAngle(20.0);
  gi->SetLightBeamAngle(15.0);
  gi->SetLightIntensity(10.0);
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(256);
  gi->SetInterleave(1);
  gi->SetFilter(false);
  gi->SetDirectLighting(false);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(-0.85, 1.9, -0.2);
  cam->SetFocalPoint(-0.85, 0.0, -0.2);
  cam->SetViewUp(1, 0, 0);
  cam->SetViewAngle(70.0);

  const std::vector<PointGITestRect> rects = PointGITestSceneRects(scene);
  const glm::dvec3 disk(1.0, 1.4, zc);
  auto region = [&](double x, double z) {
    if (x < -0.97 || x > -0.82)
      return 0;
    if (z >= -0.70 && z <= -0.40)
      return 1; // shadowed
    if (z >= 0.0 && z <= 0.30)
      return 2; // open
    return 0;
  };
  // The set-up's premise, analytically.
  int setupBad = 0;
  for (double x = -0.97; x <= -0.82; x += 0.05)
  {
    for (double dz = 0.0; dz <= 0.3; dz += 0.05)
    {
      setupBad += PointGITestSegmentBlocked(rects, glm::dvec3(x, 0.0, -0.70 + dz), disk, 0.01) ? 0 : 1;
      setupBad += PointGITestSegmentBlocked(rects, glm::dvec3(x, 0.0, 0.0 + dz), disk, 0.01) ? 1 : 0;
    }
  }

  double ratio[2] = { 0.0, 0.0 };
  int counts[2][2] = { { 0, 0 }, { 0, 0 } };
  double means[2][2] = { { 0, 0 }, { 0, 0 } };
  for (int pass = 0; pass < 2; ++pass)
  {
    gi->SetIndirectVisibility(pass == 0);
    win->Render();
    std::vector<float> hdr, pos, nrm;
    int w, h, pw, ph;
    if (!gi->ReadHDRImage(ren, hdr, w, h) || !gi->ReadResource(ren, "camera-position", pos, pw, ph) ||
      !gi->ReadResource(ren, "camera-normal", nrm, pw, ph) || pw != w || ph != h)
    {
      std::cerr << "no HDR image\n";
      return EXIT_FAILURE;
    }
    const double* o = gi->GetPointBuffer()->GetOrigin();
    double sum[2] = { 0, 0 };
    int n[2] = { 0, 0 };
    for (int i = 0; i < w * h; ++i)
    {
      const float* p = &pos[4 * i];
      if (p[3] <= 0.0f || nrm[4 * i + 1] < 0.9f)
      {
        continue;
      }
      double x = p[0] + o[0], y = p[1] + o[1], z = p[2] + o[2];
      int r = std::fabs(y) < 0.02 ? region(x, z) : 0;
      if (r == 0)
      {
        continue;
      }
      const float* c = &hdr[3 * i];
      sum[r - 1] += 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
      ++n[r - 1];
    }
    for (int k = 0; k < 2; ++k)
    {
      counts[pass][k] = n[k];
      means[pass][k] = n[k] ? sum[k] / n[k] : 0.0;
    }
    ratio[pass] = means[pass][1] > 0.0 ? means[pass][0] / means[pass][1] : 1e9;
  }
  std::printf("indirect shadow: premise violations %d; ISM visibility: shadowed %g (%d px), open %g "
              "(%d px), ratio %.4f (bound < %.2f); visibility 1: shadowed %g (%d px), open %g (%d "
              "px), ratio %.4f (bound > 0.9)\n",
    setupBad, means[0][0], counts[0][0], means[0][1], counts[0][1], ratio[0], ShadowBound,
    means[1][0], counts[1][0], means[1][1], counts[1][1], ratio[1]);
  const bool paths = PointGICheckForcedPaths(gi, "indirect shadow");
  gi->ReleaseGraphicsResources(win);
  const bool enough = counts[0][0] > 50 && counts[0][1] > 50;
  return (paths && setupBad == 0 && enough && ratio[0] < ShadowBound && ratio[1] > 0.9)
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}
