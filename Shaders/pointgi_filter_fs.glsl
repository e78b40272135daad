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
uniform sampler2D uIndirect;
uniform sampler2D uNormal;
uniform sampler2D uPosition;
uniform int uInterleave;
uniform int uFilter;
uniform float uDepthTolerance;
uniform float uNormalTolerance;
uniform vec2 uSize;
layout(location = 0) out vec4 outRadiance;
void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 pos = texelFetch(uPosition, p, 0);
  if (pos.a <= 0.0)
  {
    outRadiance = vec4(0.0);
    return;
  }
  if (uFilter == 0 || uInterleave <= 1)
  {
    outRadiance = vec4(texelFetch(uIndirect, p, 0).rgb, 0.0);
    return;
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
      vec4 qp = texelFetch(uPosition, q, 0);
      if (qp.a <= 0.0 || abs(qp.a - pos.a) > uDepthTolerance * pos.a)
      {
        continue;
      }
      if (dot(texelFetch(uNormal, q, 0).xyz, n) < uNormalTolerance)
      {
        continue;
      }
      sum += texelFetch(uIndirect, q, 0).rgb;
      w += 1.0;
    }
  }
  outRadiance = vec4(w > 0.0 ? sum / w : vec3(0.0), 0.0);
}
