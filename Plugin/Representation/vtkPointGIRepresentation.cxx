#include "vtkPointGIRepresentation.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkPointGIRepresentation);
