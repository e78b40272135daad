// PointGI packed diffuse VPLs (stage "indirect-shading", PGI_DIFFUSE_ONLY
// frames): drawn over an N x 2 target, texel (j, 0) = (Y, oct.x) and texel
// (j, 1) = (oct.y, Phi f_Y) for VPL j of the set, with oct the octahedral
// encoding of its normal (pgiOctEncode) and Phi f_Y its flux times its
// Lambertian BRDF (pgiDiffuseVPLRadiance, Shaders/pointgi_formulas.glsl; 0 for
// an invalid VPL). The indirect shader then reads each VPL with two texel
// fetches instead of five (Shaders/pointgi_indirect_fs.glsl, PGI_PACKED_VPLS).
uniform sampler2D uVPLPosition; // a: 1 valid
uniform sampler2D uVPLNormal;   // a: ks
uniform sampler2D uVPLAlbedo;   // a: shininess
uniform sampler2D uVPLFlux;
layout(location = 0) out vec4 outPacked;
void main()
{
  ivec2 t = ivec2(gl_FragCoord.xy);
  vec4 Y = texelFetch(uVPLPosition, ivec2(t.x, 0), 0);
  vec4 nY = texelFetch(uVPLNormal, ivec2(t.x, 0), 0);
  vec2 oct = (Y.a > 0.0) ? pgiOctEncode(normalize(nY.xyz)) : vec2(0.0);
  if (t.y == 0)
  {
    outPacked = vec4(Y.xyz, oct.x);
    return;
  }
  vec3 fluxBRDF = vec3(0.0);
  if (Y.a > 0.0)
  {
    vec4 aY = texelFetch(uVPLAlbedo, ivec2(t.x, 0), 0);
    vec3 flux = texelFetch(uVPLFlux, ivec2(t.x, 0), 0).rgb;
    // Diffuse: the directions do not matter (the lobe compiles away).
    fluxBRDF = flux * pgiBRDF(aY.rgb, nY.a, aY.a, nY.xyz, nY.xyz, nY.xyz);
  }
  outPacked = vec4(oct.y, fluxBRDF);
}
