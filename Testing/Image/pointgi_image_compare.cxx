// pointgi-image-compare: PointGICompareImages (PointGIImageCompare.h) on two files,
// for the pvpython tests, the LiDAR render check and the mutation tests.
//   pointgi-image-compare TEST BASELINE [--mean F] [--region F] [--rmse F] [--grid N]
//       exit 0: match, 1: differ (or unreadable), 2: usage
//   pointgi-image-compare --transform HOW IN OUT
//       HOW: scale:F (values x F, 8-bit images clamped), mirror, flip; for planting faults
#include "PointGIImageCompare.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
int Usage()
{
  std::cerr << "usage: pointgi-image-compare TEST BASELINE [--mean F] [--region F] [--rmse F] [--grid N]\n"
               "       pointgi-image-compare --transform scale:F|mirror|flip IN OUT\n";
  return 2;
}

bool Number(const char* s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end && *end == '\0' && v >= 0.0;
}
}

int main(int argc, char* argv[])
{
  if (argc == 5 && std::string(argv[1]) == "--transform")
  {
    PointGITestImage img;
    std::string error;
    if (!PointGIReadImage(argv[3], img, error))
    {
      std::cerr << "FAILED: " << error << "\n";
      return 1;
    }
    const bool exr = std::string(argv[3]).find(".exr") != std::string::npos;
    if (!PointGITransformImage(img, argv[2], !exr))
    {
      std::cerr << "unknown transform '" << argv[2] << "'\n";
      return 2;
    }
    if (!PointGIWriteImage(argv[4], img, error))
    {
      std::cerr << "FAILED: " << error << "\n";
      return 1;
    }
    return 0;
  }
  std::string files[2];
  int nfiles = 0;
  PointGIImageTolerance tol;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    double v = 0.0;
    if (a == "--mean" || a == "--region" || a == "--rmse" || a == "--grid")
    {
      if (i + 1 >= argc || !Number(argv[i + 1], v))
      {
        std::cerr << a << " needs a non-negative number\n";
        return 2;
      }
      ++i;
      if (a == "--mean")
        tol.Mean = v;
      else if (a == "--region")
        tol.Region = v;
      else if (a == "--rmse")
        tol.RMSE = v;
      else
        tol.Grid = static_cast<int>(v);
    }
    else if (!a.empty() && a[0] == '-')
    {
      std::cerr << "unknown option '" << a << "'\n";
      return Usage();
    }
    else if (nfiles < 2)
    {
      files[nfiles++] = a;
    }
    else
    {
      return Usage();
    }
  }
  if (nfiles != 2)
  {
    return Usage();
  }
  PointGITestImage test, base;
  std::string error;
  if (!PointGIReadImage(files[0], test, error) || !PointGIReadImage(files[1], base, error))
  {
    std::cerr << "FAILED: " << error << "\n";
    return 1;
  }
  const PointGIImageComparison cmp = PointGICompareImages(test, base, tol);
  std::cout << files[0] << " against " << files[1] << ":\n" << cmp.Report;
  if (!cmp.Pass)
  {
    std::cout << "FAILED: the image differs from its baseline\n";
  }
  return cmp.Pass ? 0 : 1;
}
