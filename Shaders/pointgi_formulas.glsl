// PointGI formulas: the one place each lighting formula is written.
//
// This file is compiled twice: as GLSL (prepended to every stage's shader by
// vtkPointGIFrameResources) and as C++ through Rendering/vtkPointGIFormulas.h,
// which includes it inside namespace pointgi with GLM providing vec3, dot, ...
// So it may only use the common subset of GLSL 4.50 and C++17/GLM: float and
// vec3 values, no references, no overloading on qualifiers, literals with an
// `f` suffix.
//
// Units (see DESIGN.md, "Numbers and units"):
//   radiant intensity I [W/sr], distance [scene units, treated as metres],
//   irradiance E = I cos / d^2 [W/m^2], radiance L [W/(m^2 sr)].

#ifndef POINTGI_FORMULAS_GLSL
#define POINTGI_FORMULAS_GLSL

#define PGI_PI 3.14159265358979f
#define PGI_INV_PI 0.318309886183791f

// Spot light angular profile (the same as Mitsuba 3's `spot` emitter): full
// intensity inside the beam half-angle, falling linearly *in angle* to zero at
// the cutoff half-angle. cosTheta is the cosine between the spot axis and the
// direction from the light to the receiver; angles are in radians.
float pgiSpotFalloff(float cosTheta, float beamAngle, float cutoffAngle)
{
  float theta = acos(clamp(cosTheta, -1.0f, 1.0f));
  if (theta >= cutoffAngle)
  {
    return 0.0f;
  }
  if (theta <= beamAngle || cutoffAngle <= beamAngle)
  {
    return 1.0f;
  }
  return (cutoffAngle - theta) / (cutoffAngle - beamAngle);
}

// Normalized (energy-conserving) Blinn-Phong lobe f_s = ks (n + 8) / (8 pi) cos^n(theta_h).
// ks is the specular albedo (0 disables the lobe), n the shininess.
float pgiSpecularLobe(vec3 N, vec3 L, vec3 V, float ks, float shininess)
{
  if (ks <= 0.0f)
  {
    return 0.0f;
  }
  vec3 H = normalize(L + V);
  float cosH = max(dot(N, H), 0.0f);
  return ks * (shininess + 8.0f) / (8.0f * PGI_PI) * pow(cosH, shininess);
}

// BRDF of a PointGI surface: Lambertian diffuse albedo/pi plus the lobe above.
vec3 pgiBRDF(vec3 albedo, float ks, float shininess, vec3 N, vec3 L, vec3 V)
{
  return albedo * PGI_INV_PI + vec3(pgiSpecularLobe(N, L, V, ks, shininess));
}

// Radiance reflected towards V at a surface point P with normal N lit by a spot
// at lightPos (axis spotDir, unit) with intensity I [W/sr, RGB]:
//   L = f(l, v) * I * falloff(theta) * max(cos_surface, 0) / d^2
// Visibility (the shadow map) is applied by the caller.
vec3 pgiSpotRadiance(vec3 P, vec3 N, vec3 V, vec3 albedo, float ks, float shininess,
  vec3 lightPos, vec3 spotDir, vec3 intensity, float beamAngle, float cutoffAngle)
{
  vec3 toLight = lightPos - P;
  float d2 = dot(toLight, toLight);
  if (d2 <= 0.0f)
  {
    return vec3(0.0f);
  }
  vec3 l = toLight / sqrt(d2);
  float cosSurface = dot(N, l);
  if (cosSurface <= 0.0f)
  {
    return vec3(0.0f);
  }
  float falloff = pgiSpotFalloff(dot(-l, spotDir), beamAngle, cutoffAngle);
  return pgiBRDF(albedo, ks, shininess, N, l, V) * intensity * (falloff * cosSurface / d2);
}

#endif
