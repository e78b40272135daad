/**
 * @class   vtkPointGIAttributeAlbedo
 * @brief   Linear RGB albedo ("albedo", float x3 in [0,1]) from LiDAR attributes.
 *
 * Static helpers used by vtkPointGINormalEstimation (its AlbedoFrom property)
 * and the pointgi-prepare CLI:
 *
 * - FromRGB: an RGB array (unsigned char, 8-bit sRGB; or 16-bit LAS colour,
 *   detected when any value exceeds 255, divided by 65535) decoded sRGB -> linear.
 * - FromIntensity: grey albedo = MaximumAlbedo x min(1, I / I99), I99 being the
 *   99th percentile of the intensities (robust to specular outliers).
 * - FromClassification: a fixed colour per ASPRS class (LAS 1.4 table 17:
 *   ground brown, vegetation greens, building brick, water blue, ...; unknown
 *   classes grey), given in sRGB and linearised.
 */
#ifndef vtkPointGIAttributeAlbedo_h
#define vtkPointGIAttributeAlbedo_h

#include "PointGIFiltersModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for return values

#include <string> // for error messages

class vtkDataArray;
class vtkFloatArray;

class POINTGIFILTERS_EXPORT vtkPointGIAttributeAlbedo : public vtkObject
{
public:
  static vtkPointGIAttributeAlbedo* New();
  vtkTypeMacro(vtkPointGIAttributeAlbedo, vtkObject);

  enum Source
  {
    NONE = 0,
    RGB = 1,
    INTENSITY = 2,
    CLASSIFICATION = 3
  };

  /// Parse "rgb", "intensity", "classification", "none"; -1 when unknown.
  static int SourceFromString(const char* name);

  /// Each returns nullptr (and sets `error`) when the array is unusable.
  static vtkSmartPointer<vtkFloatArray> FromRGB(vtkDataArray* rgb, std::string* error = nullptr);
  static vtkSmartPointer<vtkFloatArray> FromIntensity(
    vtkDataArray* intensity, double maximumAlbedo = 0.8, std::string* error = nullptr);
  static vtkSmartPointer<vtkFloatArray> FromClassification(
    vtkDataArray* classification, std::string* error = nullptr);

  /// Linear RGB of an ASPRS class.
  static void GetClassificationColor(int classification, double rgb[3]);

  static double SRGBToLinear(double c);

protected:
  vtkPointGIAttributeAlbedo() = default;
  ~vtkPointGIAttributeAlbedo() override = default;

private:
  vtkPointGIAttributeAlbedo(const vtkPointGIAttributeAlbedo&) = delete;
  void operator=(const vtkPointGIAttributeAlbedo&) = delete;
};

#endif
