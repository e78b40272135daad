// PointGI indirect-cache display (stage "indirect-cache", after the spread).
//
// Adds to the radiance target (additive blending, on top of direct light) the
// indirect light of the point each pixel shows: its cached light when it has
// one, else the merge-filter's value at the pixel (points the spread could not
// cache: centre hidden, at a silhouette; the indirect stage shaded all of
// their pixels' windows). So a view shows the same light on the frame that
// filled the cache and on every frame that reuses it.
uniform sampler2D uFiltered;
layout(location = 0) out vec4 outRadiance;
void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  int id = pgiPixelPoint(p);
  if (id < 0)
  {
    outRadiance = vec4(0.0);
    return;
  }
  outRadiance = vec4(pgiIndirectCached(id) ? pgiCachedIndirect(id) : texelFetch(uFiltered, p, 0).rgb, 0.0);
}
