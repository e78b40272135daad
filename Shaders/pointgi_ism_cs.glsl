// PointGI imperfect shadow maps, compute-shader splatting (issue 8, item 4;
// Schutz, Kerbl and Wimmer 2021, "Rendering point clouds with compute
// shaders"; the single-pixel ISM of karyon/many-lights-gi).
//
// The same splats as the raster path (Shaders/pointgi_ism_vs.glsl and
// pointgi_ism_fs.glsl: read those for the splat size and the tangent-plane
// depth): one invocation per point, which computes the point's VPL, its
// paraboloid position and splat size exactly as the vertex shader does, then
// loops over the texels of its square footprint (the texels a GL point sprite
// of that size covers: centre inside the square), applies the fragment
// shader's tests (own tile, paraboloid disk, tangent-plane disk) and keeps the
// nearest distance with one 32-bit atomic per texel instead of a depth test.
//
// Encoding: the atlas (R32F, cleared to 0) is bound as an r32ui image. A
// positive float's bits grow with its value, so ~floatBitsToUint(d) shrinks
// with d and imageAtomicMax keeps the nearest; 0 (the clear value) loses to
// every splat. uMode 1 decodes the atlas in place afterwards (0 stays 0 =
// "no splat", what pull-push expects).
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };
layout(r32ui, binding = 0) uniform coherent uimage2D uAtlas;

uniform int uMode;          // 0: splat, 1: decode
uniform int uCount;         // invocations of the splat (points after the stride)
uniform sampler2D uVPLPosition;
uniform sampler2D uVPLNormal;
uniform int uNumberOfVPLs;
uniform int uOffset;
uniform int uStride;        // light-side subset: every uStride-th point (1: all)
uniform float uAtlasResolution;
uniform float uMaxDistance;
uniform float uMaxPointSize;

int pgiInvocation()
{
  return int(gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x));
}

void pgiDecode()
{
  int a = int(uAtlasResolution);
  int id = pgiInvocation();
  if (id >= a * a)
  {
    return;
  }
  ivec2 p = ivec2(id % a, id / a);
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
  int id = pgiInvocation();
  if (id >= uCount)
  {
    return;
  }
  // --- as pointgi_ism_vs.glsl ---
  int i = id * uStride;
  int j = (id + uOffset) % uNumberOfVPLs;
  vec4 Y = texelFetch(uVPLPosition, ivec2(j, 0), 0);
  vec4 pr = pgiPosRadius[i];
  if (Y.a <= 0.0 || pr.w <= 0.0)
  {
    return;
  }
  vec3 nY = texelFetch(uVPLNormal, ivec2(j, 0), 0).xyz;
  vec3 d = pr.xyz - Y.xyz;
  float dist0 = length(d);
  if (dist0 <= 1e-3 * pr.w)
  {
    return;
  }
  vec3 dir0 = d / dist0;
  if (dot(dir0, nY) <= 0.0)
  {
    return; // behind the VPL's surface
  }
  vec2 m0 = pgiParaboloidProject(dir0, nY);
  vec2 tile = vec2(float(j % uTilesPerRow), float(j / uTilesPerRow)) * uTileResolution;
  vec2 pix = tile + (0.5 * m0 + 0.5) * uTileResolution;
  vec3 nP = pgiNormalKs[i].xyz;
  bool hasNormal = dot(nP, nP) > 0.25;
  float c = hasNormal ? max(abs(dot(nP, dir0)), 0.25) : 1.0;
  float h = pr.w / 1.3;
  float area = 3.0 * float(uNumberOfVPLs) * float(uStride) * h * h;
  float diskRadius = min(sqrt(area / PGI_PI), 0.5 * dist0);
  float omega = area * c / (dist0 * dist0);
  float s = 2.0 * sqrt(omega / (PGI_PI * pgiParaboloidJacobian(m0))) * 0.5 * uTileResolution;
  s = clamp(s, 1.0, uMaxPointSize);

  // --- the point sprite's texels (centre inside the square of side s), in its tile ---
  ivec2 lo = ivec2(ceil(pix - 0.5 * s - 0.5));
  ivec2 hi = ivec2(ceil(pix + 0.5 * s - 0.5)) - 1;
  ivec2 tlo = ivec2(tile);
  ivec2 thi = tlo + ivec2(int(uTileResolution)) - 1;
  lo = max(lo, tlo);
  hi = min(hi, thi);
  // --- as pointgi_ism_fs.glsl, per texel ---
  for (int y = lo.y; y <= hi.y; ++y)
  {
    for (int x = lo.x; x <= hi.x; ++x)
    {
      vec2 p = vec2(x, y) + 0.5;
      float dist = dist0;
      if (hasNormal)
      {
        vec2 m = (p - tile) / uTileResolution * 2.0 - 1.0;
        if (dot(m, m) > 1.0)
        {
          continue;
        }
        vec3 dir = pgiParaboloidUnproject(m, nY);
        float den = dot(dir, nP);
        if (abs(den) > 1e-4)
        {
          float t = dot(d, nP) / den;
          if (t > 0.0)
          {
            if (length(dir * t - d) > diskRadius)
            {
              continue;
            }
            dist = t;
          }
        }
      }
      else
      {
        vec2 q = (p - pix) / (0.5 * s);
        if (dot(q, q) > 1.0)
        {
          continue; // round splats for points without a normal
        }
      }
      if (dist < uMaxDistance) // the raster path's depth test (1 = the clear value)
      {
        imageAtomicMax(uAtlas, ivec2(x, y), ~floatBitsToUint(dist));
      }
    }
  }
}
