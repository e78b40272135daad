#include "vtkPointGIView.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

void vtkPointGIView::SetFromCamera(vtkCamera* camera, double aspect, const double origin[3])
{
  // world (relative to origin) -> clip: the camera's matrix after a translation by the origin
  vtkNew<vtkMatrix4x4> t;
  t->SetElement(0, 3, origin[0]);
  t->SetElement(1, 3, origin[1]);
  t->SetElement(2, 3, origin[2]);
  vtkNew<vtkMatrix4x4> m;
  vtkMatrix4x4::Multiply4x4(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1), t, m);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      this->WorldToClip[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
  const double* p = camera->GetPosition();
  double dop[3];
  camera->GetDirectionOfProjection(dop);
  for (int i = 0; i < 3; ++i)
  {
    this->Eye[i] = static_cast<float>(p[i] - origin[i]);
    this->ViewDirection[i] = static_cast<float>(dop[i]);
  }
  this->Orthographic = camera->GetParallelProjection() ? 1 : 0;
}
