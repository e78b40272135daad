// PointGI pull-push hole filling of the ISM atlas (Marroquim et al. 2007, as
// Knecht uses it for ISMs). A texel value of 0 means "no splat".
//   pull (uMode 0): level k from level k-1: the farthest of the valid children
//                   (0 when none is valid); the farthest, not the mean, so a
//                   hole next to a depth edge is not filled with a distance
//                   nearer than either side (false indirect shadows);
//   push (uMode 1): level k-1 from level k (already filled): a valid texel
//                   keeps its value, a hole takes the coarser level's value,
//                   stored negated: the shading stage gives filled texels the
//                   depth bias of the coarse level they came from.
// Tiles are R x R with R a power of two and the atlas is T R wide, so a texel
// of level k never mixes tiles while R / 2^k >= 1: hole filling stays inside
// each VPL's map.
uniform sampler2D uFine;    // pull: level k-1;        push: level k-1 (unfilled)
uniform sampler2D uCoarse;  // push: level k (filled)
uniform int uMode;
layout(location = 0) out vec4 outDistance;
void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (uMode == 0)
  {
    // The 2 x 2 children in one gather at the corner they share; distances are
    // > 0 where a splat is and 0 elsewhere (never negative before the push).
    vec4 v = textureGather(uFine, vec2(2 * p + 1) / vec2(textureSize(uFine, 0)), 0);
    outDistance = vec4(max(max(max(v.x, v.y), max(v.z, v.w)), 0.0), 0.0, 0.0, 1.0);
  }
  else
  {
    float v = texelFetch(uFine, p, 0).r;
    outDistance = vec4(v > 0.0 ? v : -abs(texelFetch(uCoarse, p / 2, 0).r), 0.0, 0.0, 1.0);
  }
}
