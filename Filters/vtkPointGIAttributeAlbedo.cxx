#include "vtkPointGIAttributeAlbedo.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPointGIAttributeAlbedo);

namespace
{
vtkSmartPointer<vtkFloatArray> NewAlbedo(vtkIdType n)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName("albedo");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  return a;
}
void SetError(std::string* error, const std::string& msg)
{
  if (error)
  {
    *error = msg;
  }
}
}

int vtkPointGIAttributeAlbedo::SourceFromString(const char* name)
{
  if (!name)
  {
    return -1;
  }
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "none")
    return NONE;
  if (s == "rgb")
    return RGB;
  if (s == "intensity")
    return INTENSITY;
  if (s == "classification")
    return CLASSIFICATION;
  return -1;
}

double vtkPointGIAttributeAlbedo::SRGBToLinear(double c)
{
  c = std::min(1.0, std::max(0.0, c));
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

vtkSmartPointer<vtkFloatArray> vtkPointGIAttributeAlbedo::FromRGB(
  vtkDataArray* rgb, std::string* error)
{
  if (!rgb || rgb->GetNumberOfComponents() < 3)
  {
    SetError(error, "the RGB array is missing or has fewer than 3 components");
    return nullptr;
  }
  const vtkIdType n = rgb->GetNumberOfTuples();
  double maxValue = 0;
  for (int c = 0; c < 3; ++c)
  {
    maxValue = std::max(maxValue, rgb->GetRange(c)[1]);
  }
  // float arrays in [0,1] are taken as sRGB fractions, 8-bit codes as /255,
  // LAS 16-bit colour as /65535.
  const bool isFloat = rgb->GetDataType() == VTK_FLOAT || rgb->GetDataType() == VTK_DOUBLE;
  const double scale = (isFloat && maxValue <= 1.0) ? 1.0 : (maxValue > 255.0 ? 65535.0 : 255.0);
  auto out = NewAlbedo(n);
  // sRGB decoding table for 8-bit input, direct formula otherwise
  std::vector<float> lut(256);
  for (int i = 0; i < 256; ++i)
  {
    lut[i] = static_cast<float>(SRGBToLinear(i / 255.0));
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = rgb->GetComponent(i, c);
      float lin;
      if (scale == 255.0 && v >= 0 && v <= 255 && v == std::floor(v))
      {
        lin = lut[static_cast<int>(v)];
      }
      else
      {
        lin = static_cast<float>(SRGBToLinear(v / scale));
      }
      out->SetTypedComponent(i, c, lin);
    }
  }
  return out;
}

vtkSmartPointer<vtkFloatArray> vtkPointGIAttributeAlbedo::FromIntensity(
  vtkDataArray* intensity, double maximumAlbedo, std::string* error)
{
  if (!intensity || intensity->GetNumberOfComponents() != 1)
  {
    SetError(error, "the Intensity array is missing or not a scalar");
    return nullptr;
  }
  const vtkIdType n = intensity->GetNumberOfTuples();
  std::vector<double> v(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    v[i] = intensity->GetComponent(i, 0);
  }
  double p99 = 0;
  if (n > 0)
  {
    std::vector<double> sorted(v);
    const size_t k = static_cast<size_t>(0.99 * (n - 1));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    p99 = sorted[k];
  }
  if (!(p99 > 0))
  {
    p99 = std::max(1.0, intensity->GetRange(0)[1]);
  }
  auto out = NewAlbedo(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float a = static_cast<float>(maximumAlbedo * std::min(1.0, std::max(0.0, v[i] / p99)));
    out->SetTypedComponent(i, 0, a);
    out->SetTypedComponent(i, 1, a);
    out->SetTypedComponent(i, 2, a);
  }
  return out;
}

void vtkPointGIAttributeAlbedo::GetClassificationColor(int cls, double rgb[3])
{
  // sRGB 8-bit colours, ASPRS LAS 1.4 standard classes
  unsigned char c[3] = { 170, 170, 170 }; // 0 never classified, 1 unclassified, others
  switch (cls)
  {
    case 2: // ground
      c[0] = 150; c[1] = 120; c[2] = 85; break;
    case 3: // low vegetation
      c[0] = 140; c[1] = 190; c[2] = 90; break;
    case 4: // medium vegetation
      c[0] = 90; c[1] = 160; c[2] = 60; break;
    case 5: // high vegetation
      c[0] = 50; c[1] = 120; c[2] = 40; break;
    case 6: // building
      c[0] = 200; c[1] = 110; c[2] = 90; break;
    case 7: // low point (noise)
    case 18: // high noise
      c[0] = 230; c[1] = 60; c[2] = 200; break;
    case 9: // water
      c[0] = 60; c[1] = 110; c[2] = 200; break;
    case 10: // rail
      c[0] = 120; c[1] = 90; c[2] = 110; break;
    case 11: // road surface
      c[0] = 110; c[1] = 110; c[2] = 115; break;
    case 13: // wire guard
    case 14: // wire conductor
      c[0] = 240; c[1] = 220; c[2] = 60; break;
    case 15: // transmission tower
      c[0] = 200; c[1] = 160; c[2] = 40; break;
    case 17: // bridge deck
      c[0] = 180; c[1] = 170; c[2] = 150; break;
    default:
      break;
  }
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = SRGBToLinear(c[k] / 255.0);
  }
}

vtkSmartPointer<vtkFloatArray> vtkPointGIAttributeAlbedo::FromClassification(
  vtkDataArray* classification, std::string* error)
{
  if (!classification || classification->GetNumberOfComponents() != 1)
  {
    SetError(error, "the Classification array is missing or not a scalar");
    return nullptr;
  }
  const vtkIdType n = classification->GetNumberOfTuples();
  double table[256][3];
  for (int c = 0; c < 256; ++c)
  {
    GetClassificationColor(c, table[c]);
  }
  auto out = NewAlbedo(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int c = static_cast<int>(classification->GetComponent(i, 0)) & 255;
    for (int k = 0; k < 3; ++k)
    {
      out->SetTypedComponent(i, k, static_cast<float>(table[c][k]));
    }
  }
  return out;
}
