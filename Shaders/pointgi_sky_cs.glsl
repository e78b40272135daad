// PointGI sky stage (vtkPointGISkyPass): one sky direction d, every point.
//
// Adds to each point's white-sky irradiance (pgiSkyIrradiance, Shaders/pointgi_point_buffer.glsl;
// its readers multiply by the sky's colour)
//   w * V * max(0, n . d)
// w: the direction's weight (vtkPointGISkyModel), V: the
// point's visibility along d from the direction's depth map, tested as the sun's
// shadow (pgiShadowVisibility of Shaders/pointgi_visibility.glsl; the light
// uniforms are the direction's sun record). A point without a normal counts as
// facing up (uSkyUp); with uTwoSided the normal's sign is ignored.
layout(local_size_x = 64) in;

uniform vec3 uSkyDirection; // unit, towards the sky
uniform float uSkyWeight;   // W/m^2 per unit cosine, a white sky
uniform vec3 uSkyUp;
uniform int uTwoSided;
uniform int uCount;
uniform float uRescale;     // 1, or for the first direction of a later batch F_before / F_after

void main()
{
  int i = int(gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 64u);
  if (i >= uCount)
  {
    return;
  }
  vec3 P = pgiPosRadius[i].xyz;
  vec3 n = pgiNormalKsAt(i).xyz;
  n = dot(n, n) < 0.25 ? uSkyUp : normalize(n);
  float c = dot(n, uSkyDirection);
  if (uTwoSided == 1 && c < 0.0)
  {
    n = -n;
    c = -c;
  }
  float V = 0.0;
  if (c > 0.0)
  {
    V = PGI_FAULT_SKY_LIT != 0 ? 1.0 : pgiShadowVisibility(P, n); // a planted fault (Rendering/vtkPointGIFaults.h)
  }
  if (V > 0.0 || uRescale != 1.0)
  {
    pgiSkyIrradiance[i] = pgiSkyIrradiance[i] * uRescale + uSkyWeight * (max(c, 0.0) * V);
  }
}
