// The frame's light, as one record (Rendering/vtkPointGILightRecord.h, whose
// SetUniforms sets these uniforms). The only GLSL that knows the light's type:
// every stage asks it for the light a point receives, the direction to the
// light, the shadow map's depth and texel size, and a light-G-buffer texel's
// flux weight.
//   uLightType 0: spot (pgiSpotIrradiance of Shaders/pointgi_formulas.glsl);
//   uLightType 1: sun, a directional light (pgiSunIrradiance);
//   uLightType 2: one face of a point light (pgiPointIrradiance, on the
//   directions whose major axis is the face's, pgiPointFace).

#define PGI_LIGHT_SPOT 0
#define PGI_LIGHT_SUN 1
#define PGI_LIGHT_POINT 2

uniform int uLightType;
uniform vec3 uLightPos;     // the light view's eye, relative to the origin
uniform vec3 uLightAxis;    // unit: the spot's aim; the direction the sun's light travels
uniform vec3 uIntensity;    // spot: W/sr; sun: W/m^2 (DNI); RGB (x colour)
uniform float uBeamAngle;   // spot: radians, half-angle
uniform float uCutoffAngle; // spot: radians, half-angle
uniform float uSunPenumbra; // sun: penumbra width per unit occluder distance, 2 tan(diameter / 2); 0: hard

// 1 where the direction d from a point light belongs to the face of axis
// `axis` (its major axis, ties to the lower axis index), else 0: the six faces
// light each direction once.
float pgiPointFace(vec3 d, vec3 axis)
{
  vec3 a = abs(d);
  int k = (a.x >= a.y && a.x >= a.z) ? 0 : (a.y >= a.z ? 1 : 2);
  vec3 major = vec3(0.0);
  major[k] = d[k] >= 0.0 ? 1.0 : -1.0;
  return dot(major, axis) > 0.5 ? 1.0 : 0.0;
}

// Irradiance [W/m^2, RGB] the light gives a surface point P with unit normal N,
// before visibility (the shadow map).
vec3 pgiLightIrradiance(vec3 P, vec3 N)
{
  if (uLightType == PGI_LIGHT_SUN)
  {
    return pgiSunIrradiance(N, -uLightAxis, uIntensity);
  }
  if (uLightType == PGI_LIGHT_POINT)
  {
    return pgiPointIrradiance(P, N, uLightPos, uIntensity) * pgiPointFace(P - uLightPos, uLightAxis);
  }
  return pgiSpotIrradiance(P, N, uLightPos, uLightAxis, uIntensity, uBeamAngle, uCutoffAngle);
}

// Unit direction from P towards the light.
vec3 pgiLightDirection(vec3 P)
{
  return (uLightType == PGI_LIGHT_SUN) ? -uLightAxis : normalize(uLightPos - P);
}

// Radiance reflected towards V by a point lit by the light, before visibility.
vec3 pgiLightRadiance(vec3 P, vec3 N, vec3 V, vec3 albedo, float ks, float shininess)
{
  return pgiBRDF(albedo, ks, shininess, N, pgiLightDirection(P), V) * pgiLightIrradiance(P, N);
}

// The shadow map's depth of P (Shaders/pointgi_gbuffer_outputs.glsl, uDepthMode
// = vtkPointGILightRecord::GetDepthMode): the distance to the spot, or the
// distance along the sun's axis from the light view's eye plane.
float pgiLightShadowDepth(vec3 P)
{
  return (uLightType == PGI_LIGHT_SUN) ? dot(P - uLightPos, uLightAxis) : length(uLightPos - P);
}

// The world size of one shadow-map texel at P, from uShadowTexelSize
// (vtkPointGILightRecord::GetShadowTexelSize): the spot's texel angle times the
// distance; the sun's texels are the same size everywhere.
float pgiLightShadowTexel(float texelSize, float depth)
{
  return (uLightType == PGI_LIGHT_SUN) ? texelSize : texelSize * depth;
}

// A light-G-buffer texel's flux weight g at the surface point `world`: the
// flux it receives per unit of uIntensity, before the surface's cosine (the
// texel's footprint on the surface grows as the cosine falls). uTexelArea:
// vtkPointGILightRecord::GetTexelArea.
//   spot: g = falloff(alpha) * Omega_texel,  Omega_texel = texelArea * cos^3(alpha)
//         (alpha: the angle between the axis and the direction to the texel);
//   point light face: the same with falloff 1 on the face's own directions;
//   sun:  g = texelArea (the texel's world area normal to the axis).
float pgiLightTexelWeight(vec3 world, float texelArea)
{
  if (uLightType == PGI_LIGHT_SUN)
  {
    return texelArea;
  }
  vec3 toP = normalize(world - uLightPos);
  float cosA = max(dot(toP, uLightAxis), 0.0);
  float profile = (uLightType == PGI_LIGHT_POINT) ? pgiPointFace(toP, uLightAxis)
                                                 : pgiSpotFalloff(cosA, uBeamAngle, uCutoffAngle);
  return profile * texelArea * cosA * cosA * cosA;
}
