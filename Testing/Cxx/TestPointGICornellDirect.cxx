// Direct spot lighting and shadows on the built-in Cornell scene, through the
// Rendering module alone (no ParaView), against a PNG baseline.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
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
  gi->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  gi->SetLightPosition(lp);
  gi->SetLightFocalPoint(lf);
  gi->SetLightCutoffAngle(cutoff);
  gi->SetLightBeamAngle(beam);
  gi->SetLightIntensity(intensity);
  ren->SetPass(gi);

  double cp[3], cf[3], up[3], angle;
  scene->GetDefaultCamera(cp, cf, up, angle);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(cp);
  cam->SetFocalPoint(cf);
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);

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
