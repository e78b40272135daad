// Direct spot lighting and shadows on the built-in Cornell scene, through the
// Rendering module alone (no ParaView), against a PNG baseline.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "PointGIPathCheck.h"
#include "PointGITestUtilities.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "PointGIRegressionTest.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int TestPointGICornellDirect(int argc, char* argv[])
{
  PointGISceneView view = PointGIMakeSceneView(vtkPointGISceneSource::CORNELL, 60000, 320, 240);
  vtkPointGIPass* gi = view.GI;
  vtkRenderWindow* win = view.Window;
  view.Actor->GetMapper()->ScalarVisibilityOff();
  gi->SetBounces(0); // direct light only
  win->Render();
  if (!gi->GetLastFrameRanGI())
  {
    std::cerr << "the GI stages did not run\n";
    return EXIT_FAILURE;
  }
  // The -lightvis variant (POINTGI_LIGHT_GBUFFER=visibility) must have taken that path.
  const bool path = PointGICheckForcedPaths(gi, "Cornell direct");
  const int ret = PointGIRegressionTestImage(win, argc, argv);
  gi->ReleaseGraphicsResources(win);
  return path ? ret : EXIT_FAILURE;
}
