/**
 * @class   vtkPointGIFrameResources
 * @brief   The textures, framebuffers, matrices and settings one PointGI frame shares.
 *
 * Owned by vtkPointGIPass; every stage (vtkPointGIStagePass subclass) reads and
 * writes the named resources below and nothing else, so the data flow of a
 * frame is visible in one place:
 *
 * | resource            | format   | written by            | read by                  |
 * |---------------------|----------|-----------------------|--------------------------|
 * | CameraAlbedo        | RGBA16F  | camera G-buffer       | direct, indirect         |
 * | CameraNormal        | RGBA16F  | camera G-buffer       | direct, indirect         |
 * | CameraPosition      | RGBA32F  | camera G-buffer       | direct, indirect         |
 * | CameraDepth         | DEPTH32F | camera G-buffer       | compose (gl_FragDepth)   |
 * | CameraIds           | R32UI    | camera G-buffer id pass (visibility path) | camera G-buffer resolve |
 * | LightIds            | R32UI    | light G-buffer id pass (visibility path)  | light G-buffer resolve  |
 * | LightAlbedo/Normal  | RGBA16F  | light G-buffer        | VPL seeding              |
 * | LightPosition       | RGBA32F  | light G-buffer        | direct (shadow map)      |
 * | LightImportance     | RGBA32F, mipmapped | light G-buffer | VPL seeding (r: importance, g: flux weight) |
 * | VPLs: Position, Normal, Albedo, Flux, Incident, Direct, DirectIncident | RGBA32F, N x 1 | VPL seeding, redistribution | ISM, indirect, redistribution |
 * | NextVPLs            | as VPLs  | redistribution (then swapped with VPLs) | -    |
 * | RedistributionWeights | RGBA32F, N x 1 | redistribution (additive) | redistribution |
 * | RedistributionChoice  | RGBA32F + DEPTH32F, N x 1 | redistribution (depth test) | redistribution |
 * | ISMLevels[k]        | R32F     | ISM (k = 0), pull (k > 0) | pull-push            |
 * | ISMFilled[k]        | R32F     | push                  | indirect (k = 0)         |
 * | Indirect            | RGBA32F (a: view depth, 0 = not shaded) | indirect shading | merge + filter |
 * | IndirectCache (SSBO 6) | uint per point (RGB9E5; 0: none) | indirect-cache (spread; diffuse scenes) | indirect-cache |
 * | IndirectNeed        | R32F, W/S x H/S | indirect-cache      | indirect shading         |
 * | FilteredIndirect    | RGBA32F  | merge + filter (with the cache) | indirect-cache (spread, display) |
 * | Radiance            | RGBA32F  | direct, + filter (additive) | compose, HDR read-back, accumulate |
 * | Accumulation[2]     | 2 x RGBA32F (ping-pong) | accumulate (progressive still frames) | compose, HDR read-back |
 *
 * The frame graph (vtkPointGIFrameGraph) names these by what the stages
 * declare: "points" (vtkPointGIPointBuffer), "view" (Camera) and "light/k"
 * (Lights[k]) are imports; "sky-irradiance" the sky buffer; "camera-gbuffer"
 * CameraGBuffer; "light-gbuffer/k" light view k's G-buffer (LightGBuffer when
 * selected, else LightGBuffers[k]); "vpl-set" and "vpl-set-next" VPLs and
 * NextVPLs; "ism-levels" and "ism-filled" ISMLevels and ISMFilled (layout:
 * ISMLayout); "vpl-sets" and "ism-atlases" the kept shading sets CachedVPLs
 * and CachedISMs (each with its layout); "indirect-cache" and "indirect-need"
 * the per-point cache and IndirectNeed; "indirect", "filtered-indirect",
 * "radiance" and "accumulation" as named; "display" the view's framebuffer.
 *
 * Float formats: positions and distances need 24 bits of mantissa (RGBA32F);
 * albedo, normals and material fit half floats; radiance is RGBA32F so HDR
 * values (1e4 dynamic range and more) neither overflow nor band.
 *
 * Positions in every resource are world coordinates relative to the point
 * buffer's origin (double precision on the CPU, float on the GPU).
 */
#ifndef vtkPointGIFrameResources_h
#define vtkPointGIFrameResources_h

#include "vtkObject.h"
#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGILightRecord.h" // for the frame's light
#include "vtkPointGISkyModel.h"    // for the sky samples
#include "vtkPointGIView.h"        // for the views

#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderTimer;
class vtkOpenGLRenderWindow;
class vtkPointGIPointBuffer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class POINTGIRENDERING_EXPORT vtkPointGIFrameResources : public vtkObject
{
public:
  static vtkPointGIFrameResources* New();
  vtkTypeMacro(vtkPointGIFrameResources, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A G-buffer: three colour targets (albedo, normal, position) and depth.
  struct GBuffer
  {
    vtkOpenGLFramebufferObject* FBO = nullptr;
    vtkTextureObject* Albedo = nullptr;
    vtkTextureObject* Normal = nullptr;
    vtkTextureObject* Position = nullptr;
    vtkTextureObject* Depth = nullptr;
    vtkTextureObject* Importance = nullptr; ///< light G-buffer only, mipmapped
    /// Camera G-buffer with the sky on: each pixel's point's sky irradiance (attachment 3, RGBA16F).
    vtkTextureObject* Sky = nullptr;
    /// Visibility path only: point id + 1 (R32UI, attachment 4 of IdFBO, which also has
    /// the targets 0-2, Importance at 3 where present, and Depth).
    vtkOpenGLFramebufferObject* IdFBO = nullptr;
    vtkTextureObject* Ids = nullptr;
    /// Whether the last RasterizeGBuffer into it took the visibility path (Ids hold this frame's points).
    bool IdsValid = false;
    int Size[2] = { 0, 0 };
  };

  /// A render target: one texture (or several, for the VPL buffer) in one FBO.
  struct Target
  {
    vtkOpenGLFramebufferObject* FBO = nullptr;
    std::vector<vtkTextureObject*> Textures;
    vtkTextureObject* Depth = nullptr;
    int Size[2] = { 0, 0 };
  };

  /// Per-frame view data (vtkPointGIView.h).
  using View = vtkPointGIView;


  /// The light of this frame: one typed record (vtkPointGILightRecord.h).
  using Light = vtkPointGILightRecord;


  /**
   * The frame's settings, filled by vtkPointGIPass each frame from its own
   * (the settings table, vtkPointGISettings.h, whose defaults these start
   * at), plus what the frame derives (spacing, strides, the effective ISM
   * tile, the cache mode).
   */
  struct Settings
  {
    Settings(); ///< the table's defaults (vtkPointGISettings.h)
    double Exposure;
    int ToneMapping;
    int ShadowMapResolution; ///< a power of two with bounces
    double ShadowBias;
    bool Shadows;
    bool TwoSided;
    int Bounces;
    int NumberOfVPLs;
    int ISMResolution = 64; ///< the effective tile (vtkPointGIPass::GetEffectiveISMResolution)
    int Interleave;
    int PullPushIterations;
    double ISMBias;
    double GeometryClamp;
    bool Filter;
    bool Direct;
    bool IndirectVisibility;
    double MeanSpacing = 0.0;
    /// No point has specular albedo: shaders are built without the specular lobe.
    bool DiffuseOnly = false;
    /**
     * The ISM and redistribution stages use every LightSideStride-th point (a
     * stratified subset of the cloud, each point standing for that many times
     * its area); 1 = all points. See vtkPointGIPass::LightSidePointBudget.
     */
    int LightSideStride = 1;
    /**
     * The light G-buffer draws every LightGBufferStride-th point, radius times
     * sqrt(stride): ceil(points / (2 x ShadowMapResolution^2)), so at most two
     * points per texel
     * (1 when LightSidePointBudget is 0). See vtkPointGILightGBufferPass.
     */
    int LightGBufferStride = 1;
    /// The sky's depth maps (vtkPointGISkyPass) draw every SkyMapStride-th point, radius
    /// times sqrt(stride): at most two points per texel of a SkyMapResolution^2 map (and
    /// at least LightGBufferStride; 1 when LightSidePointBudget is 0).
    int SkyMapStride = 1;
    /**
     * Splats as point sprites (one vertex each; the fragment shader intersects
     * the pixel's ray with the disk) where their footprint fits the context's
     * point size, as quads (6 vertices) elsewhere. See RasterizeGBuffer.
     */
    bool PointSprites;
    /**
     * Clip splats at sharp edges with their points' clip planes
     * (vtkPointGIPass::ClipSplatsAtEdges; Shaders/pointgi_splat_clip.glsl),
     * in every splat path of both G-buffers, where the point buffer has them.
     */
    bool ClipSplats;
    /**
     * Per-point indirect-light cache (Shaders/pointgi_indirect_cache.glsl):
     * 0 off; 1 the merge-filter stores every pixel's filtered indirect light
     * at its point; 2 in addition the cache is read: the indirect-cache stage
     * marks the blocks with uncached points, indirect shading skips pixels no
     * uncached pixel's filter window holds, and the filter takes the cached
     * value where there is one. Set by the frame graph's indirect-cache-validity node (vtkPointGIPass::BuildFrameGraph).
     */
    int IndirectCacheMode = 0;
    /**
     * The sky is on (vtkPointGISkyPass): each point's sky irradiance is in the
     * sky buffer, the camera G-buffer carries it (target 3, GBuffer::Sky) and
     * direct lighting adds it. SkySamples: its directions and weights
     * (vtkPointGISkyModel); SkyColor multiplies the weights; SkyMapResolution:
     * each direction's depth map.
     */
    bool Sky = false;
    /**
     * Progressive still frames (vtkPointGIPass::ProgressiveFrames): the frame's
     * sample s, 0 for a single frame and the first of an accumulation. Frame s
     * takes the Halton points s N + 1 .. (s + 1) N for its VPLs
     * (vtkPointGIVPLSeedingPass; the sky's VPLs a shifted stratum), another
     * point-to-ISM assignment (vtkPointGIISMPass), another redistribution hash
     * (vtkPointGIRedistributionPass), another interleave pattern
     * (Shaders/pointgi_indirect_fs.glsl) and a sub-pixel offset of the camera
     * (Jitter, in pixels, applied to Camera.WorldToClip by vtkPointGIPass).
     */
    int SampleIndex = 0;
    double Jitter[2] = { 0.0, 0.0 };
    /**
     * The camera G-buffer draws every CameraStride-th point, radius times
     * sqrt(stride) (interactive renders: vtkPointGIPass::InteractivePointBudget);
     * 1 = all points.
     */
    int CameraStride = 1;
    /**
     * Interactive renders of a COPC cloud: the camera G-buffer draws the CameraLOD
     * points of the view's level of detail (vtkPointGILevelOfDetail, SetCameraLOD)
     * instead; 0 = not.
     */
    vtkIdType CameraLOD = 0;
    std::vector<vtkPointGISkyModel::Sample> SkySamples;
    double SkyColor[3] = { 1.0, 1.0, 1.0 };
    int SkyMapResolution = 256;
  };

  //@{
  /// Frame state filled by vtkPointGIPass before the stages run.
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkPointGIPointBuffer* Points = nullptr;
  View Camera;
  GBuffer SkyGBuffer; ///< one sky direction's depth map at a time (vtkPointGISkyPass)
  std::vector<Light> Lights;          ///< see SetLights
  std::vector<GBuffer> LightGBuffers; ///< the views' G-buffers; the selected one's is in LightGBuffer
  int SelectedLight = 0;
  /**
   * The sky's light as a source of the first VPL set (vtkPointGISkyPass fills
   * it, vtkPointGIVPLSeedingPass draws from it): the candidate points (the
   * light-side subset), each one's sampling weight lum(E_sky) a reflectivity,
   * the luminance flux [W] the sky delivers to the points (sum of
   * lum(E_sky) a), and its share of the last seeded set.
   */
  struct SkyEmitterSet
  {
    std::vector<uint32_t> Ids; ///< point indices (the buffer holds fewer than 2^32 points)
    std::vector<float> Weights; ///< each candidate's sampling weight
    /// The weights' running sum (double) at the end of each block of BlockSize candidates.
    std::vector<double> BlockSums;
    static constexpr size_t BlockSize = 64;
    /// Appends a candidate (weight > 0).
    void Add(uint32_t id, double weight);
    /// The sum of every weight.
    double Total() const { return this->BlockSums.empty() ? 0.0 : this->BlockSums.back(); }
    /**
     * The candidate k where the running sum first reaches u (0 <= u <= Total()):
     * the block by binary search on BlockSums, then a walk through its weights in
     * double; its weight in *weight.
     */
    size_t Find(double u, double* weight) const;
    /// Every point's white-sky irradiance (as SSBO 8; times Settings::SkyColor), kept from the read-back that built the CDF.
    std::vector<float> Irradiance;
    double Flux = 0.0;
    int Stride = 1;
    double SeededFlux = 0.0; ///< luminance flux the sky's VPLs of the last first set carry
    int SeededVPLs = 0;
  };
  SkyEmitterSet SkyEmitters;
  Light LightSource; ///< the selected light view (vtkPointGILightRecord), with LightGBuffer its G-buffer

  //@{
  /**
   * The frame's light views, in order (one for a spot or the sun, six per
   * point light). LightSource and LightGBuffer hold the selected one; the
   * others' G-buffers wait in LightGBuffers. SetLights replaces the list
   * (selecting view 0); SelectLight(k) swaps view k in, so every stage that
   * reads LightSource and LightGBuffer works on it unchanged.
   */
  void SetLights(const std::vector<Light>& lights);

  /**
   * What the indirect cache multiplies the radiance by before it stores it
   * (Shaders/pointgi_indirect_cache.glsl): one over the lights' irradiance
   * scale, the sum over the light views of the largest intensity component (a
   * sun's W/m^2; a spot's or point light's W/sr over the cloud's squared
   * diagonal) and, with the sky, its colour's largest; 1 without light.
   * Proportional to the lights and unchanged when the scene and its
   * intensities scale together, so the cache's fixed range and rounding follow
   * the light: the picture stays linear in the intensities.
   */
  double GetIndirectCacheScale() const;

  /**
   * The interactive level of detail's list (vtkPointGILevelOfDetail::Selection::List):
   * uploaded for the camera G-buffer, which draws through it while
   * Settings::CameraLOD is its length.
   */
  void SetCameraLOD(const std::vector<uint32_t>& list);
  /// The point buffer's bindings (vtkPointGIPointBuffer::Bind) and, while a camera G-buffer
  /// draws through it, the level of detail's list at binding 10.
  void BindPoints();
  void SelectLight(int k);
  int GetNumberOfLights() const { return static_cast<int>(this->Lights.size()); }
  /// Whether light view k's G-buffer exists (it may be parked in LightGBuffers).
  bool HasLightGBuffer(int k) const
  {
    return k == this->SelectedLight ? this->LightGBuffer.FBO != nullptr
      : (k >= 0 && k < static_cast<int>(this->LightGBuffers.size()) &&
          this->LightGBuffers[static_cast<size_t>(k)].FBO != nullptr);
  }
  const Light& GetLight(int k) const { return this->Lights[static_cast<size_t>(k)]; }
  /// Luminance flux [W] each light view's VPLs of the last first set carry (vtkPointGIVPLSeedingPass).
  std::vector<double> SeededLightFlux;
  /// A range of VPL slots: texels First .. First + Count - 1 of every set (and their ISM tiles).
  struct SlotRange
  {
    int First = 0;
    int Count = 0;
  };
  /**
   * The budget split of the last first set (vtkPointGIVPLSeedingPass::PlanRanges):
   * one range per light view, then the sky's. Slot j's chain (its ISM tile, its
   * successor in the redistribution) depends only on slot j's VPL in the
   * previous-VPL-only chain, so one range can be made anew alone.
   */
  std::vector<SlotRange> SlotRanges;
  /**
   * The invocations a light-side stage draws for the points of `range` among `points`
   * dealt to `n` slots (Count 0: every point): Count x ceil(points / n), each mapped to
   * its point by pgiSlotRangePoint (Shaders/pointgi_point_buffer.glsl).
   */
  static vtkIdType SlotRangeInvocations(const SlotRange& range, vtkIdType points, int n)
  {
    return range.Count <= 0
      ? points
      : static_cast<vtkIdType>(range.Count) * ((points + n - 1) / (n > 0 ? n : 1));
  }
  /**
   * A partial light-side update (vtkPointGIPass::RunLightSide): the stages start
   * from kept outputs and make only the slots of Ranges (their VPLs, their ISM
   * tiles) anew; the other slots are the kept ones. Inactive: the whole set.
   */
  struct PartialUpdate
  {
    bool Active = false;
    std::vector<SlotRange> Ranges;
    std::vector<bool> Views; ///< seeding: which light views' ranges are seeded anew
    bool Sky = false;        ///< seeding: whether the sky's range is
    Target* BaseVPLs = nullptr; ///< the kept set this stage's output starts from
    Target* BaseISM = nullptr;  ///< the kept (filled) ISM atlas the ISM stage starts from
  };
  PartialUpdate Partial;
  //@}
  /// The frame's settings, read-only for the stages (the root pass fills them).
  const Settings& GetFrame() const { return this->Frame; }
  int ViewportOrigin[2] = { 0, 0 };
  int ViewportSize[2] = { 0, 0 };
  //@}

  //@{
  /// Named textures and framebuffers (see the table above).
  GBuffer CameraGBuffer;
  GBuffer LightGBuffer;
  vtkOpenGLFramebufferObject* RadianceFBO = nullptr;
  vtkTextureObject* Radiance = nullptr;
  /**
   * Progressive still frames (vtkPointGIAccumulatePass): the running mean of
   * the frames so far, ping-pong (Accumulation[AccumulationCurrent] is the
   * newest). Texture 0: rgb the mean radiance with uncovered pixels as 0
   * (so edges average their coverage: anti-aliasing), a the covered
   * fraction of the frames; texture 1: r the nearest depth any frame had
   * there. ComposeAccumulated: compose, the automatic exposure and
   * ReadHDRImage read the mean instead of Radiance.
   */
  Target Accumulation[2];
  int AccumulationCurrent = 0;
  int AccumulatedFrames = 0;
  bool ComposeAccumulated = false;
  /**
   * The current VPL set, NumberOfVPLTextures attachments: 0 position (a: 1
   * valid), 1 normal (a: ks), 2 albedo (a: shininess), 3 flux from the
   * previous VPL or, for the first set, from its light view or the sky [W] (a: the probability
   * the set's sampler gave it), 4 unit direction that flux came from, 5 flux
   * reaching it directly from the light [W] (a: luminance flux of the newest
   * order of reflection it carries), 6 unit direction to the light.
   */
  Target VPLs;
  Target NextVPLs;             ///< the set the redistribution stage writes
  /// Diffuse frames: the shading set packed into N x 2 texels (Shaders/pointgi_vpl_pack_fs.glsl).
  Target PackedVPLs;
  /**
   * The light side's outputs ("vpl-sets", "ism-atlases"; vtkPointGIPass::RunLightSide):
   * for every VPL set that shades the camera, a copy of the set and of its
   * shading ISM. The shading node shades from them, so a frame whose light side
   * did not change runs none of the light G-buffer, seeding, ISM, pull-push and
   * redistribution stages. (Not kept past CacheBudget, and not for progressive
   * frames s > 0: those sets are shaded as they are made.)
   */
  std::vector<Target> CachedVPLs;
  /**
   * How an ISM atlas holds its maps: one tile per VPL, TilesPerRow per row,
   * TileResolution texels a side, and the pull-push levels that filled it.
   * The atlas's own descriptor, kept with it and with every cached copy, so a
   * shading pass reads any atlas with its layout (never with the settings).
   */
  struct ISMAtlasLayout
  {
    int TilesPerRow = 1;
    int TileResolution = 8;
    int FilledLevels = 0;
  };
  /// An ISM atlas with its layout (the light-side cache keeps these).
  struct ISMAtlas
  {
    Target Atlas;
    ISMAtlasLayout Layout;
  };
  std::vector<ISMAtlas> CachedISMs;
  /// A kept set's turn: the set and ISM the indirect shading reads instead of VPLs / GetShadingISM().
  Target* ShadingVPLs = nullptr;
  const ISMAtlas* ShadingISMOverride = nullptr;
  Target RedistributionWeights;
  Target RedistributionChoice;
  static constexpr int NumberOfVPLTextures = 7;
  std::vector<Target> ISMLevels; ///< level 0 has the depth attachment
  std::vector<Target> ISMFilled; ///< filled levels; [0] is what shading reads
  Target Indirect;
  /// The layout of ISMLevels[0] / ISMFilled (the ISM stage writes the tiles, pull-push the levels).
  ISMAtlasLayout ISMLayout;
  /// Block mask of the indirect-light cache (R32F, ceil(W / S) x ceil(H / S)).
  Target IndirectNeed;
  /// With the indirect-light cache: the merge-filter's output (a = 1: complete window).
  Target FilteredIndirect;
  /**
   * Distributed rendering: this frame's camera G-buffer position and normal composited
   * across the ranks (vtkPointGIDepthComposite), which the merge-filter read and the
   * indirect cache's spread reads; nullptr when the filter ran on this rank's own image.
   * Set by vtkPointGIFilterPass each frame; owned by it.
   */
  vtkTextureObject* CompositedPosition = nullptr;
  vtkTextureObject* CompositedNormal = nullptr;
  vtkTextureObject* CompositedDepth = nullptr; ///< the nearest depth over the ranks (the exposure counts this rank's nearest pixels)
  //@}

  //@{
  /**
   * The per-point indirect-light cache: one uint per point (SSBO binding 6;
   * the filtered indirect radiance in the shared-exponent RGB9E5 format, 0
   * where none is stored: Shaders/pointgi_indirect_cache.glsl). EnsureIndirectCache
   * (re)allocates it for `points` points, cleared; ClearIndirectCache zeroes
   * it; BindIndirectCache binds it. Released with the other resources.
   */
  void EnsureIndirectCache(vtkIdType points);
  void ClearIndirectCache();
  void BindIndirectCache();
  //@}

  //@{
  /**
   * Each point's sky irradiance: one float per point (SSBO binding 8, W/m^2
   * under a white sky: the sky has one colour, Settings::SkyColor, which its
   * readers multiply in), written by vtkPointGISkyPass, read by the camera
   * G-buffer's splats (Shaders/pointgi_point_buffer.glsl, pgiSkyAt). EnsureSkyBuffer
   * (re)allocates it for `points` points and clears it; BindSkyBuffer binds it
   * (a one-element zero buffer before the first EnsureSkyBuffer).
   */
  void EnsureSkyBuffer(vtkIdType points);
  void BindSkyBuffer();
  /// Whether the sky buffer exists for `points` points (its values kept).
  bool HasSkyBuffer(vtkIdType points) const;
  /// Read `count` floats of the sky buffer from element `first` (false when it is smaller).
  bool ReadSkyBuffer(vtkIdType first, vtkIdType count, float* irradiance);
  /**
   * Progressive still frames s > 0 sample the sky with their own directions
   * (vtkPointGISkyModel::MakeSamples): SelectSkyScratch(true) swaps in a second
   * sky buffer and SkyEmitters set, so that frame 0's sky stays for the frames
   * after the mean (a camera move keeps it); false swaps frame 0's back.
   */
  void SelectSkyScratch(bool scratch);
  //@}

  /**
   * Bytes of the per-point buffers the stages allocated (the indirect-light
   * cache and the sky irradiance, 16 per point each where in use, the large-
   * splat list, 4 per point), on the GPU, and of the CPU copy of the sky
   * irradiance (16 per point with the sky).
   */
  double GetPerPointGPUBytes() const;
  double GetPerPointHostBytes() const;

  /**
   * Create or resize a target of `count` colour textures (internal format
   * `internalFormat`), optionally with a DEPTH32F attachment.
   */
  void EnsureTarget(Target& t, int width, int height, int count, unsigned int internalFormat,
    bool depth);
  void ReleaseTarget(Target& t, vtkWindow* win);

  /// Copy every texture of `src` into `dst` (created or resized to match; glCopyImageSubData).
  void CopyTarget(Target& src, Target& dst, unsigned int internalFormat);
  /// Copy one texture into a one-texture target `dst`.
  void CopyTexture(vtkTextureObject* src, Target& dst, unsigned int internalFormat);

  /// Bind a target's FBO for drawing into all its colour attachments, viewport = its size.
  void BindTarget(Target& t);

  /**
   * Create or resize a G-buffer's textures (no-op when nothing changed): with
   * `importance` the light G-buffer's mipmapped importance at attachment 3,
   * with `sky` (the camera G-buffer while the sky is on) GBuffer::Sky there.
   */
  void EnsureGBuffer(GBuffer& g, int width, int height, bool importance = false, bool sky = false);

  /// Create or resize the radiance target.
  void EnsureRadiance(int width, int height);

  /**
   * Compile (once, cached by the context's shader cache) and bind a program
   * made of "#version 450", Shaders/pointgi_formulas.glsl and the given stage
   * sources (with PGI_DIFFUSE_ONLY defined when Frame.DiffuseOnly: the
   * specular lobe compiles to 0, the skip of issue 8). Returns nullptr (and reports the compiler log) on failure.
   */
  vtkShaderProgram* ReadyProgram(const char* vertexSource, const char* fragmentSource,
    const char* library = nullptr, const char* fragmentLibrary = nullptr);

  /**
   * Compile (once, cached here by source) and bind a compute program made of
   * the same header as ReadyProgram and `computeSource`. VTK 9.2's shader
   * cache has no compute stage, so this is a raw GL program: it releases the
   * cache's current program first (the cache would otherwise skip re-binding
   * it). Returns 0 (and reports the compiler log) on failure.
   */
  unsigned int ReadyComputeProgram(const char* computeSource, const char* library = nullptr);

  /**
   * Bind the shadow map and set the uniforms of pgiShadowVisibility
   * (Shaders/pointgi_visibility.glsl); returns the texture to Deactivate().
   */
  vtkTextureObject* SetShadowUniforms(vtkShaderProgram* program);

  /**
   * Bind the shading ISM atlas and set the uniforms of pgiISMVisibility;
   * returns the texture to Deactivate() (nullptr: no ISM yet).
   */
  vtkTextureObject* SetISMUniforms(vtkShaderProgram* program);

  /// Set the uniforms of a view (uWorldToClip, uEye, uViewDir, uOrtho).
  static void SetViewUniforms(vtkShaderProgram* program, const View& view);

  /// Draw all points as splats (6 vertices each) with the bound program; `count` >= 0:
  /// that many (the first of the program's point list, uOwnList).
  void DrawSplats(int stride = 1, vtkIdType count = -1);

  /// Number of G-buffer rasterizations that used point sprites (for tests).
  int SpritePasses = 0;

  /**
   * Clear a G-buffer and rasterize all points into it as splats seen from
   * `view` (depthMode 0: view-axis depth, 1: distance to the eye; twoSided: flip
   * back-facing splats instead of culling them). Shared by the
   * camera and light G-buffer stages.
   *
   * With `sprites` (and Frame.PointSprites), the splats whose footprint is at
   * most 16 pixels (pgiSplatPixelSize) are drawn as point sprites: one vertex
   * each, the fragment shader intersecting the pixel's ray with the disk for
   * the position, normal and depth written to the targets; the depth test uses
   * the splat centre's depth (no gl_FragDepth, which would disable early depth
   * testing), so where two surfaces cross within a splat radius the nearer
   * centre wins. The larger splats go to a list that a second pass draws as
   * quads (indirect draw). Measured on llvmpipe, 1M points at 1280 x 720: the
   * camera G-buffer 405 ms instead of 636. The light G-buffer uses sprites only
   * through the visibility path below (its direct sprites were slower than
   * quads: 634 against 457 ms).
   *
   * Camera G-buffer paths (env POINTGI_GBUFFER=direct|visibility; default
   * visibility). "direct": the sprites' fragment shader
   * (Shaders/pointgi_gbuffer_fs.glsl) does the ray-disk test and writes the
   * three targets for every covered sprite fragment, overdraw included.
   * "visibility" (a visibility buffer): the
   * sprites write only their point id + 1 (GBuffer::Ids, R32UI, attachment 4
   * of GBuffer::IdFBO, which shares the targets and Depth; targets 0-3 not
   * drawn), their coverage tested in Shaders/pointgi_visbuf_fs.glsl against the
   * exact conic of the disk's projection that the vertex shader computes (5
   * floats + the centre, flat; no albedo fetch); the large-splat quads then
   * write the targets as in "direct" plus their id with bit 31 set; a
   * full-screen resolve (Shaders/pointgi_visbuf_resolve_fs.glsl) writes, for
   * the pixels a sprite won, the targets from the point buffer (ray-plane
   * intersection once per pixel, the same normal rules, depth and empty = 0).
   * Every path writes the targets through one function, pgiWriteGBuffer
   * (Shaders/pointgi_gbuffer_outputs.glsl: albedo, normal, position + depth,
   * the light's importance with its flipped rule).
   * Depth test and depth attachment are those of "direct". Same image up to
   * edge pixels: HDR output at 1280 x 720, Cornell, --bounces 0: 100k points
   * bit-identical; 1M points 48 of 921,600 pixels differ (6 by more than
   * 1e-3: sprite-edge pixels where rounding picks the other splat; relative
   * RMSE 8.2e-3, all from those 6). Measured on llvmpipe (2 cores), camera-only
   * frames (--bounces 0 --frames 6 --orbit 1), 4 alternating runs each,
   * medians, camera G-buffer GPU ms / frame ms:
   *
   * | points | direct    | visibility | speed-up (G-buffer) |
   * |--------|-----------|------------|---------------------|
   * | 100k   | 148 / 202 | 124 / 174  | 16%                 |
   * | 1M     | 433 / 485 | 230 / 283  | 47%                 |
   *
   * Light G-buffer (vtkPointGILightGBufferPass; env
   * POINTGI_LIGHT_GBUFFER=quads|auto|visibility, default auto: the
   * visibility path where the drawn points are at least 0.15 per shadow-map
   * texel, quads below): the same visibility path, twoSided (the resolve flags
   * flipped normals, which receive no importance), depthMode 1, and the
   * importance target written by the large-splat quads (attachment 3 of IdFBO)
   * and the resolve (4 targets), then mipmapped as on the quad path. One
   * difference from the camera: the sprites' depth is the centre's reversed
   * depth near / w0 (PGI_REVERSED_DEPTH, tested with GL_GREATER; the
   * large-splat quads write the reversed depth of their plane at each texel),
   * for float precision at every scale, which keeps early depth testing (the
   * measurements are in vtkPointGILightGBufferPass.h).
   *
   * With `stride` s > 1 only every s-th point is drawn, its radius times
   * sqrt(s) so that the subset covers the same area (the light G-buffer on
   * the light-side subset, Settings::LightSideStride); the camera G-buffer
   * always draws every point.
   *
   * `ownPoints`: distributed, only this rank's own points (through the point
   * buffer's own-point list, vtkPointGIPointBuffer::HasOwnPointList): the camera
   * G-buffer; the light views draw every point.
   */
  void RasterizeGBuffer(GBuffer& g, const View& view, int depthMode, bool twoSided,
    const Light* importanceOf = nullptr, bool sprites = false, int stride = 1,
    bool ownPoints = false);

  /// The ISM atlas the indirect stage reads (filled level 0, or the raw one).
  vtkTextureObject* GetShadingISM();

  /// A named resource as a texture ("camera-position", "vpl-flux", "ism", ...; nullptr if none).
  vtkTextureObject* GetNamedTexture(const std::string& name);

  /// Draw all points as GL_POINTS (one vertex each) with the bound program.
  void DrawPoints(vtkIdType count = -1);

  /**
   * Make what the previous draws rendered visible to vertex shaders that
   * sample it (the ISM and redistribution stages read the VPL set and the
   * redistribution weights in their vertex shaders). The GL orders render-to-
   * texture before sampling; Mesa's llvmpipe does not for vertex-shader
   * sampling (measured: later bounces came out different run to run), so this
   * issues a texture-fetch memory barrier, which makes llvmpipe finish.
   */
  void VertexFetchBarrier();

  /// Draw one full-screen triangle with the bound program.
  void DrawFullScreen();

  //@{
  /// GPU timing of the stages (GL timer queries), active when CollectTimings is on.
  bool CollectTimings = false;
  void BeginStage(const char* name);
  void EndStage(const char* name);
  /// Collect the finished queries of this frame (blocks until they are ready).
  void GatherTimings();
  /// Stage name -> GPU milliseconds of the last gathered frame.
  std::map<std::string, double> StageTimes;
  /// Stage name -> number of times it ran since the resources were created.
  std::map<std::string, long> StageRuns;
  //@}

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkPointGIFrameResources();
  ~vtkPointGIFrameResources() override;

  void ReleaseGBuffer(GBuffer& g, vtkWindow* win);
  /// Create the visibility-buffer id target of a G-buffer (R32UI + its Depth) if missing.
  void EnsureIdTarget(GBuffer& g);

  struct Internals;
  std::unique_ptr<Internals> Impl;

  /// Written only by vtkPointGIPass, once per frame before the stages run.
  Settings Frame;
  friend class vtkPointGIPass;

private:
  vtkPointGIFrameResources(const vtkPointGIFrameResources&) = delete;
  void operator=(const vtkPointGIFrameResources&) = delete;
};

#endif
