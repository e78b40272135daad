// PointGI per-point indirect-light cache (vtkPointGIIndirectCachePass).
//
// On a diffuse scene (no point has specular albedo) the indirect light a
// point reflects does not depend on the view: the merge-filter stage stores
// each pixel's filtered indirect radiance at the point the pixel shows
// (pgiIndirectCache[id], pgiStoreIndirect), and frames whose light side is
// replayed (camera-only changes) reuse it: only pixels showing points not yet
// cached, and the neighbours their filter windows read, are shaded again
// (the block mask of Shaders/pointgi_indirect_cache_mask_fs.glsl). The cache
// is cleared whenever the light side is recomputed or a setting the indirect
// light depends on changes (vtkPointGIPass::RenderStages). Several pixels of
// one point write it in the same frame; any of them is a valid estimate.
//
// One uint a point: the radiance in the shared-exponent RGB9E5 format of
// EXT_texture_shared_exponent (three 9-bit mantissas, one 5-bit exponent,
// bias 15: 2^-24 to 65408 at about 0.2% of the largest channel), 0 where none
// is stored (a stored black has exponent 1). The cache holds the radiance times
// uIndirectCacheScale, one over the lights' strength
// (vtkPointGIFrameResources::GetIndirectCacheScale), so that its range follows
// the lights and the picture stays exactly linear in their intensity (the same
// numbers are stored at 1 and at 1e4 W/sr). Light beyond the format's range is
// not stored: its pixels are shaded every frame, as uncached points are.
layout(std430, binding = 6) buffer PointGIIndirectCache { uint pgiIndirectCache[]; };
uniform float uIndirectCacheScale;
uniform usampler2D uIds; // camera G-buffer: point id + 1 (bit 31: a quad wrote it), 0: none

const float PGI_RGB9E5_MAX = 65408.0; // (511 / 512) * 2^16

// Whether point i's indirect light is cached.
bool pgiIndirectCached(int i)
{
  return pgiIndirectCache[i] != 0u;
}

// Point i's cached indirect radiance (pgiIndirectCached(i) true).
vec3 pgiCachedIndirect(int i)
{
  uint v = pgiIndirectCache[i];
  float scale = exp2(float(int(v >> 27) - 24)); // 2^(e - bias - mantissa bits)
  return vec3(float(v & 511u), float((v >> 9) & 511u), float((v >> 18) & 511u)) * scale / uIndirectCacheScale;
}

// Cache radiance L at point i (times uIndirectCacheScale, in EXT_texture_shared_exponent's encoding; the
// exponent at least 1, so that a stored black is not 0). Returns false, and
// stores nothing, for light the format cannot hold (beyond its range, NaN).
bool pgiStoreIndirect(int i, vec3 L)
{
  L = max(L * uIndirectCacheScale, vec3(0.0));
  float m = max(L.r, max(L.g, L.b));
  if (!(m <= PGI_RGB9E5_MAX))
  {
    return false; // NaN or too bright
  }
  // floor(log2(m)) exactly, from the float's own exponent (0 for m below 2^-126)
  int e = m > 0.0 ? ((floatBitsToInt(m) >> 23) & 0xff) - 127 : -127;
  e = max(e, -16) + 16;
  if (floor(m / exp2(float(e - 24)) + 0.5) >= 512.0)
  {
    ++e; // rounding the largest mantissa overflowed it
  }
  e = clamp(e, 1, 31);
  uvec3 q = uvec3(min(floor(L / exp2(float(e - 24)) + 0.5), vec3(511.0)));
  pgiIndirectCache[i] = q.r | (q.g << 9) | (q.b << 18) | (uint(e) << 27);
  return true;
}

// The point seen at pixel p, or -1 for the background.
int pgiPixelPoint(ivec2 p)
{
  return int(texelFetch(uIds, p, 0).r & 0x7fffffffu) - 1;
}
