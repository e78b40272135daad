#include "PointGIRegressionTest.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <iostream>

PointGITestImage PointGIGrabWindow(vtkRenderWindow* win)
{
  PointGITestImage image;
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  vtkDataArray* s = img->GetPointData()->GetScalars();
  int dims[3];
  img->GetDimensions(dims);
  image.Width = dims[0];
  image.Height = dims[1];
  image.Channels = 3;
  image.Data.assign(static_cast<size_t>(image.Width) * image.Height * 3, 0.0f);
  for (int y = 0; y < image.Height; ++y)
  {
    const vtkIdType row = static_cast<vtkIdType>(image.Height - 1 - y) * image.Width;
    for (int x = 0; x < image.Width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        image.Data[(static_cast<size_t>(y) * image.Width + x) * 3 + c] =
          static_cast<float>(s->GetComponent(row + x, c) / 255.0);
      }
    }
  }
  return image;
}

std::string PointGITestArgument(int argc, char* argv[], const char* flag)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == flag)
    {
      return argv[i + 1];
    }
  }
  return std::string();
}

bool PointGICheckBaseline(
  const PointGITestImage& image, int argc, char* argv[], const PointGIImageTolerance& tol)
{
  const std::string baseline = PointGITestArgument(argc, argv, "-V");
  const std::string temp = PointGITestArgument(argc, argv, "-T");
  if (baseline.empty())
  {
    std::cerr << "FAILED: no baseline given (-V BASELINE.png)\n";
    return false;
  }
  const size_t slash = baseline.find_last_of('/');
  const std::string name = slash == std::string::npos ? baseline : baseline.substr(slash + 1);
  std::string error;
  if (!temp.empty())
  {
    const std::string out = temp + "/" + name;
    std::remove(out.c_str());
    if (!PointGIWriteImage(out, image, error))
    {
      std::cerr << "warning: " << error << "\n";
    }
  }
  const char* update = std::getenv("POINTGI_UPDATE_BASELINES");
  if (update && *update && std::string(update) != "0")
  {
    if (!PointGIWriteImage(baseline, image, error))
    {
      std::cerr << "FAILED: " << error << "\n";
      return false;
    }
    std::cout << "WARNING: wrote the baseline " << baseline << " (look at it before committing)\n";
    return true;
  }
  PointGITestImage base;
  if (!PointGIReadImage(baseline, base, error))
  {
    std::cerr << "FAILED: baseline: " << error
              << " (rerun with POINTGI_UPDATE_BASELINES=1 to write it)\n";
    return false;
  }
  const PointGIImageComparison cmp = PointGICompareImages(image, base, tol);
  std::cout << "against " << baseline << ":\n" << cmp.Report;
  if (!cmp.Pass)
  {
    std::cerr << "FAILED: the image differs from its baseline " << baseline
              << (temp.empty() ? std::string() : " (test image: " + temp + "/" + name + ")") << "\n";
  }
  return cmp.Pass;
}

int PointGIRegressionTestImage(
  vtkRenderWindow* win, int argc, char* argv[], const PointGIImageTolerance& tol)
{
  return PointGICheckBaseline(PointGIGrabWindow(win), argc, argv, tol) ? EXIT_SUCCESS : EXIT_FAILURE;
}
