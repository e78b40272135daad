// PointGI VPL redistribution, weights and choice passes: every point is one
// GL_POINT on texel j (its VPL) of an N x 1 target. See
// Shaders/pointgi_redistribute.glsl for the estimator.
//   uPass 0 (weights): additive blending sums w_i per VPL.
//   uPass 1 (choice):  depth 1 / (1 + x_i), x_i = -ln(u_i) W_j / w_i, depth test
//                      GREATER: the texel keeps a point drawn with probability w_i / W_j.

uniform int uPass;
uniform sampler2D uWeights;   // pass 1: W_j in r

flat out float vWeight;
flat out int vIndex;

void main()
{
  int i = gl_VertexID;
  pgiCandidate c = pgiEvaluate(i);
  int j = pgiOwner(i);
  vWeight = c.w;
  vIndex = i;
  gl_PointSize = 1.0;
  float x = (float(j) + 0.5) / float(uNumberOfVPLs) * 2.0 - 1.0;
  if (!(c.w > 0.0) || isinf(c.w))
  {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // nothing to pass on: culled
    return;
  }
  float depth = 0.5;
  if (uPass == 1)
  {
    float W = texelFetch(uWeights, ivec2(j, 0), 0).r;
    float key = -log(pgiUniform(i, uBounce)) * (W / c.w);
    depth = 1.0 / (1.0 + key);
  }
  gl_Position = vec4(x, 0.0, depth * 2.0 - 1.0, 1.0);
}
