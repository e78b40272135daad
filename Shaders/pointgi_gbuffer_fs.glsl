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

#ifdef PGI_POINT_SPRITES
// Point-sprite path: the pixel's ray meets the splat's plane at vWorld; outside
// the disk the fragment is discarded. The depth test keeps the sprite's (its
// centre's) depth: writing gl_FragDepth would turn off early depth testing,
// which costs more than the sprites save (vtkPointGIFrameResources::RasterizeGBuffer).
flat in vec3 vCenter;
flat in float vRadius;
uniform mat4 uClipToWorld;
uniform vec2 uViewportSize;
uniform int uOrtho;
#else
in vec2 vLocal;
in vec3 vWorld;
#endif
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
#ifdef PGI_VISIBILITY
// Large splats of the camera G-buffer's visibility path (RasterizeGBuffer): the
// targets as above, and at 3 the point id + 1 with bit 31 set, which tells the
// resolve (Shaders/pointgi_visbuf_resolve_fs.glsl) to keep what this wrote.
flat in uint vId;
layout(location = 3) out uint outId;
#else
layout(location = 3) out vec4 outImportance;
#endif

void main()
{
#ifdef PGI_POINT_SPRITES
  vec2 ndc = gl_FragCoord.xy / uViewportSize * 2.0 - 1.0;
  vec4 a = uClipToWorld * vec4(ndc, 0.9, 1.0); // far from the eye: a well-conditioned direction
  vec3 ro = (uOrtho == 1) ? a.xyz / a.w : uEye;
  vec3 rd = (uOrtho == 1) ? uViewDir : normalize(a.xyz / a.w - uEye);
  float denom = dot(rd, vNormal);
  if (abs(denom) < 1e-7)
  {
    discard;
  }
  vec3 vWorld = ro + (dot(vCenter - ro, vNormal) / denom) * rd;
  vec3 dl = vWorld - vCenter;
  if (dot(dl, dl) > vRadius * vRadius)
  {
    discard;
  }
#else
  if (dot(vLocal, vLocal) > 1.0)
  {
    discard;
  }
#endif
  float depth = (uDepthMode == 1) ? length(vWorld - uEye) : dot(vWorld - uEye, uViewDir);
  outAlbedo = vec4(vAlbedoShininess.rgb, vKs);
  outNormal = vec4(vNormal, vAlbedoShininess.a);
  outPosition = vec4(vWorld, max(depth, 1e-30));
#ifdef PGI_VISIBILITY
  outId = (vId + 1u) | 0x80000000u;
#else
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
#endif
}
