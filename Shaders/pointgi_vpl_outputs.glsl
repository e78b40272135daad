// PointGI VPL set layout: the outputs of the stages that write a VPL set
// (seeding: Shaders/pointgi_vpl_seed_fs.glsl; redistribution:
// Shaders/pointgi_redistribute_finalize_fs.glsl), one texel per VPL in
// vtkPointGIFrameResources::VPLs (RGBA32F, NumberOfVPLTextures targets):
//   0 position (xyz, relative to the origin; a = 1 valid, 0 none)
//   1 normal (xyz), a = ks                2 albedo (rgb), a = shininess
//   3 flux from the previous VPL, or for the first set from the spot (rgb, W),
//     a = the probability the set's sampler gave this VPL
//   4 unit direction that flux came from
//   5 flux reaching it directly from the spot (rgb, W; 0 in the first set and
//     for the previous-VPL-only transport), a = luminance flux of the newest
//     order of reflection it carries
//   6 unit direction to the spot

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;
layout(location = 3) out vec4 outFlux;
layout(location = 4) out vec4 outIncident;
layout(location = 5) out vec4 outDirect;
layout(location = 6) out vec4 outDirectIncident;

// An empty texel: no VPL.
void pgiNoVPL()
{
  outPosition = vec4(0.0);
  outNormal = vec4(0.0, 0.0, 1.0, 0.0);
  outAlbedo = vec4(0.0);
  outFlux = vec4(0.0);
  outIncident = vec4(0.0, 0.0, 1.0, 0.0);
  outDirect = vec4(0.0);
  outDirectIncident = vec4(0.0, 0.0, 1.0, 0.0);
}
