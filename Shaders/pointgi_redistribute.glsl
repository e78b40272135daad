// PointGI VPL redistribution (paper, 4.5): the next bounce's VPL set, drawn
// from the points, one new VPL per current VPL, so the count stays N.
//
// Every point i is dealt to one current VPL, j = (i + offset) mod N, so VPL j
// owns the subset S_j (an even 1/N subsample of the cloud). Within S_j the new
// VPL is one point drawn with probability q_i (below):
//
//   weights pass: additive blending sums the weights' totals over S_j;
//   choice pass:  each point writes the depth key 1 / (1 + x_i), x_i = -ln(u_i) / q_i
//                 (u_i uniform in (0, 1), a hash of i and the bounce), and the
//                 depth test (GREATER) keeps the smallest x_i. The x_i are
//                 exponential variables of rates q_i (sum 1), so the smallest is
//                 point i with probability exactly q_i (the exponential race;
//                 "keep the best candidate" would be biased);
//   finalize:     one texel per VPL reads the winner back and writes the set.
//
// Estimator. Point i stands for the surface area a_i around it (area per
// point of the cloud, vtkPointGIPointBuffer::EstimateAreaPerPoint), so S_j
// stands for N a_i each. Let
//   P_i = [sum over the channels c of VPL j: Phi_c f_j(in_c, w) ] cos_j cos_i / max(d^2, dMin^2) V_j(i) * N a_i
// be the flux VPL j sends onto the area point i stands for (w: unit direction
// from VPL j to the point, V_j the ISM test of VPL j, the channels as below),
// and, with the light's irradiance E_spot (pgiLightIrradiance of the selected
// light view, Shaders/pointgi_light.glsl, and its shadow map),
//   D_i = E_spot(i) * N a_i / N = E_spot(i) a_i
// the light's flux onto the area point i stands for, shared by the N new VPLs
// (with several light views the root pass uses the previous-VPL-only chain,
// which does not pass D on).
// With the weights wP_i = lum(P_i) r_i and wD_i = lum(D_i) r_i (r_i =
// pgiReflectivity: steers VPLs to surfaces that pass more light on, glossy
// ones first) and their totals WP, WD over S_j, the point is drawn from the
// even mixture of the two proportional samplers (one-sample MIS, balance
// heuristic), q_i = (wP_i / WP + wD_i / WD) / 2 (a term whose total is 0 is
// dropped and the other taken whole), and the new VPL, point z, carries
//   Phi_P = P_z / q_z,   Phi_D = D_z / q_z,
// unbiased estimates of the flux VPL j sends into the scene and of 1/N of the
// spot's flux on the surfaces (E[Phi_P] = sum_i q_i P_i / q_i = sum_i P_i over
// S_j). Each stays within twice what a sampler of its own channel alone would
// give (q_i >= wP_i / (2 WP)), so neither channel's variance explodes where the
// other dominates. Phi_P arrives from VPL j (incident direction: to
// VPL j), Phi_D from the spot (incident direction: to the spot); both are
// reflected by the new VPL's full BRDF, diffuse and specular (paper, figure 4),
// when they are passed on or shade the camera.
//
// Area calibration. The per-point areas come from a density estimate whose
// error (a few % on small faces and at edges) would scale every later bounce.
// The first redistribution of a frame therefore also sums lum(D_i) over all
// points, the spot's flux on the surfaces as the points see it, and the root
// pass compares it with the same flux as the light G-buffer measures it
// (exact texel solid angles: the first set's total flux); their ratio
// uAreaCalibration multiplies the areas, i.e. the written Phi_P, Phi_D.
//
// Channels passed on. Full transport (default, the paper's figure 3): VPL j
// passes on its flux from the previous VPL and its direct flux, so a set k VPL
// (k >= 2) carries light reflected 1 .. k-1 times in Phi_P (and 0 times in
// Phi_D). Shading the camera with every set would count light reflected m
// times once per set k >= m; instead the camera is shaded with the first set
// (light reflected once: importance-sampled from the spot) and with the last
// set's Phi_P (light reflected 2 .. K times), which counts every order of
// reflection once: the image converges to the K-bounce solution.
// Previous-VPL-only (Knecht's chain): VPL j passes on only Phi_P, a set k VPL
// carries light reflected exactly k-1 times, and every set shades the camera.
//
// Newest order. Phi_D.a carries the luminance flux of the newest order in the
// VPL (reflected k-1 times for set k): for full transport the share of
// Phi_P(j)'s newest order, newest_j / lum(Phi_P(j)), of what VPL j passes on
// from its Phi_P. The pass sums it per set to stop bouncing (BounceThreshold).

// The points: Shaders/pointgi_point_buffer.glsl (SSBO bindings 0-2; the areas: pgiAreaAt).

uniform sampler2D uVPLPosition;
uniform sampler2D uVPLNormal;
uniform sampler2D uVPLAlbedo;
uniform sampler2D uVPLFlux;
uniform sampler2D uVPLIncident;
uniform sampler2D uVPLDirect;
uniform sampler2D uVPLDirectIncident;
uniform int uNumberOfVPLs;
uniform int uOffset;          // dealing offset of this bounce
uniform int uStride;          // light-side subset: every uStride-th point (1: all)
uniform int uBounce;          // seeds the hash
uniform int uCarryDirect;     // 1: full transport, 0: previous VPL only
uniform int uVisibility;      // 0: every VPL sees every point (reference comparisons)
uniform float uMinDistance2;  // geometry-term clamp, as in indirect shading
uniform int uShadows;
uniform float uAreaCalibration; // finalize: scales the areas (see above)
uniform int uSubsetPoints;    // points of the light-side subset (after the stride)
uniform int uRangeFirst;      // a partial update: only the points of slots uRangeFirst ..
uniform int uRangeCount;      //   uRangeFirst + uRangeCount - 1 (0: every point; pgiSlotRangePoint)

struct pgiCandidate
{
  vec3 P;         // flux from VPL j onto the point's area (times N: see above)
  vec3 D;         // the light's flux onto the point's area
  float newest;   // luminance of P's newest order
  float wP;       // sampling weight of the P channel
  float wD;       // sampling weight of the D channel
};

// The probability q_i of drawing the candidate, given the totals (WP, WD) of its VPL's subset.
float pgiChoiceProbability(pgiCandidate c, vec2 totals)
{
  bool p = totals.x > 0.0 && !isinf(totals.x);
  bool d = totals.y > 0.0 && !isinf(totals.y);
  if (p && d)
  {
    return 0.5 * (c.wP / totals.x + c.wD / totals.y);
  }
  if (p)
  {
    return c.wP / totals.x;
  }
  if (d)
  {
    return c.wD / totals.y;
  }
  return 0.0;
}

int pgiOwner(int i)
{
  return (i / uStride + uOffset) % uNumberOfVPLs;
}

// A uniform number in (0, 1) from a point index and the bounce (PCG hash).
float pgiUniform(int i, int bounce)
{
  uint v = uint(i) * 747796405u + uint(bounce) * 2891336453u + 12345u;
  uint word = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
  word = (word >> 22u) ^ word;
  return (float(word >> 8u) + 0.5) / 16777216.0;
}

pgiCandidate pgiEvaluate(int i)
{
  pgiCandidate c;
  c.P = vec3(0.0);
  c.D = vec3(0.0);
  c.newest = 0.0;
  c.wP = 0.0;
  c.wD = 0.0;
  int j = pgiOwner(i);
  vec4 Y = texelFetch(uVPLPosition, ivec2(j, 0), 0);
  vec4 pr = pgiPosRadius[i];
  if (Y.a <= 0.0 || pr.w <= 0.0)
  {
    return c;
  }
  vec4 nk = pgiNormalKsAt(i);
  vec4 mat = pgiAlbedoShininessAt(i);
  float reflectivity = pgiReflectivity(mat.rgb, pgiSpecularAlbedo(nk), mat.a);
  if (reflectivity <= 0.0)
  {
    return c; // a black point passes nothing on
  }
  bool hasNormal = dot(nk.xyz, nk.xyz) > 0.25;
  float area = pgiAreaAt(uint(i)) * float(uStride);

  vec3 dv = pr.xyz - Y.xyz;
  float d2 = dot(dv, dv);
  if (d2 > 0.0)
  {
    vec3 w = dv / sqrt(d2);
    vec4 nY = texelFetch(uVPLNormal, ivec2(j, 0), 0);
    float cosY = dot(nY.xyz, w);
    // a point without a normal faces its VPL
    float cosZ = hasNormal ? -dot(nk.xyz, w) : 1.0;
    if (cosY > 0.0 && cosZ > 0.0)
    {
      vec4 aY = texelFetch(uVPLAlbedo, ivec2(j, 0), 0);
      vec4 fluxP = texelFetch(uVPLFlux, ivec2(j, 0), 0);
      vec3 inP = texelFetch(uVPLIncident, ivec2(j, 0), 0).xyz;
      vec3 fromP = fluxP.rgb * pgiBRDF(aY.rgb, nY.a, aY.a, nY.xyz, inP, w);
      vec3 sent = fromP;
      vec4 direct = texelFetch(uVPLDirect, ivec2(j, 0), 0);
      if (uCarryDirect == 1)
      {
        vec3 inD = texelFetch(uVPLDirectIncident, ivec2(j, 0), 0).xyz;
        sent += direct.rgb * pgiBRDF(aY.rgb, nY.a, aY.a, nY.xyz, inD, w);
      }
      float g = cosY * cosZ / max(d2, uMinDistance2);
      float v = (uVisibility == 1) ? pgiISMVisibility(j, pr.xyz, Y.xyz, nY.xyz) : 1.0;
      float s = g * v * float(uNumberOfVPLs) * area;
      c.P = sent * s;
      float lumP = pgiLuminance(fluxP.rgb);
      float share = (uCarryDirect == 1) ? (lumP > 0.0 ? direct.a / lumP : 0.0) : 1.0;
      c.newest = pgiLuminance(fromP) * s * share;
    }
  }
  if (hasNormal) // computed for the calibration even when not passed on
  {
    vec3 E = pgiLightIrradiance(pr.xyz, nk.xyz);
    if (uShadows == 1 && (E.r + E.g + E.b) > 0.0)
    {
      E *= pgiShadowVisibility(pr.xyz, nk.xyz);
    }
    c.D = E * area;
  }
  c.wP = pgiLuminance(c.P) * reflectivity;
  c.wD = (uCarryDirect == 1) ? pgiLuminance(c.D) * reflectivity : 0.0;
  return c;
}
