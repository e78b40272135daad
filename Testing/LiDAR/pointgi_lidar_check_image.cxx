// Checks a LiDAR GI render: the EXR is finite and not black, and the PNG matches
// the baseline (PointGICompareImages, Testing/Image, with its default tolerances).
// A missing baseline FAILS (the candidate is left next to the render for review
// and copying into Testing/Data/Baseline/).
//   pointgi-lidar-check-image RENDER.exr RENDER.png BASELINE.png
#include "PointGIImageCompare.h"

#include <ImfArray.h>
#include <ImfRgbaFile.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: %s RENDER.exr RENDER.png BASELINE.png\n", argv[0]);
    return 2;
  }
  long nonFinite = 0, lit = 0, total = 0;
  double sum = 0;
  try
  {
    Imf::RgbaInputFile file(argv[1]);
    const Imath::Box2i dw = file.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    Imf::Array2D<Imf::Rgba> px(h, w);
    file.setFrameBuffer(&px[0][0] - dw.min.x - dw.min.y * w, 1, w);
    file.readPixels(dw.min.y, dw.max.y);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        const float c[3] = { px[y][x].r, px[y][x].g, px[y][x].b };
        ++total;
        bool finite = true;
        double l = 0;
        for (float v : c)
        {
          finite = finite && std::isfinite(v);
          l += v;
        }
        if (!finite)
        {
          ++nonFinite;
          continue;
        }
        sum += l / 3;
        lit += l > 0.03 ? 1 : 0;
      }
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "FAILED: cannot read '%s': %s\n", argv[1], e.what());
    return 1;
  }
  std::printf("exr: %ld pixels, %ld non-finite, %.1f%% lit (> 0.03), mean %.4f\n", total,
    nonFinite, 100.0 * lit / std::max(1L, total), sum / std::max(1L, total));
  if (nonFinite > 0 || total == 0)
  {
    std::fprintf(stderr, "FAILED: the render has non-finite pixels\n");
    return 1;
  }
  if (lit < total / 20)
  {
    std::fprintf(stderr, "FAILED: the render is black (under 5%% of pixels lit)\n");
    return 1;
  }
  if (!std::ifstream(argv[3]).good())
  {
    std::fprintf(stderr, "FAILED: missing baseline '%s'; review '%s' and copy it there\n", argv[3],
      argv[2]);
    return 1;
  }
  PointGITestImage test, base;
  std::string error;
  if (!PointGIReadImage(argv[2], test, error) || !PointGIReadImage(argv[3], base, error))
  {
    std::fprintf(stderr, "FAILED: %s\n", error.c_str());
    return 1;
  }
  const PointGIImageComparison cmp = PointGICompareImages(test, base, PointGIImageTolerance());
  std::printf("against the baseline %s:\n%s", argv[3], cmp.Report.c_str());
  if (!cmp.Pass)
  {
    std::fprintf(stderr, "FAILED: '%s' differs from the baseline '%s'\n", argv[2], argv[3]);
    return 1;
  }
  return 0;
}
