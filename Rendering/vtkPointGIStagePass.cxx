#include "vtkPointGIStagePass.h"

//------------------------------------------------------------------------------
void vtkPointGIStagePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stage: " << this->GetStageName() << "\n";
}
