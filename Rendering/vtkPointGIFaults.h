/**
 * @file   vtkPointGIFaults.h
 * @brief  Planted faults for PointGI's mutation tests (Testing/Mutation).
 *
 * A test suite is only as good as the faults it catches. When PointGI is built
 * with the CMake option POINTGI_FAULT_INJECTION (ON by default, since the
 * mutation tests of `./pointgi test` need it), the environment variable
 * POINTGI_FAULT=name[,name...] plants the named faults below in the renderer,
 * and the `mutation` tests check that the suite fails for each one. Without
 * the variable (or with the option OFF) nothing changes: every fault flag is 0
 * and the branches on it fold away.
 *
 * C++ reads a fault with vtkPointGIFaultActive("name"); GLSL and the shared
 * formula header (Shaders/pointgi_formulas.glsl) read PGI_FAULT_<NAME>, 0 or 1,
 * defined in every shader by vtkPointGIFrameResources and in C++ below.
 */
#ifndef vtkPointGIFaults_h
#define vtkPointGIFaults_h

#include <cstdlib>
#include <string>

// X(NAME, "name", what it breaks)
#define PGI_FAULT_LIST(X)                                                                          \
  X(COSINE, "cosine", "the spot and sun irradiance use sqrt(cos) of the surface angle instead of cos")   \
  X(SHADOW_LIT, "shadow-lit", "the shadow-map test always returns lit")                          \
  X(ISM_LIT, "ism-lit", "the imperfect-shadow-map test always returns visible")                  \
  X(ALBEDO, "albedo", "the albedo array is ignored (the solid colour is used)")                  \
  X(EXPOSURE, "exposure", "the exposure is applied twice")                                       \
  X(BOUNCE, "bounce", "the last of two or more bounces is dropped")                              \
  X(CACHE_KEY, "cache-key", "the light intensity is left out of the light-side cache key")       \
  X(FILTER, "filter", "the geometry-aware filter is off whatever the setting")             \
  X(LOBE, "lobe", "the Phong lobe's normalisation uses n + 1 instead of n + 2")                  \
  X(AZIMUTH, "azimuth", "the sun's azimuth counts anticlockwise from north instead of clockwise") \
  X(SUN_UNITS, "sun-units", "the sun's VPLs carry their texel's flux without the sun's irradiance") \
  X(SKY_LIT, "sky-lit", "every point sees the whole sky (no sky occlusion)")                    \
  X(SKY_SCALE, "sky-scale", "the sky's weights are normalised to pi x DHI instead of DHI")   \
  X(SKY_VPLS, "sky-vpls", "the sky's VPLs of the first set carry no flux")                      \
  X(UP_DEFAULT, "up-default", "the up direction ignores the data's normals and shape (+y, a viewer's default)") \
  X(AUTO_EXPOSURE, "auto-exposure", "the automatic exposure is always 1")                      \
  X(COLOR_MAP, "color-map", "the colour mapping is ignored (grey points)")                     \
  X(SUN_HARD, "sun-hard", "the sun's angular diameter is ignored (hard shadows)")             \
  X(LOCAL_LIGHT_SIDE, "local-light-side", "distributed: each rank builds its light side from its own points alone") \
  X(POINT_ORDER, "point-order", "the points keep their pieces' order (no canonical order): the VPLs depend on the distribution") \
  X(EMPTY_IMAGES, "empty-images", "distributed: the representation does not ask IceT to render ranks with nothing in view") \
  X(PROGRESSIVE_SAMPLE, "progressive-sample", "progressive frames all use frame 0's sample (the same VPLs, pattern and pixel position)") \
  X(SKY_RESAMPLE, "sky-resample", "progressive frames all take frame 0's sky directions") \
  X(CLIP_SHARE, "clip-share", "several ranks: each rank keeps the edge clip planes of its own share of the points (no exchange)") \
  X(DISTRIBUTED_FILTER, "distributed-filter", "several ranks: the merge-filter reads each rank's own image (not the inputs composited across the ranks)") \
  X(DISTRIBUTED_ACCUMULATE, "distributed-accumulate", "progressive frames on several ranks: each rank adds its own image (not the frame composited across the ranks)") \
  X(GRAPH_READS, "graph-reads", "the frame graph leaves what a node reads out of its key (a node keeps its outputs when only its inputs changed)") \
  X(PARTIAL_STALE, "partial-stale", "a partial light-side update remakes no range (a changed light keeps its old VPLs and ISMs)") \
  X(PROGRESSIVE_CLIENT, "progressive-client", "the ParaView client does not render again while progressive frames are pending") \
  X(COPC_CLIENT, "copc-client", "the ParaView client never refines a COPC file's coarse first levels") \
  X(COPC_LOD_STATIC, "copc-lod-static", "interactive frames of a COPC cloud take its coarsest points whatever the view")

/// True when POINTGI_FAULT names this fault (read once per process).
inline bool vtkPointGIFaultActive(const char* name)
{
#ifdef POINTGI_FAULT_INJECTION
  static const std::string list = [] {
    const char* e = std::getenv("POINTGI_FAULT");
    return e && *e ? "," + std::string(e) + "," : std::string();
  }();
  return !list.empty() && list.find("," + std::string(name) + ",") != std::string::npos;
#else
  (void)name;
  return false;
#endif
}

/// "#define PGI_FAULT_<NAME> 0|1" for every fault, for the shaders (built once per process).
inline const std::string& vtkPointGIFaultShaderDefines()
{
  static const std::string defines = [] {
    std::string s;
#define PGI_FAULT_DEFINE(NAME, name, what)                                                         \
  s += std::string("#define PGI_FAULT_" #NAME " ") + (vtkPointGIFaultActive(name) ? "1\n" : "0\n");
    PGI_FAULT_LIST(PGI_FAULT_DEFINE)
#undef PGI_FAULT_DEFINE
    return s;
  }();
  return defines;
}

// The C++ view of the flags, for the shared formula header.
#define PGI_FAULT_COSINE (vtkPointGIFaultActive("cosine") ? 1 : 0)
#define PGI_FAULT_LOBE (vtkPointGIFaultActive("lobe") ? 1 : 0)

#endif
