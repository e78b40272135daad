// PointGI visibility-buffer fragment shader: the point sprites of the camera
// G-buffer's visibility path (vtkPointGIFrameResources::RasterizeGBuffer).
//
// Writes only the id + 1 of the point whose sprite covers the pixel (R32UI at
// location 3; 0 = no point; the G-buffer targets 0-2 are not drawn), with the
// depth test on the sprite centre's depth as Shaders/pointgi_gbuffer_fs.glsl.
// The large splats (quads) that follow write the targets themselves
// (pointgi_gbuffer_fs.glsl with PGI_VISIBILITY); the resolve
// (Shaders/pointgi_visbuf_resolve_fs.glsl) then writes the targets of the
// pixels a sprite won, once per pixel.
//
// Instead of intersecting the pixel's ray with the disk, the pixel offset d
// from the projected centre is tested against the exact conic of the disk's
// projection (Shaders/pointgi_splat_vs.glsl, PGI_ID_ONLY):
//   d^T [a b; b c] d + 2 (e, f).d <= 1,  vConicA = (centre.xy, a, b), vConicB = (c, e, f),
// the pixels whose ray meets the disk (up to rounding at its edge).

flat in uint vId;
flat in vec4 vConicA;
flat in vec3 vConicB;

layout(location = 3) out uint outId;

void main()
{
  vec2 d = gl_FragCoord.xy - vConicA.xy;
  float q = d.x * (vConicA.z * d.x + 2.0 * (vConicA.w * d.y + vConicB.y)) +
    d.y * (vConicB.x * d.y + 2.0 * vConicB.z);
  if (!(q <= 1.0)) // NaN (an edge-on disk) too
  {
    discard;
  }
  outId = vId + 1u;
}
