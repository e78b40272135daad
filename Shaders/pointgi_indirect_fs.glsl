// PointGI indirect shading: one bounce from the VPLs, per camera G-buffer texel.
//
//   L_ind(x) = sum_j pgiVPLRadiance(x, VPL j) * V_j(x)
//
// Interleaved sampling (Keller and Heidrich 2001; paper, 4.4): the image is S x S
// interleaved sub-images; pixel (px, py) belongs to sub-image k = (px mod S) +
// S (py mod S) (plus the progressive frame's shift, mod S^2) and is shaded only by the
// VPLs j = k, k + S^2, k + 2 S^2, ... The
// subset's sum is scaled by N / |subset| so that every sub-image is an unbiased
// estimate; the geometry-aware filter then merges neighbouring sub-images. (The
// sub-images are not copied into separate tiles: on a CPU rasterizer that copy
// buys nothing, the arithmetic is the same.)
//
// Visibility V_j: pgiISMVisibility (Shaders/pointgi_visibility.glsl).
//
// With uCacheMask = 1 (camera-only frames of a diffuse scene, see
// Shaders/pointgi_indirect_cache.glsl) a pixel is shaded only when the filter
// window of some pixel whose point is not cached yet holds it; the others
// write 0 (their filtered light comes from the cache).

in vec2 vUV;

uniform sampler2D uAlbedo;
uniform sampler2D uNormal;
uniform sampler2D uPosition;
uniform sampler2D uVPLPosition;
uniform sampler2D uVPLNormal;
uniform sampler2D uVPLAlbedo;
uniform sampler2D uVPLFlux;
uniform sampler2D uVPLIncident;
#ifdef PGI_PACKED_VPLS
// Diffuse frames: each VPL packed into two texels (Shaders/pointgi_vpl_pack_fs.glsl).
uniform sampler2D uVPLPacked;
#endif
uniform int uNumberOfVPLs;
uniform int uInterleave;
uniform int uInterleaveShift;    // progressive frame s: s mod S^2 (another VPL subset per pixel)
uniform int uVisibility;         // 0: V = 1 (reference comparisons)
uniform float uMinDistance2;     // geometry-term clamp: d^2 >= this
uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uCacheMask;    // 1: skip pixels no uncached pixel's filter window holds
uniform int uFilterWindow; // the merge-filter's window side (1: no filter)
uniform sampler2D uNeed;   // block mask: 1 where an S x S block shows an uncached point

// Whether a pixel of the block mask overlapping the pixels p whose filter
// window [p - o, p - o + F - 1] (o = F / 2) holds q is set: those p lie in
// [q - (F - 1 - o), q + o], at most 2 x 2 mask blocks (of side S = uInterleave,
// Shaders/pointgi_indirect_cache_mask_fs.glsl; F = S with the filter, 1
// without: then only q's own block).
bool pgiIndirectNeeded(ivec2 q)
{
  int F = max(uFilterWindow, 1);
  int B = max(uInterleave, 1);
  int o = F / 2;
  ivec2 lim = textureSize(uPosition, 0) - 1;
  ivec2 b0 = clamp(q - ivec2(F - 1 - o), ivec2(0), lim) / B;
  ivec2 b1 = clamp(q + ivec2(o), ivec2(0), lim) / B;
  for (int by = b0.y; by <= b1.y; ++by)
  {
    for (int bx = b0.x; bx <= b1.x; ++bx)
    {
      if (texelFetch(uNeed, ivec2(bx, by), 0).r > 0.5)
      {
        return true;
      }
    }
  }
  return false;
}

layout(location = 0) out vec4 outIndirect;

void main()
{
  ivec2 pix = ivec2(gl_FragCoord.xy);
  vec4 pos = texelFetch(uPosition, pix, 0);
  if (pos.a <= 0.0 || (uCacheMask == 1 && !pgiIndirectNeeded(pix)))
  {
    outIndirect = vec4(0.0);
    return;
  }
  vec4 alb = texelFetch(uAlbedo, pix, 0);
  vec4 nrm = texelFetch(uNormal, pix, 0);
  vec3 N = normalize(nrm.xyz);
  vec3 V = (uOrtho == 1) ? -uViewDir : normalize(uEye - pos.xyz);
  int S = uInterleave;
  int K = S * S;
  int k = ((pix.x % S) + S * (pix.y % S) + uInterleaveShift) % K;
  vec3 L = vec3(0.0);
  int count = 0;
  for (int j = k; j < uNumberOfVPLs; j += K)
  {
    ++count;
#ifdef PGI_PACKED_VPLS
    vec4 A = texelFetch(uVPLPacked, ivec2(j, 0), 0);
    vec4 B = texelFetch(uVPLPacked, ivec2(j, 1), 0);
    if (B.y + B.z + B.w <= 0.0)
    {
      continue; // invalid, or it reflects nothing
    }
    vec3 Y = A.xyz;
    vec3 nY = pgiOctDecode(vec2(A.w, B.x));
    vec3 c = pgiDiffuseVPLRadiance(pos.xyz, N, V, alb.rgb, alb.a, nrm.a, Y, nY, B.yzw,
      uMinDistance2);
#else
    vec4 Y4 = texelFetch(uVPLPosition, ivec2(j, 0), 0);
    if (Y4.a <= 0.0)
    {
      continue;
    }
    vec3 Y = Y4.xyz;
    vec4 nY4 = texelFetch(uVPLNormal, ivec2(j, 0), 0);
    vec3 nY = nY4.xyz;
    vec4 aY = texelFetch(uVPLAlbedo, ivec2(j, 0), 0);
    vec3 flux = texelFetch(uVPLFlux, ivec2(j, 0), 0).rgb;
    vec3 inY = texelFetch(uVPLIncident, ivec2(j, 0), 0).xyz;
    vec3 c = pgiVPLRadiance(pos.xyz, N, V, alb.rgb, alb.a, nrm.a, Y, nY, aY.rgb, nY4.a,
      aY.a, inY, flux, uMinDistance2);
#endif
    if (uVisibility == 1 && (c.r + c.g + c.b) > 0.0)
    {
      c *= pgiISMVisibility(j, pos.xyz, Y, nY);
    }
    L += c;
  }
  if (count > 0)
  {
    L *= float(uNumberOfVPLs) / float(count);
  }
  // alpha: the pixel's view depth (> 0: shaded), so the merge-filter reads a
  // neighbour's light and depth in one fetch.
  outIndirect = vec4(L, pos.a);
}
