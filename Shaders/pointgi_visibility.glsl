// PointGI visibility tests shared by the shading and redistribution stages.
//
// Shadow map: the light G-buffer stores the light's depth (pgiLightShadowDepth
// of Shaders/pointgi_light.glsl: the distance to a spot, the distance along the
// sun's axis). A receiver is lit when its own depth exceeds the stored one by
// no more than a bias; the bias grows with the world size of a shadow-map texel
// at the receiver (pgiLightShadowTexel) and with the slope (1 / cos), scaled by
// the user's ShadowBias. The sun's orthographic map, whose texels are not
// square for an elongated scene, takes the exact slope instead: across one
// texel, of edges eU, eV (world vectors), the receiver's plane (normal N)
// changes its depth along the axis a by (|N.eU| + |N.eV|) / |N.a|; the bias is
// ShadowBias times that, plus ShadowBias x 0.5 texel.
// 3x3 percentage-closer filtering with bilinear weights smooths the shadow edge.
// The sun's soft shadows (uSunPenumbra > 0: its angular diameter; percentage-
// closer soft shadows): a blocker search over 5 x 5 texels spread across the
// penumbra the farthest possible occluder would cast gives the occluders' mean
// depth d_B; the penumbra is w = (d - d_B) uSunPenumbra wide, and the light is
// the lit fraction of 7 x 7 samples over a disc of diameter w (each tested with
// the receiver plane's depth change to it). Narrower than two texels: the 3x3 PCF.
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
uniform float uShadowTexelSize;    // vtkPointGILightRecord::GetShadowTexelSize
uniform float uShadowBias;         // in shadow-map texels
uniform vec2 uShadowMapSize;
uniform vec3 uShadowTexelU;        // sun: one texel's edges (vtkPointGILightRecord::GetShadowTexelEdges)
uniform vec3 uShadowTexelV;

uniform sampler2D uISM;            // filled atlas level 0 (distance)
uniform int uTilesPerRow;
uniform float uTileResolution;
uniform float uFilledScale;        // 2^(pull-push levels)
uniform float uISMBias;
uniform float uISMSlack;           // world units

float pgiShadowVisibility(vec3 P, vec3 N)
{
  if (PGI_FAULT_SHADOW_LIT != 0) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    return 1.0;
  }
  vec4 clip = uLightWorldToClip * vec4(P, 1.0);
  if (clip.w <= 0.0)
  {
    return 0.0;
  }
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = 0.5 * ndc.xy + 0.5;
  float dist = pgiLightShadowDepth(P);
  float cosL = max(dot(N, pgiLightDirection(P)), 0.05);
  float bias = (uLightType == PGI_LIGHT_SUN)
    ? uShadowBias * ((abs(dot(N, uShadowTexelU)) + abs(dot(N, uShadowTexelV))) / cosL +
        0.5 * uShadowTexelSize)
    : uShadowBias * pgiLightShadowTexel(uShadowTexelSize, dist) * (1.0 + 1.0 / cosL);
  bias += 1e-5 * abs(dist);

  vec2 texel = uv * uShadowMapSize - 0.5;
  if (uLightType == PGI_LIGHT_SUN && uSunPenumbra > 0.0)
  {
    // the receiver plane's depth change per texel of offset (sun: exact slope)
    float slope = (abs(dot(N, uShadowTexelU)) + abs(dot(N, uShadowTexelV))) / cosL;
    float searchR = clamp(0.5 * dist * uSunPenumbra / uShadowTexelSize, 1.0, 24.0);
    float blockers = 0.0, blockerDepth = 0.0;
    for (int j = 0; j < 5; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        vec2 o = (vec2(i, j) - 2.0) * (0.5 * searchR);
        ivec2 t = ivec2(floor(texel + o + 0.5));
        if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, ivec2(uShadowMapSize))))
        {
          continue;
        }
        float stored = texelFetch(uShadowMap, t, 0).a;
        if (stored > 0.0 && stored + bias + slope * length(o) < dist)
        {
          blockers += 1.0;
          blockerDepth += stored;
        }
      }
    }
    if (blockers == 0.0)
    {
      return 1.0;
    }
    float radius = min(0.5 * (dist - blockerDepth / blockers) * uSunPenumbra / uShadowTexelSize, 24.0);
    if (radius > 1.0)
    {
      float lit = 0.0, count = 0.0;
      for (int j = 0; j < 7; ++j)
      {
        for (int i = 0; i < 7; ++i)
        {
          vec2 o = (vec2(i, j) - 3.0) * (radius / 3.0);
          if (dot(o, o) > radius * radius * 1.0001)
          {
            continue;
          }
          ivec2 t = ivec2(floor(texel + o + 0.5));
          if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, ivec2(uShadowMapSize))))
          {
            continue;
          }
          float stored = texelFetch(uShadowMap, t, 0).a;
          lit += (stored <= 0.0 || dist <= stored + bias + slope * length(o)) ? 1.0 : 0.0;
          count += 1.0;
        }
      }
      return count > 0.0 ? lit / count : 1.0;
    }
  }
  vec2 base = floor(texel);
  vec2 f = texel - base;
  // Tent weights over the 4 x 4 texels base + (-1..2) = 3x3 PCF with bilinear
  // interpolation; texels outside the map do not count (weight 0).
  vec4 wx = vec4(1.0 - f.x, 1.0, 1.0, f.x);
  vec4 wy = vec4(1.0 - f.y, 1.0, 1.0, f.y);
  vec4 ix = base.x + vec4(-1.0, 0.0, 1.0, 2.0);
  vec4 iy = base.y + vec4(-1.0, 0.0, 1.0, 2.0);
  wx *= step(0.0, ix) * step(ix, vec4(uShadowMapSize.x - 1.0));
  wy *= step(0.0, iy) * step(iy, vec4(uShadowMapSize.y - 1.0));
  float wsum = dot(wx, vec4(1.0)) * dot(wy, vec4(1.0));
  float lit = 0.0;
  // Four gathers of 2 x 2 texels (alpha: the stored distance), each at the
  // corner its texels share; a gather returns (i0, j1), (i1, j1), (i1, j0), (i0, j0).
  for (int by = 0; by < 2; ++by)
  {
    for (int bx = 0; bx < 2; ++bx)
    {
      vec4 stored = textureGather(uShadowMap, (base + vec2(2 * bx, 2 * by)) / uShadowMapSize, 3);
      vec4 v = max(vec4(lessThanEqual(stored, vec4(0.0))),
        vec4(lessThanEqual(vec4(dist), stored + bias)));
      float a0 = wx[2 * bx], a1 = wx[2 * bx + 1];
      float b0 = wy[2 * by], b1 = wy[2 * by + 1];
      lit += dot(v, vec4(a0 * b1, a1 * b1, a1 * b0, a0 * b0));
    }
  }
  return wsum > 0.0 ? lit / wsum : 0.0;
}

float pgiISMVisibility(int j, vec3 X, vec3 Y, vec3 nY)
{
  if (PGI_FAULT_ISM_LIT != 0) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    return 1.0;
  }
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
