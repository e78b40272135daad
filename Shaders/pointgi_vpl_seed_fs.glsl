// PointGI VPL seeding: one fragment per VPL (target: N x 1 texels).
//
// VPL j starts from the 2D Halton point u = H(j + 1 + uHaltonOffset) (the offset: the
// progressive frame's s N, so successive frames continue the sequence) and walks down the mip
// pyramid of the light G-buffer's importance (hierarchical sample warping,
// Clarberg et al. 2005): at each level the 2x2 children of the current texel
// split u first between the left and right column in proportion to their
// summed importance, then between bottom and top within the chosen column,
// rescaling u each time. At level 0 the chosen texel i has probability
//   p_i = importance_i / sum(importance)
// (the box-filtered mip levels are proportional to the sums). Because the
// Halton points are stratified, the warped set keeps their even spread where
// importance is even and concentrates VPLs where it is high.
//
// The VPL takes position, normal and material from texel i of the light
// G-buffer and carries the flux
//   Phi_j = I * g_i / (N p_i)      (g_i: see Shaders/pointgi_gbuffer_fs.glsl)
// so that sum_j Phi_j is an unbiased estimate of the flux the spot delivers to
// the surfaces, whatever importance was used.
//
// Writes the VPL set layout of Shaders/pointgi_vpl_outputs.glsl; target 5 (direct
// flux) is 0 in this first set (its flux is the spot's), its alpha lum(flux).

uniform sampler2D uImportance;  // mipmapped, r = importance, g = flux weight
uniform sampler2D uLightAlbedo;
uniform sampler2D uLightNormal;
uniform sampler2D uLightPosition;
uniform int uLevels;            // log2(resolution)
uniform int uNumberOfVPLs;      // this light view's share of the set
uniform int uFirstVPL;          // its first texel (the views' ranges follow each other, then the sky's)
uniform int uHaltonOffset;      // progressive frame s: s x uNumberOfVPLs (0: a single frame)

// Outputs and pgiNoVPL(): Shaders/pointgi_vpl_outputs.glsl (prepended by the stage).

void main()
{
  int j = int(gl_FragCoord.x) - uFirstVPL; // this light view's VPL index (its range of the set)
  if (j < 0 || j >= uNumberOfVPLs)
  {
    pgiNoVPL(); // another view's VPLs, the sky's (vtkPointGIVPLSeedingPass) or none
    return;
  }
  vec2 u = pgiHalton2D(j + 1 + uHaltonOffset);
  ivec2 t = ivec2(0);
  for (int level = uLevels - 1; level >= 0; --level)
  {
    ivec2 c = 2 * t;
    float w00 = texelFetch(uImportance, c, level).r;
    float w10 = texelFetch(uImportance, c + ivec2(1, 0), level).r;
    float w01 = texelFetch(uImportance, c + ivec2(0, 1), level).r;
    float w11 = texelFetch(uImportance, c + ivec2(1, 1), level).r;
    float left = w00 + w01;
    float right = w10 + w11;
    if (left + right <= 0.0)
    {
      pgiNoVPL();
      return;
    }
    float pl = left / (left + right);
    float b, tp;
    if (u.x < pl)
    {
      u.x = u.x / pl;
      b = w00;
      tp = w01;
    }
    else
    {
      u.x = (u.x - pl) / (1.0 - pl);
      c.x += 1;
      b = w10;
      tp = w11;
    }
    float pb = b / max(b + tp, 1e-38);
    if (u.y < pb)
    {
      u.y = u.y / pb;
    }
    else
    {
      u.y = (u.y - pb) / max(1.0 - pb, 1e-30);
      c.y += 1;
    }
    u = clamp(u, vec2(0.0), vec2(0.99999994));
    t = c;
  }
  int res = 1 << uLevels;
  float total = texelFetch(uImportance, ivec2(0), uLevels).r * float(res) * float(res);
  vec4 imp = texelFetch(uImportance, t, 0);
  vec4 pos = texelFetch(uLightPosition, t, 0);
  if (pos.a <= 0.0 || imp.r <= 0.0 || total <= 0.0)
  {
    pgiNoVPL();
    return;
  }
  float p = imp.r / total;
  vec4 n = texelFetch(uLightNormal, t, 0);
  outPosition = vec4(pos.xyz, 1.0);
  outNormal = vec4(normalize(n.xyz), texelFetch(uLightAlbedo, t, 0).a);
  outAlbedo = vec4(texelFetch(uLightAlbedo, t, 0).rgb, n.a);
  outFlux = vec4(uIntensity * (imp.g / (float(uNumberOfVPLs) * p)), p);
  if (PGI_FAULT_SUN_UNITS != 0 && uLightType == PGI_LIGHT_SUN) // a planted fault (Rendering/vtkPointGIFaults.h)
  {
    outFlux.rgb = vec3(imp.g / (float(uNumberOfVPLs) * p));
  }
  outIncident = vec4(pgiLightDirection(pos.xyz), 0.0);
  outDirect = vec4(0.0, 0.0, 0.0, pgiLuminance(outFlux.rgb));
  outDirectIncident = outIncident;
}
