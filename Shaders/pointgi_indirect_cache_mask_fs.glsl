// PointGI indirect-cache block mask (stage "indirect-cache").
//
// Drawn at ceil(W / S) x ceil(H / S) (S = interleave, the filter window's
// size): texel b is 1 when a pixel of the S x S block b shows a point whose
// indirect light is not cached yet (Shaders/pointgi_indirect_cache.glsl), else
// 0. The indirect-shading stage shades a pixel only when a block overlapping
// the pixels whose filter windows hold it is 1 (pgiIndirectNeeded in
// Shaders/pointgi_indirect_fs.glsl), so every filter window of an uncached
// pixel is shaded exactly as without the cache. On several ranks (uUseNearest) a
// rank looks only at the pixels where its point is the nearest over the ranks
// (uDepth <= uNearest, the depth composited by vtkPointGIFilterPass); the ranks'
// masks are then combined (vtkPointGIIndirectCachePass::Render).
uniform int uInterleave;
uniform sampler2D uDepth;
uniform sampler2D uNearest;
uniform int uUseNearest;
uniform ivec2 uImageSize;
layout(location = 0) out vec4 outNeed;
void main()
{
  ivec2 b = ivec2(gl_FragCoord.xy);
  int S = max(uInterleave, 1);
  float need = 0.0;
  for (int j = 0; j < S; ++j)
  {
    for (int i = 0; i < S; ++i)
    {
      ivec2 p = b * S + ivec2(i, j);
      if (p.x < uImageSize.x && p.y < uImageSize.y)
      {
        int id = pgiPixelPoint(p);
        bool mine = uUseNearest == 0 || texelFetch(uDepth, p, 0).r <= texelFetch(uNearest, p, 0).r;
        if (id >= 0 && mine && !pgiIndirectCached(id))
        {
          need = 1.0;
        }
      }
    }
  }
  outNeed = vec4(need, 0.0, 0.0, 1.0);
}
