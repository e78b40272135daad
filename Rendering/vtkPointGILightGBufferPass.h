/**
 * @class   vtkPointGILightGBufferPass
 * @brief   PointGI stage "light-gbuffer".
 *
 * Rasterizes the GI points seen from the selected light view
 * (vtkPointGIFrameResources::SelectLight; the view of its
 * vtkPointGILightRecord: a spot's or a point-light face's square perspective
 * frustum, the sun's orthographic view) into the light G-buffer; its target 2
 * stores the light's depth (the distance to a spot or point light, the
 * distance along the sun's axis) and is the shadow map. vtkPointGIPass runs
 * it once per light view whose key changed.
 *
 * A cloud of more than two points per shadow-map texel (4M points at the
 * default 1024^2) gains nothing from its extra points here but pays for each
 * splat: the stage then draws every s-th point, s = ceil(points / (2 R^2)),
 * with radius sqrt(s) times larger so the subset covers the same surface
 * (Settings::LightGBufferStride; LightSidePointBudget 0 turns it off). The
 * importance and flux weight are per texel, so VPL seeding stays unbiased.
 * Measured (Cornell, 256 x 192 against Mitsuba, `./pointgi bench accuracy
 * --points 4000000 --bounces 0 --light-side-budget 0 1000000`): at 4M points
 * (stride 2) direct-light relMSE 0.0363 against 0.0364 with every point, RMSE
 * 0.0523 against 0.0518, the stage 855 ms against 1506 at 1280 x 720. At 1M
 * points stride 2 (one point per texel) raised RMSE from 0.057 to 0.062,
 * hence the threshold of two points per texel.
 *
 * Paths (env POINTGI_LIGHT_GBUFFER=quads|auto|visibility; default auto,
 * see "Status" below).
 * "quads": every splat a quad (6 vertices) with the full fragment shader,
 * writing the 4 targets. "visibility": the camera G-buffer's visibility buffer
 * (vtkPointGIFrameResources::RasterizeGBuffer): point sprites write only the
 * point id after an exact conic coverage test, with the sprite centre's
 * reversed depth near / w0 in the depth test (early depth testing kept; see
 * "Centre depth" below), splats over 16 pixels are
 * quads writing the targets and a flagged id, and a full-screen resolve writes
 * albedo, normal, position + distance to the light and the importance of the
 * sprite texels (one formula for all paths: Shaders/pointgi_gbuffer_outputs.glsl,
 * flipped splats receive none), then the importance is mipmapped as before.
 * "auto": visibility where the drawn points are at least 0.15 per texel
 * (small splats: the sprites' cheap test pays), quads below (large splats:
 * sprite squares, the id pass and the full-screen resolve cost more than the
 * quads' shading, measured 7% slower at 0.1 points per texel, 33% at 0.024).
 *
 * Measured on llvmpipe (2 cores, noisy shared machine), Cornell, 1280 x 720,
 * `pointgi-render --scene cornell --points N --width 1280 --height 720 --vpls
 * 256 --bounces 1 --interleave 4 --frames 5 --light-orbit 1 --timings t.json
 * [--shadow-map-resolution R]`, quads and visibility forced, alternating runs
 * (4 at 1024^2, 3 otherwise), medians of the runs' stages_gpu_ms["light-gbuffer"]
 * / of the frames after the first, ms:
 *
 * | points | R    | points/texel | quads light / frame | visibility light / frame | light G-buffer |
 * |--------|------|--------------|---------------------|--------------------------|----------------|
 * | 100k   | 1024 | 0.095        | 248 / 1201          | 265 / 1119               | +7% (auto: quads) |
 * | 100k   | 2048 | 0.024        | 637 / 1626          | 846 / 1794               | +33% (auto: quads) |
 * | 1M     | 512  | 2 (stride 2) | 245 / 994           | 96 / 776                 | -61%           |
 * | 1M     | 1024 | 0.96         | 650 / 1359          | 340 / 1245               | -48%           |
 * | 1M     | 2048 | 0.24         | 1459 / 2647         | 1222 / 2376              | -16%           |
 *
 * HDR output, visibility against quads (exrdiff: relative RMSE over RGB,
 * pixels differing by more than 1e-3): 1M points, --bounces 0: 1.1e-3, 360 of
 * 921,600 (0.04%: shadow-edge pixels); --bounces 1: 3.4e-3, 12% of the pixels,
 * mean 0.13% lower (the importance map differs by rounding, sum ratio
 * 1.00013, which moves some of the 256 VPLs' hierarchical samples). 100k
 * points (visibility forced): 2.9e-4, 187 pixels (0.02%); 3.5e-4, 0.16%.
 * The quad path is bit-identical to the one before the visibility path
 * landed (HDR, 100k and 1M, 0 and 1 bounce).
 *
 * Status: "auto" is the default. With the visibility path PointGI.Stress.Scale
 * first failed (direct image of the scene scaled by 1e-3 against the unscaled
 * one: relative RMSE 2.5e-3, bound 1e-3). Not the depth test (double-
 * precision planes, the reversed depth near / w, now used: no change): the
 * resolve found each texel's point by a ray from the inverse projection,
 * which with the light view's near / far of 1e-4 loses about 4 digits, so
 * stored shadow distances moved by 1e-5 relative and shadow taps flipped. The
 * resolve now maps the pixel onto the splat's plane from the splat's centre
 * (the conic's own mapping, Shaders/pointgi_visbuf_resolve_fs.glsl): scale
 * 1e-3 gives 3.1e-6, 1e3 3.0e-6. After that fix, 1M points, 1280 x 720,
 * visibility (auto) against quads, same run: light G-buffer 258-282 ms
 * against 477-503, light-change frames 924-995 against 1152-1224 ms; HDR
 * relative RMSE 9.7e-7 direct, 1.7e-4 with one bounce (0.06% of the pixels
 * over 1%). At 100k points (auto: quads) visibility measured 191-196 against
 * 164-189 ms.
 *
 * Centre depth: an exact-depth variant, writing the reversed
 * depth of each sprite's plane at each texel (gl_FragDepth, so each texel is won by
 * the splat a quad would win), turns llvmpipe's early depth test off.
 * With the centre's depth for the whole sprite (the camera G-buffer's rule;
 * the resolve still places each texel on the winner's plane): 1M points,
 * 1280 x 720, 1 bounce, --light-orbit 1, 2 alternating runs, light G-buffer
 * 279-281 ms against 320-364, frames 820-860 against 923-953 ms. Direct light
 * (--bounces 0) against the exact depth: HDR relative RMSE 9.1e-6, 2 of
 * 921,600 pixels differ by more than 1e-3; with one bounce 0.32% (the
 * importance map's rounding moves some VPLs). Error against the path-traced
 * reference unchanged to 4 digits (256 x 192, Benchmarks/results/acc_cd_on
 * and acc_cd_off: relMSE 0.00373 / 0.005769 at 100k points, direct / 2
 * bounces, which draw quads; 0.003304 / 0.01197 at 1M). Depth can only differ
 * where overlapping splats cross, and there the winner's plane is at most
 * the nearer plane's depth plus the splat's own slope over its radius, which
 * the slope-scaled shadow bias already covers.
 *
 * Run by vtkPointGIPass; see vtkPointGIFrameResources for the resources it
 * reads and writes.
 */
#ifndef vtkPointGILightGBufferPass_h
#define vtkPointGILightGBufferPass_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIStagePass.h"

class POINTGIRENDERING_EXPORT vtkPointGILightGBufferPass : public vtkPointGIStagePass
{
public:
  static vtkPointGILightGBufferPass* New();
  vtkTypeMacro(vtkPointGILightGBufferPass, vtkPointGIStagePass);

  void Render(const vtkRenderState* s) override;
  const char* GetStageName() const override { return "light-gbuffer"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override;

protected:
  vtkPointGILightGBufferPass() = default;
  ~vtkPointGILightGBufferPass() override = default;

private:
  vtkPointGILightGBufferPass(const vtkPointGILightGBufferPass&) = delete;
  void operator=(const vtkPointGILightGBufferPass&) = delete;
};

#endif
