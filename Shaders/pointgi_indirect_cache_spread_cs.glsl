// PointGI indirect-cache spread (stage "indirect-cache", after merge-filter).
//
// Stores, at every point not cached yet, the merge-filter's light at the pixel
// its centre projects to (FilteredIndirect), when that pixel lies on the
// point's own surface (its depth within uDepthTolerance of the point's, normals
// within acos(uNormalTolerance): the filter's test) and its filter window was
// complete (alpha 1: every pixel accepted and shaded). A point need not win
// that pixel: where splats overlap, the neighbours it lost to are on its
// surface, and which one wins changes with every camera move. Points whose
// centre is hidden by another surface, outside the view, back-facing or at a
// silhouette stay uncached and are shaded where they show. One invocation per
// point, reading only the G-buffer and FilteredIndirect: no races, and the
// same view gives the same cache.
layout(local_size_x = 64) in;

// The points: Shaders/pointgi_point_buffer.glsl (SSBO bindings 0-2).

uniform sampler2D uFiltered; // merge-filter output, a = 1: complete window
uniform sampler2D uPosition; // camera G-buffer: position, a = view-axis depth
uniform sampler2D uNormal;   // camera G-buffer: normal facing the eye
uniform mat4 uWorldToClip;
uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uTwoSided;
uniform int uCount;
uniform float uDepthTolerance;
uniform float uNormalTolerance;

void main()
{
  int i = int(gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x));
  if (i >= uCount || pgiIndirectCached(i))
  {
    return;
  }
  vec3 c = pgiPosRadius[i].xyz;
  vec4 clip = uWorldToClip * vec4(c, 1.0);
  if (clip.w <= 0.0)
  {
    return;
  }
  vec2 ndc = clip.xy / clip.w;
  ivec2 size = textureSize(uPosition, 0);
  ivec2 p = ivec2(floor((0.5 * ndc + 0.5) * vec2(size)));
  if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, size)))
  {
    return;
  }
  // The pixel's depth first: most points that fail are hidden behind another
  // surface, and need no other fetch.
  vec4 q = texelFetch(uPosition, p, 0);
  float depth = dot(c - uEye, uViewDir);
  if (q.a <= 0.0 || abs(depth - q.a) > uDepthTolerance * q.a)
  {
    return;
  }
  vec4 f = texelFetch(uFiltered, p, 0);
  if (f.a < 0.5)
  {
    return;
  }
  vec3 n = pgiNormalKsAt(i).xyz;
  if (dot(n, n) >= 0.25)
  {
    vec3 toEye = (uOrtho == 1) ? -uViewDir : normalize(uEye - c);
    if (dot(n, toEye) < 0.0)
    {
      if (uTwoSided == 0)
      {
        return; // culled: never shown
      }
      n = -n;
    }
    if (dot(normalize(n), texelFetch(uNormal, p, 0).xyz) < uNormalTolerance)
    {
      return;
    }
  }
  pgiStoreIndirect(i, f.rgb);
}
