#include "PointGIImageCompare.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  if (s.size() < suffix.size())
  {
    return false;
  }
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == suffix;
}

bool ReadPNG(const std::string& path, PointGITestImage& image, std::string& error)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "'" + path + "' is not a readable PNG";
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  vtkDataArray* s = img ? img->GetPointData()->GetScalars() : nullptr;
  int dims[3];
  img->GetDimensions(dims);
  if (!s || dims[0] <= 0 || dims[1] <= 0)
  {
    error = "'" + path + "' has no pixels";
    return false;
  }
  const int nc = s->GetNumberOfComponents();
  const double scale = s->GetDataType() == VTK_UNSIGNED_SHORT ? 65535.0 : 255.0;
  image.Width = dims[0];
  image.Height = dims[1];
  image.Channels = nc >= 3 ? 3 : 1;
  image.Data.assign(static_cast<size_t>(image.Width) * image.Height * image.Channels, 0.0f);
  for (int y = 0; y < image.Height; ++y)
  {
    // VTK's rows start at the bottom; ours at the top.
    const vtkIdType row = static_cast<vtkIdType>(image.Height - 1 - y) * image.Width;
    for (int x = 0; x < image.Width; ++x)
    {
      for (int c = 0; c < image.Channels; ++c)
      {
        image.Data[(static_cast<size_t>(y) * image.Width + x) * image.Channels + c] =
          static_cast<float>(s->GetComponent(row + x, c) / scale);
      }
    }
  }
  return true;
}

bool ReadEXR(const std::string& path, PointGITestImage& image, std::string& error)
{
  try
  {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    const Imf::ChannelList& ch = file.header().channels();
    const bool rgb = ch.findChannel("R") && ch.findChannel("G") && ch.findChannel("B");
    const bool grey = !rgb && ch.findChannel("Y");
    if (!rgb && !grey)
    {
      error = "'" + path + "' has neither R, G, B nor Y channels";
      return false;
    }
    image.Width = w;
    image.Height = h;
    image.Channels = rgb ? 3 : 1;
    image.Data.assign(static_cast<size_t>(w) * h * image.Channels, 0.0f);
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float) * image.Channels, ys = xs * w;
    char* base = reinterpret_cast<char*>(image.Data.data()) -
      (static_cast<ptrdiff_t>(dw.min.x) * xs + static_cast<ptrdiff_t>(dw.min.y) * ys);
    const char* names[3] = { "R", "G", "B" };
    for (int c = 0; c < image.Channels; ++c)
    {
      fb.insert(rgb ? names[c] : "Y", Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  }
  catch (const std::exception& e)
  {
    error = "cannot read '" + path + "': " + e.what();
    return false;
  }
  return true;
}
}

bool PointGIReadImage(const std::string& path, PointGITestImage& image, std::string& error)
{
  if (!std::ifstream(path).good())
  {
    error = "'" + path + "' does not exist";
    return false;
  }
  if (EndsWith(path, ".exr"))
  {
    return ReadEXR(path, image, error);
  }
  return ReadPNG(path, image, error);
}

bool PointGIWriteImage(const std::string& path, const PointGITestImage& image, std::string& error)
{
  const int w = image.Width, h = image.Height, nc = image.Channels;
  if (w <= 0 || h <= 0 || (nc != 1 && nc != 3))
  {
    error = "nothing to write";
    return false;
  }
  if (EndsWith(path, ".exr"))
  {
    try
    {
      Imf::Header header(w, h);
      const char* names[3] = { "R", "G", "B" };
      for (int c = 0; c < nc; ++c)
      {
        header.channels().insert(nc == 3 ? names[c] : "Y", Imf::Channel(Imf::FLOAT));
      }
      Imf::OutputFile file(path.c_str(), header);
      Imf::FrameBuffer fb;
      const size_t xs = sizeof(float) * nc, ys = xs * w;
      char* base = const_cast<char*>(reinterpret_cast<const char*>(image.Data.data()));
      for (int c = 0; c < nc; ++c)
      {
        fb.insert(nc == 3 ? names[c] : "Y", Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
      }
      file.setFrameBuffer(fb);
      file.writePixels(h);
    }
    catch (const std::exception& e)
    {
      error = "cannot write '" + path + "': " + e.what();
      return false;
    }
    return true;
  }
  vtkNew<vtkImageData> img;
  img->SetDimensions(w, h, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, nc);
  auto* s = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetScalars());
  for (int y = 0; y < h; ++y)
  {
    const vtkIdType row = static_cast<vtkIdType>(h - 1 - y) * w;
    for (int x = 0; x < w; ++x)
    {
      for (int c = 0; c < nc; ++c)
      {
        const double v = std::min(1.0, std::max(0.0, static_cast<double>(image.At(x, y, c))));
        s->SetComponent(row + x, c, std::floor(v * 255.0 + 0.5));
      }
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(img);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

PointGIImageComparison PointGICompareImages(
  const PointGITestImage& test, const PointGITestImage& base, const PointGIImageTolerance& tol)
{
  PointGIImageComparison r;
  std::ostringstream rep;
  if (test.Width != base.Width || test.Height != base.Height || test.Channels != base.Channels ||
    base.Data.empty())
  {
    rep << "size: " << test.Width << " x " << test.Height << " x " << test.Channels
        << " against the baseline's " << base.Width << " x " << base.Height << " x "
        << base.Channels << ": FAIL\n";
    r.Report = rep.str();
    return r;
  }
  const int w = base.Width, h = base.Height, nc = base.Channels;
  bool pass = true;
  char line[256];

  // 1. Means.
  double mt[3] = { 0, 0, 0 }, mb[3] = { 0, 0, 0 };
  double num = 0.0, den = 0.0;
  bool finite = true;
  for (size_t i = 0; i < base.Data.size(); ++i)
  {
    const int c = static_cast<int>(i % nc);
    const double t = test.Data[i], b = base.Data[i];
    finite = finite && std::isfinite(t);
    mt[c] += t;
    mb[c] += b;
    num += (t - b) * (t - b);
    den += b * b;
  }
  if (!finite)
  {
    rep << "the test image has non-finite values: FAIL\n";
    pass = false;
  }
  const double npx = static_cast<double>(w) * h;
  double largest = 0.0;
  for (int c = 0; c < nc; ++c)
  {
    mt[c] /= npx;
    mb[c] /= npx;
    largest = std::max(largest, mb[c]);
  }
  const char* cname = nc == 3 ? "RGB" : "Y";
  for (int c = 0; c < nc; ++c)
  {
    if (mb[c] <= 0.01 * largest || mb[c] <= 0.0)
    {
      r.MeanRatio[c] = 1.0;
      const bool ok = std::fabs(mt[c] - mb[c]) <= tol.Mean * std::max(largest, 1e-12);
      std::snprintf(line, sizeof(line), "mean %c: %.6g against a dark baseline %.6g (limit +- %.3g): %s\n",
        cname[c], mt[c], mb[c], tol.Mean * largest, ok ? "ok" : "FAIL");
      pass = pass && ok;
      rep << line;
      continue;
    }
    r.MeanRatio[c] = mt[c] / mb[c];
    const bool ok = std::fabs(r.MeanRatio[c] - 1.0) <= tol.Mean;
    std::snprintf(line, sizeof(line), "mean %c: %.6g / %.6g = %.4f (limit 1 +- %.3g): %s\n", cname[c],
      mt[c], mb[c], r.MeanRatio[c], tol.Mean, ok ? "ok" : "FAIL");
    pass = pass && ok;
    rep << line;
  }

  // 2. Regions.
  const int g = std::max(1, std::min({ tol.Grid, w, h }));
  int failing = 0;
  for (int c = 0; c < nc; ++c)
  {
    for (int gy = 0; gy < g; ++gy)
    {
      for (int gx = 0; gx < g; ++gx)
      {
        const int x0 = gx * w / g, x1 = (gx + 1) * w / g, y0 = gy * h / g, y1 = (gy + 1) * h / g;
        double st = 0.0, sb = 0.0;
        for (int y = y0; y < y1; ++y)
        {
          for (int x = x0; x < x1; ++x)
          {
            st += test.At(x, y, c);
            sb += base.At(x, y, c);
          }
        }
        const double n = static_cast<double>(x1 - x0) * (y1 - y0);
        st /= n;
        sb /= n;
        double err;
        if (mb[c] > 0.0 && sb >= tol.RegionMinFraction * mb[c])
        {
          err = std::fabs(st / sb - 1.0) / tol.Region;
        }
        else
        {
          err = std::fabs(st - sb) / (tol.Region * std::max(mb[c], 1e-3 * std::max(largest, 1e-9)));
        }
        if (err > r.WorstRegionError)
        {
          r.WorstRegionError = err;
          r.WorstRegionX = gx;
          r.WorstRegionY = gy;
          r.WorstRegionChannel = c;
        }
        if (err > 1.0)
        {
          ++failing;
          if (failing <= 6)
          {
            std::snprintf(line, sizeof(line), "  tile (%d, %d) of %d x %d (from the top left), %c: %.6g against %.6g\n",
              gx, gy, g, g, cname[c], st, sb);
            rep << line;
          }
        }
      }
    }
  }
  std::snprintf(line, sizeof(line),
    "regions: %d of %d tile means outside 1 +- %.3g (worst at %.2f x the limit): %s\n", failing,
    g * g * nc, tol.Region, r.WorstRegionError, failing ? "FAIL" : "ok");
  rep << line;
  pass = pass && failing == 0;

  // 3. RMSE.
  r.RelRMSE = std::sqrt(num / std::max(den, 1e-30));
  const bool ok = r.RelRMSE <= tol.RMSE;
  std::snprintf(line, sizeof(line), "relative RMSE: %.5f (limit %.3g): %s\n", r.RelRMSE, tol.RMSE,
    ok ? "ok" : "FAIL");
  rep << line;
  pass = pass && ok;
  r.Pass = pass;
  r.Report = rep.str();
  return r;
}

bool PointGITransformImage(PointGITestImage& image, const std::string& how, bool clamp)
{
  const int w = image.Width, h = image.Height, nc = image.Channels;
  if (how.rfind("scale:", 0) == 0)
  {
    const double f = std::atof(how.c_str() + 6);
    for (float& v : image.Data)
    {
      v = static_cast<float>(v * f);
      if (clamp)
      {
        v = std::min(1.0f, std::max(0.0f, v));
      }
    }
    return true;
  }
  if (how == "mirror" || how == "flip")
  {
    PointGITestImage out = image;
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const int sx = how == "mirror" ? w - 1 - x : x, sy = how == "flip" ? h - 1 - y : y;
        for (int c = 0; c < nc; ++c)
        {
          out.Data[(static_cast<size_t>(y) * w + x) * nc + c] = image.At(sx, sy, c);
        }
      }
    }
    image = out;
    return true;
  }
  return false;
}
