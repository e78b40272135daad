// PointGI visibility tests shared by the shading and redistribution stages.
//
// Shadow map (the spot): the light G-buffer stores the radial distance to the
// light. A receiver is lit when its own distance exceeds the stored one by no
// more than a bias; the bias grows with the world size of a shadow-map texel at
// the receiver and with the slope (1 / cos), scaled by the user's ShadowBias.
// 3x3 percentage-closer filtering with bilinear weights smooths the shadow edge.
// Uniforms set by vtkPointGIFrameResources::SetShadowUniforms.
//
// Visibility V_j from VPL j's imperfect shadow map: the receiver is lit when its
// distance to the VPL is at most the map's distance s in that direction times
// (1 + b), plus one point spacing; a hole (0) counts as lit. The relative bias
//   b = uISMBias + tan(theta) * dtheta,   dtheta = (4 / R) / (1 + |m|^2) * 2^k
// adds the change of the distance across one texel of a surface seen at angle
// theta from the VPL's normal (dtheta: the texel's angular size; k = 0 for a
// splatted texel, k = pull-push levels for a filled one, stored negated).
// Uniforms set by vtkPointGIFrameResources::SetISMUniforms.

#ifndef POINTGI_VISIBILITY_GLSL
#define POINTGI_VISIBILITY_GLSL

uniform sampler2D uShadowMap;      // light G-buffer target 2 (a = distance)
uniform mat4 uLightWorldToClip;
uniform float uShadowTexelAngle;   // 2 tan(cutoff) / resolution
uniform float uShadowBias;         // in shadow-map texels
uniform vec2 uShadowMapSize;

uniform sampler2D uISM;            // filled atlas level 0 (distance)
uniform int uTilesPerRow;
uniform float uTileResolution;
uniform float uFilledScale;        // 2^(pull-push levels)
uniform float uISMBias;
uniform float uISMSlack;           // world units

float pgiShadowVisibility(vec3 P, vec3 N, vec3 lightPos)
{
  vec4 clip = uLightWorldToClip * vec4(P, 1.0);
  if (clip.w <= 0.0)
  {
    return 0.0;
  }
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = 0.5 * ndc.xy + 0.5;
  vec3 toLight = lightPos - P;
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

float pgiISMVisibility(int j, vec3 X, vec3 Y, vec3 nY)
{
  vec3 d = X - Y;
  float dist = length(d);
  vec2 m = pgiParaboloidProject(d / dist, nY);
  vec2 tile = vec2(float(j % uTilesPerRow), float(j / uTilesPerRow)) * uTileResolution;
  vec2 pix = tile + (0.5 * m + 0.5) * uTileResolution;
  ivec2 t = clamp(ivec2(pix), ivec2(tile), ivec2(tile) + ivec2(int(uTileResolution) - 1));
  float stored = texelFetch(uISM, t, 0).r;
  if (stored == 0.0)
  {
    return 1.0;
  }
  float z = max(dot(d / dist, nY), 1e-3);
  float tanTheta = min(sqrt(max(1.0 - z * z, 0.0)) / z, 10.0);
  float dTheta = (4.0 / uTileResolution) / (1.0 + dot(m, m)) * (stored < 0.0 ? uFilledScale : 1.0);
  float b = uISMBias + tanTheta * dTheta;
  return (dist <= abs(stored) * (1.0 + b) + uISMSlack) ? 1.0 : 0.0;
}

#endif
