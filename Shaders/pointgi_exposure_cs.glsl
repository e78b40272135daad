// PointGI automatic exposure: a histogram of the luminance of the covered pixels.
//
// Each pixel a GI point covers (camera G-buffer depth below 1) adds one to the
// bin of its luminance Y (Rec. 709 weights of the linear radiance): bin 0 holds
// black pixels (Y <= 2^-20, and non-finite ones), bins 1..255 log2 Y in
// [-20, 22.5) at PGI_EXPOSURE_BINS_PER_OCTAVE (6) bins per octave. The CPU side
// (vtkPointGIComposePass::ComputeAutomaticExposure) turns the histogram into
// the exposure. Pixels no point covers (the background) never count. On several
// ranks (uUseNearest) a rank counts only the pixels where its point is the nearest
// over the ranks (uNearest: the depth composited by vtkPointGIFilterPass), so that
// the ranks' histograms sum to the one-process histogram.

layout(local_size_x = 16, local_size_y = 16) in;

uniform sampler2D uRadiance;
uniform sampler2D uDepth;
uniform ivec2 uSize;
uniform int uAccumulated; // 1: uRadiance holds (mean, coverage): the pixel's value is rgb / a
uniform sampler2D uNearest;
uniform int uUseNearest;

layout(std430, binding = 9) buffer PointGIExposureHistogram { uint pgiExposureBins[256]; };

shared uint sBins[256];

const float PGI_EXPOSURE_BINS_PER_OCTAVE = 6.0;
const float PGI_EXPOSURE_MIN_LOG2 = -20.0;

void main()
{
  uint li = gl_LocalInvocationIndex;
  sBins[li] = 0u; // 256 invocations, one bin each
  barrier();
  ivec2 pix = ivec2(gl_GlobalInvocationID.xy);
  float d = all(lessThan(pix, uSize)) ? texelFetch(uDepth, pix, 0).r : 1.0;
  if (d < 1.0 && (uUseNearest == 0 || d <= texelFetch(uNearest, pix, 0).r))
  {
    vec4 R = texelFetch(uRadiance, pix, 0);
    vec3 L = max(uAccumulated == 1 ? R.rgb / max(R.a, 1e-6) : R.rgb, vec3(0.0));
    float y = dot(L, vec3(0.2126, 0.7152, 0.0722));
    uint bin = 0u;
    if (y > exp2(PGI_EXPOSURE_MIN_LOG2) && !isinf(y) && !isnan(y))
    {
      bin = uint(clamp(floor((log2(y) - PGI_EXPOSURE_MIN_LOG2) * PGI_EXPOSURE_BINS_PER_OCTAVE) + 1.0, 1.0, 255.0));
    }
    atomicAdd(sBins[bin], 1u);
  }
  barrier();
  if (sBins[li] > 0u)
  {
    atomicAdd(pgiExposureBins[li], sBins[li]);
  }
}
