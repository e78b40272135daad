// PointGI imperfect shadow maps, raster path: a splat writes, per texel, the
// distance pgiISMTexelDistance gives (Shaders/pointgi_ism_splat.glsl): from
// the VPL to the point's tangent plane along the texel's direction, only inside
// the point's disk and inside its own tile (point sprites would otherwise bleed
// into neighbouring tiles).
flat in vec4 vTile;
flat in vec3 vPoint;
flat in vec3 vPointN;
flat in vec3 vVPLN;
flat in vec2 vDiskSize;
layout(location = 0) out vec4 outDistance;
void main()
{
  pgiISMSplat sp;
  sp.tile = vTile.xy;
  sp.pixel = vTile.zw;
  sp.d = vPoint;
  sp.nP = vPointN;
  sp.nY = vVPLN;
  sp.diskRadius = vDiskSize.x;
  sp.size = vDiskSize.y;
  sp.dist = length(vPoint);
  float dist = pgiISMTexelDistance(sp, gl_FragCoord.xy, 2.0 * gl_PointCoord - 1.0);
  if (dist < 0.0)
  {
    discard;
  }
  outDistance = vec4(dist, 0.0, 0.0, 1.0);
  gl_FragDepth = clamp(dist / uMaxDistance, 0.0, 1.0);
}
