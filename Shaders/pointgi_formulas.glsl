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

// Luminance (Rec. 709) of a linear RGB colour.
PGI_FN float pgiLuminance(vec3 c)
{
  return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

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
#ifdef PGI_DIFFUSE_ONLY
  // no point of the frame has specular albedo (vtkPointGIFrameResources::Settings::DiffuseOnly)
  return 0.0f;
#endif
  if (ks <= 0.0f)
  {
    return 0.0f;
  }
  vec3 R = 2.0f * dot(N, V) * N - V;
  float cosR = dot(R, L);
  if (cosR <= 0.0f)
  {
    return 0.0f; // also keeps pow(0, 0) (undefined in GLSL, NaN on some GPUs) out
  }
  // PGI_FAULT_LOBE: a planted fault (Rendering/vtkPointGIFaults.h).
  return ks * (shininess + (PGI_FAULT_LOBE != 0 ? 1.0f : 2.0f)) / (2.0f * PGI_PI) * pow(cosR, shininess);
}

// BRDF of a PointGI surface: Lambertian diffuse albedo/pi plus the lobe above.
PGI_FN vec3 pgiBRDF(vec3 albedo, float ks, float shininess, vec3 N, vec3 L, vec3 V)
{
  return albedo * PGI_INV_PI + vec3(pgiSpecularLobe(N, L, V, ks, shininess));
}

// Irradiance [W/m^2, RGB] at a surface point P with normal N from a spot at
// lightPos (axis spotDir, unit) with intensity I [W/sr, RGB]:
//   E = I * falloff(theta) * max(cos_surface, 0) / d^2
// Visibility (the shadow map) is applied by the caller.
PGI_FN vec3 pgiSpotIrradiance(vec3 P, vec3 N, vec3 lightPos, vec3 spotDir, vec3 intensity,
  float beamAngle, float cutoffAngle)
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
  if (PGI_FAULT_COSINE != 0) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    cosSurface = sqrt(cosSurface);
  }
  float falloff = pgiSpotFalloff(dot(-l, spotDir), beamAngle, cutoffAngle);
  return intensity * (falloff * cosSurface / d2);
}

// Irradiance [W/m^2, RGB] at a surface point P with normal N from an isotropic
// point light at lightPos with intensity I [W/sr, RGB]:
//   E = I * max(cos_surface, 0) / d^2
// Visibility (the shadow maps of its faces) is applied by the caller.
PGI_FN vec3 pgiPointIrradiance(vec3 P, vec3 N, vec3 lightPos, vec3 intensity)
{
  vec3 toLight = lightPos - P;
  float d2 = dot(toLight, toLight);
  if (d2 <= 0.0f)
  {
    return vec3(0.0f);
  }
  float cosSurface = dot(N, toLight / sqrt(d2));
  if (cosSurface <= 0.0f)
  {
    return vec3(0.0f);
  }
  if (PGI_FAULT_COSINE != 0) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    cosSurface = sqrt(cosSurface);
  }
  return intensity * (cosSurface / d2);
}

// Irradiance [W/m^2, RGB] at a surface with normal N from a directional light
// (the sun) shining from the unit direction towardSun with direct normal
// irradiance E [W/m^2, RGB] (on a surface facing it):
//   E_surface = E * max(cos_surface, 0)
// Visibility (the shadow map) is applied by the caller.
PGI_FN vec3 pgiSunIrradiance(vec3 N, vec3 towardSun, vec3 E)
{
  float cosSurface = dot(N, towardSun);
  if (cosSurface <= 0.0f)
  {
    return vec3(0.0f);
  }
  if (PGI_FAULT_COSINE != 0) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    cosSurface = sqrt(cosSurface);
  }
  return E * cosSurface;
}

// Radiance reflected towards V at a surface point P lit by the spot above:
//   L = f(l, v) * E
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
  return pgiBRDF(albedo, ks, shininess, N, l, V) *
    pgiSpotIrradiance(P, N, lightPos, spotDir, intensity, beamAngle, cutoffAngle);
}

// How much a surface is worth as a virtual point light, per unit of the light
// it receives (paper, 4.1: "reflection indicators"): its diffuse albedo's
// luminance plus its specular albedo, raised for glossy lobes (a sharp lobe
// throws its light into a small solid angle, where it matters more):
//   reflectivity = lum(albedo) + ks * min(1 + shininess / 16, 16).
// Used by the light G-buffer's importance and the VPL redistribution; any
// positive weight keeps both estimators unbiased, this one only steers samples.
PGI_FN float pgiReflectivity(vec3 albedo, float ks, float shininess)
{
  return pgiLuminance(albedo) + ks * min(1.0f + shininess / 16.0f, 16.0f);
}


// The 2D Halton point of index i >= 1 (radical inverses in bases 2 and 3).
PGI_FN vec2 pgiHalton2D(int i)
{
  float h2 = 0.0f;
  float f = 0.5f;
  int n = i;
  while (n > 0)
  {
    h2 += f * float(n % 2);
    n /= 2;
    f *= 0.5f;
  }
  float h3 = 0.0f;
  f = 1.0f / 3.0f;
  n = i;
  while (n > 0)
  {
    h3 += f * float(n % 3);
    n /= 3;
    f /= 3.0f;
  }
  return vec2(h2, h3);
}

// Orthonormal basis (t1, t2, n) around a unit normal n (Duff et al. 2017).
PGI_FN vec3 pgiTangent1(vec3 n)
{
  float s = (n.z >= 0.0f) ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  return vec3(1.0f + s * n.x * n.x * a, s * n.x * n.y * a, -s * n.x);
}
PGI_FN vec3 pgiTangent2(vec3 n)
{
  float s = (n.z >= 0.0f) ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  return vec3(n.x * n.y * a, s + n.y * n.y * a, -n.y);
}

// Paraboloid map of the hemisphere around n (Brabec et al. 2002): a unit
// direction d with local coordinates (x, y, z) = (d.t1, d.t2, d.n), z >= 0, maps
// to m = (x, y) / (1 + z) in the unit disk; the centre is n, the rim the horizon.
PGI_FN vec2 pgiParaboloidProject(vec3 d, vec3 n)
{
  vec3 l = vec3(dot(d, pgiTangent1(n)), dot(d, pgiTangent2(n)), dot(d, n));
  return vec2(l.x, l.y) / (1.0f + l.z);
}
// Inverse: the unit direction of map point m (|m| <= 1).
PGI_FN vec3 pgiParaboloidUnproject(vec2 m, vec3 n)
{
  float r2 = dot(m, m);
  float z = (1.0f - r2) / (1.0f + r2);
  vec2 xy = m * (1.0f + z);
  return xy.x * pgiTangent1(n) + xy.y * pgiTangent2(n) + z * n;
}
// Solid angle per unit map area at map point m: d(omega) = 4 / (1 + |m|^2)^2 dm
// (4 at the centre, 1 at the rim).
PGI_FN float pgiParaboloidJacobian(vec2 m)
{
  float q = 1.0f + dot(m, m);
  return 4.0f / (q * q);
}

// One-bounce radiance at a receiver X from one virtual point light (VPL) at Y,
// visibility excluded (the caller multiplies by the ISM test):
//   L = Phi * f_Y(w_in, -w) * f_X(w, v) * cos_X * cos_Y / max(d^2, dMin2)
// Phi [W, RGB] is the flux the VPL carries (already divided by N p, see the
// seeding stage), w_in the unit direction from the VPL towards where its light
// came from, w the unit direction from the receiver to the VPL. dMin2 bounds
// the geometry term (the named clamp; 0 = none).
//
// pgiVPLDirection gives w (0 where X = Y); pgiVPLGeometry the geometry term
// cos_X cos_Y / max(d^2, dMin2), 0 where either side faces away.
PGI_FN vec3 pgiVPLDirection(vec3 X, vec3 Y)
{
  vec3 dv = Y - X;
  float d2 = dot(dv, dv);
  return d2 > 0.0f ? dv / sqrt(d2) : vec3(0.0f);
}
PGI_FN float pgiVPLGeometry(vec3 X, vec3 NX, vec3 Y, vec3 NY, vec3 w, float dMin2)
{
  vec3 dv = Y - X;
  float d2 = dot(dv, dv);
  float cosX = dot(NX, w);
  float cosY = -dot(NY, w);
  if (d2 <= 0.0f || cosX <= 0.0f || cosY <= 0.0f)
  {
    return 0.0f;
  }
  return cosX * cosY / max(d2, dMin2);
}
PGI_FN vec3 pgiVPLRadiance(vec3 X, vec3 NX, vec3 V, vec3 albedoX, float ksX, float shinX,
  vec3 Y, vec3 NY, vec3 albedoY, float ksY, float shinY, vec3 inY, vec3 flux, float dMin2)
{
  vec3 w = pgiVPLDirection(X, Y);
  float G = pgiVPLGeometry(X, NX, Y, NY, w, dMin2);
  if (G <= 0.0f)
  {
    return vec3(0.0f);
  }
  vec3 fY = pgiBRDF(albedoY, ksY, shinY, NY, inY, -w);
  vec3 fX = pgiBRDF(albedoX, ksX, shinX, NX, w, V);
  return flux * fY * fX * G;
}
// The same for a diffuse VPL (PGI_DIFFUSE_ONLY frames): f_Y = albedo_Y / pi
// does not depend on the directions, so fluxBRDF = Phi * f_Y is computed once
// per VPL (Shaders/pointgi_vpl_pack_fs.glsl) and
//   L = fluxBRDF * f_X(w, v) * cos_X * cos_Y / max(d^2, dMin2).
PGI_FN vec3 pgiDiffuseVPLRadiance(vec3 X, vec3 NX, vec3 V, vec3 albedoX, float ksX, float shinX,
  vec3 Y, vec3 NY, vec3 fluxBRDF, float dMin2)
{
  vec3 w = pgiVPLDirection(X, Y);
  float G = pgiVPLGeometry(X, NX, Y, NY, w, dMin2);
  if (G <= 0.0f)
  {
    return vec3(0.0f);
  }
  return fluxBRDF * pgiBRDF(albedoX, ksX, shinX, NX, w, V) * G;
}

// Octahedral encoding of a unit vector (Cigolle et al. 2014): two floats in
// [-1, 1]^2, decoded to within about 1e-7 in float (the packed diffuse VPLs).
PGI_FN vec2 pgiOctEncode(vec3 n)
{
  vec3 a = n / (abs(n.x) + abs(n.y) + abs(n.z));
  vec2 p = vec2(a.x, a.y);
  if (a.z < 0.0f)
  {
    vec2 s = vec2(p.x >= 0.0f ? 1.0f : -1.0f, p.y >= 0.0f ? 1.0f : -1.0f);
    p = (vec2(1.0f) - vec2(abs(p.y), abs(p.x))) * s;
  }
  return p;
}
PGI_FN vec3 pgiOctDecode(vec2 e)
{
  vec3 n = vec3(e.x, e.y, 1.0f - abs(e.x) - abs(e.y));
  if (n.z < 0.0f)
  {
    vec2 s = vec2(n.x >= 0.0f ? 1.0f : -1.0f, n.y >= 0.0f ? 1.0f : -1.0f);
    vec2 p = (vec2(1.0f) - vec2(abs(n.y), abs(n.x))) * s;
    n = vec3(p.x, p.y, n.z);
  }
  return normalize(n);
}

#endif
