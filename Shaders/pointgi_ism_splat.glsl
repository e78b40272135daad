// PointGI imperfect shadow maps (Ritschel et al. 2008): one splat, the same for
// the raster path (pointgi_ism_vs.glsl + pointgi_ism_fs.glsl: GL_POINTS, depth
// test) and the compute path (pointgi_ism_cs.glsl: atomics). Every GI point is
// splatted once, into the paraboloid map of one VPL.
//
// Point i goes to VPL j = (i + offset) mod N, so each of the N maps receives an
// even 1/N subsample of the cloud and the cost of the stage does not depend on
// N. The point is projected with the paraboloid map of the VPL's hemisphere
// (pgiParaboloidProject) into tile j of the atlas (tiles of R x R texels, T per
// row), and stores its distance to the VPL (depth-tested: the nearest wins).
//
// Splat size. In map j the points are N times sparser than in the cloud, so
// each stands for the surface area N * h^2 around it (h: the mean spacing,
// r / 1.3 for a point of splat radius r). Disks of exactly that area would
// leave e^-1 = 37% of a randomly sampled surface uncovered, so each splat is a
// disk of area A = 3 N h^2 (e^-3 = 5% holes, which pull-push fills). Seen from the VPL at distance d with
// cosine c between the point's normal and the line of sight, A subtends the
// solid angle  Omega = A c / d^2.  The paraboloid map has
//   d(omega) = J(m) dm,   J(m) = 4 / (1 + |m|^2)^2
// solid angle per unit map area at map point m, and the map's [-1, 1] spans R
// texels, so A covers  Omega / J(m)  map area, i.e. a disk of diameter
//   s = 2 sqrt(Omega / (pi J(m))) * R / 2   texels,
// quadratic in 1/d as the paper says (its area ~ 1/d^2). c is bounded below by
// 0.25 so that grazing surfaces still close; the size is clamped to
// [1, uMaxPointSize]. Holes that remain are filled by the pull-push stage.
//
// Depth: the fragment shader intersects each texel's direction with the
// point's tangent plane and keeps the texel only inside the disk of area A
// (radius sqrt(A / pi)) around the point, storing that exact distance. A splat
// covering several texels therefore does not carry one distance across
// directions where the surface is nearer or farther (which would need a large
// depth bias against false shadowing).

// The points: Shaders/pointgi_point_buffer.glsl (SSBO bindings 0-2).

uniform sampler2D uVPLPosition;
uniform sampler2D uVPLNormal;
uniform int uNumberOfVPLs;
uniform int uOffset;
uniform int uStride;         // light-side subset: every uStride-th point (1: all)
uniform float uAtlasResolution;
uniform float uMaxDistance;
uniform float uMaxPointSize;
uniform int uCount;          // points of the light-side subset (after the stride)
uniform int uRangeFirst;     // a partial update: only the points of slots uRangeFirst ..
uniform int uRangeCount;     //   uRangeFirst + uRangeCount - 1 (0: every point; pgiSlotRangePoint)

struct pgiISMSplat
{
  vec2 tile;        // the VPL's tile, lower corner in atlas pixels
  vec2 pixel;       // the point's projection, atlas pixels
  vec3 d;           // point relative to the VPL
  vec3 nP;          // point normal (0 if none)
  vec3 nY;          // VPL normal
  float diskRadius; // world units
  float size;       // sprite side in texels
  float dist;       // |d|
};

// The splat of the id-th point of the light-side subset; false when it casts
// nothing (no VPL, no size, at the VPL, or behind the VPL's surface).
bool pgiISMSplatOf(int id, out pgiISMSplat sp)
{
  int i = id * uStride;
  int j = (id + uOffset) % uNumberOfVPLs;
  vec4 Y = texelFetch(uVPLPosition, ivec2(j, 0), 0);
  vec4 pr = pgiPosRadius[i];
  if (Y.a <= 0.0 || pr.w <= 0.0)
  {
    return false;
  }
  sp.nY = texelFetch(uVPLNormal, ivec2(j, 0), 0).xyz;
  sp.d = pr.xyz - Y.xyz;
  sp.dist = length(sp.d);
  if (sp.dist <= 1e-3 * pr.w)
  {
    return false;
  }
  vec3 dir = sp.d / sp.dist;
  if (dot(dir, sp.nY) <= 0.0)
  {
    return false; // behind the VPL's surface
  }
  vec2 m = pgiParaboloidProject(dir, sp.nY);
  sp.tile = vec2(float(j % uTilesPerRow), float(j / uTilesPerRow)) * uTileResolution;
  sp.pixel = sp.tile + (0.5 * m + 0.5) * uTileResolution;
  vec3 nP = pgiNormalKsAt(i).xyz;
  bool hasNormal = dot(nP, nP) > 0.25;
  sp.nP = hasNormal ? nP : vec3(0.0);
  float c = hasNormal ? max(abs(dot(nP, dir)), 0.25) : 1.0;
  float h = pr.w / 1.3;
  float area = 3.0 * float(uNumberOfVPLs) * float(uStride) * h * h;
  // Near the VPL a disk that large would roof over the VPL itself.
  sp.diskRadius = min(sqrt(area / PGI_PI), 0.5 * sp.dist);
  float omega = area * c / (sp.dist * sp.dist);
  float s = 2.0 * sqrt(omega / (PGI_PI * pgiParaboloidJacobian(m))) * 0.5 * uTileResolution;
  sp.size = clamp(s, 1.0, uMaxPointSize);
  return true;
}

// The distance the splat stores in the atlas texel whose centre is p (atlas
// pixels), or -1 where it stores nothing: outside its tile, outside the
// paraboloid disk, or off the point's tangent-plane disk. q is the texel's
// position in the sprite's square, [-1, 1]^2 (points without a normal are
// round sprites).
float pgiISMTexelDistance(pgiISMSplat sp, vec2 p, vec2 q)
{
  if (p.x < sp.tile.x || p.y < sp.tile.y || p.x >= sp.tile.x + uTileResolution ||
    p.y >= sp.tile.y + uTileResolution)
  {
    return -1.0;
  }
  float dist = sp.dist;
  if (dot(sp.nP, sp.nP) > 0.25)
  {
    vec2 m = (p - sp.tile) / uTileResolution * 2.0 - 1.0;
    if (dot(m, m) > 1.0)
    {
      return -1.0;
    }
    vec3 dir = pgiParaboloidUnproject(m, sp.nY);
    float den = dot(dir, sp.nP);
    if (abs(den) > 1e-4)
    {
      float t = dot(sp.d, sp.nP) / den;
      if (t > 0.0)
      {
        if (length(dir * t - sp.d) > sp.diskRadius)
        {
          return -1.0;
        }
        dist = t;
      }
    }
  }
  else if (dot(q, q) > 1.0)
  {
    return -1.0; // round splats for points without a normal
  }
  return dist;
}
