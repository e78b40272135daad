// PointGI imperfect shadow maps, raster path: one GL_POINT per point of the
// light-side subset, sized and placed by pgiISMSplatOf
// (Shaders/pointgi_ism_splat.glsl, which explains the splat); its depth is the
// distance to the VPL, so the depth test keeps the nearest.

flat out vec4 vTile;     // tile lower corner, sprite centre (atlas pixels)
flat out vec3 vPoint;    // point relative to the VPL
flat out vec3 vPointN;   // point normal (0 if none)
flat out vec3 vVPLN;     // VPL normal
flat out vec2 vDiskSize; // disk radius, sprite side

void main()
{
  pgiISMSplat sp;
  int id = pgiSlotRangePoint(gl_VertexID, uRangeFirst, uRangeCount, uOffset, uNumberOfVPLs, uCount);
  if (id < 0 || !pgiISMSplatOf(id, sp))
  {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // culled
    gl_PointSize = 1.0;
    vTile = vec4(0.0);
    vPoint = vec3(0.0);
    vPointN = vec3(0.0);
    vVPLN = vec3(0.0, 0.0, 1.0);
    vDiskSize = vec2(0.0, 1.0);
    return;
  }
  vTile = vec4(sp.tile, sp.pixel);
  vPoint = sp.d;
  vPointN = sp.nP;
  vVPLN = sp.nY;
  vDiskSize = vec2(sp.diskRadius, sp.size);
  gl_PointSize = sp.size;
  gl_Position = vec4(sp.pixel / uAtlasResolution * 2.0 - 1.0,
    clamp(sp.dist / uMaxDistance, 0.0, 1.0) * 2.0 - 1.0, 1.0);
}
