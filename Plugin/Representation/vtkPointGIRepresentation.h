#ifndef vtkPointGIRepresentation_h
#define vtkPointGIRepresentation_h
#include "vtkGeometryRepresentation.h"
#include "PointGIParaViewRepresentationModule.h"
class POINTGIPARAVIEWREPRESENTATION_EXPORT vtkPointGIRepresentation : public vtkGeometryRepresentation
{
public:
  static vtkPointGIRepresentation* New();
  vtkTypeMacro(vtkPointGIRepresentation, vtkGeometryRepresentation);
protected:
  vtkPointGIRepresentation() = default;
  ~vtkPointGIRepresentation() override = default;
private:
  vtkPointGIRepresentation(const vtkPointGIRepresentation&) = delete;
  void operator=(const vtkPointGIRepresentation&) = delete;
};
#endif
