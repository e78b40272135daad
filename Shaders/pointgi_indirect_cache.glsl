// PointGI per-point indirect-light cache (vtkPointGIIndirectCachePass).
//
// On a diffuse scene (no point has specular albedo) the indirect light a
// point reflects does not depend on the view: the merge-filter stage stores
// each pixel's filtered indirect radiance at the point the pixel shows
// (pgiIndirectCache[id], alpha 1 = valid), and frames whose light side is
// replayed (camera-only changes) reuse it: only pixels showing points not yet
// cached, and the neighbours their filter windows read, are shaded again
// (the block mask of Shaders/pointgi_indirect_cache_mask_fs.glsl). The cache
// is cleared whenever the light side is recomputed or a setting the indirect
// light depends on changes (vtkPointGIPass::RenderStages). Several pixels of
// one point write it in the same frame; any of them is a valid estimate.
layout(std430, binding = 6) buffer PointGIIndirectCache { vec4 pgiIndirectCache[]; };
uniform usampler2D uIds; // camera G-buffer: point id + 1 (bit 31: a quad wrote it), 0: none

// The point seen at pixel p, or -1 for the background.
int pgiPixelPoint(ivec2 p)
{
  return int(texelFetch(uIds, p, 0).r & 0x7fffffffu) - 1;
}
