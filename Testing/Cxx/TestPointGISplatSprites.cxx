// The camera G-buffer's point-sprite splats (PointSpriteSplats, default on)
// against quads for every splat, on the Cornell scene:
//  - from the scene's camera (splats of a few pixels): the sprite path ran, no
//    hole appears (every pixel the quads cover is covered), and the images
//    differ only at surface edges, where the depth test decides between
//    crossing splats by their centres' depth: at most 5% of the pixels differ
//    by more than 1e-3 and the mean radiance agrees within 2% (measured: 0.95%
//    and a mean ratio of 1.0002 with splats clipped at edges and the sprites
//    centred just outside the view drawn as quads; 3.6% and 0.9% before; with
//    whole disks, against the path-traced reference, the sprites' error was
//    the lower one, relMSE 0.196 against 0.235 at 100k points, see the README);
//  - close to a wall (splats far over the sprite limit, drawn as quads through
//    the large-splat list): the same holds, so no splat is lost between the two
//    passes.
// The per-point indirect cache is off: the quad path has no point ids, so it
// would compare per-point with per-pixel indirect light.
#include "PointGITestUtilities.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
bool Compare(PointGISceneView& v, const char* what)
{
  std::vector<float> sprites, quads, pos;
  int w, h;
  v.GI->SetPointSpriteSplats(true);
  const int before = v.GI->GetNumberOfSpritePasses();
  v.Window->Render();
  const bool ran = v.GI->GetNumberOfSpritePasses() > before;
  v.GI->ReadHDRImage(v.Renderer, sprites, w, h);
  std::vector<float> spritePos;
  int pw, ph;
  v.GI->ReadResource(v.Renderer, "camera-position", spritePos, pw, ph);
  v.GI->SetPointSpriteSplats(false);
  v.Window->Render();
  v.GI->ReadHDRImage(v.Renderer, quads, w, h);
  v.GI->ReadResource(v.Renderer, "camera-position", pos, pw, ph);
  int differing = 0, holes = 0, covered = 0;
  double ms = 0, mq = 0;
  for (int i = 0; i < w * h; ++i)
  {
    double d = 0;
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::fabs(double(sprites[3 * i + c]) - quads[3 * i + c]));
      ms += sprites[3 * i + c];
      mq += quads[3 * i + c];
    }
    differing += d > 1e-3 ? 1 : 0;
    if (pos[4 * i + 3] > 0.0f)
    {
      ++covered;
      holes += spritePos[4 * i + 3] > 0.0f ? 0 : 1;
    }
  }
  const double frac = double(differing) / (w * h);
  const bool ok = ran && covered > 0 && holes == 0 && frac <= 0.05 && std::fabs(ms / mq - 1.0) <= 0.02;
  std::printf("%s %s: sprite pass ran %d, %d covered pixels, %d holes, %.2f%% pixels differ, "
              "mean ratio %.4f\n",
    ok ? "ok  " : "FAIL", what, ran ? 1 : 0, covered, holes, 100.0 * frac, ms / mq);
  return ok;
}
}

int TestPointGISplatSprites(int, char*[])
{
  PointGISceneView v = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 200, 150);
  v.GI->SetBounces(1);
  v.GI->SetNumberOfVPLs(64);
  v.GI->SetCacheIndirectLight(false);
  bool ok = Compare(v, "scene camera");
  vtkCamera* cam = v.Renderer->GetActiveCamera();
  cam->SetPosition(0.0, 1.0, -0.85); // 15 cm from the back wall
  cam->SetFocalPoint(0.0, 1.0, -1.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  v.Renderer->ResetCameraClippingRange();
  ok = Compare(v, "close to the back wall") && ok;
  v.GI->ReleaseGraphicsResources(v.Window);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
