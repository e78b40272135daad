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
// Depth: without PGI_EXACT_DEPTH the depth test uses the sprite centre's depth
// (camera G-buffer: early depth testing kept). With PGI_EXACT_DEPTH (light
// G-buffer: the shadow map) the fragment's depth is that of the splat's plane
// at the pixel, the affine function of d the vertex shader computed
// (vDepthPlane: depth at the centre, gradient per pixel), i.e. the depth a
// quad of the splat would rasterize, so the same splat wins every texel as on
// the quad path.

flat in uint vId;
flat in vec4 vConicA;
flat in vec3 vConicB;
#ifdef PGI_EXACT_DEPTH
flat in vec3 vDepthPlane;
#endif

layout(location = 4) out uint outId;

void main()
{
  vec2 d = gl_FragCoord.xy - vConicA.xy;
  float q = d.x * (vConicA.z * d.x + 2.0 * (vConicA.w * d.y + vConicB.y)) +
    d.y * (vConicB.x * d.y + 2.0 * vConicB.z);
  if (!(q <= 1.0)) // NaN (an edge-on disk) too
  {
    discard;
  }
#ifdef PGI_EXACT_DEPTH
  gl_FragDepth = vDepthPlane.x + dot(vDepthPlane.yz, d);
#endif
  outId = vId + 1u;
}
