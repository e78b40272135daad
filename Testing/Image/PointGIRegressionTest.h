// PointGI's replacement for vtkRegressionTestImage in the C++ tests: the
// window's image against a PNG baseline with PointGICompareImages
// (PointGIImageCompare.h), which sees a 10% change of brightness, a mirrored
// image or a bounce more or less; VTK 9.2's comparison does not.
//
// Arguments, as VTK's: `-V BASELINE.png` (the baseline) and `-T DIR` (where the
// test image, and the baseline's copy on failure, are written). Environment:
// POINTGI_UPDATE_BASELINES=1 writes the test image as the new baseline (and
// passes with a warning: look at it before committing it).
#ifndef PointGIRegressionTest_h
#define PointGIRegressionTest_h

#include "PointGIImageCompare.h"

#include <string>

class vtkRenderWindow;

/// The window's RGB image (rows from the top), values / 255.
PointGITestImage PointGIGrabWindow(vtkRenderWindow* win);

/// The value of `flag` in argv (e.g. "-V"), or "" when absent.
std::string PointGITestArgument(int argc, char* argv[], const char* flag);

/// Compares image with the baseline named by -V; writes DIR/<baseline name> (the
/// test image) under -T. Returns true when it matches (or was written as the new
/// baseline); prints the comparison's report either way.
bool PointGICheckBaseline(const PointGITestImage& image, int argc, char* argv[],
  const PointGIImageTolerance& tol = PointGIImageTolerance());

/// The window against the baseline: EXIT_SUCCESS or EXIT_FAILURE.
int PointGIRegressionTestImage(vtkRenderWindow* win, int argc, char* argv[],
  const PointGIImageTolerance& tol = PointGIImageTolerance());

#endif
