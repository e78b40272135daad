// PointGI direct lighting: the spot light with shadows, per camera G-buffer texel.
//
// L_direct = f(l, v) * I * falloff(theta) * cos / d^2 * V   (pgiSpotRadiance)
//
// Visibility V comes from the light G-buffer (the shadow map stores the radial
// distance to the light). A receiver is lit when its own distance exceeds the
// stored one by no more than a bias; the bias grows with the world size of a
// shadow-map texel at the receiver and with the slope (1 / cos), scaled by the
// user's ShadowBias. 3x3 percentage-closer filtering with bilinear weights
// smooths the shadow edge.

in vec2 vUV;

uniform sampler2D uAlbedo;
uniform sampler2D uNormal;
uniform sampler2D uPosition;
uniform sampler2D uShadowMap;      // light G-buffer target 2 (a = distance)

uniform vec3 uEye;                 // camera position, relative to the origin
uniform vec3 uViewDir;
uniform int uOrtho;
uniform vec3 uLightPos;            // relative to the origin
uniform vec3 uSpotDir;             // unit
uniform vec3 uIntensity;           // W/sr, RGB (intensity x colour)
uniform float uBeamAngle;          // radians, half-angle
uniform float uCutoffAngle;        // radians, half-angle
uniform mat4 uLightWorldToClip;
uniform float uShadowTexelAngle;   // 2 tan(cutoff) / resolution
uniform float uShadowBias;         // in shadow-map texels
uniform int uShadows;              // 0 disables the shadow test
uniform vec2 uShadowMapSize;

layout(location = 0) out vec4 outRadiance;

float pgiShadowVisibility(vec3 P, vec3 N)
{
  vec4 clip = uLightWorldToClip * vec4(P, 1.0);
  if (clip.w <= 0.0)
  {
    return 0.0;
  }
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = 0.5 * ndc.xy + 0.5;
  vec3 toLight = uLightPos - P;
  float dist = length(toLight);
  float cosL = max(dot(N, toLight / dist), 0.05);
  float bias = uShadowBias * uShadowTexelAngle * dist * (1.0 + 1.0 / cosL) + 1e-5 * dist;

  vec2 texel = uv * uShadowMapSize - 0.5;
  vec2 base = floor(texel);
  vec2 f = texel - base;
  float lit = 0.0;
  float wsum = 0.0;
  for (int j = -1; j <= 2; ++j)
  {
    for (int i = -1; i <= 2; ++i)
    {
      // tent weights over a 4x4 footprint = 3x3 PCF with bilinear interpolation
      float wx = (i == -1) ? (1.0 - f.x) : ((i == 2) ? f.x : 1.0);
      float wy = (j == -1) ? (1.0 - f.y) : ((j == 2) ? f.y : 1.0);
      ivec2 t = ivec2(base) + ivec2(i, j);
      if (t.x < 0 || t.y < 0 || t.x >= int(uShadowMapSize.x) || t.y >= int(uShadowMapSize.y))
      {
        continue;
      }
      float stored = texelFetch(uShadowMap, t, 0).a;
      float v = (stored <= 0.0 || dist <= stored + bias) ? 1.0 : 0.0;
      lit += wx * wy * v;
      wsum += wx * wy;
    }
  }
  return wsum > 0.0 ? lit / wsum : 0.0;
}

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
  vec3 L = pgiSpotRadiance(pos.xyz, N, V, alb.rgb, alb.a, nrm.a, uLightPos, uSpotDir,
    uIntensity, uBeamAngle, uCutoffAngle);
  if (uShadows == 1 && (L.r + L.g + L.b) > 0.0)
  {
    L *= pgiShadowVisibility(pos.xyz, N);
  }
  outRadiance = vec4(L, 1.0);
}
