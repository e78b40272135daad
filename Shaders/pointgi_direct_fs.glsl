// PointGI direct lighting: the spot light with shadows, per camera G-buffer texel.
//
// L_direct = f(l, v) * E * V   (pgiLightRadiance, Shaders/pointgi_light.glsl)
//
// Visibility V: pgiShadowVisibility (Shaders/pointgi_visibility.glsl).

in vec2 vUV;

uniform sampler2D uAlbedo;
uniform sampler2D uNormal;
uniform sampler2D uPosition;

uniform vec3 uEye;                 // camera position, relative to the origin
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uShadows;              // 0 disables the shadow test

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
  outRadiance = vec4(L, 1.0);
}
