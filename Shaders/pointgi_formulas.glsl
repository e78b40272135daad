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

// PGI_FN marks every function: empty in GLSL, `inline` in C++.
#ifndef PGI_FN
#define PGI_FN
#endif

#define PGI_PI 3.14159265358979f
#define PGI_INV_PI 0.318309886183791f

// Spot light angular profile (the same as Mitsuba 3's `spot` emitter): full
// intensity inside the beam half-angle, falling linearly *in angle* to zero at
// the cutoff half-angle. cosTheta is the cosine between the spot axis and the
// direction from the light to the receiver; angles are in radians.
PGI_FN float pgiSpotFalloff(float cosTheta, float beamAngle, float cutoffAngle)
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

// Normalized Phong lobe (Lafortune and Willems 1994, "modified Phong"):
//   f_s = ks (n + 2) / (2 pi) max(0, dot(R, L))^n,   R = reflect(-V, N)
// Its hemispherical integral of f_s cos(theta_l) is at most ks for every view
// direction and shininess n (equal to ks at normal incidence), so the lobe never
// reflects more than its specular albedo ks (0 disables it).
PGI_FN float pgiSpecularLobe(vec3 N, vec3 L, vec3 V, float ks, float shininess)
{
  if (ks <= 0.0f)
  {
    return 0.0f;
  }
  vec3 R = 2.0f * dot(N, V) * N - V;
  float cosR = max(dot(R, L), 0.0f);
  return ks * (shininess + 2.0f) / (2.0f * PGI_PI) * pow(cosR, shininess);
}

// BRDF of a PointGI surface: Lambertian diffuse albedo/pi plus the lobe above.
PGI_FN vec3 pgiBRDF(vec3 albedo, float ks, float shininess, vec3 N, vec3 L, vec3 V)
{
  return albedo * PGI_INV_PI + vec3(pgiSpecularLobe(N, L, V, ks, shininess));
}

// Radiance reflected towards V at a surface point P with normal N lit by a spot
// at lightPos (axis spotDir, unit) with intensity I [W/sr, RGB]:
//   L = f(l, v) * I * falloff(theta) * max(cos_surface, 0) / d^2
// Visibility (the shadow map) is applied by the caller.
PGI_FN vec3 pgiSpotRadiance(vec3 P, vec3 N, vec3 V, vec3 albedo, float ks, float shininess,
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
