// PointGI imperfect shadow maps, compute-shader splatting (issue 8, item 4;
// Schutz, Kerbl and Wimmer 2021, "Rendering point clouds with compute
// shaders"; the single-pixel ISM of karyon/many-lights-gi).
//
// The same splats as the raster path, from the same functions
// (Shaders/pointgi_ism_splat.glsl: pgiISMSplatOf, pgiISMTexelDistance): one
// invocation per point loops over the texels of its square footprint (the
// texels a GL point sprite of that size covers: centre inside the square) and
// keeps the nearest distance with one 32-bit atomic per texel instead of a
// depth test.
//
// Encoding: the atlas (R32F, cleared to 0) is bound as an r32ui image. A
// positive float's bits grow with its value, so ~floatBitsToUint(d) shrinks
// with d and imageAtomicMax keeps the nearest; 0 (the clear value) loses to
// every splat. uMode 1 decodes the atlas in place afterwards (0 stays 0 =
// "no splat", what pull-push expects).
layout(local_size_x = 64) in;

layout(r32ui, binding = 0) uniform coherent uimage2D uAtlas;

uniform int uMode;          // 0: splat, 1: decode
uniform int uDecodeFirstRow; // decode: the first atlas row (0: all)

int pgiInvocation()
{
  return int(gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x));
}

void pgiDecode()
{
  int a = int(uAtlasResolution);
  int id = pgiInvocation();
  if (id >= a * (a - uDecodeFirstRow))
  {
    return;
  }
  ivec2 p = ivec2(id % a, id / a + uDecodeFirstRow); // rows from uDecodeFirstRow (a range's tiles)
  int res = int(uTileResolution);
  int tile = (p.y / res) * uTilesPerRow + p.x / res;
  if (uRangeCount > 0 && (tile < uRangeFirst || tile >= uRangeFirst + uRangeCount))
  {
    return; // a kept tile (a partial update): already decoded
  }
  uint v = imageLoad(uAtlas, p).r;
  imageStore(uAtlas, p, uvec4(v == 0u ? 0u : ~v, 0u, 0u, 0u));
}

void main()
{
  if (uMode == 1)
  {
    pgiDecode();
    return;
  }
  int id = pgiSlotRangePoint(pgiInvocation(), uRangeFirst, uRangeCount, uOffset, uNumberOfVPLs, uCount);
  if (id < 0)
  {
    return;
  }
  pgiISMSplat sp;
  if (!pgiISMSplatOf(id, sp))
  {
    return;
  }
  // The texels a GL point sprite of side sp.size covers (centre inside the
  // square), in the splat's tile; the raster path's tests on each.
  ivec2 lo = ivec2(ceil(sp.pixel - 0.5 * sp.size - 0.5));
  ivec2 hi = ivec2(ceil(sp.pixel + 0.5 * sp.size - 0.5)) - 1;
  ivec2 tlo = ivec2(sp.tile);
  ivec2 thi = tlo + ivec2(int(uTileResolution)) - 1;
  lo = max(lo, tlo);
  hi = min(hi, thi);
  for (int y = lo.y; y <= hi.y; ++y)
  {
    for (int x = lo.x; x <= hi.x; ++x)
    {
      vec2 p = vec2(x, y) + 0.5;
      float dist = pgiISMTexelDistance(sp, p, (p - sp.pixel) / (0.5 * sp.size));
      if (dist >= 0.0 && dist < uMaxDistance) // the raster path's depth test (1 = the clear value)
      {
        imageAtomicMax(uAtlas, ivec2(x, y), ~floatBitsToUint(dist));
      }
    }
  }
}
