// PointGI imperfect shadow maps (Ritschel et al. 2008): every GI point is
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

layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };

uniform sampler2D uVPLPosition;
uniform sampler2D uVPLNormal;
uniform int uNumberOfVPLs;
uniform int uOffset;
uniform int uStride;         // light-side subset: every uStride-th point (1: all)
uniform float uAtlasResolution;
uniform float uMaxDistance;
uniform float uMaxPointSize;

flat out vec4 vTile;     // tile rectangle in atlas pixels: xmin, ymin, xmax, ymax
flat out vec3 vPoint;    // point relative to the VPL
flat out vec3 vPointN;   // point normal (0 if none)
flat out vec3 vVPLN;     // VPL normal
flat out float vDiskRadius;

void pgiCull()
{
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
  gl_PointSize = 1.0;
  vTile = vec4(0.0);
  vPoint = vec3(0.0);
  vPointN = vec3(0.0);
  vVPLN = vec3(0.0, 0.0, 1.0);
  vDiskRadius = 0.0;
}

void main()
{
  int i = gl_VertexID * uStride;
  int j = (gl_VertexID + uOffset) % uNumberOfVPLs;
  vec4 Y = texelFetch(uVPLPosition, ivec2(j, 0), 0);
  vec4 pr = pgiPosRadius[i];
  if (Y.a <= 0.0 || pr.w <= 0.0)
  {
    pgiCull();
    return;
  }
  vec3 nY = texelFetch(uVPLNormal, ivec2(j, 0), 0).xyz;
  vec3 d = pr.xyz - Y.xyz;
  float dist = length(d);
  if (dist <= 1e-3 * pr.w)
  {
    pgiCull();
    return;
  }
  vec3 dir = d / dist;
  if (dot(dir, nY) <= 0.0)
  {
    pgiCull(); // behind the VPL's surface
    return;
  }
  vec2 m = pgiParaboloidProject(dir, nY);
  vec2 tile = vec2(float(j % uTilesPerRow), float(j / uTilesPerRow)) * uTileResolution;
  vec2 pix = tile + (0.5 * m + 0.5) * uTileResolution;
  vTile = vec4(tile, tile + vec2(uTileResolution));
  vPoint = d;
  vVPLN = nY;

  vec3 nP = pgiNormalKs[i].xyz;
  float c = dot(nP, nP) > 0.25 ? max(abs(dot(nP, dir)), 0.25) : 1.0;
  float h = pr.w / 1.3;
  float area = 3.0 * float(uNumberOfVPLs) * float(uStride) * h * h;
  vPointN = dot(nP, nP) > 0.25 ? nP : vec3(0.0);
  // Near the VPL a disk that large would roof over the VPL itself.
  vDiskRadius = min(sqrt(area / PGI_PI), 0.5 * dist);
  float omega = area * c / (dist * dist);
  float s = 2.0 * sqrt(omega / (PGI_PI * pgiParaboloidJacobian(m))) * 0.5 * uTileResolution;
  gl_PointSize = clamp(s, 1.0, uMaxPointSize);
  gl_Position = vec4(pix / uAtlasResolution * 2.0 - 1.0, clamp(dist / uMaxDistance, 0.0, 1.0) * 2.0 - 1.0, 1.0);
}
