// PointGI visibility-buffer resolve (camera G-buffer, pass 2 of 2).
//
// Full-screen pass (Shaders/pointgi_fullscreen_vs.glsl) after the id passes
// (point sprites: Shaders/pointgi_visbuf_fs.glsl; large splats:
// Shaders/pointgi_gbuffer_fs.glsl with PGI_VISIBILITY, which set bit 31 and
// wrote the targets already: those pixels are left as they are). Reads the
// id + 1 of the point seen at the pixel (0: none), fetches that point from the point buffer's SSBOs (bindings
// 0-2, as Shaders/pointgi_splat_vs.glsl), intersects the pixel's ray with the
// point's tangent plane and writes the three camera G-buffer targets exactly
// as Shaders/pointgi_gbuffer_fs.glsl does for a point sprite:
//   0 albedo.rgb, a = ks   1 normal (facing the eye), a = shininess
//   2 position (relative to the origin), a = depth (uDepthMode)
// and all zero where no point is. The normal follows the splat vertex shader's
// rules: a missing normal (0,0,0) faces the eye; a back-facing one is flipped
// with uTwoSided = 1 (with 0 the id pass culled it). The depth attachment is
// the id pass's (sprite centre depths), untouched here.

layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };
layout(std430, binding = 2) readonly buffer PointGIMaterials { vec4 pgiAlbedoShininess[]; };

uniform usampler2D uIds;
uniform mat4 uClipToWorld;
uniform vec2 uViewportSize;
uniform int uOrtho;
uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uDepthMode; // 0: view-axis depth, 1: distance to uEye
uniform int uTwoSided;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;

void main()
{
  uint id1 = texelFetch(uIds, ivec2(gl_FragCoord.xy), 0).r;
  if (id1 == 0u)
  {
    outAlbedo = vec4(0.0);
    outNormal = vec4(0.0);
    outPosition = vec4(0.0);
    return;
  }
  if ((id1 & 0x80000000u) != 0u)
  {
    discard; // a large splat (quad) won the pixel and wrote its targets
  }
  int id = int(id1 - 1u);
  vec4 pr = pgiPosRadius[id];
  vec4 nk = pgiNormalKs[id];
  vec3 toEye = (uOrtho == 1) ? -uViewDir : normalize(uEye - pr.xyz);
  vec3 n = nk.xyz;
  if (dot(n, n) < 0.25)
  {
    n = toEye;
  }
  else if (uTwoSided == 1 && dot(n, toEye) < 0.0)
  {
    n = -n;
  }

  vec2 ndc = gl_FragCoord.xy / uViewportSize * 2.0 - 1.0;
  vec4 a = uClipToWorld * vec4(ndc, 0.9, 1.0); // far from the eye: a well-conditioned direction
  vec3 ro = (uOrtho == 1) ? a.xyz / a.w : uEye;
  vec3 rd = (uOrtho == 1) ? uViewDir : normalize(a.xyz / a.w - uEye);
  float denom = dot(rd, n);
  vec3 world = (abs(denom) < 1e-7) ? pr.xyz : ro + (dot(pr.xyz - ro, n) / denom) * rd;
  float depth = (uDepthMode == 1) ? length(world - uEye) : dot(world - uEye, uViewDir);
  vec4 as = pgiAlbedoShininess[id];
  outAlbedo = vec4(as.rgb, nk.w);
  outNormal = vec4(n, as.a);
  outPosition = vec4(world, max(depth, 1e-30));
}
