// PointGI imperfect shadow maps: a splat writes, per texel, the distance from
// the VPL to the point's tangent plane along the texel's direction, only inside
// the point's disk and inside its own tile (point sprites would otherwise bleed
// into neighbouring tiles). See Shaders/pointgi_ism_vs.glsl.
flat in vec4 vTile;
flat in vec3 vPoint;
flat in vec3 vPointN;
flat in vec3 vVPLN;
flat in float vDiskRadius;
uniform float uMaxDistance;
layout(location = 0) out vec4 outDistance;
void main()
{
  vec2 p = gl_FragCoord.xy;
  if (p.x < vTile.x || p.y < vTile.y || p.x >= vTile.z || p.y >= vTile.w)
  {
    discard;
  }
  float dist = length(vPoint);
  if (dot(vPointN, vPointN) > 0.25)
  {
    vec2 m = (p - vTile.xy) / uTileResolution * 2.0 - 1.0;
    if (dot(m, m) > 1.0)
    {
      discard;
    }
    vec3 dir = pgiParaboloidUnproject(m, vVPLN);
    float den = dot(dir, vPointN);
    if (abs(den) > 1e-4)
    {
      float t = dot(vPoint, vPointN) / den;
      if (t > 0.0)
      {
        if (length(dir * t - vPoint) > vDiskRadius)
        {
          discard;
        }
        dist = t;
      }
    }
  }
  else
  {
    vec2 q = 2.0 * gl_PointCoord - 1.0;
    if (dot(q, q) > 1.0)
    {
      discard; // round splats for points without a normal
    }
  }
  outDistance = vec4(dist, 0.0, 0.0, 1.0);
  gl_FragDepth = clamp(dist / uMaxDistance, 0.0, 1.0);
}
