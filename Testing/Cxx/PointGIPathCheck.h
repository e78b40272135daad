// The forced-path ctest variants (Testing/Cxx/CMakeLists.txt) set
// POINTGI_ISM_SPLATTING=compute or POINTGI_LIGHT_GBUFFER=visibility. A path
// that cannot run falls back in silence (the compute ISM to raster splatting,
// the light visibility buffer to quads), so a variant would test the default
// path twice. PointGICheckForcedPaths() fails the test unless every run of the
// stage took the forced path: vtkPointGIPass::GetStageRuns() counts
// "ism-compute" against "ism" and "light-gbuffer-visibility" against
// "light-gbuffer". Without either variable it checks nothing and returns true.
#ifndef PointGIPathCheck_h
#define PointGIPathCheck_h

#include "vtkPointGIPass.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

inline long PointGIStageRuns(vtkPointGIPass* gi, const char* stage)
{
  auto it = gi->GetStageRuns().find(stage);
  return it == gi->GetStageRuns().end() ? 0 : it->second;
}

inline bool PointGICheckForcedPaths(vtkPointGIPass* gi, const char* what = "")
{
  bool ok = true;
  auto check = [&](const char* var, const char* value, const char* stage, const char* path) {
    const char* e = std::getenv(var);
    if (!e || std::strcmp(e, value) != 0)
    {
      return;
    }
    const long all = PointGIStageRuns(gi, stage), forced = PointGIStageRuns(gi, path);
    const bool good = all > 0 && forced == all;
    std::printf("%s%s%s=%s: %ld of %ld \"%s\" runs took the %s path%s\n", what, *what ? ": " : "",
      var, value, forced, all, stage, value,
      good ? "" : (all == 0 ? "  <- FAIL (the stage never ran)" : "  <- FAIL (fell back)"));
    ok = ok && good;
  };
  check("POINTGI_ISM_SPLATTING", "compute", "ism", "ism-compute");
  check("POINTGI_LIGHT_GBUFFER", "visibility", "light-gbuffer", "light-gbuffer-visibility");
  return ok;
}

#endif
