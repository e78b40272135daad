// PointGI compose: exposure, tone mapping and depth compositing.
//
// Reads the linear HDR radiance (direct + indirect) and writes the final colour
// of GI pixels into the renderer's framebuffer, with the camera G-buffer depth
// as gl_FragDepth so GI points and the delegate's props (other datasets, axes)
// occlude each other correctly. Pixels no GI point covers are discarded and
// keep what the delegate drew (background, other props).
//
// Operators (uToneMapping): 0 clamp, 1 Reinhard, 2 exponential, 3 ACES (Narkowicz
// 2015 fit), 4 none: exposure-scaled linear radiance, no sRGB encoding, for an
// outer tone-mapping pass (ParaView's view setting) to process.
// The LDR image is sRGB-encoded (IEC 61966-2-1) after tone mapping.
//
// Progressive still frames (uAccumulated = 1): uRadiance is the running mean
// (Shaders/pointgi_accumulate_fs.glsl: rgb the mean with uncovered frames as
// 0, a the covered fraction) and uDepth the nearest depth of the frames. The
// pixel shows the mean over the frames that covered it, blended over what the
// delegate drew with the covered fraction as alpha: anti-aliased edges.

in vec2 vUV;

uniform sampler2D uRadiance;
uniform sampler2D uDepth;        // camera G-buffer depth attachment
uniform float uExposure;         // linear multiplier
uniform int uToneMapping;
uniform vec2 uViewportOrigin;  // lower-left corner of the renderer in the target
uniform int uAccumulated;        // 1: uRadiance holds (mean, coverage), blended by coverage

layout(location = 0) out vec4 outColor;

vec3 pgiToneMap(vec3 x, int op)
{
  if (op == 1)
  {
    return x / (1.0 + x);
  }
  if (op == 2)
  {
    return 1.0 - exp(-x);
  }
  if (op == 3)
  {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  }
  return clamp(x, 0.0, 1.0);
}

vec3 pgiLinearToSRGB(vec3 c)
{
  vec3 lo = 12.92 * c;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.0031308))));
}

void main()
{
  ivec2 pix = ivec2(gl_FragCoord.xy) - ivec2(uViewportOrigin);
  float depth = texelFetch(uDepth, pix, 0).r;
  if (depth >= 1.0)
  {
    discard;
  }
  // bounded before tone mapping: ACES and Reinhard would turn radiance above ~1e19 into inf/inf = NaN
  vec4 R = texelFetch(uRadiance, pix, 0);
  float alpha = 1.0;
  if (uAccumulated == 1)
  {
    alpha = clamp(R.a, 0.0, 1.0);
    if (alpha <= 0.0)
    {
      discard;
    }
    R.rgb /= alpha; // the mean over the frames that covered the pixel
  }
  vec3 L = min(max(R.rgb, vec3(0.0)) * uExposure, vec3(1e6));
  vec3 c = (uToneMapping == 4) ? L : pgiLinearToSRGB(pgiToneMap(L, uToneMapping));
  outColor = vec4(c, alpha);
  gl_FragDepth = depth;
}
