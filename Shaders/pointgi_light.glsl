// The frame's light, as one record (Rendering/vtkPointGILightRecord.h, whose
// SetUniforms sets these uniforms). The only GLSL that knows the light's type:
// every stage asks it for the light a point receives.
//   uLightType 0: spot (pgiSpotIrradiance of Shaders/pointgi_formulas.glsl).

uniform int uLightType;
uniform vec3 uLightPos;     // relative to the origin
uniform vec3 uSpotDir;      // unit axis
uniform vec3 uIntensity;    // W/sr, RGB (intensity x colour)
uniform float uBeamAngle;   // radians, half-angle
uniform float uCutoffAngle; // radians, half-angle

// Irradiance [W/m^2, RGB] the light gives a surface point P with unit normal N,
// before visibility (the shadow map).
vec3 pgiLightIrradiance(vec3 P, vec3 N)
{
  return pgiSpotIrradiance(P, N, uLightPos, uSpotDir, uIntensity, uBeamAngle, uCutoffAngle);
}

// Radiance reflected towards V by a point lit by the light, before visibility.
vec3 pgiLightRadiance(vec3 P, vec3 N, vec3 V, vec3 albedo, float ks, float shininess)
{
  return pgiSpotRadiance(P, N, V, albedo, ks, shininess, uLightPos, uSpotDir, uIntensity,
    uBeamAngle, uCutoffAngle);
}
