// Non-GI props next to a GI cloud: an opaque cone (another dataset) is
// depth-composited with the GI points and shaded by VTK as usual, a text actor
// (overlay) is drawn on top, and the renderer fills only the right half of the
// window (a viewport that is not the whole window) while the left half holds a
// plain renderer.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkConeSource.h"
#include "vtkNew.h"
#include "PointGITestUtilities.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "PointGIRegressionTest.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestPointGIComposite(int argc, char* argv[])
{
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetNumberOfPoints(40000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> cloud;
  cloud->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(cloud);

  vtkNew<vtkConeSource> coneSource;
  coneSource->SetCenter(-0.5, 0.4, 0.0);
  coneSource->SetDirection(0, 1, 0);
  coneSource->SetHeight(0.8);
  coneSource->SetRadius(0.3);
  coneSource->SetResolution(24);
  vtkNew<vtkPolyDataMapper> coneMapper;
  coneMapper->SetInputConnection(coneSource->GetOutputPort());
  vtkNew<vtkActor> cone;
  cone->SetMapper(coneMapper);
  cone->GetProperty()->SetColor(0.2, 0.4, 1.0);

  vtkNew<vtkTextActor> text;
  text->SetInput("PointGI");
  text->GetTextProperty()->SetFontSize(18);
  text->GetTextProperty()->SetColor(1.0, 1.0, 0.0);
  text->SetPosition(10, 10);

  vtkNew<vtkRenderer> ren;
  ren->SetViewport(0.5, 0.0, 1.0, 1.0);
  ren->SetBackground(0.1, 0.1, 0.2);
  ren->AddActor(cloud);
  ren->AddActor(cone);
  ren->AddActor2D(text);
  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetExposure(1.0); // the window image meets its baseline at a fixed exposure
  gi->SetBounces(0); // direct light only
  gi->SetToneMapping(vtkPointGIPass::TONEMAP_REINHARD);
  ren->SetPass(gi);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, 3.0, 3.0);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(40);

  vtkNew<vtkRenderer> left;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  left->SetBackground(0.3, 0.1, 0.1);
  vtkNew<vtkPolyDataMapper> coneMapper2;
  coneMapper2->SetInputConnection(coneSource->GetOutputPort());
  vtkNew<vtkActor> cone2;
  cone2->SetMapper(coneMapper2);
  left->AddActor(cone2);

  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(400, 200);
  win->AddRenderer(left);
  win->AddRenderer(ren);
  win->Render();
  left->ResetCamera();
  win->Render();
  if (!gi->GetLastFrameRanGI())
  {
    std::cerr << "the GI stages did not run\n";
    return EXIT_FAILURE;
  }
  const int ret = PointGIRegressionTestImage(win, argc, argv);
  gi->ReleaseGraphicsResources(win);
  return ret;
}
