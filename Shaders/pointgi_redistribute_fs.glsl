// PointGI VPL redistribution, weights and choice passes (see the vertex shader).
//   pass 0: r = wP_i, g = wD_i, b = lum(D_i) (for the area calibration), a = 1
//           (candidate count), all summed by additive blending
//   pass 1: the point index, split so that float32 holds it exactly: r = i mod 4096,
//           g = i / 4096, a = 1 (a choice was made)

uniform int uPass;

flat in vec3 vWeight;
flat in int vIndex;

layout(location = 0) out vec4 outValue;

void main()
{
  if (uPass == 0)
  {
    outValue = vec4(vWeight, 1.0);
  }
  else
  {
    outValue = vec4(float(vIndex % 4096), float(vIndex / 4096), 0.0, 1.0);
  }
}
