// PointGI point buffer (vtkPointGIPointBuffer): the GI points as shader
// storage buffers, one vec4 per point, positions float32 relative to the
// buffer's double-precision origin. Prepended to every PointGI shader
// (vtkPointGIFrameResources::ReadyProgram, ReadyComputeProgram), so each stage
// that reads the points declares them once, here; blocks a stage does not use
// are inactive. Binding 3 (the area per point) is declared where it is used
// (Shaders/pointgi_redistribute.glsl); 4-5 are the large-splat list, 6 the
// indirect cache, 7 the clip planes, 8 the sky irradiance (below).
#ifndef POINTGI_POINT_BUFFER_GLSL
#define POINTGI_POINT_BUFFER_GLSL
layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };     // xyz, splat radius
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };       // unit normal (0: none), ks (+ 2: clip planes)
layout(std430, binding = 2) readonly buffer PointGIMaterials { vec4 pgiAlbedoShininess[]; }; // linear albedo, shininess
// Each point's sky irradiance, rgb W/m^2 (vtkPointGISkyPass writes it; vtkPointGIFrameResources::EnsureSkyBuffer).
layout(std430, binding = 8) buffer PointGISky { vec4 pgiSkyIrradiance[]; };

// w of the normal buffer: the specular albedo ks, plus 2 where the point has
// edge clip planes (vtkPointGIPointBuffer::ClipFlagOffset; the splat shaders
// fetch the clip buffer, Shaders/pointgi_splat_clip.glsl, only for those).
// ks is clamped to [0, 1] when the buffer is built (NaN: 0), so the flag is
// unambiguous. Read ks through pgiSpecularAlbedo.
float pgiSpecularAlbedo(vec4 nk)
{
  return nk.w >= 1.5 ? nk.w - 2.0 : nk.w;
}
bool pgiHasClipPlanes(vec4 nk)
{
  return nk.w >= 1.5;
}
#endif
