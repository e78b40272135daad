// PointGI's image comparison for regression baselines (C++ tests, pvpython
// tests through pointgi-image-compare, the LiDAR render check).
//
// VTK 9.2's vtkImageDifference ignores per-channel differences under 105/255
// (Threshold 105, with averaging), so an image at 60% of the right brightness
// scores an error of 0 there. PointGI compares instead, per channel c of the
// test image T against the baseline B (both as floats: PNG values / 255, EXR
// values as stored):
//
//   1. mean:   ratio mean(T_c) / mean(B_c) within 1 +- Mean, for every channel
//              whose baseline mean exceeds 1% of the largest channel mean;
//   2. region: the image cut into Grid x Grid tiles; in each tile whose baseline
//              mean (of c) is at least RegionMinFraction of the image's, the
//              ratio of the tile means within 1 +- Region; in the other tiles
//              |mean(T_c) - mean(B_c)| <= Region * mean(B_c over the image)
//              (light where the baseline is dark);
//   3. RMSE:   relative RMSE sqrt(sum (T - B)^2 / sum B^2) over all pixels and
//              channels <= RMSE (a mirrored or shifted image, a moved shadow).
//
// The defaults (see PointGIImageTolerance) sit well above llvmpipe's noise and
// well below the changes a test must see. Measured on the Cornell GI tests
// (320 x 240): the same test run twice, or with LP_NUM_THREADS=1 against the
// default threads, gives identical images (relative RMSE 0; llvmpipe renders
// deterministically); a baseline written before code changes that were "the
// same image to float rounding" differs by a relative RMSE of 0.0017 and mean
// ratios within 2e-5. Against that, 4 bounces against 3 differ by a mean ratio
// of 0.970 and a relative RMSE of 0.033, a 10% darker image by 0.91 and 0.09,
// a mirrored one by a relative RMSE of 0.59 (the `mutation` tests,
// Testing/Mutation, check each).
#ifndef PointGIImageCompare_h
#define PointGIImageCompare_h

#include <string>
#include <vector>

/// An image as floats, rows from the top (file order), channels interleaved.
struct PointGITestImage
{
  int Width = 0;
  int Height = 0;
  int Channels = 0;
  std::vector<float> Data;
  float At(int x, int y, int c) const { return this->Data[(static_cast<size_t>(y) * this->Width + x) * this->Channels + c]; }
};

struct PointGIImageTolerance
{
  double Mean = 0.015;  ///< relative, per channel mean
  double Region = 0.04; ///< relative, per channel and tile
  double RMSE = 0.02;   ///< relative RMSE over the image
  int Grid = 4;         ///< tiles per side
  double RegionMinFraction = 0.1; ///< tiles darker than this fraction of the image mean use the absolute rule
};

struct PointGIImageComparison
{
  bool Pass = false;
  double MeanRatio[4] = { 1, 1, 1, 1 };
  double WorstRegionError = 0.0; ///< largest tile error, in units of its tolerance's measure
  int WorstRegionX = -1, WorstRegionY = -1, WorstRegionChannel = -1;
  double RelRMSE = 0.0;
  std::string Report; ///< one line per measure, with its limit and "ok"/"FAIL"
};

/// Reads a PNG (8 or 16 bit, values scaled to [0, 1]) or an OpenEXR file
/// (linear floats); RGB(A) or grey. Alpha is dropped. False and a message on error.
bool PointGIReadImage(const std::string& path, PointGITestImage& image, std::string& error);

/// Writes an 8-bit PNG (values clamped to [0, 1]) or a float OpenEXR (by the extension).
bool PointGIWriteImage(const std::string& path, const PointGITestImage& image, std::string& error);

/// The comparison described above. Images of different sizes or channel counts fail.
PointGIImageComparison PointGICompareImages(
  const PointGITestImage& test, const PointGITestImage& baseline, const PointGIImageTolerance& tol);

/// Planted faults for the mutation tests: "scale:F" multiplies every value by F
/// (clamped to [0, 1] for 8-bit data when clamp is true), "mirror" flips left and right,
/// "flip" top and bottom. False for an unknown name.
bool PointGITransformImage(PointGITestImage& image, const std::string& how, bool clamp);

#endif
