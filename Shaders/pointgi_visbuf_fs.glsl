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
// Depth: the sprite centre's depth for the whole sprite (early depth testing
// kept): the camera G-buffer's NDC depth, the light G-buffer's reversed depth
// near / w0 (Shaders/pointgi_splat_vs.glsl, PGI_REVERSED_DEPTH). The resolve
// then places each pixel on the winning splat's plane.

flat in uint vId;
flat in vec4 vConicA;
flat in vec3 vConicB;
flat in vec4 vClipLines;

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
  outId = vId + 1u;
}
