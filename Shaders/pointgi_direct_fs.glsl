// PointGI direct lighting: the frame's light with shadows, and the sky, per
// camera G-buffer texel.
//
// L_direct = f(l, v) * E * V + albedo / pi * E_sky
//   E, f: pgiLightRadiance (Shaders/pointgi_light.glsl); V: pgiShadowVisibility
//   (Shaders/pointgi_visibility.glsl); E_sky: the point's sky irradiance, with
//   its occlusion (vtkPointGISkyPass), from the camera G-buffer's target 3;
//   the sky's light is reflected diffusely.

in vec2 vUV;

uniform sampler2D uAlbedo;
uniform sampler2D uNormal;
uniform sampler2D uPosition;

uniform vec3 uEye;                 // camera position, relative to the origin
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uShadows;              // 0 disables the shadow test
uniform int uSky;                  // 1: add the sky (uSkyIrradiance)
uniform sampler2D uSkyIrradiance;  // camera G-buffer target 3

layout(location = 0) out vec4 outRadiance;

void main()
{
  ivec2 pix = ivec2(gl_FragCoord.xy);
  vec4 pos = texelFetch(uPosition, pix, 0);
  if (pos.a <= 0.0)
  {
    outRadiance = vec4(0.0);
    return;
  }
  vec4 alb = texelFetch(uAlbedo, pix, 0);
  vec4 nrm = texelFetch(uNormal, pix, 0);
  vec3 N = normalize(nrm.xyz);
  vec3 V = (uOrtho == 1) ? -uViewDir : normalize(uEye - pos.xyz);
  vec3 L = pgiLightRadiance(pos.xyz, N, V, alb.rgb, alb.a, nrm.a);
  if (uShadows == 1 && (L.r + L.g + L.b) > 0.0)
  {
    L *= pgiShadowVisibility(pos.xyz, N);
  }
  if (uSky == 1)
  {
    L += alb.rgb * PGI_INV_PI * texelFetch(uSkyIrradiance, pix, 0).rgb;
  }
  outRadiance = vec4(L, 1.0);
}
