// PointGI splat footprint: an upper bound of the diameter in pixels of a disk
// of radius r centred at c, seen through worldToClip on a viewport of
// `viewport` pixels. The disk lies inside the sphere of radius r around c;
// under a perspective projection the sphere projects to an ellipse centred
// near c's projection, about 1 / cos(theta) longer than r f / w along the
// radial direction (theta: angle between the view axis and the direction to
// c, f: the projection's pixel scale, w: c's clip w), plus 1 pixel. Returns -1
// when c is at or behind the eye (the quad path draws those).
// Shared by the point-sprite and quad splat vertex shaders, which use it to
// split the points between them (vtkPointGIFrameResources::RasterizeGBuffer).
float pgiSplatPixelSize(mat4 worldToClip, vec2 viewport, vec3 eye, vec3 viewDir, int ortho,
  vec3 c, float r)
{
  vec4 clip = worldToClip * vec4(c, 1.0);
  if (clip.w <= 1e-30)
  {
    return -1.0;
  }
  float fx = length(vec3(worldToClip[0][0], worldToClip[1][0], worldToClip[2][0])) * 0.5 * viewport.x;
  float fy = length(vec3(worldToClip[0][1], worldToClip[1][1], worldToClip[2][1])) * 0.5 * viewport.y;
  float stretch = 1.0;
  if (ortho == 0)
  {
    float cosT = dot(normalize(c - eye), viewDir);
    if (cosT <= 0.05)
    {
      return -1.0;
    }
    stretch = 1.0 / cosT;
  }
  return 2.0 * r * max(fx, fy) / clip.w * stretch + 1.0;
}
