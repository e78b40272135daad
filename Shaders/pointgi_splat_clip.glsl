// PointGI splat clipping at sharp edges: the one place its formulas live.
// Prepended (with Shaders/pointgi_splat_size.glsl) to the splat vertex and
// fragment shaders of both G-buffers (vtkPointGIFrameResources::RasterizeGBuffer):
// the point sprites of the visibility path, the quads, and the direct sprites
// (POINTGI_GBUFFER=direct). The ISMs do not clip.
//
// Each point has up to two clip planes (vtkPointGIPointBuffer::UpdateClipPlanes,
// SSBO binding 7, 6 half floats + a count for each point that has planes; an
// index of 32-point blocks finds a point's entry: CompactClipPlanes in
// Rendering/vtkPointGIPointBuffer.cxx describes the table): plane k as the world
// vector l = m r0 / o (m: unit normal pointing out of the kept side, o: the
// distance from the point p to the plane, r0: the point's stored radius), so a
// point x of the splat is kept iff dot(l, x - p) <= r0. Every path writes that
// half-space as a line in its own coordinates and tests
//   dot(line, coordinate) <= 1      (pgiClipKeeps: one dot product per line)
// with
//  - world offsets x - p (direct sprites): line = l / r0 (pgiClipLineWorld);
//  - the splat's unit-disk coordinates (u, v), x = p + r (u t1 + v t2) (quads,
//    vLocal): line = (r / r0) (l.t1, l.t2) (pgiClipLineLocal);
//  - pixel offsets d from the projected centre (sprites of the visibility
//    path): with the homography of Shaders/pointgi_splat_vs.glsl, (u, v) =
//    w0 s / (1 - g.s), s = M^-1 d, the local test L.(u, v) <= 1 becomes
//    (w0 L + g).s <= 1 (1 - g.s > 0 in front of the eye), i.e.
//    line = w0 M^-T L + k with k = M^-T g (pgiClipLinePixel).
// A point without planes (or uClipSplats = 0) gets the null line (0, 0),
// which keeps every pixel: the fast path, no fetch beyond the count word.
// NaN lines (edge-on splats) keep nothing, as the conic test does.
#ifndef POINTGI_SPLAT_CLIP_GLSL
#define POINTGI_SPLAT_CLIP_GLSL
layout(std430, binding = 7) readonly buffer PointGIClipPlanes { uvec4 pgiClipPlanes[]; };
uniform int uClipSplats; // 1: the point buffer has clip planes and ClipSplatsAtEdges is on

// The clip planes of point id as world vectors l / r0 (zero vectors: no plane);
// false when the point has none.
bool pgiClipPlanesWorld(int id, vec4 nk, float r0, out vec3 l1, out vec3 l2)
{
  l1 = vec3(0.0);
  l2 = vec3(0.0);
  if (uClipSplats == 0 || !pgiHasClipPlanes(nk))
  {
    return false; // no fetch: most points have no planes
  }
  // The block's (mask, first entry) from the index, then the point's entry.
  uint u = uint(id);
  uvec4 h = pgiClipPlanes[u >> 6];
  uvec2 block = (u & 32u) == 0u ? h.xy : h.zw;
  uint bit = 1u << (u & 31u);
  if ((block.x & bit) == 0u)
  {
    return false;
  }
  uvec4 c = pgiClipPlanes[block.y + uint(bitCount(block.x & (bit - 1u)))];
  if (c.w == 0u || !(r0 > 0.0))
  {
    return false;
  }
  vec2 a = unpackHalf2x16(c.x);
  vec2 b = unpackHalf2x16(c.y);
  vec2 e = unpackHalf2x16(c.z);
  l1 = vec3(a, b.x) / r0;
  l2 = vec3(b.y, e) / r0;
  return true;
}

// World offsets x - p: kept iff dot(l, x - p) <= 1 with l from pgiClipPlanesWorld.
vec3 pgiClipLineWorld(vec3 l)
{
  return l;
}

// Unit-disk coordinates (u, v) of the splat x = p + r (u t1 + v t2).
vec2 pgiClipLineLocal(vec3 l, vec3 t1, vec3 t2, float r)
{
  return r * vec2(dot(l, t1), dot(l, t2));
}

// Pixel offsets d from the projected centre, from the local line L: Mi = M^-1,
// k = M^-T g, w0 the centre's clip w (Shaders/pointgi_splat_vs.glsl).
vec2 pgiClipLinePixel(vec2 L, mat2 Mi, vec2 k, float w0)
{
  return w0 * (transpose(Mi) * L) + k;
}

// The test, two lines at a time (vec4: line 1 in xy, line 2 in zw).
bool pgiClipKeeps(vec4 lines, vec2 c)
{
  return dot(lines.xy, c) <= 1.0 && dot(lines.zw, c) <= 1.0;
}
bool pgiClipKeeps(vec3 line1, vec3 line2, vec3 c)
{
  return dot(line1, c) <= 1.0 && dot(line2, c) <= 1.0;
}
#endif
