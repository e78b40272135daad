// PointGI visibility-buffer fragment shader: the point sprites of the
// visibility path of the camera and light G-buffers
// (vtkPointGIFrameResources::RasterizeGBuffer).
//
// Writes only the id + 1 of the point whose sprite covers the pixel (R32UI at
// location 4; 0 = no point; the G-buffer targets 0-3 are not drawn). The large
// splats (quads) that follow write the targets themselves
// (pointgi_gbuffer_fs.glsl with PGI_VISIBILITY); the resolve
// (Shaders/pointgi_visbuf_resolve_fs.glsl) then writes the targets of the
// pixels a sprite won, once per pixel.
//
// Instead of intersecting the pixel's ray with the disk, the pixel offset d
// from the projected centre is tested against the exact conic of the disk's
// projection (Shaders/pointgi_splat_vs.glsl, PGI_ID_ONLY):
//   d^T [a b; b c] d + 2 (e, f).d <= 1,  vConicA = (centre.xy, a, b), vConicB = (c, e, f),
// the pixels whose ray meets the disk (up to rounding at its edge).
//
// Edge clipping: the pixel must also be on the kept side of the point's clip
// lines in pixel offsets (vClipLines, Shaders/pointgi_splat_clip.glsl; null
// lines keep every pixel).
//
// Depth: without PGI_EXACT_DEPTH the depth test uses the sprite centre's depth
// (camera G-buffer: early depth testing kept). With PGI_EXACT_DEPTH (light
// G-buffer: the shadow map) the fragment's depth is that of the splat's plane
// at the pixel, as the reversed depth near / w (tested with GL_GREATER against
// a depth buffer cleared to 0; the large-splat quads of this path write the
// same, Shaders/pointgi_gbuffer_fs.glsl): 1 / w is affine in d, so
// near / w = vDepthPlane.x (1 - vDepthPlane.yz . d) with vDepthPlane.x =
// near / w0 and vDepthPlane.yz = k (Shaders/pointgi_splat_vs.glsl). It has
// float's relative precision at every distance, so the same splat wins each
// texel whatever the scene's scale (an NDC depth did not: Stress.Scale).

flat in uint vId;
flat in vec4 vConicA;
flat in vec3 vConicB;
flat in vec4 vClipLines;
#ifdef PGI_EXACT_DEPTH
flat in vec3 vDepthPlane;
#endif

layout(location = 4) out uint outId;

void main()
{
  vec2 d = gl_FragCoord.xy - vConicA.xy;
  float q = d.x * (vConicA.z * d.x + 2.0 * (vConicA.w * d.y + vConicB.y)) +
    d.y * (vConicB.x * d.y + 2.0 * vConicB.z);
  if (!(q <= 1.0) || !pgiClipKeeps(vClipLines, d)) // NaN (an edge-on disk) too
  {
    discard;
  }
#ifdef PGI_EXACT_DEPTH
  gl_FragDepth = vDepthPlane.x * (1.0 - dot(vDepthPlane.yz, d)); // near / w, GL_GREATER
#endif
  outId = vId + 1u;
}
