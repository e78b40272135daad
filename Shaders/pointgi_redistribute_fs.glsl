// PointGI VPL redistribution, weights and choice passes (see the vertex shader).
//   pass 0: r = w_i (summed by additive blending), g = 1 (candidate count)
//   pass 1: the point index, split so that float32 holds it exactly: r = i mod 4096,
//           g = i / 4096, a = 1 (a choice was made)

uniform int uPass;

flat in float vWeight;
flat in int vIndex;

layout(location = 0) out vec4 outValue;

void main()
{
  if (uPass == 0)
  {
    outValue = vec4(vWeight, 1.0, 0.0, 0.0);
  }
  else
  {
    outValue = vec4(float(vIndex % 4096), float(vIndex / 4096), 0.0, 1.0);
  }
}
