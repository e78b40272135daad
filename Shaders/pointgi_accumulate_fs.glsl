// PointGI accumulate: the running mean of progressive still frames.
//
// Frame n (1-based) of an accumulation adds its radiance to the mean of the
// n - 1 before it, per pixel:
//   M_n = M_(n-1) + (X_n - M_(n-1)) / n,
//   X_n = (L, 1) where a GI point covers the pixel in frame n, (0, 0) elsewhere,
// so rgb is the mean radiance with uncovered frames counted as 0 (the
// sub-pixel offsets then average an edge pixel's coverage: anti-aliasing) and
// a the fraction of the frames that covered it. Target 1 keeps the nearest
// depth any of the frames had at the pixel (1: none), for the depth composite.
// Reads the previous mean from the other texture pair (ping-pong).

in vec2 vUV;

uniform sampler2D uRadiance;     // this frame's linear radiance
uniform sampler2D uDepth;        // this frame's camera G-buffer depth
uniform sampler2D uPrevious;     // the mean of the frames before (rgb, coverage)
uniform sampler2D uPreviousDepth;
uniform int uFrame;              // n: 1 for the first frame (the previous mean is ignored)

layout(location = 0) out vec4 outMean;
layout(location = 1) out vec4 outDepth;

void main()
{
  ivec2 pix = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(uDepth, pix, 0).r;
  bool covered = depth < 1.0;
  vec4 x = covered ? vec4(max(texelFetch(uRadiance, pix, 0).rgb, vec3(0.0)), 1.0) : vec4(0.0);
  if (uFrame <= 1)
  {
    outMean = x;
    outDepth = vec4(covered ? depth : 1.0);
    return;
  }
  vec4 m = texelFetch(uPrevious, pix, 0);
  outMean = m + (x - m) / float(uFrame);
  outDepth = vec4(min(texelFetch(uPreviousDepth, pix, 0).r, covered ? depth : 1.0));
}
