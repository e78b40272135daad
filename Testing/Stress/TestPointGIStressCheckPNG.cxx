// Checks that a PNG written by a CLI stress case is not black: at least
// MIN_LIT pixels that are not the black background.
// Usage: TestPointGIStressCheckPNG FILE.png MIN_LIT
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdlib>
#include <iostream>

int TestPointGIStressCheckPNG(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestPointGIStressCheckPNG FILE.png MIN_LIT\n";
    return EXIT_FAILURE;
  }
  if (!vtksys::SystemTools::FileExists(argv[1], true))
  {
    std::cerr << "FAILED: " << argv[1] << " does not exist\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkPNGReader> r;
  r->SetFileName(argv[1]);
  r->Update();
  vtkImageData* img = r->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int comps = img->GetNumberOfScalarComponents();
  long lit = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      int sum = 0;
      for (int c = 0; c < std::min(comps, 3); ++c)
      {
        sum += static_cast<int>(img->GetScalarComponentAsDouble(x, y, 0, c));
      }
      lit += sum > 0 ? 1 : 0;
    }
  }
  const long minLit = std::atol(argv[2]);
  std::cout << argv[1] << ": " << lit << " lit pixels of " << dims[0] * dims[1] << " (at least "
            << minLit << ")\n";
  return lit >= minLit ? EXIT_SUCCESS : EXIT_FAILURE;
}
