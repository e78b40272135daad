// PointGI visibility-buffer resolve (camera and light G-buffers, last pass).
//
// Full-screen pass (Shaders/pointgi_fullscreen_vs.glsl) after the id passes
// (point sprites: Shaders/pointgi_visbuf_fs.glsl; large splats:
// Shaders/pointgi_gbuffer_fs.glsl with PGI_VISIBILITY, which set bit 31 and
// wrote the targets already: those pixels are left as they are). Reads the
// id + 1 of the point seen at the pixel (0: none), fetches that point from the
// point buffer's SSBOs (bindings 0-2, as Shaders/pointgi_splat_vs.glsl),
// finds the pixel's point on the splat's tangent plane (below) and writes the
// G-buffer targets through pgiWriteGBuffer
// (Shaders/pointgi_gbuffer_outputs.glsl, the same function the splat fragment
// shader calls: albedo, normal, position + depth (uDepthMode) and, for the
// light G-buffer (uImportance = 1), the importance), and all zero where no
// point is. The normal follows the splat vertex shader's rules: a missing
// normal (0,0,0) faces the eye; a back-facing one is flipped with uTwoSided = 1
// (and then receives no importance; with 0 the id pass culled it). The depth
// attachment is the id pass's, untouched here.

// The points: Shaders/pointgi_point_buffer.glsl (SSBO bindings 0-2).

uniform usampler2D uIds;
uniform mat4 uWorldToClip;
uniform vec2 uViewportSize;
uniform int uOrtho;
uniform int uTwoSided;

void main()
{
  uint id1 = texelFetch(uIds, ivec2(gl_FragCoord.xy), 0).r;
  if (id1 == 0u)
  {
    pgiWriteEmptyGBuffer();
    return;
  }
  if ((id1 & 0x80000000u) != 0u)
  {
    discard; // a large splat (quad) won the pixel and wrote its targets
  }
  int id = int(id1 - 1u);
  vec4 pr = pgiPosRadius[id];
  vec4 nk = pgiNormalKsAt(id);
  vec3 toEye = (uOrtho == 1) ? -uViewDir : normalize(uEye - pr.xyz);
  vec3 n = nk.xyz;
  bool flipped = false;
  if (dot(n, n) < 0.25)
  {
    n = toEye;
  }
  else if (uTwoSided == 1 && dot(n, toEye) < 0.0)
  {
    n = -n;
    flipped = true;
  }

  // The pixel's point on the splat's plane, from the plane's own mapping to
  // pixels (as the sprite's conic, Shaders/pointgi_splat_vs.glsl): with
  // P(u, v) = c + u t1 + v t2, clip c0 + u c1 + v c2, the pixel offset d from
  // the projected centre satisfies W d = M (u, v) with M = [h1 h2] and
  // W = c0.w + g.(u, v), g = (c1.w, c2.w), so (u, v) = c0.w s / (1 - g.s),
  // s = M^-1 d. Everything is relative to the splat's centre, so the point
  // keeps the precision of the point's own coordinates (a ray from the inverse
  // projection lost digits with the light view's near / far of 1e-4).
  float sg = (n.z >= 0.0) ? 1.0 : -1.0;
  float ba = -1.0 / (sg + n.z);
  float bb = n.x * n.y * ba;
  vec3 t1 = vec3(1.0 + sg * n.x * n.x * ba, sg * bb, -sg * n.x);
  vec3 t2 = vec3(bb, sg + n.y * n.y * ba, -n.y);
  vec4 c0 = uWorldToClip * vec4(pr.xyz, 1.0);
  vec4 c1 = uWorldToClip * vec4(t1, 0.0);
  vec4 c2 = uWorldToClip * vec4(t2, 0.0);
  vec2 halfSize = 0.5 * uViewportSize;
  vec2 centre = (c0.xy / c0.w + 1.0) * halfSize;
  vec2 h1 = (c1.xy + c1.w) * halfSize - centre * c1.w;
  vec2 h2 = (c2.xy + c2.w) * halfSize - centre * c2.w;
  mat2 M = mat2(h1, h2);
  vec3 world = pr.xyz;
  float det = determinant(M);
  if (abs(det) > 0.0 && c0.w > 0.0)
  {
    vec2 sv = inverse(M) * (gl_FragCoord.xy - centre);
    float q = 1.0 - dot(vec2(c1.w, c2.w), sv);
    if (q > 0.0)
    {
      vec2 uv = (c0.w / q) * sv;
      world = pr.xyz + uv.x * t1 + uv.y * t2;
    }
  }
  pgiWriteGBuffer(world, n, pgiAlbedoShininessAt(id), pgiSpecularAlbedo(nk), flipped,
    uSkyTarget == 1 ? pgiSkyAt(uint(id)) : vec3(0.0));
}
