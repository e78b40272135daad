// PointGI VPL redistribution, finalize pass: one fragment per VPL (N x 1)
// writes the next set from the point each VPL chose (see
// Shaders/pointgi_redistribute.glsl for the estimator); same layout as the
// seeding stage's targets.

uniform sampler2D uWeights;   // r, g = the totals WP, WD of VPL j
uniform sampler2D uChoice;    // r, g = chosen index, a = 1 if any

// Outputs and pgiNoVPL(): Shaders/pointgi_vpl_outputs.glsl (prepended by the stage).

void main()
{
  int j = int(gl_FragCoord.x);
  vec4 choice = texelFetch(uChoice, ivec2(j, 0), 0);
  if (choice.a <= 0.0)
  {
    pgiNoVPL();
    return;
  }
  int i = int(choice.r) + 4096 * int(choice.g);
  pgiCandidate c = pgiEvaluate(i);
  float q = pgiChoiceProbability(c, texelFetch(uWeights, ivec2(j, 0), 0).rg);
  if (!(q > 0.0))
  {
    pgiNoVPL();
    return;
  }
  float s = uAreaCalibration / q;
  vec4 pr = pgiPosRadius[i];
  vec4 nk = pgiNormalKsAt(i);
  vec4 mat = pgiAlbedoShininessAt(i);
  vec3 Y = texelFetch(uVPLPosition, ivec2(j, 0), 0).xyz;
  vec3 toY = normalize(Y - pr.xyz);
  vec3 n = dot(nk.xyz, nk.xyz) > 0.25 ? nk.xyz : toY;
  outPosition = vec4(pr.xyz, 1.0);
  outNormal = vec4(n, pgiSpecularAlbedo(nk));
  outAlbedo = mat;
  outFlux = vec4(c.P * s, q);
  outIncident = vec4(toY, 0.0);
  outDirect = (uCarryDirect == 1) ? vec4(c.D * s, c.newest * s) : vec4(0.0, 0.0, 0.0, c.newest * s);
  outDirectIncident = vec4(pgiLightDirection(pr.xyz), 0.0);
}
