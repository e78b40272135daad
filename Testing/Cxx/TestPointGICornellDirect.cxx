// Direct spot lighting and shadows on the built-in Cornell scene, through the
// Rendering module alone (no ParaView), against a PNG baseline.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "PointGITestUtilities.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int TestPointGICornellDirect(int argc, char* argv[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::CORNELL);
  scene->SetNumberOfPoints(60000);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetBounces(0); // direct light only
  ren->SetPass(gi);

  PointGIUseSceneCamera(scene, ren->GetActiveCamera());

  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(320, 240);
  win->AddRenderer(ren);
  win->Render();
  if (!gi->GetLastFrameRanGI())
  {
    std::cerr << "the GI stages did not run\n";
    return EXIT_FAILURE;
  }
  int ret = vtkRegressionTestImage(win);
  gi->ReleaseGraphicsResources(win);
  return ret == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
