// PointGI VPL redistribution, weights and choice passes: every point is one
// GL_POINT on texel j (its VPL) of an N x 1 target. See
// Shaders/pointgi_redistribute.glsl for the estimator.
//   uPass 0 (weights): additive blending sums wP_i and wD_i per VPL.
//   uPass 1 (choice):  depth 1 / (1 + x_i), x_i = -ln(u_i) / q_i, depth test
//                      GREATER: the texel keeps a point drawn with probability q_i.

uniform int uPass;
uniform sampler2D uWeights;   // pass 1: the totals WP, WD of VPL j in r, g

flat out vec3 vWeight;
flat out int vIndex;

void main()
{
  int id = pgiSlotRangePoint(gl_VertexID, uRangeFirst, uRangeCount, uOffset, uNumberOfVPLs, uSubsetPoints);
  if (id < 0)
  {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // past the subset: culled
    gl_PointSize = 1.0;
    vWeight = vec3(0.0);
    vIndex = 0;
    return;
  }
  int i = id * uStride;
  pgiCandidate c = pgiEvaluate(i);
  int j = pgiOwner(i);
  vWeight = vec3(c.wP, c.wD, pgiLuminance(c.D));
  vIndex = i;
  gl_PointSize = 1.0;
  float x = (float(j) + 0.5) / float(uNumberOfVPLs) * 2.0 - 1.0;
  float w = c.wP + c.wD + vWeight.z;
  if (!(w > 0.0) || isinf(w))
  {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // nothing to pass on: culled
    return;
  }
  float depth = 0.5;
  if (uPass == 1)
  {
    float q = pgiChoiceProbability(c, texelFetch(uWeights, ivec2(j, 0), 0).rg);
    if (!(q > 0.0))
    {
      gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
      return;
    }
    float key = -log(pgiUniform(i, uBounce)) / q;
    depth = 1.0 / (1.0 + key);
  }
  gl_Position = vec4(x, 0.0, depth * 2.0 - 1.0, 1.0);
}
