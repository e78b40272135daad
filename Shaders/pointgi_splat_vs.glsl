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

// The points: Shaders/pointgi_point_buffer.glsl (SSBO bindings 0-2).
//
// Edge clipping (Shaders/pointgi_splat_clip.glsl, uClipSplats): each splat
// passes its point's clip planes (at most two) to the fragment shader as flat
// lines in the coordinates that shader tests: pixel offsets (sprites of the
// visibility path), unit-disk coordinates vLocal (quads) or world offsets from
// the centre (direct sprites); points without planes pass null lines.

uniform mat4 uWorldToClip;   // world (relative to the buffer origin) -> clip
uniform vec3 uEye;           // eye / light position, relative to the origin
uniform vec3 uViewDir;       // unit view direction (used when uOrtho == 1)
uniform int uOrtho;          // 1 for a parallel projection
uniform int uSkyTarget;      // 1: pass each point's sky irradiance on (vSky)
uniform float uRadiusScale;  // radius scale: sqrt(uStride), so a subset covers the same area
uniform int uStride;         // every uStride-th point (1: all; the light G-buffer's light-side subset, interactive camera frames)
uniform int uOwnList;        // 1: the points are those of pgiOwn (distributed: this rank's own, for the camera)
uniform int uLODList;        // 1: pgiOwn is the interactive level of detail's list (vtkPointGILevelOfDetail):
                             // index in bits 0-26, radius exponent above (radius x 2^e)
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
uniform float uDepthNear;   // PGI_REVERSED_DEPTH: the view's near distance (reversed depth near / w)
#if defined(PGI_POINT_SPRITES) || defined(PGI_LARGE_SPLATS)
layout(std430, binding = 4) buffer PointGILargeSplatDraw { uint pgiLargeVertexCount; uint pgiLargeInstances; uint pgiLargeFirst; uint pgiLargeBase; };
layout(std430, binding = 5) buffer PointGILargeSplats { uint pgiLargeList[]; };
#endif
layout(std430, binding = 10) readonly buffer PointGIOwnPoints { uint pgiOwn[]; };

// Visibility buffer (PGI_VISIBILITY, camera and light G-buffers; see
// vtkPointGIFrameResources::RasterizeGBuffer): every splat also writes its point
// id (vId). Sprites then write only the id (Shaders/pointgi_visbuf_fs.glsl; the
// resolve, Shaders/pointgi_visbuf_resolve_fs.glsl, writes the targets) and
// carry, instead of the disk, the exact conic of its projection: in pixel
// offsets d from the projected centre vConicA.xy, the pixel's ray meets the
// disk iff d^T [a b; b c] d + 2 (e, f).d <= 1 with vConicA.zw = (a, b),
// vConicB = (c, e, f). Large splats keep every output below.
#if defined(PGI_VISIBILITY) && defined(PGI_POINT_SPRITES)
#define PGI_ID_ONLY
#endif
#ifdef PGI_VISIBILITY
flat out uint vId;
#endif
#ifdef PGI_ID_ONLY
flat out vec4 vConicA;
flat out vec3 vConicB;
flat out vec4 vClipLines;    // two lines in pixel offsets d: kept iff dot(line, d) <= 1
#else
#ifdef PGI_POINT_SPRITES
flat out vec3 vCenter;       // splat centre, relative to the origin
flat out float vRadius;
flat out vec3 vClipLine1;    // two lines in world offsets from the centre
flat out vec3 vClipLine2;
#else
out vec2 vLocal;             // position in the splat, unit disk
out vec3 vWorld;             // world position relative to the origin
flat out vec4 vClipLines;    // two lines in vLocal: kept iff dot(line, vLocal) <= 1
#endif
flat out vec3 vNormal;
flat out vec4 vAlbedoShininess;
flat out float vKs;
flat out vec3 vSky;          // the point's sky irradiance (uSkyTarget 1: the camera G-buffer with the sky)
flat out float vFlipped;     // 1 when the normal was flipped to face the eye
#endif

const vec2 pgiCorners[6] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0),
  vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));

void pgiCullSplat(vec3 n)
{
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: culled
  gl_PointSize = 1.0;
#ifdef PGI_VISIBILITY
  vId = 0u;
#endif
#ifdef PGI_ID_ONLY
  vConicA = vec4(0.0);
  vConicB = vec3(0.0);
  vClipLines = vec4(0.0);
#else
#ifdef PGI_POINT_SPRITES
  vCenter = vec3(0.0);
  vRadius = 0.0;
  vClipLine1 = vec3(0.0);
  vClipLine2 = vec3(0.0);
#else
  vLocal = vec2(2.0);
  vWorld = vec3(0.0);
  vClipLines = vec4(0.0);
#endif
  vNormal = n;
  vAlbedoShininess = vec4(0.0);
  vKs = 0.0;
  vSky = vec3(0.0);
#endif
}

void main()
{
#ifdef PGI_POINT_SPRITES
  uint entry = uOwnList != 0 ? pgiOwn[gl_VertexID * uStride] : uint(gl_VertexID * uStride);
  vec2 corner = vec2(0.0);
#elif defined(PGI_LARGE_SPLATS)
  if (gl_VertexID / 6 >= pgiLargeList.length())
  {
    pgiCullSplat(vec3(0.0, 0.0, 1.0));
    return;
  }
  uint entry = pgiLargeList[gl_VertexID / 6]; // as the sprite pass read it
  vec2 corner = pgiCorners[gl_VertexID - 6 * (gl_VertexID / 6)];
#else
  uint entry = uOwnList != 0 ? pgiOwn[(gl_VertexID / 6) * uStride] : uint((gl_VertexID / 6) * uStride);
  vec2 corner = pgiCorners[gl_VertexID - 6 * (gl_VertexID / 6)];
#endif
  int id = uLODList != 0 ? int(entry & 0x07ffffffu) : int(entry);
  float lodScale = uLODList != 0 ? exp2(float(entry >> 27)) : 1.0;
  vec4 pr = pgiPosRadius[id];
  vec4 nk = pgiNormalKsAt(id);

  vec3 toEye = (uOrtho == 1) ? -uViewDir : normalize(uEye - pr.xyz);
  vec3 n = nk.xyz;
#ifndef PGI_ID_ONLY
  vFlipped = 0.0;
#endif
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
#ifndef PGI_ID_ONLY
    vFlipped = 1.0;
#endif
  }
  // Orthonormal basis around n (Duff et al. 2017, branchless).
  float s = (n.z >= 0.0) ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t1 = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 t2 = vec3(b, s + n.y * n.y * a, -n.y);

  float r = pr.w * uRadiusScale * lodScale;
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
  vec3 clip1, clip2; // the clip planes as world lines (zero: none), fetched once the splat is drawn here
#ifdef PGI_POINT_SPRITES
  // A point's sprite is clipped by its centre: one centred just outside the
  // view whose splat reaches into it would leave the border pixels it covers
  // empty, so such points go to the quads too (the quads are clipped exactly).
  vec4 centreClip = uWorldToClip * vec4(pr.xyz, 1.0);
  bool outsideView = centreClip.w > 0.0 &&
    (abs(centreClip.x) > centreClip.w || abs(centreClip.y) > centreClip.w);
  bool reachesIn = outsideView && size >= 0.0 &&
    all(lessThan(abs(centreClip.xy) / centreClip.w - vec2(1.0), vec2(size) / uViewportSize));
  if (outsideView && !reachesIn)
  {
    pgiCullSplat(n); // wholly outside the view
    return;
  }
  if (size < 0.0 || size > uMaxPointSize || reachesIn)
  {
    uint slot = atomicAdd(pgiLargeVertexCount, 6u) / 6u;
    if (slot < uint(pgiLargeList.length()))
    {
      pgiLargeList[slot] = entry;
    }
    pgiCullSplat(n); // the quad pass draws it
    return;
  }
  gl_PointSize = size;
  gl_Position = centreClip;
  bool clipped = pgiClipPlanesWorld(id, nk, pr.w, clip1, clip2);
#ifdef PGI_ID_ONLY
  {
    // The plane (u, v) -> c + r (u t1 + v t2) maps to homogeneous pixel offsets
    // from the projected centre by H = [M 0; g^T w0] (M: 2x2, g = the clip w of
    // r t1, r t2; w0: the centre's clip w). With s = M^-1 d the ray of the
    // pixel at offset d meets the plane at (u, v) = w0 s / (1 - g.s), inside
    // the disk iff w0^2 |s|^2 <= (1 - g.s)^2, i.e. with k = M^-T g:
    //   d^T (w0^2 M^-T M^-1 - k k^T) d + 2 k.d <= 1   (exact, also in parallel views: g = 0).
    vec4 c0 = gl_Position;
    vec2 halfSize = 0.5 * uViewportSize;
    vec2 centre = (c0.xy / c0.w + 1.0) * halfSize;
    vec4 c1 = uWorldToClip * vec4(r * t1, 0.0);
    vec4 c2 = uWorldToClip * vec4(r * t2, 0.0);
    vec2 h1 = (c1.xy + c1.w) * halfSize - centre * c1.w;
    vec2 h2 = (c2.xy + c2.w) * halfSize - centre * c2.w;
    mat2 Mi = inverse(mat2(h1, h2)); // columns h1, h2; edge-on: inf / NaN, no pixel passes
    vec2 k = transpose(Mi) * vec2(c1.w, c2.w);
    mat2 Q = (c0.w * c0.w) * (transpose(Mi) * Mi) - outerProduct(k, k);
    vConicA = vec4(centre, Q[0][0], Q[0][1]);
    vConicB = vec3(Q[1][1], k);
    vClipLines = vec4(0.0);
    if (clipped)
    {
      vClipLines.xy = pgiClipLinePixel(pgiClipLineLocal(clip1, t1, t2, r), Mi, k, c0.w);
      if (clip2 != vec3(0.0))
      {
        vClipLines.zw = pgiClipLinePixel(pgiClipLineLocal(clip2, t1, t2, r), Mi, k, c0.w);
      }
    }
    // The sprite only has to hold the conic's pixels: (d - d0)^T Q (d - d0) <=
    // 1 + k.d0 with d0 = -Q^-1 k spans |d - d0| <= sqrt((1 + k.d0) diag(Q^-1))
    // per axis. That square is tighter than pgiSplatPixelSize's sphere bound
    // plus a pixel (measured: camera G-buffer 228-236 ms against 238-289 at 1M
    // points, 1280 x 720; no change at 100k; the same pixels, bit-identical
    // images); the bound stays where the conic is not an ellipse (edge-on, NaN).
    {
      mat2 Qi = inverse(Q);
      vec2 d0 = -(Qi * k);
      float g = 1.0 + dot(k, d0);
      vec2 ext = sqrt(g * vec2(Qi[0][0], Qi[1][1]));
      float tight = 2.0 * max(abs(d0.x) + ext.x, abs(d0.y) + ext.y) + 0.02;
      if (Q[0][0] > 0.0 && determinant(Q) > 0.0 && g > 0.0 && tight > 0.0 && tight < size)
      {
        gl_PointSize = max(tight, 1.0);
      }
    }
#ifdef PGI_REVERSED_DEPTH
    // Light G-buffer: the sprite's depth is its centre's reversed depth near /
    // w0 (clip z = 2 near - w0 gives window depth near / w0; tested with
    // GL_GREATER against 0): float's relative precision at every distance (an
    // NDC depth with near / far = 1e-4 resolves only about 3e-4 of the
    // distance, and which of two nearly tied splats won then changed with the
    // scene's scale), and a constant depth per sprite keeps early depth
    // testing (see vtkPointGILightGBufferPass.h).
    gl_Position.z = 2.0 * uDepthNear - c0.w;
#endif
  }
#else
  vCenter = pr.xyz;
  vRadius = r;
  vClipLine1 = pgiClipLineWorld(clip1);
  vClipLine2 = pgiClipLineWorld(clip2);
#endif
#else
  if (size >= 0.0 && size <= uMinQuadSize)
  {
    pgiCullSplat(n); // the point-sprite path drew it
    return;
  }
  pgiClipPlanesWorld(id, nk, pr.w, clip1, clip2);
  vec3 w = pr.xyz + r * (corner.x * t1 + corner.y * t2);
  vLocal = corner;
  vWorld = w;
  vClipLines = vec4(pgiClipLineLocal(clip1, t1, t2, r), pgiClipLineLocal(clip2, t1, t2, r));
  gl_Position = uWorldToClip * vec4(w, 1.0);
#endif
#ifdef PGI_VISIBILITY
  vId = uint(id);
#endif
#ifndef PGI_ID_ONLY
  vNormal = n;
  vAlbedoShininess = pgiAlbedoShininessAt(id);
  vKs = pgiSpecularAlbedo(nk);
  vSky = uSkyTarget == 1 ? pgiSkyAt(uint(id)) : vec3(0.0);
#endif
}
