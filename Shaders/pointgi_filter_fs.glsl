// PointGI merge + geometry-aware filter (paper, 4.4; Segovia et al. 2006).
//
// Averages the interleaved indirect image over the S x S window
// [p - floor(S/2), p - floor(S/2) + S - 1]^2, which holds exactly one pixel of
// every sub-image, i.e. every VPL subset once. A neighbour counts only if it
// lies on the same surface: relative depth difference at most uDepthTolerance
// and normals within acos(uNormalTolerance); the result is the mean of the
// accepted neighbours (the centre always is). With uFilter = 0 the pixel's own
// value passes through (the interleave pattern stays visible). The output is
// added to the radiance target (additive blending), on top of direct light.
//
// Indirect-light cache (vtkPointGIIndirectCachePass; uCacheMode > 0): the
// result goes to the FilteredIndirect target instead (no blending), alpha 1
// when the window was complete (every pixel accepted and shaded, so every VPL
// subset counted once): only such estimates are stored at points. With
// uCacheMode 2 pixels the indirect stage skipped (raw alpha 0: their light
// comes from the cache) write 0, and skipped neighbours do not count.
uniform sampler2D uIndirect;
uniform sampler2D uNormal;
uniform sampler2D uPosition;
uniform int uInterleave;
uniform int uFilter;
uniform float uDepthTolerance;
uniform float uNormalTolerance;
uniform vec2 uSize;
uniform int uCacheMode; // 0: no cache, 1: store, 2: reuse and store
layout(location = 0) out vec4 outRadiance;
// The filtered light at p; complete: every pixel of the window was accepted
// and shaded.
vec3 pgiFiltered(ivec2 p, vec4 pos, out bool complete);

void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 pos = texelFetch(uPosition, p, 0);
  if (pos.a <= 0.0 || (uCacheMode == 2 && texelFetch(uIndirect, p, 0).a <= 0.0))
  {
    outRadiance = vec4(0.0);
    return;
  }
  bool complete;
  vec3 L = pgiFiltered(p, pos, complete);
  outRadiance = vec4(L, (uCacheMode > 0 && complete) ? 1.0 : 0.0);
}

vec3 pgiFiltered(ivec2 p, vec4 pos, out bool complete)
{
  complete = true;
  if (uFilter == 0 || uInterleave <= 1)
  {
    return texelFetch(uIndirect, p, 0).rgb;
  }
  vec3 n = texelFetch(uNormal, p, 0).xyz;
  int S = uInterleave;
  int o = S / 2;
  vec3 sum = vec3(0.0);
  float w = 0.0;
  for (int j = 0; j < S; ++j)
  {
    for (int i = 0; i < S; ++i)
    {
      ivec2 q = p + ivec2(i - o, j - o);
      if (q.x < 0 || q.y < 0 || q.x >= int(uSize.x) || q.y >= int(uSize.y))
      {
        continue;
      }
      // The indirect target's alpha is the pixel's depth (0: background, or
      // skipped by the indirect stage because the cache holds its light).
      vec4 v = texelFetch(uIndirect, q, 0);
      if (v.a <= 0.0 || abs(v.a - pos.a) > uDepthTolerance * pos.a)
      {
        continue;
      }
      if (dot(texelFetch(uNormal, q, 0).xyz, n) < uNormalTolerance)
      {
        continue;
      }
      sum += v.rgb;
      w += 1.0;
    }
  }
  complete = w >= float(S * S);
  return w > 0.0 ? sum / w : vec3(0.0);
}
