// PointGI visibility-buffer resolve (camera and light G-buffers, last pass).
//
// Full-screen pass (Shaders/pointgi_fullscreen_vs.glsl) after the id passes
// (point sprites: Shaders/pointgi_visbuf_fs.glsl; large splats:
// Shaders/pointgi_gbuffer_fs.glsl with PGI_VISIBILITY, which set bit 31 and
// wrote the targets already: those pixels are left as they are). Reads the
// id + 1 of the point seen at the pixel (0: none), fetches that point from the
// point buffer's SSBOs (bindings 0-2, as Shaders/pointgi_splat_vs.glsl),
// intersects the pixel's ray with the point's tangent plane and writes the
// G-buffer targets through pgiWriteGBuffer
// (Shaders/pointgi_gbuffer_outputs.glsl, the same function the splat fragment
// shader calls: albedo, normal, position + depth (uDepthMode) and, for the
// light G-buffer (uImportance = 1), the importance), and all zero where no
// point is. The normal follows the splat vertex shader's rules: a missing
// normal (0,0,0) faces the eye; a back-facing one is flipped with uTwoSided = 1
// (and then receives no importance; with 0 the id pass culled it). The depth
// attachment is the id pass's, untouched here.

layout(std430, binding = 0) readonly buffer PointGIPositions { vec4 pgiPosRadius[]; };
layout(std430, binding = 1) readonly buffer PointGINormals { vec4 pgiNormalKs[]; };
layout(std430, binding = 2) readonly buffer PointGIMaterials { vec4 pgiAlbedoShininess[]; };

uniform usampler2D uIds;
uniform mat4 uClipToWorld;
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
  vec4 nk = pgiNormalKs[id];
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

  vec2 ndc = gl_FragCoord.xy / uViewportSize * 2.0 - 1.0;
  vec4 a = uClipToWorld * vec4(ndc, 0.9, 1.0); // far from the eye: a well-conditioned direction
  vec3 ro = (uOrtho == 1) ? a.xyz / a.w : uEye;
  vec3 rd = (uOrtho == 1) ? uViewDir : normalize(a.xyz / a.w - uEye);
  float denom = dot(rd, n);
  vec3 world = (abs(denom) < 1e-7) ? pr.xyz : ro + (dot(pr.xyz - ro, n) / denom) * rd;
  pgiWriteGBuffer(world, n, pgiAlbedoShininess[id], nk.w, flipped);
}
