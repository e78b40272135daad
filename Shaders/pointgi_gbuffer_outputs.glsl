// PointGI G-buffer outputs: what a splat writes at a pixel, the one place these
// formulas are written. Prepended (ReadyProgram's fragment library) to the splat
// fragment shader (Shaders/pointgi_gbuffer_fs.glsl: quads, point sprites, the
// large splats of the visibility path) and to the visibility-buffer resolve
// (Shaders/pointgi_visbuf_resolve_fs.glsl), so every path of both G-buffers
// writes the same targets from the same formulas.
//
// Targets (all linear, float):
//   0 albedo.rgb (diffuse albedo, linear), a = specular albedo ks      RGBA16F
//   1 normal.xyz (world, unit, facing the eye), a = shininess          RGBA16F
//   2 position.xyz (world, relative to the buffer origin), a = depth   RGBA32F
//   3 light G-buffer (uImportance = 1): r = importance, g = flux weight  RGBA32F;
//     camera G-buffer with the sky (uSkyTarget = 1): rgb = the point's sky
//     irradiance (vtkPointGISkyPass), a = 1                          RGBA16F
// where depth is the view-axis (linear) depth for the camera and the radial
// distance to the light for the light G-buffer (uDepthMode), so the light
// G-buffer's target 2 is the shadow map. a = 0 marks an empty texel (all four
// targets 0: pgiWriteEmptyGBuffer).
//
// Importance (light G-buffer): the flux this texel's surface receives from the
// light, per unit of the light's intensity, g (pgiLightTexelWeight of
// Shaders/pointgi_light.glsl: the spot's texel solid angle times its falloff,
// the sun's texel area), times how much of it the surface reflects, raised for
// glossy surfaces (paper, 4.1):
//   importance = lum(I) * g * pgiReflectivity(albedo, ks, shininess).
// A splat the light sees from behind (its normal flipped) occludes the light
// but receives none: importance and flux weight 0, so no VPL sits on it.
// VPL seeding samples texels in proportion to it; the VPLs carry
// I * g / (N p), which keeps the estimator unbiased for any importance.

uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uDepthMode;        // 0: view-axis depth, 1: distance to uEye
uniform int uImportance;       // 1: write target 3 (light G-buffer)
uniform int uSkyTarget;        // 1: write target 3 (camera G-buffer with the sky)
uniform float uIntensityLum;   // luminance of the light's RGB intensity (spot W/sr, sun W/m^2)
uniform float uTexelArea;      // vtkPointGILightRecord::GetTexelArea

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;
layout(location = 3) out vec4 outImportance;

// world: the surface point seen at the pixel (relative to the origin); n: its
// normal facing the eye; flipped: n is the point's normal negated (two-sided);
// sky: the point's sky irradiance (used with uSkyTarget = 1).
void pgiWriteGBuffer(vec3 world, vec3 n, vec4 albedoShininess, float ks, bool flipped, vec3 sky)
{
  float depth = (uDepthMode == 1) ? length(world - uEye) : dot(world - uEye, uViewDir);
  outAlbedo = vec4(albedoShininess.rgb, ks);
  outNormal = vec4(n, albedoShininess.a);
  outPosition = vec4(world, max(depth, 1e-30));
  if (uImportance == 1 && !flipped)
  {
    float g = pgiLightTexelWeight(world, uTexelArea);
    float reflectivity = pgiReflectivity(albedoShininess.rgb, ks, albedoShininess.a);
    outImportance = vec4(uIntensityLum * g * reflectivity, g, 0.0, 1.0);
  }
  else if (uSkyTarget == 1)
  {
    outImportance = vec4(sky, 1.0);
  }
  else
  {
    outImportance = vec4(0.0);
  }
}

void pgiWriteEmptyGBuffer()
{
  outAlbedo = vec4(0.0);
  outNormal = vec4(0.0);
  outPosition = vec4(0.0);
  outImportance = vec4(0.0);
}
