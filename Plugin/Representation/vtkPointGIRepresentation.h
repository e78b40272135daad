/**
 * @class   vtkPointGIRepresentation
 * @brief   The "Point Cloud GI" representation: a point set lit by PointGI's
 *          global-illumination render pass inside a ParaView render view.
 *
 * A vtkGeometryRepresentation that shows its input as points (Representation
 * POINTS, so that ParaView's own mapper draws pickable points during hardware
 * selection) and marks its actor as a GI prop (vtkPointGIPass::MarkGIProp).
 *
 * While the representation is visible in a vtkPVRenderView it installs one
 * vtkPointGIPass in the view's renderer, between ParaView's vtkCameraPass and
 * its delegate (vtkPVDefaultPass):
 *
 *   renderer -> [vtkOpenGLFXAAPass ->] [vtkToneMappingPass / EDL ->]
 *     vtkCameraPass -> vtkPointGIPass -> vtkPVDefaultPass
 *
 * vtkPVSynchronizedRenderer::SetupPasses() rebuilds that chain whenever FXAA,
 * tone mapping or another image-processing pass is toggled, so the chain is
 * re-checked on every render (REQUEST_RENDER and the renderer's StartEvent).
 * When ParaView's own tone mapping (vtkToneMappingPass) is in the chain above
 * the camera pass, the GI pass writes linear radiance (ToneMapping NONE) so
 * that the image is tone-mapped once, by the view; otherwise GIToneMapping is
 * used. When the camera pass's delegate is not a vtkPVDefaultPass (for example
 * the view's SSAO, a value pass for "render view with values", or ray tracing)
 * the GI pass is not installed, a warning is printed once, and the points are
 * drawn as plain ParaView points.
 *
 * vtkPVDefaultPass renders every prop of the renderer whatever the render
 * state's prop list says, so the representation's actor (a vtkPVLODActor
 * subclass) draws nothing itself while the GI pass is active and no hardware
 * selection is running; during selection it draws as a normal point actor.
 *
 * Several GI representations in one render view share one pass: pass-level
 * settings (light, shadows, exposure, tone mapping) come from the most
 * recently shown GI representation in that view (the last one made visible or
 * added wins); per-representation settings (albedo array, radius array, splat
 * scale, solid colour) stay per representation. Each render view gets its own
 * pass. Hiding the representation (or switching its representation type away
 * from "Point Cloud GI") or removing it from the view restores the camera
 * pass's original delegate and releases the pass's graphics resources when it
 * was the last GI representation in that view.
 *
 * Level of detail is suppressed: the GI pass uploads the full point set once
 * and re-uses it while the camera moves.
 *
 * Limitations: works in builtin sessions (pvpython, the GUI without a server,
 * pvbatch with one rank). Under IceT compositing (MPI, client-server with
 * several ranks) ParaView forwards its passes to vtkIceTSynchronizedRenderers
 * and the renderer's chain is not the one described above.
 */
#ifndef vtkPointGIRepresentation_h
#define vtkPointGIRepresentation_h

#include "PointGIParaViewRepresentationModule.h" // for export macro
#include "vtkGeometryRepresentation.h"

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkPointGIPass;
class vtkRenderer;

class POINTGIPARAVIEWREPRESENTATION_EXPORT vtkPointGIRepresentation
  : public vtkGeometryRepresentation
{
public:
  static vtkPointGIRepresentation* New();
  vtkTypeMacro(vtkPointGIRepresentation, vtkGeometryRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /// Showing installs the GI pass in the view, hiding removes it.
  void SetVisibility(bool val) override;

  //@{
  /**
   * Always POINTS, whatever is asked: the GI pass draws the points as lit
   * splats, and during hardware selection ParaView's mapper draws them as
   * plain, pickable points.
   */
  void SetRepresentation(int) override;
  void SetRepresentation(const char*) override;
  //@}

  /// Level of detail stays off for GI points (see class documentation).
  void SetSuppressLOD(bool) override;

  //@{
  /**
   * Spot light placement: 0 explicit (GILightPosition, GILightFocalPoint,
   * GILightCutoffAngle, GILightBeamAngle, GILightIntensity in W/sr), 1
   * automatic (default: above the points' bounds along the view-up, aimed at
   * their centre; GILightIntensity is then the irradiance in W/m^2 at the aim
   * point), 2 follow the view's first switched-on positional light with a cone
   * angle below 90 degrees (GILightIntensity multiplies its intensity), 3 the
   * sun (GISunAzimuth, GISunElevation or GISunDirection, GISunIrradiance,
   * GISunColor).
   */
  void SetGILightMode(int mode);
  vtkGetMacro(GILightMode, int);
  //@}

  //@{
  /// Explicit mode: spot position and aim point, world coordinates. Defaults (0,0,1), (0,0,0).
  void SetGILightPosition(double x, double y, double z);
  vtkGetVector3Macro(GILightPosition, double);
  void SetGILightFocalPoint(double x, double y, double z);
  vtkGetVector3Macro(GILightFocalPoint, double);
  //@}

  //@{
  /// Spot cutoff and beam half-angles in degrees. Defaults 45 and 35.
  void SetGILightCutoffAngle(double deg);
  vtkGetMacro(GILightCutoffAngle, double);
  void SetGILightBeamAngle(double deg);
  vtkGetMacro(GILightBeamAngle, double);
  //@}

  //@{
  /// Light intensity (W/sr explicit, W/m^2 automatic, factor follow). Default pi.
  void SetGILightIntensity(double v);
  vtkGetMacro(GILightIntensity, double);
  //@}

  //@{
  /// Linear RGB light colour. Default (1,1,1).
  void SetGILightColor(double r, double g, double b);
  vtkGetVector3Macro(GILightColor, double);
  //@}

  //@{
  /**
   * The sun (light mode 3): azimuth (degrees clockwise from north, +y on the
   * ground) and elevation (degrees above the ground plane normal to
   * GIUpDirection), defaults 135 and 45; or GISunDirection, the direction
   * towards the sun in world coordinates, unless (0,0,0) (the default). Its
   * direct normal irradiance in W/m^2 (default pi) and linear RGB colour
   * (default (1,1,1)). See vtkPointGIPass::SetSunAzimuth.
   */
  void SetGISunAzimuth(double deg);
  vtkGetMacro(GISunAzimuth, double);
  void SetGISunElevation(double deg);
  vtkGetMacro(GISunElevation, double);
  /// The sun's angular diameter in degrees (default 0.53; 0: hard shadows). See vtkPointGIPass.
  void SetGISunAngularDiameter(double deg);
  vtkGetMacro(GISunAngularDiameter, double);
  void SetGISunIrradiance(double v);
  vtkGetMacro(GISunIrradiance, double);
  void SetGISunDirection(double x, double y, double z);
  vtkGetVector3Macro(GISunDirection, double);
  void SetGISunColor(double r, double g, double b);
  vtkGetVector3Macro(GISunColor, double);
  //@}

  //@{
  /**
   * The sun's position from a local date and time with its UTC offset,
   * "YYYY-MM-DDTHH:MM[:SS]+HH:MM", at GILatitude and GILongitude (degrees,
   * north and east positive; defaults 0); replaces GISunAzimuth and
   * GISunElevation when not empty (the default). See vtkPointGIPass::SetSunDate.
   */
  void SetGISunDate(const char* isoDateTime);
  const char* GetGISunDate() { return this->GISunDate.c_str(); }
  void SetGILatitude(double deg);
  vtkGetMacro(GILatitude, double);
  void SetGILongitude(double deg);
  vtkGetMacro(GILongitude, double);
  /// Take the place from the data's CRS (LAS/LAZ) where it has one. Default on.
  void SetGILocationFromCRS(int on);
  vtkGetMacro(GILocationFromCRS, int);
  //@}

  //@{
  /**
   * The sky (light mode 3, "Sun and sky"): its diffuse horizontal irradiance
   * in W/m^2 (default 0.8; 0 turns the sky off), luminance model (0 uniform,
   * 1 CIE overcast, 2 CIE clear, the default), sampled directions (default
   * 64), their depth maps' resolution (default 256) and linear RGB colour
   * (default (1,1,1)). See vtkPointGISkyPass.
   */
  void SetGISkyIrradiance(double v);
  vtkGetMacro(GISkyIrradiance, double);
  void SetGISkyModel(int model);
  vtkGetMacro(GISkyModel, int);
  void SetGISkySamples(int n);
  vtkGetMacro(GISkySamples, int);
  void SetGISkyMapResolution(int n);
  vtkGetMacro(GISkyMapResolution, int);
  void SetGISkyColor(double r, double g, double b);
  vtkGetVector3Macro(GISkyColor, double);
  //@}

  //@{
  /**
   * Light mode 4, "Point lights": one isotropic point light at
   * GIPointLightPosition (world, default (0,0,0)) of GIPointLightIntensity W/sr
   * (default 1; negative refused) times GIPointLightColor (default (1,1,1)).
   * See vtkPointGIPass::AddPointLight.
   */
  void SetGIPointLightPosition(double x, double y, double z);
  vtkGetVector3Macro(GIPointLightPosition, double);
  void SetGIPointLightIntensity(double v);
  vtkGetMacro(GIPointLightIntensity, double);
  void SetGIPointLightColor(double r, double g, double b);
  vtkGetVector3Macro(GIPointLightColor, double);
  //@}

  //@{
  /// The data's up direction, world coordinates; (0,0,0), the default, is automatic (the camera's view-up).
  void SetGIUpDirection(double x, double y, double z);
  vtkGetVector3Macro(GIUpDirection, double);
  //@}

  //@{
  /// Shadows from the spot's shadow map. Default on.
  void SetGIShadows(int on);
  vtkGetMacro(GIShadows, int);
  //@}

  //@{
  /// Shadow-map resolution in texels, [64, 8192]. Default 1024.
  void SetGIShadowMapResolution(int res);
  vtkGetMacro(GIShadowMapResolution, int);
  //@}

  //@{
  /// Shadow bias in shadow-map texels (slope-scaled). Default 1.5.
  void SetGIShadowBias(double bias);
  vtkGetMacro(GIShadowBias, double);
  //@}

  //@{
  /// Indirect bounces, 0-8: 0 is direct light only; K adds light reflected up to K times, through K sets of virtual point lights. Default 3 (the 4th bounce adds about 3% to the Cornell box's image). Each bounce adds an imperfect-shadow-map and a redistribution stage (see the README's bounce table for the cost).
  void SetGIBounces(int v);
  vtkGetMacro(GIBounces, int);
  //@}

  //@{
  /// Adaptive bounces: stop when the next bounce would carry less than this fraction of the first bounce's flux, 0-1. Default 0.01; 0 always runs all Bounces. Saves the stages of bounces that would add nothing visible.
  void SetGIBounceThreshold(double v);
  vtkGetMacro(GIBounceThreshold, double);
  //@}

  //@{
  /// On (default): VPLs pass on only the light of their previous VPL (Knecht's chain; every bounce shades the image, one shading pass per bounce; within about 2% per bounce on the sphere furnace). Off: they pass on that plus the spot's direct light (the paper's figure 3; two shading passes whatever the bounce count, cheaper from 3 bounces on, noisier per bounce). Both converge to the same image.
  void SetGIPreviousVPLOnly(int v);
  vtkGetMacro(GIPreviousVPLOnly, int);
  //@}

  //@{
  /// On (default): on a diffuse scene each point keeps its filtered indirect light while only the camera moves, so orbiting shades only the pixels of points not seen before (Cornell, 1M points: indirect shading 56 instead of 173 ms per camera-only frame); every pixel of a splat shows its point's light, the same view gives the same image, and the error against a path-traced reference is unchanged. Off: every pixel's indirect light is filtered per pixel every frame. Scenes with specular points never use it.
  void SetGICacheIndirectLight(int v);
  vtkGetMacro(GICacheIndirectLight, int);
  //@}

  //@{
  /// On (default): the camera G-buffer is kept across frames and redrawn only when the camera, the view size, the points or their arrays, or the splat settings change, so moving or dimming the light with the camera standing skips it (Cornell, 1M points: 370-400 ms less per light-change frame); a render in which nothing the shading reads changed (exposure, tone mapping, other representations, a screenshot of the same view) only re-composes the kept image. The image is the same either way. Off: every frame redraws and re-shades.
  void SetGICacheCameraGBuffer(int v);
  vtkGetMacro(GICacheCameraGBuffer, int);
  //@}

  //@{
  /// On (default): each point's splat is cut by the planes of up to two other surfaces that meet its own at a sharp edge (vtkPointGIPass::ClipSplatsAtEdges): straight silhouettes, no shadow scallops below lit edges. Off: whole disks. Pass-level: the most recently shown GI representation's setting applies.
  void SetGIClipSplatsAtEdges(int v);
  vtkGetMacro(GIClipSplatsAtEdges, int);
  //@}

  //@{
  /// Progressive still frames, 1-1024 (vtkPointGIPass::ProgressiveFrames). Default 1. Above 1, while nothing changes each still render adds a frame with new VPLs, interleave pattern and sub-pixel offset to a running mean, which the view shows: the image converges and edges are anti-aliased. The ParaView client renders again after each still render until the mean is complete (the plugin's progressive-rendering behaviour); pvpython scripts call Render() again while GIAccumulationPending is 1. Pass-level.
  void SetGIProgressiveFrames(int v);
  vtkGetMacro(GIProgressiveFrames, int);
  /// Interactive renders (mouse drags): the camera G-buffer draws a stratified subset of at most this many points, 0-1e9 (vtkPointGIPass::InteractivePointBudget). Default 1,000,000; 0: every point. Pass-level.
  void SetGIInteractivePointBudget(int v);
  vtkGetMacro(GIInteractivePointBudget, int);
  /// Clouds of more points get a first picture fast, refined over still renders (pvbatch: always 0).
  void SetGIRefinePoints(int v);
  vtkGetMacro(GIRefinePoints, int);
  /// Diagnostics: [frames in the mean the view shows, 1 while another still render would refine the picture (a progressive frame, a large cloud's sky batch), 2 while that waits for background work (a large cloud's clip planes): render a little later, the pass's RefinePoints (0 in pvbatch: everything in the first frame)] (property GIAccumulation).
  int* GetGIAccumulation() VTK_SIZEHINT(3);
  //@}

  //@{
  /// Number of virtual point lights, 1-1024. Default 256. More VPLs: smoother indirect light and shadows; indirect shading cost grows linearly (divided by Interleave squared), the shadow-map stage cost does not.
  void SetGIVPLs(int v);
  vtkGetMacro(GIVPLs, int);
  //@}

  //@{
  /// Side of each VPL's imperfect shadow map in texels (a power of two), 0 or 8-512. Default 0, automatic: the VPLs share an atlas of ISM Atlas Resolution squared texels (64 at 256 VPLs, 128 at 64, 32 at 1024 with the default atlas), so the ISM stage costs about the same for any VPL count. A fixed value: sharper indirect shadows at higher values, the atlas ceil(sqrt(VPLs)) tiles wide (at most 8192 texels).
  void SetGIISMResolution(int v);
  vtkGetMacro(GIISMResolution, int);
  //@}

  //@{
  /// Side in texels of the ISM atlas the automatic ISM Resolution shares among the VPLs, 64-8192. Default 1024 (4 MiB). Larger: sharper indirect shadows, ISM stage cost grows with its area. Ignored when ISM Resolution is not 0.
  void SetGIISMAtlasResolution(int v);
  vtkGetMacro(GIISMAtlasResolution, int);
  //@}

  //@{
  /// Interleaved sampling: S x S sub-images, each shaded by 1/S^2 of the VPLs (1, 2, 4 or 8). Default 4: indirect shading costs 1/16 of S = 1; the geometry-aware filter merges the sub-images.
  void SetGIInterleave(int v);
  vtkGetMacro(GIInterleave, int);
  //@}

  //@{
  /// Pull-push iterations filling holes in the imperfect shadow maps, 0-8. Default 2 (the paper: 2-3 suffice). Cheap.
  void SetGIPullPush(int v);
  vtkGetMacro(GIPullPush, int);
  //@}

  //@{
  /// Imperfect-shadow-map depth bias, relative to the distance to the VPL (a slope-scaled part is added automatically). Default 0.03. Higher: less false indirect shadowing, thinner indirect shadows.
  void SetGIISMBias(double v);
  vtkGetMacro(GIISMBias, double);
  //@}

  //@{
  /// Geometry-term clamp: the VPL-receiver distance in 1/d^2 is at least this many mean point spacings (0 = none). Default 8 (measured on the Cornell box against the path-traced reference: lower error than 3, and no blotches from later-bounce VPLs in corners). Removes fireflies from VPLs next to receivers at the price of a little energy in corners.
  void SetGIGeometryClamp(double v);
  vtkGetMacro(GIGeometryClamp, double);
  //@}

  //@{
  /**
   * Quality preset (vtkPointGIPreset): 0 Custom (default), 1 Fast, 2 Balanced,
   * 3 Quality. While it is not Custom, the preset's values replace GIBounces,
   * GIVPLs, GIInterleave, GIISMResolution, GIPullPush and
   * GIShadowMapResolution on the pass (those properties keep their own values
   * and apply again when the preset goes back to Custom; the panel hides them
   * meanwhile). Other settings stay as set.
   */
  void SetGIPreset(int preset);
  vtkGetMacro(GIPreset, int);
  //@}

  //@{
  /// Geometry-aware filter merging the interleaved sub-images (respects depth and normal edges). Default on; off shows the interleave pattern.
  void SetGIFilter(int v);
  vtkGetMacro(GIFilter, int);
  //@}

  //@{
  /// Direct light in the image; off shows the indirect light alone. Default on.
  void SetGIDirect(int v);
  vtkGetMacro(GIDirect, int);
  //@}

  //@{
  /// Exposure: linear factor on radiance before tone mapping; 0 (default): automatic.
  void SetGIExposure(double e);
  vtkGetMacro(GIExposure, double);
  //@}

  //@{
  /**
   * Tone-mapping operator: 0 clamp, 1 Reinhard, 2 exponential, 3 ACES
   * (default). Ignored (linear output) while the view's own tone mapping is on.
   */
  void SetGIToneMapping(int op);
  vtkGetMacro(GIToneMapping, int);
  //@}

  //@{
  /**
   * Point array (3 components; float: linear RGB in [0,1], unsigned char:
   * sRGB) used as diffuse albedo. "Automatic" (default; also empty, "Solid
   * Color", "None"): an array named "albedo" where present, else the colours
   * ParaView shows when colouring by an array (through the colour map, opacity
   * ignored), else an unsigned char RGB(A) array, else the DiffuseColor.
   */
  void SetGIAlbedoArray(const char* name);
  const char* GetGIAlbedoArray() { return this->GIAlbedoArray.c_str(); }
  //@}

  //@{
  /**
   * Point array (1 component, scene units) giving each point's splat radius.
   * Empty or "None": radii from the local point spacing. Default "None".
   */
  void SetGIRadiusArray(const char* name);
  const char* GetGIRadiusArray() { return this->GIRadiusArray.c_str(); }
  //@}

  //@{
  /// Factor on every splat radius, (0, 100]. Default 1.
  void SetGISplatScale(double s);
  vtkGetMacro(GISplatScale, double);
  //@}

  /**
   * The GI pass installed for this representation's view, or nullptr when the
   * representation is hidden, not in a render view, or the view's pass chain
   * is not one the pass can be inserted into. For tests and diagnostics.
   */
  vtkPointGIPass* GetGIPass();

  /// Whether the GI pass is currently inserted in this representation's view.
  bool GetGIPassInstalled();

  /**
   * The settings a preset covers as the view's GI pass holds them now:
   * Bounces, NumberOfVPLs, Interleave, ISMResolution, PullPushIterations,
   * ShadowMapResolution (all 0 without a pass). For tests and diagnostics
   * (information-only property GIAppliedSettings).
   */
  int* GetGIAppliedSettings() VTK_SIZEHINT(6);

  /**
   * The view's GI pass after its last frame, for tests and diagnostics
   * (information-only property GIPassState): pass inserted in the view (0/1),
   * last frame ran the GI stages (0/1), the pass's CacheCameraGBuffer (0/1),
   * last frame reused the camera G-buffer (0/1), runs so far of the
   * "camera-gbuffer" and "light-gbuffer" stages, GI points drawn in the last
   * frame, the pass's TwoSided (0/1). All 0 without a pass.
   */
  int* GetGIPassState() VTK_SIZEHINT(8);

  /**
   * Distributed rendering as this rank's GI pass sees it (information-only property
   * GIDistributed): ranks sharing the light side (1: one process), this rank's own
   * points, points in the whole cloud, bytes received in the last gather, seconds of
   * the last build's collective steps, point-buffer builds so far.
   */
  double* GetGIDistributed() VTK_SIZEHINT(6);

  /**
   * Write the last GI frame's linear HDR radiance and view depth as portable float
   * maps, `prefix`.rank<r>.pfm (RGB) and `prefix`.rank<r>.depth.pfm (0: no GI
   * point), r the render rank (0 in one process). Every server rank writes its own
   * image (before compositing), so a test can composite them by depth and compare
   * the result with one process's (property GIWriteHDR; an empty prefix does
   * nothing, nor does a process whose last frame did not run GI, such as the
   * client of a remote-rendering session).
   */
  void WriteGIHDR(const char* prefix);

  /**
   * Benchmarks (Benchmarks/distributed.py): write this rank's view of the last GI
   * frame as JSON to `prefix`.rank<r>.json: ranks, own and whole points, the last
   * gather's bytes and seconds, builds, resident memory (VmRSS), the point buffer's
   * GPU bytes and the stage times (GICollectTimings on). Property GIWriteStats.
   */
  void WriteGIStats(const char* prefix);
  /// GPU stage timings (vtkPointGIPass::CollectTimings); property GICollectTimings.
  void SetGICollectTimings(int on);

  /**
   * The spot light the view's GI pass used in its last frame, after the light
   * mode (information-only property GILastLight): position (3), focal point
   * (3), cutoff and beam angles (degrees), intensity (W/sr). All 0 without a
   * pass.
   */
  double* GetGILastLight() VTK_SIZEHINT(9);

  /**
   * What the view's GI pass chose in its last frame (information-only
   * properties GILastFrame, GILastUpSource, GILastAutomaticLight, shown in the
   * Properties panel's advanced view): the exposure applied, 1 when it was
   * automatic, the up direction (3), the fraction of the ground plane the data
   * roof over; where the up direction came from ("setting", "field", "crs",
   * "normals", "shape", "default"); the automatic light ("sun and sky", "spot
   * under the ceiling", "spot at the camera"; empty in the other light modes).
   */
  double* GetGILastFrame() VTK_SIZEHINT(6);
  const char* GetGILastUpSource();
  const char* GetGILastAutomaticLight();

protected:
  vtkPointGIRepresentation();
  ~vtkPointGIRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /**
   * Before ParaView's geometry filter: every point set of the input (a
   * vtkPolyData without cells, as ParaView's PLY reader gives; an unstructured
   * grid from Clip, Threshold, Extract Selection, RedistributeDataSet or D3; a
   * structured grid; the blocks of a multiblock or partitioned dataset)
   * becomes a point cloud, all its points with one vertex cell each and its
   * point and field data (nothing the user gave is modified), so that every
   * point is drawn, picked and counted in the view's bounds. A point set
   * without normals gets them estimated (vtkPointGINormalEstimation: PCA of 16
   * neighbours, PCL where built with it, with ParaView's progress bar), oriented
   * by the data's up direction (vtkPointGISceneAnalysis), walls facing out of
   * an open scene or into an enclosed one, plus a per-point splat radius from
   * the local spacing ("radius"); a warning names what was estimated. Done
   * once per data change and cached.
   */
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  void Attach();
  void Detach();
  void UpdatePropKeys();
  void SettingsChanged();

  int GILightMode; // default: the settings table
  double GILightPosition[3]; // default: the settings table (PGI_VECTOR_SETTINGS)
  double GILightFocalPoint[3]; // default: the settings table
  double GILightCutoffAngle; // default: the settings table
  double GILightBeamAngle; // default: the settings table
  double GILightIntensity; // default: the settings table
  double GILightColor[3]; // default: the settings table
  double GISunAzimuth; // default: the settings table
  double GISunElevation; // default: the settings table
  double GISunAngularDiameter; // default: the settings table
  double GISunIrradiance; // default: the settings table
  double GISunDirection[3]; // default: the settings table
  double GISunColor[3]; // default: the settings table
  double GIUpDirection[3]; // default: the settings table
  double GILatitude; // default: the settings table
  double GISkyIrradiance; // default: the settings table
  int GISkyModel; // default: the settings table
  int GISkySamples; // default: the settings table
  int GISkyMapResolution; // default: the settings table
  double GISkyColor[3]; // default: the settings table
  double GILongitude; // default: the settings table
  int GILocationFromCRS; // default: the settings table
  std::string GISunDate;
  double GIPointLightPosition[3] = { 0.0, 0.0, 0.0 };
  double GIPointLightIntensity = 1.0;
  double GIPointLightColor[3] = { 1.0, 1.0, 1.0 };
  int GIShadows; // default: the settings table
  int GIPreset = 0; // vtkPointGIPreset::CUSTOM
  int GIShadowMapResolution; // default: the settings table
  double GIShadowBias; // default: the settings table
  int GIBounces; // default: the settings table
  double GIBounceThreshold; // default: the settings table
  int GIPreviousVPLOnly; // default: the settings table
  int GICacheIndirectLight; // default: the settings table
  int GICacheCameraGBuffer; // default: the settings table
  int GIClipSplatsAtEdges; // default: the settings table
  int GIProgressiveFrames; // default: the settings table
  int GIInteractivePointBudget; // default: the settings table
  int GIRefinePoints;           // default: the settings table
  int GIAccumulation[3] = { 0, 0, 0 };
  int GIVPLs; // default: the settings table
  int GIISMResolution; // default: the settings table
  int GIISMAtlasResolution; // default: the settings table
  int GIInterleave; // default: the settings table
  int GIPullPush; // default: the settings table
  double GIISMBias; // default: the settings table
  double GIGeometryClamp; // default: the settings table
  int GIFilter; // default: the settings table
  int GIDirect; // default: the settings table
  double GIExposure; // default: the settings table
  int GIToneMapping; // default: the settings table
  std::string GIAlbedoArray = "Automatic";
  std::string GIRadiusArray = "None";
  double GISplatScale = 1.0;

  vtkRenderer* AttachedRenderer = nullptr;
  // The point cloud made from the input (RequestData), and what it was made from.
  vtkSmartPointer<vtkDataObject> PointCloud;
  vtkDataObject* PointCloudSource = nullptr;
  vtkMTimeType PointCloudSourceMTime = 0;
  int GIAppliedSettings[6] = { 0, 0, 0, 0, 0, 0 };
  int GIPassState[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  double GILastLight[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  double GILastFrame[6] = { 0, 0, 0, 0, 0, 0 };
  double GIDistributed[6] = { 1, 0, 0, 0, 0, 0 };
  bool GICollectTimings = false;
  std::string GILastUpSource;
  std::string GILastAutomaticLight;

  friend struct vtkPointGIRepresentationRegistry;

private:
  vtkPointGIRepresentation(const vtkPointGIRepresentation&) = delete;
  void operator=(const vtkPointGIRepresentation&) = delete;
};

#endif
