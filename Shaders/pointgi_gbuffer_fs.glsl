// PointGI G-buffer fragment shader (camera and light G-buffers).
//
// Targets (all linear, float):
//   0 albedo.rgb (diffuse albedo, linear), a = specular albedo ks      RGBA16F
//   1 normal.xyz (world, unit, facing the eye), a = shininess          RGBA16F
//   2 position.xyz (world, relative to the buffer origin), a = depth   RGBA32F
// where depth is the view-axis (linear) depth for the camera and the radial
// distance to the light for the light G-buffer (uDepthMode), so the light
// G-buffer's target 2 is the shadow map. a = 0 marks an empty texel.

in vec2 vLocal;
in vec3 vWorld;
flat in vec3 vNormal;
flat in vec4 vAlbedoShininess;
flat in float vKs;

uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uDepthMode; // 0: view-axis depth, 1: distance to uEye

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;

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
}
