// PointGI G-buffer fragment shader (camera and light G-buffers).
//
// Targets (all linear, float):
//   0 albedo.rgb (diffuse albedo, linear), a = specular albedo ks      RGBA16F
//   1 normal.xyz (world, unit, facing the eye), a = shininess          RGBA16F
//   2 position.xyz (world, relative to the buffer origin), a = depth   RGBA32F
//   3 (light G-buffer only, uImportance = 1) r = importance, g = flux weight  RGBA32F
// where depth is the view-axis (linear) depth for the camera and the radial
// distance to the light for the light G-buffer (uDepthMode), so the light
// G-buffer's target 2 is the shadow map. a = 0 marks an empty texel.
//
// Importance (light G-buffer): the flux this texel's surface receives from the
// spot, per unit of the spot's intensity,
//   g = falloff(alpha) * Omega_texel,  Omega_texel = texelArea * cos^3(alpha),
// (alpha: angle between the spot axis and the direction to the texel;
// texelArea: the texel's area on the image plane at unit distance), times how
// much of it the surface reflects, raised for glossy surfaces (paper, 4.1):
//   importance = lum(I) * g * pgiReflectivity(albedo, ks, shininess).
// A splat the light sees from behind (its normal flipped) occludes the light
// but receives none: importance and flux weight 0, so no VPL sits on it.
// VPL seeding samples texels in proportion to it; the VPLs carry
// I * g / (N p), which keeps the estimator unbiased for any importance.

in vec2 vLocal;
in vec3 vWorld;
flat in vec3 vNormal;
flat in vec4 vAlbedoShininess;
flat in float vKs;
flat in float vFlipped;

uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uDepthMode; // 0: view-axis depth, 1: distance to uEye
uniform int uImportance;       // 1: write target 3 (light G-buffer)
uniform float uIntensityLum;   // luminance of the spot's RGB intensity [W/sr]
uniform float uTexelArea;      // (2 tan(cutoff) / resolution)^2
uniform float uBeamAngle;      // radians
uniform float uCutoffAngle;    // radians

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;
layout(location = 3) out vec4 outImportance;

void main()
{
  if (dot(vLocal, vLocal) > 1.0)
  {
    discard;
  }
  float depth = (uDepthMode == 1) ? length(vWorld - uEye) : dot(vWorld - uEye, uViewDir);
  outAlbedo = vec4(vAlbedoShininess.rgb, vKs);
  outNormal = vec4(vNormal, vAlbedoShininess.a);
  outPosition = vec4(vWorld, max(depth, 1e-30));
  if (uImportance == 1 && vFlipped < 0.5)
  {
    vec3 toP = normalize(vWorld - uEye);
    float cosA = max(dot(toP, uViewDir), 0.0);
    float g = pgiSpotFalloff(cosA, uBeamAngle, uCutoffAngle) * uTexelArea * cosA * cosA * cosA;
    float reflectivity = pgiReflectivity(vAlbedoShininess.rgb, vKs, vAlbedoShininess.a);
    outImportance = vec4(uIntensityLum * g * reflectivity, g, 0.0, 1.0);
  }
  else
  {
    outImportance = vec4(0.0);
  }
}
