// PointGI splat vertex shader: every GI point becomes an oriented disk.
//
// Used by the camera G-buffer and the light G-buffer stages. Points are pulled
// from the shared vtkPointGIPointBuffer (SSBOs, positions float32 relative to a
// double-precision origin); no vertex attributes are bound. Each point is drawn
// as two triangles (6 vertices, gl_VertexID / 6 = point index) spanning the
// square [-r, r]^2 in the point's tangent plane; the fragment shader discards
// outside the unit disk. Because the quad is real geometry in world space, the
// splat is perspective-correct by construction and its depth is the depth of
// the tangent plane, with any camera (perspective or orthographic).
//
// Back faces: with uTwoSided = 0 a splat whose normal faces away from the eye
// is culled (the camera G-buffer's default: the back of an oriented surface is
// not seen, and splats of a face seen from behind do not poke out past its
// edges); with uTwoSided = 1 its normal is flipped to face the eye (the light
// G-buffer always: every surface occludes the light, whatever its orientation).
// Points without a normal (stored as 0,0,0) become disks facing the eye.

layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };
layout(std430, binding = 2) readonly buffer PointGIMaterials { vec4 pgiAlbedoShininess[]; };

uniform mat4 uWorldToClip;   // world (relative to the buffer origin) -> clip
uniform vec3 uEye;           // eye / light position, relative to the origin
uniform vec3 uViewDir;       // unit view direction (used when uOrtho == 1)
uniform int uOrtho;          // 1 for a parallel projection
uniform float uRadiusScale;  // radius scale: sqrt(uStride), so a subset covers the same area
uniform int uStride;         // every uStride-th point (1: all; the light G-buffer's light-side subset)
uniform float uTargetHeight; // target height in pixels (0: no minimum splat size)
uniform int uTwoSided;       // 1: flip back-facing splats, 0: cull them
uniform vec2 uViewportSize;  // target size in pixels
// Point sprites (PGI_POINT_SPRITES defined): one vertex per point, drawn as a
// GL_POINT of pgiSplatPixelSize pixels; the fragment shader intersects each
// pixel's ray with the splat's disk. Points whose footprint exceeds
// uMaxPointSize are culled here and drawn by the quad path, which in turn
// culls the points at most uMinQuadSize pixels wide (-1: draws all).
// The sprite pass appends the points it leaves to the quad path to a list
// whose length (x 6 vertices) is the count of the quad pass's indirect draw;
// the quad pass (PGI_LARGE_SPLATS) draws only those. Without either define the
// quad path draws every point (uMinQuadSize -1) or those the sprites left.
uniform float uMaxPointSize;
uniform float uMinQuadSize;
#if defined(PGI_POINT_SPRITES) || defined(PGI_LARGE_SPLATS)
layout(std430, binding = 4) buffer PointGILargeSplatDraw { uint pgiLargeVertexCount; uint pgiLargeInstances; uint pgiLargeFirst; uint pgiLargeBase; };
layout(std430, binding = 5) buffer PointGILargeSplats { uint pgiLargeList[]; };
#endif

#ifdef PGI_POINT_SPRITES
flat out vec3 vCenter;       // splat centre, relative to the origin
flat out float vRadius;
#else
out vec2 vLocal;             // position in the splat, unit disk
out vec3 vWorld;             // world position relative to the origin
#endif
flat out vec3 vNormal;
flat out vec4 vAlbedoShininess;
flat out float vKs;
flat out float vFlipped;     // 1 when the normal was flipped to face the eye

const vec2 pgiCorners[6] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0),
  vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));

void pgiCullSplat(vec3 n)
{
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
  gl_PointSize = 1.0;
#ifdef PGI_POINT_SPRITES
  vCenter = vec3(0.0);
  vRadius = 0.0;
#else
  vLocal = vec2(2.0);
  vWorld = vec3(0.0);
#endif
  vNormal = n;
  vAlbedoShininess = vec4(0.0);
  vKs = 0.0;
}

void main()
{
#ifdef PGI_POINT_SPRITES
  int id = gl_VertexID * uStride;
  vec2 corner = vec2(0.0);
#elif defined(PGI_LARGE_SPLATS)
  if (gl_VertexID / 6 >= pgiLargeList.length())
  {
    pgiCullSplat(vec3(0.0, 0.0, 1.0));
    return;
  }
  int id = int(pgiLargeList[gl_VertexID / 6]);
  vec2 corner = pgiCorners[gl_VertexID - 6 * (gl_VertexID / 6)];
#else
  int id = (gl_VertexID / 6) * uStride;
  vec2 corner = pgiCorners[gl_VertexID - 6 * (gl_VertexID / 6)];
#endif
  vec4 pr = pgiPosRadius[id];
  vec4 nk = pgiNormalKs[id];

  vec3 toEye = (uOrtho == 1) ? -uViewDir : normalize(uEye - pr.xyz);
  vec3 n = nk.xyz;
  vFlipped = 0.0;
  if (dot(n, n) < 0.25)
  {
    n = toEye;
  }
  else if (dot(n, toEye) < 0.0)
  {
    if (uTwoSided == 0)
    {
      pgiCullSplat(n);
      return;
    }
    n = -n;
    vFlipped = 1.0;
  }
  // Orthonormal basis around n (Duff et al. 2017, branchless).
  float s = (n.z >= 0.0) ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t1 = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 t2 = vec3(b, s + n.y * n.y * a, -n.y);

  float r = pr.w * uRadiusScale;
  if (uTargetHeight > 0.0)
  {
    // A splat under about a pixel covers no pixel centre and vanishes (a tiny
    // splat scale made the whole cloud black): keep its radius at least 0.75
    // pixel at its depth. clip.w is the view depth (1 for parallel views); the
    // length of the matrix's second row is the projection's y scale.
    float p11 = length(vec3(uWorldToClip[0][1], uWorldToClip[1][1], uWorldToClip[2][1]));
    float cw = uWorldToClip[0][3] * pr.x + uWorldToClip[1][3] * pr.y + uWorldToClip[2][3] * pr.z +
      uWorldToClip[3][3];
    r = max(r, 1.5 * max(cw, 0.0) / (uTargetHeight * max(p11, 1e-30)));
  }
  float size = pgiSplatPixelSize(uWorldToClip, uViewportSize, uEye, uViewDir, uOrtho, pr.xyz, r);
#ifdef PGI_POINT_SPRITES
  if (size < 0.0 || size > uMaxPointSize)
  {
    uint slot = atomicAdd(pgiLargeVertexCount, 6u) / 6u;
    if (slot < uint(pgiLargeList.length()))
    {
      pgiLargeList[slot] = uint(id);
    }
    pgiCullSplat(n); // the quad pass draws it
    return;
  }
  vCenter = pr.xyz;
  vRadius = r;
  gl_PointSize = size;
  gl_Position = uWorldToClip * vec4(pr.xyz, 1.0);
#else
  if (size >= 0.0 && size <= uMinQuadSize)
  {
    pgiCullSplat(n); // the point-sprite path drew it
    return;
  }
  vec3 w = pr.xyz + r * (corner.x * t1 + corner.y * t2);
  vLocal = corner;
  vWorld = w;
  gl_Position = uWorldToClip * vec4(w, 1.0);
#endif
  vNormal = n;
  vAlbedoShininess = pgiAlbedoShininess[id];
  vKs = nk.w;
}
