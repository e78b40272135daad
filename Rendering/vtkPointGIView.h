/**
 * @file   vtkPointGIView.h
 * @brief  A view of the GI stages (the camera's, or a light's for its light G-buffer).
 *
 * Matrices are column-major floats; world positions are relative to the point
 * buffer's origin (vtkPointGIPointBuffer::GetOrigin), so that float precision
 * holds at georeferenced coordinates.
 */
#ifndef vtkPointGIView_h
#define vtkPointGIView_h

#include "PointGIRenderingModule.h" // for export macro

class vtkCamera;

struct POINTGIRENDERING_EXPORT vtkPointGIView
{
  float WorldToClip[16];
  float Eye[3];
  float ViewDirection[3];
  int Orthographic = 0;
  /// Near clipping distance (the light view's reversed depth near / w).
  float Near = 0.0f;

  /// WorldToClip, Eye, ViewDirection and Orthographic of a vtkCamera with this aspect ratio.
  void SetFromCamera(vtkCamera* camera, double aspect, const double origin[3]);
};

#endif
