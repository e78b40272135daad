// Indirect light on the built-in Cornell scene (256 VPLs, imperfect shadow
// maps, geometry-aware filter) against a PNG baseline; `--interleave S` picks
// the interleaving, `--bounces K` the bounce count (default 1; the ctest
// entries run one bounce with S = 1 and S = 4, and 2, 3, 4 bounces with S = 4,
// as the paper's figure 9). The HDR output must
// be finite, and the indirect light must reach the parts of the room the spot
// does not light directly (the ceiling).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "PointGIRegressionTest.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <string>

int TestPointGICornellGI(int argc, char* argv[])
{
  int interleave = 4, bounces = 1;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--interleave")
    {
      interleave = std::atoi(argv[i + 1]);
    }
    if (std::string(argv[i]) == "--bounces")
    {
      bounces = std::atoi(argv[i + 1]);
    }
  }
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 320, 240);
  vtkPointGIPass* gi = view.GI;
  vtkRenderer* ren = view.Renderer;
  vtkRenderWindow* win = view.Window;
  gi->SetBounces(bounces);
  gi->SetBounceThreshold(0.0);
  gi->SetNumberOfVPLs(256);
  gi->SetInterleave(interleave);
  win->Render();

  std::vector<float> hdr;
  int w, h;
  if (!gi->ReadHDRImage(ren, hdr, w, h))
  {
    return EXIT_FAILURE;
  }
  // The top rows show the ceiling, outside the spot's cone: lit only indirectly.
  double top = 0.0;
  int n = 0;
  for (int y = h - 10; y < h; ++y)
  {
    for (int x = w / 4; x < 3 * w / 4; ++x)
    {
      top += hdr[3 * (y * w + x) + 1];
      ++n;
    }
  }
  for (float v : hdr)
  {
    if (!std::isfinite(v))
    {
      std::cerr << "non-finite HDR value\n";
      return EXIT_FAILURE;
    }
  }
  top /= n;
  std::cout << "mean ceiling radiance (green channel): " << top << "\n";
  if (!(top > 1e-3))
  {
    std::cerr << "the ceiling receives no indirect light\n";
    return EXIT_FAILURE;
  }
  const int ret = PointGIRegressionTestImage(win, argc, argv);
  gi->ReleaseGraphicsResources(win);
  return ret;
}
