// PointGI point buffer (vtkPointGIPointBuffer): the GI points as shader
// storage buffers, positions float32 relative to the buffer's double-precision
// origin (16 bytes a point), normals and materials packed (8 bytes each; read
// them through pgiNormalKsAt, pgiAreaAt and pgiAlbedoShininessAt). Prepended to every
// PointGI shader (vtkPointGIFrameResources::ReadyProgram, ReadyComputeProgram), so each
// stage that reads the points declares them once, here; blocks a stage does not use
// are inactive. 4-5 are the large-splat list, 6 the indirect cache, 7 the clip planes,
// 8 the sky irradiance (below).
#ifndef POINTGI_POINT_BUFFER_GLSL
#define POINTGI_POINT_BUFFER_GLSL
layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };     // xyz, splat radius
// x: the unit normal, octahedral, two snorm16 (0x80008000: none); y: from bit 0, ks as a
// 12-bit unorm, the clip flag (bit 12), the point's area (bits 13-31: the top 19 bits of
// its float32). vtkPointGIPointBuffer.cxx, PackKsArea, writes it.
layout(std430, binding = 1) readonly buffer PointGINormals { uvec2 pgiNormalPacked[]; };
// Linear albedo and shininess, four half floats (vtkPointGIPointBuffer::Upload packs them).
layout(std430, binding = 2) readonly buffer PointGIMaterials { uvec2 pgiMaterialPacked[]; };
// Each point's sky irradiance under a white sky, W/m^2, one float a point (vtkPointGISkyPass
// writes it; vtkPointGIFrameResources::EnsureSkyBuffer). The sky has one colour over all its
// directions (vtkPointGIPass::SkyColor), so a point's rgb irradiance is that colour times this
// sum: read it through pgiSkyAt.
layout(std430, binding = 8) buffer PointGISky { float pgiSkyIrradiance[]; };
uniform vec3 uSkyColor; // the sky's linear colour (vtkPointGIFrameResources::Settings::SkyColor)
vec3 pgiSkyAt(uint i)
{
  return uSkyColor * pgiSkyIrradiance[i];
}

// Point i's unit normal (vec3(0): none) and, in w, its ks with the clip flag.
vec4 pgiNormalKsAt(uint i)
{
  uvec2 p = pgiNormalPacked[i];
  vec3 n = vec3(0.0);
  if (p.x != 0x80008000u)
  {
    vec2 e = unpackSnorm2x16(p.x);
    vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (v.z < 0.0)
    {
      v.xy = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
    }
    n = normalize(v);
  }
  return vec4(n, float(p.y & 0xfffu) / 4095.0 + ((p.y & 0x1000u) != 0u ? 2.0 : 0.0));
}
// Point i's area (world units squared; the splat's share of its surface).
float pgiAreaAt(uint i)
{
  return uintBitsToFloat((pgiNormalPacked[i].y >> 13) << 12);
}
vec4 pgiNormalKsAt(int i)
{
  return pgiNormalKsAt(uint(i));
}
// Point i's linear albedo (rgb) and shininess (a).
vec4 pgiAlbedoShininessAt(uint i)
{
  uvec2 p = pgiMaterialPacked[i];
  return vec4(unpackHalf2x16(p.x), unpackHalf2x16(p.y));
}
vec4 pgiAlbedoShininessAt(int i)
{
  return pgiAlbedoShininessAt(uint(i));
}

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

// The light side deals point id of its subset to VPL slot (id + offset) mod N
// (the ISM splat, Shaders/pointgi_ism_splat.glsl, and the redistribution,
// Shaders/pointgi_redistribute.glsl). A partial update (one light view's range
// of slots, vtkPointGIPass::RunLightSide) enumerates only the points of slots
// first .. first + count - 1: invocation v is the (v / count)-th point of slot
// first + v mod count, in increasing id per slot (the order of the whole draw).
// count 0: every point, id = v. Returns -1 past the subset's `points`.
int pgiSlotRangePoint(int v, int first, int count, int offset, int n, int points)
{
  if (count <= 0)
  {
    return v < points ? v : -1;
  }
  int slot = first + v % count;
  int id = ((slot - offset) % n + n) % n + (v / count) * n;
  return id < points ? id : -1;
}
#endif
