// PointGI G-buffer fragment shader (camera and light G-buffers).
//
// Finds the surface point of the splat seen at the pixel (or discards the
// pixel outside the splat's disk) and writes the targets through
// pgiWriteGBuffer (Shaders/pointgi_gbuffer_outputs.glsl, prepended as the
// fragment library: the targets, the depth definitions and the light
// G-buffer's importance are written there, once for every path).

#ifdef PGI_POINT_SPRITES
// Point-sprite path: the pixel's ray meets the splat's plane at vWorld; outside
// the disk the fragment is discarded. The depth test keeps the sprite's (its
// centre's) depth: writing gl_FragDepth would turn off early depth testing,
// which costs more than the sprites save (vtkPointGIFrameResources::RasterizeGBuffer).
flat in vec3 vCenter;
flat in float vRadius;
flat in vec3 vClipLine1; // edge clip lines in world offsets from the centre (Shaders/pointgi_splat_clip.glsl)
flat in vec3 vClipLine2;
uniform mat4 uClipToWorld;
uniform vec2 uViewportSize;
uniform int uOrtho;
#else
in vec2 vLocal;
in vec3 vWorld;
flat in vec4 vClipLines; // edge clip lines in vLocal (Shaders/pointgi_splat_clip.glsl)
#endif
flat in vec3 vNormal;
flat in vec4 vAlbedoShininess;
flat in float vKs;
flat in float vFlipped;
flat in vec3 vSky;

#ifdef PGI_VISIBILITY
// Large splats of the visibility path (RasterizeGBuffer): the targets as above,
// and at location 4 the point id + 1 with bit 31 set, which tells the resolve
// (Shaders/pointgi_visbuf_resolve_fs.glsl) to keep what this wrote.
flat in uint vId;
layout(location = 4) out uint outId;
#endif

#ifdef PGI_REVERSED_DEPTH
uniform float uDepthNear;
#endif

void main()
{
#ifdef PGI_POINT_SPRITES
  vec2 ndc = gl_FragCoord.xy / uViewportSize * 2.0 - 1.0;
  vec4 a = uClipToWorld * vec4(ndc, 0.9, 1.0); // far from the eye: a well-conditioned direction
  vec3 ro = (uOrtho == 1) ? a.xyz / a.w : uEye;
  vec3 rd = (uOrtho == 1) ? uViewDir : normalize(a.xyz / a.w - uEye);
  float denom = dot(rd, vNormal);
  if (abs(denom) < 1e-7)
  {
    discard;
  }
  vec3 vWorld = ro + (dot(vCenter - ro, vNormal) / denom) * rd;
  vec3 dl = vWorld - vCenter;
  if (dot(dl, dl) > vRadius * vRadius || !pgiClipKeeps(vClipLine1, vClipLine2, dl))
  {
    discard;
  }
#else
  if (dot(vLocal, vLocal) > 1.0 || !pgiClipKeeps(vClipLines, vLocal))
  {
    discard;
  }
#endif
  pgiWriteGBuffer(vWorld, vNormal, vAlbedoShininess, vKs, vFlipped >= 0.5, vSky);
#ifdef PGI_VISIBILITY
  outId = (vId + 1u) | 0x80000000u;
#endif
#ifdef PGI_REVERSED_DEPTH
  // The light visibility path's depth test: near / w, as its sprites write
  // (Shaders/pointgi_visbuf_fs.glsl); gl_FragCoord.w is 1 / clip w.
  gl_FragDepth = uDepthNear * gl_FragCoord.w;
#endif
}
