/**
 * @class   vtkPointGIPass
 * @brief   Root of the PointGI render-pass chain: global illumination on point clouds.
 *
 * Set it on a vtkOpenGLRenderer (renderer->SetPass(giPass)) and mark the
 * actors whose points are to be lit with MarkGIProp(actor). Each frame:
 *
 *  1. the delegate pass (default: a vtkRenderStepsPass) renders every other
 *     3D prop as usual, clearing the framebuffer and drawing the background;
 *  2. the GI stages run on the marked props' points, drawn by their own
 *     shader programs from one vtkPointGIPointBuffer, as the nodes of a
 *     frame graph (vtkPointGIFrameGraph; the list is BuildFrameGraph()):
 *       sky -> camera G-buffer -> light G-buffer per light view (shadow map,
 *       importance) -> light side [VPL seeding -> per bounce k = 1..K:
 *       { imperfect shadow maps -> pull-push -> redistribution (the set for
 *       bounce k + 1) }] -> shading [indirect shading of every kept set ->
 *       direct lighting -> merge + filter] -> accumulate -> compose
 *       (exposure, tone mapping, depth composite); the light side's stages
 *       run with Bounces >= 1. Each stage declares what it reads and writes
 *       (vtkPointGIStagePass::Declare) and a node whose declared inputs and
 *       settings did not change keeps its outputs (the caches below);
 *  3. 2D props (vtkActor2D: text, scalar bars) are drawn last, on top.
 *
 * GI points are depth-composited with the delegate's props, never shaded by
 * VTK's lights. During hardware selection (picking), and when no GI prop is
 * visible, the pass only runs the delegate, with every prop, so selection sees
 * the points as the actor's own mapper draws them.
 *
 * Units: positions in scene units (treated as metres), spot light radiant
 * intensity in W/sr, linear radiance [W/(m^2 sr)] in the HDR target
 * (ReadHDRImage()); exposure and tone mapping apply only to the displayed image.
 *
 * Rendering settings: every setting below but the light's is one row of the
 * settings table, Rendering/vtkPointGISettings.h, which defines its default,
 * range and short documentation once (the CLI, the ParaView representation and
 * the cache keys read it too); the comments here say what a setting does and
 * costs. SetSetting/GetSetting reach any of them by name.
 *
 * Per-prop settings are information keys on the prop (GetPropertyKeys()):
 * ALBEDO_ARRAY (default "albedo"), RADIUS_ARRAY (default "radius"),
 * SPLAT_SCALE (default 1). The solid albedo of a prop without an albedo array
 * is its vtkProperty's diffuse colour; its specular albedo and shininess are the
 * property's Specular and SpecularPower.
 */
#ifndef vtkPointGIPass_h
#define vtkPointGIPass_h

#include "vtkOpenGLRenderPass.h"
#include "PointGIRenderingModule.h" // for export macro

#include <cstdint> // for std::uint64_t
#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

struct vtkPointGILightRecord;

class vtkInformationDoubleKey;
class vtkInformationIntegerKey;
class vtkInformationStringKey;
class vtkMultiProcessController;
class vtkPointGIFrameResources;
class vtkPointGIFrameGraph;
class vtkPointGIPointBuffer;
class vtkProp;
class vtkRenderer;

class POINTGIRENDERING_EXPORT vtkPointGIPass : public vtkOpenGLRenderPass
{
public:
  static vtkPointGIPass* New();
  vtkTypeMacro(vtkPointGIPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  //@{
  /**
   * The pass that renders the non-GI props. If none is set, a
   * vtkRenderStepsPass is created on first use.
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  //@}

  //@{
  /// Information keys marking a prop as a GI point cloud and carrying its settings.
  static vtkInformationIntegerKey* GI_PROP();
  static vtkInformationStringKey* ALBEDO_ARRAY();
  static vtkInformationStringKey* RADIUS_ARRAY();
  static vtkInformationDoubleKey* SPLAT_SCALE();
  /// Mark (or unmark) a prop as a GI point cloud.
  static void MarkGIProp(vtkProp* prop, bool gi = true);
  static bool IsGIProp(vtkProp* prop);
  //@}

  enum LightModes
  {
    LIGHT_EXPLICIT = 0,  ///< LightPosition, LightFocalPoint, angles and intensity as set
    LIGHT_AUTOMATIC = 1, ///< the light that fits the scene: sun and sky, or a spot (see SetLightMode)
    LIGHT_FOLLOW = 2,    ///< the renderer's first switched-on positional (spot) vtkLight
    LIGHT_SUN = 3,       ///< the sun (SunAzimuth, SunElevation or SunDirection) and the sky (SkyIrradiance)
    LIGHT_POINT = 4,     ///< the point lights added with AddPointLight
    LIGHT_FOLLOW_ALL = 5, ///< every switched-on vtkLight of the renderer
    LIGHT_AUTOMATIC_SPOT = 6 ///< a spot placed over the data (ComputeAutomaticLight)
  };

  //@{
  /**
   * Which light. LIGHT_AUTOMATIC (the default) picks the light that fits the
   * scene, once per data change (and per UpDirection change), from the data
   * (vtkPointGISceneAnalysis) and the camera of that first frame; it then
   * stays fixed in the world, so orbiting keeps the shadows and the light-side
   * cache:
   *  - open scenes (terrain, cities, building exteriors, single objects: the
   *    data do not roof over the ground plane) get the sun and the sky, as
   *    LIGHT_SUN with the sun's azimuth over the camera's shoulder (35 degrees
   *    to the right of the direction from the focal point to the camera,
   *    projected on the ground; for a camera looking straight down, from the
   *    top left of the picture, the cartographers' convention) at SunElevation,
   *    SunIrradiance and the sky's settings;
   *  - enclosed scenes (a room, an indoor scan: floor and a ceiling, facing
   *    down, over at least 60% of the ground plane) with the camera inside their bounds, or with
   *    normals facing inwards (a room scan seen from outside: the camera sees
   *    its inside through the back-facing walls): the spot under the ceiling
   *    of LIGHT_AUTOMATIC_SPOT's inside placement;
   *  - enclosed scenes with outward normals, or none, seen from outside (a
   *    closed shell): a spot at the camera (slightly above it along up) aimed at the
   *    focal point, its cone covering the view, with irradiance LightIntensity
   *    [W/m^2] at the focal point: it reaches what the camera sees.
   * GetLastAutomaticLight() tells which was chosen.
   * LIGHT_AUTOMATIC_SPOT: the spot sits above the centre of the GI points'
   * bounds (along the up direction, see SetUpDirection) at 1.5 x their
   * diagonal, aims at the centre and its cutoff covers the bounds; the
   * intensity is then LightIntensity x d^2, so LightIntensity is the irradiance
   * [W/m^2] at the aim point. With the camera inside the bounds (a room, an
   * indoor scan) the spot hangs under the top of the bounds instead, aimed at
   * the bottom's centre (ComputeAutomaticLight). LIGHT_EXPLICIT uses the
   * settings below as given.
   * LIGHT_FOLLOW takes position, focal point, cone angle (as the cutoff),
   * colour and intensity (times LightIntensity, in W/sr) from the renderer's
   * first switched-on positional light whose cone angle is below 90 degrees,
   * falling back to LIGHT_AUTOMATIC_SPOT when there is none.
   * LIGHT_SUN lights the scene with the sun, a directional light (see
   * SetSunAzimuth), whose shadow map is an orthographic view fitted to the GI
   * points' bounds. LIGHT_FOLLOW_ALL takes every switched-on light of the
   * renderer (ParaView's Light Inspector lights, the light kit, the headlight):
   * a positional light with a cone below 90 degrees becomes a spot, a wider one a
   * point light, a directional one a sun; its intensity times LightIntensity
   * [W/sr] (spots, point lights) or SunIrradiance [W/m^2] (directional), its
   * diffuse colour. Lights that move with the camera (the light kit, the
   * headlight) change the light side on every camera move. Without a
   * switched-on light it falls back to LIGHT_AUTOMATIC_SPOT.
   */
  virtual void SetLightMode(int value); ///< clamped to [LIGHT_EXPLICIT, LIGHT_AUTOMATIC_SPOT]
  vtkGetMacro(LightMode, int);
  //@}

  //@{
  /// Spot light position and aim point in world coordinates (explicit mode). Default (0,0,1) and (0,0,0).
  vtkSetVector3Macro(LightPosition, double);
  vtkGetVector3Macro(LightPosition, double);
  vtkSetVector3Macro(LightFocalPoint, double);
  vtkGetVector3Macro(LightFocalPoint, double);
  //@}

  //@{
  /**
   * Cutoff half-angle in degrees (no light beyond it) and beam half-angle (full
   * intensity inside it); linear in angle between them, as Mitsuba's spot.
   * Cutoff is clamped to [0.1, 89] (the shadow map is one perspective view),
   * the beam to [0, cutoff] where it is used.
   */
  virtual void SetLightCutoffAngle(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(LightCutoffAngle, double);
  virtual void SetLightBeamAngle(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(LightBeamAngle, double);
  //@}

  //@{
  /**
   * Radiant intensity in W/sr (see LightMode for its meaning in automatic
   * mode). Negative or non-finite values are rejected with an error and the
   * previous value is kept.
   */
  virtual void SetLightIntensity(double intensity); ///< non-finite and negative values are rejected (error, value kept)
  vtkGetMacro(LightIntensity, double);
  //@}

  //@{
  /// Linear RGB colour multiplying the intensity, each in [0, 1]. Default (1,1,1).
  vtkSetVector3Macro(LightColor, double);
  vtkGetVector3Macro(LightColor, double);
  //@}

  //@{
  /**
   * The sun (LightMode LIGHT_SUN), in the data's frame: up is UpDirection
   * (automatic, (0,0,0): from the data, see SetUpDirection), north is +y projected on the
   * ground plane normal to up (-z when up is along y), east is north x up.
   * SunAzimuth: degrees clockwise from north seen from above (90 east), default
   * 135; SunElevation: degrees above the ground plane, [0, 90], default 45 (as
   * surveying and pvlib count them). SunDirection, the direction towards the
   * sun in world coordinates, replaces both unless it is (0,0,0) (the default).
   * SunIrradiance: the direct normal irradiance (DNI) in W/m^2 on a surface
   * facing the sun, default pi (a white Lambertian surface facing the sun then
   * has radiance 1); negative and non-finite values are refused (error, value
   * kept). SunColor: linear RGB multiplying it, default (1,1,1).
   */
  virtual void SetSunAzimuth(double value);   ///< clamped to [0, 360]; NaN refused
  vtkGetMacro(SunAzimuth, double);
  virtual void SetSunElevation(double value); ///< clamped to [0, 90]; NaN refused
  vtkGetMacro(SunElevation, double);
  /**
   * The sun's angular diameter in degrees (default 0.53, the real sun's; 0:
   * hard shadows): its shadows are soft, the penumbra about angular diameter x
   * the distance from the occluder to the receiver wide (percentage-closer
   * soft shadows: a blocker search in the shadow map, then a filter of that
   * width; Shaders/pointgi_visibility.glsl).
   */
  virtual void SetSunAngularDiameter(double value); ///< clamped to [0, 10]; NaN refused
  vtkGetMacro(SunAngularDiameter, double);
  virtual void SetSunIrradiance(double value); ///< W/m^2; negative and non-finite refused
  vtkGetMacro(SunIrradiance, double);
  vtkSetVector3Macro(SunDirection, double);
  vtkGetVector3Macro(SunDirection, double);
  vtkSetVector3Macro(SunColor, double);
  vtkGetVector3Macro(SunColor, double);
  //@}

  //@{
  /**
   * The sun's position from a date and time, and the data's place: SunDate is
   * an ISO 8601 local time with its UTC offset, "YYYY-MM-DDTHH:MM[:SS]+HH:MM"
   * (or Z for UTC); Latitude and Longitude in degrees, north and east positive
   * (default 0, 0). When SunDate is set (not empty, the default) it replaces
   * SunAzimuth and SunElevation (vtkPointGISolarPosition: libnova, geometric
   * elevation), with north along +y of the data (grid north for projected
   * coordinates). A sun below the horizon gives no sunlight, with a warning; a
   * date that does not parse is reported once and the azimuth and elevation
   * are used.
   */
  virtual void SetSunDate(const char* isoDateTime);
  const char* GetSunDate() const { return this->SunDate.c_str(); }
  virtual void SetLatitude(double value);  ///< clamped to [-90, 90]; NaN refused
  vtkGetMacro(Latitude, double);
  virtual void SetLongitude(double value); ///< clamped to [-180, 180]; NaN refused
  vtkGetMacro(Longitude, double);
  //@}

  //@{
  /**
   * With SunDate set, take the place from the data's coordinate reference
   * system where the GI data carry one (the "CRS" field data of LAS/LAZ,
   * vtkPointGILASReader): the latitude and longitude of the centre of the GI
   * points' bounds, through PROJ (vtkPointGIGeoLocation); Latitude and
   * Longitude are used for data without a CRS (or when PROJ cannot read it,
   * with a warning). Default on.
   */
  vtkSetMacro(LocationFromCRS, bool);
  vtkGetMacro(LocationFromCRS, bool);
  vtkBooleanMacro(LocationFromCRS, bool);
  //@}

  /// The latitude and longitude the last frame's SunDate used, and whether they came from the data's CRS.
  void GetLastLocation(double& latitude, double& longitude, bool& fromCRS) const;

  /// The sun's azimuth and elevation (degrees) of the last frame: from SunDate when set (then negative at night).
  void GetLastSunAngles(double& azimuthDeg, double& elevationDeg) const;

  /**
   * The up direction the last frame used (unit, world) and where it came from:
   * "setting" (UpDirection), or from the data (vtkPointGISceneAnalysis):
   * "field" (an "UpDirection" field-data array), "crs" (georeferenced: +z),
   * "normals", "shape", "default" (+z).
   */
  void GetLastUpDirection(double up[3]) const;
  const char* GetLastUpSource() const { return this->LastUpSource.c_str(); }

  /**
   * LIGHT_AUTOMATIC's choice in the last frame: "sun and sky", "spot under the
   * ceiling" or "spot at the camera" (empty in the other modes), and the
   * fraction of the ground plane that the data roof over (vtkPointGISceneAnalysis).
   */
  const char* GetLastAutomaticLight() const { return this->LastAutomaticLight.c_str(); }
  double GetLastRoofedFraction() const { return this->LastRoofedFraction; }

  //@{
  /**
   * The sky, with the sun (LightMode LIGHT_SUN, "sun and sky"): a dome of
   * diffuse horizontal irradiance SkyIrradiance [W/m^2] (DHI: what an open
   * horizontal surface receives; default 0.8, 0 turns the sky off; negative
   * and non-finite values are refused), luminance distribution SkyModel
   * (vtkPointGISkyModel: SKY_UNIFORM, SKY_CIE_OVERCAST, SKY_CIE_CLEAR, the
   * default, which follows the sun), colour SkyColor (linear RGB, default
   * (1,1,1)). The scene occludes it: each point's sky irradiance comes from its
   * visibility along SkySamples directions (default 64, [8, 1024]), each an
   * orthographic depth map of SkyMapResolution^2 texels (default 256),
   * computed once per change of the points or the sky (vtkPointGISkyPass), so
   * camera moves cost nothing. Its light is reflected diffusely, and passes
   * into the bounces: the first VPL set draws part of its VPLs from the
   * sky-lit points, the budget split between the sun and the sky by the flux
   * each delivers.
   */
  virtual void SetSkyIrradiance(double value); ///< W/m^2; negative and non-finite refused
  vtkGetMacro(SkyIrradiance, double);
  virtual void SetSkyModel(int value); ///< clamped to [SKY_UNIFORM, SKY_CIE_CLEAR]
  vtkGetMacro(SkyModel, int);
  virtual void SetSkySamples(int value); ///< clamped to [8, 1024]
  vtkGetMacro(SkySamples, int);
  virtual void SetSkyMapResolution(int value); ///< clamped to [64, 4096]
  vtkGetMacro(SkyMapResolution, int);
  vtkSetVector3Macro(SkyColor, double);
  vtkGetVector3Macro(SkyColor, double);
  //@}

  enum SkyModels
  {
    SKY_UNIFORM = 0,
    SKY_CIE_OVERCAST = 1,
    SKY_CIE_CLEAR = 2
  };

  //@{
  /**
   * The data's up direction in world coordinates; (0,0,0), the default, is
   * automatic: from the data, once per data change (vtkPointGISceneAnalysis:
   * an "UpDirection" field-data array, +z for georeferenced data such as
   * LAS/LAZ, else the normals or the shape of the cloud, else +z). The sun's
   * azimuth and elevation are measured in its frame; the automatic light
   * (LightMode) and the sky use it. GetLastUpDirection() tells what was used.
   */
  vtkSetVector3Macro(UpDirection, double);
  vtkGetVector3Macro(UpDirection, double);
  //@}

  //@{
  /**
   * Point lights (LightMode LIGHT_POINT, or added to any mode's light, see
   * AddSpotLight): isotropic, of radiant intensity
   * `intensity` [W/sr] times a linear RGB colour (nullptr: white), at
   * `position` (world). Each has six shadow maps (the faces of a cube,
   * vtkPointGILightRecord::MakePointFaces) and seeds VPLs over the sphere of
   * directions; the VPL budget is split between all the light views by the
   * flux each delivers to the points. AddPointLight refuses (error, false) a
   * non-finite position or intensity, a negative intensity or colour. With
   * LIGHT_POINT and no point light the automatic spot is used (a warning).
   */
  bool AddPointLight(const double position[3], double intensity, const double color[3] = nullptr);
  void RemoveAllPointLights();
  int GetNumberOfPointLights() const { return static_cast<int>(this->PointLights.size()); }
  //@}

  //@{
  /**
   * Spot lights added to the frame's lights: position and aim point (world),
   * cutoff and beam half-angles (degrees, clamped to [0.1, 89] and [0, cutoff]),
   * radiant intensity [W/sr] times a linear RGB colour (nullptr: white).
   * Added spots and point lights join the light of the LightMode (the spot,
   * the sun and the sky), or are the only lights with LIGHT_POINT; every light
   * view has its own shadow map, the VPL budget is split between them by the
   * flux each delivers, and changing one light redraws only its own light
   * G-buffers. AddSpotLight refuses (error, false) non-finite values, a
   * negative intensity or colour.
   */
  bool AddSpotLight(const double position[3], const double focalPoint[3], double cutoffDeg,
    double beamDeg, double intensity, const double color[3] = nullptr);
  void RemoveAllSpotLights();
  int GetNumberOfSpotLights() const { return static_cast<int>(this->SpotLights.size()); }
  //@}

  /**
   * The unit direction towards the sun for an up direction (unit), an azimuth
   * and an elevation in degrees (see SetSunAzimuth): north is +y projected on
   * the plane normal to up (-z when up is along y), east north x up.
   */
  static void ComputeSunDirection(
    const double up[3], double azimuthDeg, double elevationDeg, double towardSun[3]);

  /// The light views of the last frame (one per spot or sun, six per point light), and whether it had the sky.
  int GetNumberOfLightViews() const;
  bool GetLastFrameHadSky() const;

  /// The direction towards the sun used in the last frame (unit, world), or (0,0,0) without a sun.
  void GetLastSunDirection(double towardSun[3]) const;

  //@{
  /// Shadows from the shadow map (the light G-buffer).
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  //@}

  //@{
  /**
   * Draw back-facing splats (normal pointing away from the camera) with their
   * normal flipped, instead of culling them. Off (default) suits oriented
   * clouds: the back of a surface is hidden and splats of a face seen from
   * behind do not poke out past its edges. Turn on for clouds whose normals are
   * not consistently oriented. The shadow map always uses both sides.
   */
  vtkSetMacro(TwoSided, bool);
  vtkGetMacro(TwoSided, bool);
  vtkBooleanMacro(TwoSided, bool);
  //@}

  //@{
  /// Shadow-map (light G-buffer) resolution in texels.
  virtual void SetShadowMapResolution(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(ShadowMapResolution, int);
  //@}

  //@{
  /// Shadow bias in shadow-map texels (slope-scaled).
  virtual void SetShadowBias(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(ShadowBias, double);
  //@}

  //@{
  /**
   * Indirect bounces: 0 is direct light only; K >= 1 renders light that
   * reached the visible surface after up to K reflections, through K sets of
   * virtual point lights (each new set drawn from the previous one by the
   * redistribution stage). The default was chosen by measurement on the Cornell
   * box (README, "Bounces"): bounce 2 adds 43% to the indirect light, bounce
   * 3 another 19%, bounce 4 only 10% (3% of the image) for 30% more time.
   * Every bounce costs one ISM + pull-push + redistribution + indirect
   * shading (with PreviousVPLOnly off, the shading runs twice in all).
   */
  virtual void SetBounces(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(Bounces, int);
  //@}

  //@{
  /**
   * Adaptive bounce count: bouncing stops early when the flux the next VPL set
   * would carry into the scene falls below BounceThreshold x the flux of the
   * first set. 0 always runs Bounces bounces.
   */
  virtual void SetBounceThreshold(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(BounceThreshold, double);
  //@}

  //@{
  /**
   * VPL transport across bounces (see Shaders/pointgi_redistribute.glsl for
   * both estimators). On (default): a VPL passes on only what came from its
   * previous VPL (Knecht's chain) and every set shades the camera (K shading
   * passes): each bounce is its own estimate, within about 2% of the analytic value
   * per bounce on the sphere furnace. Off: every VPL caches both the light
   * reaching it from its previous VPL and the light reaching it directly from
   * the spot (the paper's figure 3) and passes both on; the camera is shaded
   * by the first and the last set only (2 shading passes for any bounce
   * count). Both converge to the same image; off is cheaper from 3 bounces on
   * but noisier per bounce (measured: up to 9% per bounce, 1.7% in the sum of
   * 4, on the furnace with 256 VPLs), hence the default.
   */
  vtkSetMacro(PreviousVPLOnly, bool);
  vtkGetMacro(PreviousVPLOnly, bool);
  vtkBooleanMacro(PreviousVPLOnly, bool);
  //@}

  //@{
  /**
   * Number of virtual point lights per bounce. More VPLs: less
   * noise and fewer blotches, indirect shading cost grows linearly (divided by
   * Interleave^2); with the automatic ISMResolution (the default) the ISM
   * stage cost hardly depends on it: the VPLs share an atlas of fixed size.
   */
  virtual void SetNumberOfVPLs(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(NumberOfVPLs, int);
  //@}

  //@{
  /**
   * Resolution of each VPL's imperfect shadow map (tile side in texels; rounded
   * down to a power of two); 0 (the default) is automatic: the VPLs
   * share an atlas of about ISMAtlasResolution^2 texels, so the tile is the
   * largest power of two with ceil(sqrt(VPLs)) tiles in ISMAtlasResolution
   * (64 at 256 VPLs, 128 at 64, 32 at 1024 with the default atlas), clamped
   * to [8, 512]. That keeps the ISM stage's cost (clearing, splatting,
   * pull-push: all per atlas texel) nearly independent of the VPL count, and
   * the texels per map matched to the points per map, which fall as 1/VPLs.
   * A value in [8, 512] fixes the tile instead (the atlas then grows with the
   * VPL count). Either way the atlas is at most 8192 texels wide (the tile
   * shrinks to fit). Values in (0, 8) become 8.
   */
  void SetISMResolution(int r);
  vtkGetMacro(ISMResolution, int);
  //@}

  //@{
  /**
   * Side in texels of the ISM atlas the automatic ISMResolution fills,
   * (the default, 1024, is 4 MiB of R32F). Ignored when ISMResolution > 0.
   */
  virtual void SetISMAtlasResolution(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(ISMAtlasResolution, int);
  //@}

  /**
   * The ISM tile side the current settings give: ISMResolution, or the
   * automatic choice for it, halved until the atlas of ceil(sqrt(VPLs)) tiles
   * per row fits 8192 texels. The ISM stage uses this value; each atlas keeps
   * it in its own layout, which the shading reads.
   */
  int GetEffectiveISMResolution() const;

  //@{
  /**
   * Interleaved sampling: S x S sub-images, each shaded by 1/S^2 of the VPLs.
   * One of 1, 2, 4, 8 (other values are rounded down to one of these). The default,
   * 4: indirect shading costs 1/16 of S = 1, at the price of detail the
   * geometry-aware filter must smooth.
   */
  virtual void SetInterleave(int s);
  vtkGetMacro(Interleave, int);
  //@}

  //@{
  /// Pull-push iterations filling ISM holes (the paper: 2-3 suffice).
  virtual void SetPullPushIterations(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(PullPushIterations, int);
  //@}

  //@{
  /**
   * ISM depth bias, relative to the distance to the VPL.
   * Higher: less false self-shadowing, thinner indirect shadows.
   */
  virtual void SetISMBias(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(ISMBias, double);
  //@}

  //@{
  /**
   * Geometry-term clamp: the VPL-receiver distance in the 1/d^2 term is taken
   * as at least GeometryClamp x the cloud's mean point spacing. 0
   * disables it. The default (on the Cornell box at 3 bounces: relMSE 0.212
   * against the path-traced reference with 8, 0.215 with 3, and no blotches of
   * later-bounce VPLs in corners). Bounds the singularity of VPLs next to receivers
   * (fireflies) at the price of a small energy loss near corners; its bias is
   * measured on the sphere furnace (see the README).
   */
  virtual void SetGeometryClamp(double value); ///< clamped to its range; NaN is rejected (error, value kept)
  vtkGetMacro(GeometryClamp, double);
  //@}

  //@{
  /// Geometry-aware filter merging the interleaved sub-images.
  vtkSetMacro(Filter, bool);
  vtkGetMacro(Filter, bool);
  vtkBooleanMacro(Filter, bool);
  //@}

  //@{
  /// Direct light in the output; off = indirect light only.
  vtkSetMacro(DirectLighting, bool);
  vtkGetMacro(DirectLighting, bool);
  vtkBooleanMacro(DirectLighting, bool);
  //@}

  //@{
  /**
   * ISM visibility for indirect light; off treats every VPL as
   * visible (for comparisons with references that ignore visibility).
   */
  vtkSetMacro(IndirectVisibility, bool);
  vtkGetMacro(IndirectVisibility, bool);
  vtkBooleanMacro(IndirectVisibility, bool);
  //@}

  //@{
  /**
   * Exposure: linear multiplier applied to radiance before tone mapping; 0,
   * the default, is automatic: the log-average luminance of the lit pixels
   * maps to middle grey, every frame (vtkPointGIComposePass). Any value above 0
   * turns the automatic exposure off. The HDR radiance (ReadHDRImage) is never
   * exposed. GetLastExposure() is the exposure the last frame applied.
   */
  virtual void SetExposure(double value); ///< clamped to its range; NaN and negative values are rejected (error, value kept)
  vtkGetMacro(Exposure, double);
  double GetLastExposure() const;
  //@}

  enum ToneMappingOperators
  {
    TONEMAP_CLAMP = 0,
    TONEMAP_REINHARD = 1,
    TONEMAP_EXPONENTIAL = 2,
    TONEMAP_ACES = 3,
    TONEMAP_NONE = 4 ///< linear output for an outer tone-mapping pass (no sRGB encoding)
  };

  //@{
  /**
   * Tone-mapping operator for the displayed image (the HDR target is never
   * tone-mapped). All but NONE end with sRGB encoding.
   */
  virtual void SetToneMapping(int value); ///< clamped to [TONEMAP_CLAMP, TONEMAP_NONE]
  vtkGetMacro(ToneMapping, int);
  static const char* GetToneMappingName(int op);
  /// Operator by name ("clamp", "reinhard", "exponential", "aces", "none"); -1 if unknown.
  static int GetToneMappingFromName(const char* name);
  //@}

  //@{
  /// Measure per-stage GPU times with timer queries (waits for them each frame). Default off.
  vtkSetMacro(CollectTimings, bool);
  vtkGetMacro(CollectTimings, bool);
  vtkBooleanMacro(CollectTimings, bool);
  //@}

  //@{
  /**
   * Clouds larger than the GPU holds. Each point takes 16 bytes in each of
   * its vertex-pulling buffers, and one shader storage block may be at most
   * GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes (Mesa llvmpipe: 128 MiB, 8.4
   * million points; desktop GPUs 2 GiB and more); where the driver reports
   * its memory (GL_NVX_gpu_memory_info), at most half of it at about 100
   * bytes per point. A single-process frame whose GI points exceed this
   * draws a stratified subset (every k-th point of each input, through
   * vtkMaskPoints, cached while the input stands; the splats grow with the
   * spacing) and warns once per data change with the numbers.
   * GetMaximumGPUPoints: the limit the last frame used. Testing:
   * SetSimulatedGPUPointLimit(n > 0) imposes a limit of n points.
   */
  vtkIdType GetMaximumGPUPoints() const { return this->MaximumGPUPoints; }
  vtkSetMacro(SimulatedGPUPointLimit, vtkIdType);
  vtkGetMacro(SimulatedGPUPointLimit, vtkIdType);
  //@}

  //@{
  /**
   * Testing and diagnostics: behave as if the OpenGL context lacked what
   * PointGI needs (OpenGL 4.3: shader storage buffers), so that the fallback
   * can be exercised on any machine: one error, then plain rendering of every
   * prop by the delegate (the GI props through their own mappers), never a
   * black view. Default off.
   */
  vtkSetMacro(SimulateMissingCapability, bool);
  vtkGetMacro(SimulateMissingCapability, bool);
  vtkBooleanMacro(SimulateMissingCapability, bool);
  //@}

  /// Stage name -> GPU milliseconds of the last frame (CollectTimings on).
  const std::map<std::string, double>& GetLastStageTimes() const;

  /// Stage name -> number of times the stage ran. Besides the stages, two
  /// counters say which path a stage took: "ism-compute" (the ISM stage ran the
  /// compute-shader splatting, not the raster fallback) and
  /// "light-gbuffer-visibility" (the light G-buffer ran the visibility-buffer
  /// path, not quads); tests compare them with "ism" and "light-gbuffer".
  const std::map<std::string, long>& GetStageRuns() const;

  //@{
  /**
   * Any setting of the settings table (vtkPointGISettings.h: every setting
   * above but the light's, with its default, range and documentation) by its
   * name, e.g. SetSetting("Bounces", 2): the same as the typed setter (values
   * clamped to the range; booleans 0/1; enumerations by index). SetSetting
   * returns false, with an error, for an unknown name or NaN; GetSetting
   * returns NaN for an unknown name.
   */
  bool SetSetting(const char* name, double value);
  double GetSetting(const char* name);
  //@}

  /// Number of GI points drawn in the last frame.
  vtkIdType GetNumberOfGIPoints() const;

  //@{
  /**
   * The memory the GI data take beyond what VTK holds, for the points (not the
   * per-pixel targets): GPU bytes (the point buffer's vertex-pulling buffers,
   * the indirect-light cache, the sky irradiance, the large-splat list) and
   * host bytes (the point buffer's CPU copies, the sky's per-point data, and while
   * the camera moves over a COPC cloud the level of detail's work arrays). The
   * per-point figures divide by GetNumberOfGIPoints(); pointgi-render
   * --timings writes them, the scale benchmark reports them.
   */
  double GetPointGPUBytes() const;
  double GetPointHostBytes() const;
  /**
   * Distributed rendering: the bytes this rank passed to collective steps in the last
   * frame (the per-frame agreement, the exposure histogram, the filter's and the
   * progressive mean's depth composites, and the point gather of a data change); 0
   * in one process.
   */
  double GetLastFrameCommunicationBytes() const;
  /// The wall-clock seconds of the last frame's per-pixel composites (the filter's inputs, the
  /// progressive mean): read-back, all-reduce and upload; 0 in one process.
  double GetLastFrameCompositeSeconds() const;
  /// A memory figure of this process in kB from /proc/self/status ("VmRSS", "VmHWM"); 0 where there is none.
  static long GetProcessMemoryKB(const char* field);
  //@}

  /// The shared point buffer (for diagnostics: dropped points, spacing, builds).
  vtkPointGIPointBuffer* GetPointBuffer() const;

  //@{
  /**
   * Distributed rendering: the ranks that render one image together (ParaView sets
   * the IceT compositor's controller; a VTK application with vtkIceTCompositePass
   * or vtkCompositeZPass sets its own). With several processes:
   * - every rank gathers the whole cloud once per data change
   *   (vtkPointGIPointBuffer::SetController), so the light side (light views and
   *   shadow maps, sky, VPL sets, ISM atlases) is built from the same points with
   *   the same global bounds, matrices and seeds on every rank, and is cached as
   *   in one process;
   * - the camera G-buffer draws only the rank's own points; shading stays per
   *   pixel; the compositor (IceT) combines the ranks' images by depth;
   * - the scene analysis (up direction, automatic light) runs on the whole cloud
   *   and rank 0's result is broadcast; automatic exposure uses the histogram of
   *   all ranks' pixels (a 2 KB reduction per frame);
   * - each frame starts with one 8-byte reduction (whether any rank has GI points,
   *   whether any needs a rebuild), so ranks without points of their own take part
   *   in every collective step. The renderer must call this pass on every rank
   *   (IceT: render empty images, vtkPVRenderView::RENDER_EMPTY_IMAGES).
   * The geometry-aware filter and the interleave merge run on each rank's own
   * image (see the README's distributed section). nullptr (default): one process.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const;
  //@}

  /// Whether the last frame ran the GI stages (false: delegate only).
  bool GetLastFrameRanGI() const { return this->LastFrameRanGI; }

  //@{
  /**
   * Cache the light side across frames. The light G-buffer, VPL
   * seeding, ISM, pull-push and redistribution stages depend only on the
   * points and their arrays, the materials, the light and the GI settings;
   * when none of these changed since the last frame (a camera move, a resize,
   * an exposure change), the frame shades the camera from the cached VPL sets
   * and ISMs and runs only the camera G-buffer, indirect shading, direct
   * lighting, filter and compose stages (GetStageRuns() counts them; with
   * CacheIndirectLight, indirect shading and the filter only where points not
   * seen before show, plus the indirect-cache stages). The cache
   * holds a copy of each shading set and its ISM atlas, at most CacheBudget
   * bytes (else everything runs every frame).
   */
  vtkSetMacro(CacheLightStages, bool);
  vtkGetMacro(CacheLightStages, bool);
  vtkBooleanMacro(CacheLightStages, bool);
  //@}

  //@{
  /**
   * With several light views (spots, point lights and the view's own lights
   * together: the previous-VPL-only chain) the light side keeps its VPL sets
   * and ISM atlases per light: each light view owns a range of the N VPL
   * slots in every set (vtkPointGIFrameResources::SlotRanges), and slot j's
   * chain depends only on slot j's VPL. A change of one light (moved, turned,
   * another colour or intensity) seeds, splats and redistributes only its
   * range; the other ranges are the kept ones, and the frame is the frame a
   * full recompute with the same split gives (TestPointGIPartialLight).
   * With several light views and CacheLightStages the split of the budget
   * stays while it is within a factor 1.5 of the split by this frame's fluxes
   * (vtkPointGIVPLSeedingPass::PlanRanges; with this setting off too, so both
   * give the same frame); one light view and the sky are split by each
   * frame's fluxes and remade whole.
   * A change of the first light view (which calibrates the point areas,
   * Shaders/pointgi_redistribute.glsl) remakes every range from the second
   * set on; points or other light-side settings remake everything.
   * Default on; off: every light change remakes the whole light side.
   * Needs CacheLightStages.
   */
  vtkSetMacro(PartialLightUpdates, bool);
  vtkGetMacro(PartialLightUpdates, bool);
  vtkBooleanMacro(PartialLightUpdates, bool);
  //@}
  static constexpr double CacheBudget = 512.0 * 1024.0 * 1024.0;

  //@{
  /**
   * Keep the camera G-buffer across frames. The camera G-buffer
   * depends only on the camera, the viewport size, the points and their
   * arrays and materials, and the splat settings (TwoSided, PointSpriteSplats,
   * ClipSplatsAtEdges); while none of these changed (the light moved, a GI
   * setting changed) the frame skips that stage, its costliest one on a still
   * camera (GetStageRuns() counts it; GetLastFrameReusedCamera()). When in
   * addition the light side is replayed (CacheLightStages) and no setting the
   * shading reads changed (an exposure or tone-mapping change, another prop
   * moved, the window was exposed), the frame runs no shading stage either and
   * only re-composes the radiance it kept (GetLastFrameReusedRadiance()).
   * Costs no memory: the G-buffer and the radiance are kept anyway.
   */
  vtkSetMacro(CacheCameraGBuffer, bool);
  vtkGetMacro(CacheCameraGBuffer, bool);
  vtkBooleanMacro(CacheCameraGBuffer, bool);
  //@}

  //@{
  /**
   * Cache each point's filtered indirect light across camera-only frames.
   * On a diffuse scene (no point has specular albedo) the light a
   * point reflects does not depend on the view, so a frame whose light side is
   * replayed (CacheLightStages) shades only the pixels of points not seen
   * since the light side was computed (and the neighbours their filter reads);
   * every other pixel takes its point's stored light
   * (vtkPointGIIndirectCachePass). Every pixel of a splat shows its point's
   * light (the filtered light at the splat's centre pixel, where that is on
   * its surface), on the frame that fills the cache as on the frames that
   * reuse it, so the same view gives the same image, with or without
   * CacheLightStages; against per-pixel filtered light (this setting off)
   * images differ by about 1-2% relative RMSE, with the same mean.
   * Needs the camera G-buffer's point ids (the default visibility buffer);
   * off for scenes with specular points. 16 bytes per point.
   */
  vtkSetMacro(CacheIndirectLight, bool);
  vtkGetMacro(CacheIndirectLight, bool);
  vtkBooleanMacro(CacheIndirectLight, bool);
  //@}

  /**
   * The per-point indirect cache in the last frame: 0 not used, 1 filled
   * (every pixel shaded), 2 reused (only pixels of uncached points shaded).
   */
  int GetLastIndirectCacheMode() const { return this->LastIndirectCacheMode; }

  //@{
  /**
   * Large clouds: the ISM and redistribution stages work on a stratified
   * subset of at most this many points (every s-th point, s = ceil(points /
   * budget), each standing for s times its area); the camera G-buffer always
   * uses every point; 0 = no limit. The default, 1,000,000: at 256 VPLs
   * that is about 4,000 points per 64 x 64 shadow map, more than it resolves.
   * The error it adds is measured by TestPointGIFurnaceBounces-subset.
   * Independently, the light G-buffer draws a subset past two points per
   * shadow-map texel (vtkPointGILightGBufferPass); 0 turns both off.
   */
  virtual void SetLightSidePointBudget(vtkIdType value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(LightSidePointBudget, vtkIdType);
  //@}

  //@{
  /**
   * Draw the camera G-buffer's small splats (footprint up to 16 pixels) as
   * point sprites: one vertex per point instead of a 6-vertex quad, the
   * fragment shader intersecting each pixel's ray with the disk (see
   * vtkPointGIFrameResources::RasterizeGBuffer). On llvmpipe, 1M
   * points at 1280 x 720, the camera G-buffer takes 405 ms instead of 636
   * (and 230 with the visibility buffer, RasterizeGBuffer's default). Off
   * draws every splat as a quad.
   */
  vtkSetMacro(PointSpriteSplats, bool);
  vtkGetMacro(PointSpriteSplats, bool);
  vtkBooleanMacro(PointSpriteSplats, bool);
  //@}

  //@{
  /**
   * Clip splats at sharp edges. A splat (a disk of 1.3 x the mean
   * spacing) of a point near a box edge overhangs the edge: silhouettes turn
   * wavy, and in the shadow map the overhang shadows a thin band below lit
   * edges (dark scallops). With this on, each point's splat is cut by the
   * planes of up to two other surfaces that meet its own at an edge within
   * its neighbourhood (vtkPointGIPointBuffer::UpdateClipPlanes: computed on
   * the CPU once per data change, in parallel; Cornell on 2 cores: 0.13 s
   * at 100k points, 1.2 s at 1M, see the README), in every splat path of the camera and light
   * G-buffers (Shaders/pointgi_splat_clip.glsl); the ISMs draw whole splats.
   * At open boundaries (a sheet's rim, a scan's border) the outermost splats
   * are cut about half a spacing past their points.
   * Points without normals and smooth or noisy surfaces keep whole disks.
   * 16 bytes per point. Off: whole disks everywhere.
   */
  vtkSetMacro(ClipSplatsAtEdges, bool);
  vtkGetMacro(ClipSplatsAtEdges, bool);
  vtkBooleanMacro(ClipSplatsAtEdges, bool);
  //@}

  //@{
  /**
   * Progressive still frames. With ProgressiveFrames N > 1, each still render
   * whose inputs (points, settings, lights, camera, viewport) did not change
   * since the last adds one frame to a running mean, up to N frames; the
   * display (and ReadHDRImage) shows the mean. Frame s (0-based) uses its own
   * sample: the Halton points s V + 1 .. (s + 1) V for its V VPLs, another
   * point-to-ISM dealing, another redistribution hash, another interleave
   * pattern and a sub-pixel camera offset (Halton, bases 2 and 3), so the
   * mean converges towards the method's expected image and edges are
   * anti-aliased (edge pixels are blended by the fraction of the frames that
   * covered them). Frame 0 is the single frame's image, so N > 1 changes
   * nothing until the application renders again. Any change restarts the
   * mean; frames past N only re-compose it (no stage runs). Frames s > 0 run
   * every stage (each costs a full frame with the light side) and leave the
   * light-side, sky and indirect caches of frame 0 intact, so the next camera
   * move shades from them. Their sky takes its own stratified directions
   * (vtkPointGISkyModel::MakeSamples) into a second buffer, unless the cloud
   * is above RefinePoints (its sky comes in batches; frames keep frame 0's).
   * On several ranks each frame is composited across them before it is added
   * (vtkPointGIAccumulatePass). Interactive renders never accumulate.
   * An application renders again while GetAccumulationPending() (ParaView's
   * "Point Cloud GI" representation does so after each still render).
   * Default 1 (no accumulation); range 1..1024.
   */
  virtual void SetProgressiveFrames(int value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(ProgressiveFrames, int);
  /// Frames in the mean the last render showed (1 for a single frame; 0 before any).
  int GetAccumulatedFrames() const;
  /// Whether rendering again (nothing changed) would refine the image: add a frame to the
  /// mean, the sky's next batch of directions, or the clip planes once computed (RefinePoints).
  bool GetAccumulationPending() const;
  /// Whether the pending refinement waits for background work (the clip planes): render
  /// again a little later, or after WaitForBackgroundWork().
  bool GetRefinementInBackground() const;
  void WaitForBackgroundWork();
  /**
   * Large clouds: above this many points (default 500,000; 0: never) the
   * first picture leaves out what costs most once per data change, and still
   * renders refine it:
   * - the sky's per-point visibility (vtkPointGISkyPass) is computed in
   *   batches of directions, one per still frame (vtkPointGISkyPass::PlanBatches:
   *   8 batches of 8 up to 1.5M points; for larger clouds a smaller first batch,
   *   one direction from 12M points on, and then doubling), each prefix a
   *   stratified share of the hemisphere, its estimate scaled to be exact on open
   *   ground (at 1M LiDAR points on llvmpipe the whole sky is about 9 s of a
   *   14 s first frame);
   * - the edge clip planes (ClipSplatsAtEdges) are computed by a background
   *   task (vtkPointGIPointBuffer::UpdateClipPlanes(true)); frames draw whole
   *   disks until they are ready.
   * GetAccumulationPending() stays true until both are complete, so ParaView
   * (the plugin's client behaviour) and pointgi-render render again.
   * Interactive renders add no sky batch.
   */
  virtual void SetRefinePoints(vtkIdType value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(RefinePoints, vtkIdType);
  //@}

  //@{
  /**
   * Interactive renders (the camera moving). INTERACTIVE_AUTOMATIC (default):
   * a render is interactive when its window's desired update rate is at least
   * 1 frame per second, as VTK's interactor sets it during interaction (its
   * InteractiveUpdateRate, 15) and ParaView's render view for its interactive
   * renders (5), against 0.0001 and 0.002 for still ones.
   * INTERACTIVE_ALWAYS / INTERACTIVE_NEVER force it (pointgi-render
   * --interactive: always). An interactive render draws the camera G-buffer
   * from a stratified subset of at most InteractivePointBudget points (every
   * s-th point, s = ceil(points / budget), radii times sqrt(s)) and never
   * accumulates; the light side and the caches are those of still frames.
   * A COPC cloud (its points carry their octree level, COPCLevel) is drawn by
   * the view instead: the points in the view, each at the coarsest level whose
   * spacing projects to at most 1.5 pixels at its depth, at most the budget
   * (vtkPointGILevelOfDetail), so the level follows the camera.
   */
  enum InteractiveModes
  {
    INTERACTIVE_AUTOMATIC = 0,
    INTERACTIVE_ALWAYS = 1,
    INTERACTIVE_NEVER = 2
  };
  vtkSetClampMacro(InteractiveMode, int, INTERACTIVE_AUTOMATIC, INTERACTIVE_NEVER);
  vtkGetMacro(InteractiveMode, int);
  /// Whether the last render was an interactive one.
  bool GetLastFrameInteractive() const { return this->LastFrameInteractive; }
  /// Default 1,000,000 points (0: every point, interactive or not).
  virtual void SetInteractivePointBudget(vtkIdType value); ///< clamped to its range (vtkPointGISettings.h)
  vtkGetMacro(InteractivePointBudget, vtkIdType);
  /// The last interactive frame's level of detail (a COPC cloud): points drawn, points in
  /// the view, and the projected spacing the budget allowed (pixels); 0 when none.
  vtkIdType GetLastCameraLODPoints() const { return this->LastCameraLODPoints; }
  vtkIdType GetLastCameraLODVisible() const { return this->LastCameraLODVisible; }
  double GetLastCameraLODPixelSpacing() const { return this->LastCameraLODPixelSpacing; }
  //@}

  //@{
  /**
   * Testing: build the shaders with the specular lobe even when no point has
   * specular albedo (by default such frames use diffuse-only shaders). Default off.
   */
  vtkSetMacro(ForceSpecularPath, bool);
  vtkGetMacro(ForceSpecularPath, bool);
  //@}

  /// Number of G-buffer rasterizations so far that used point sprites (PointSpriteSplats).
  int GetNumberOfSpritePasses() const;

  /// Whether the last frame reused the cached light side (no light-side stage ran).
  bool GetLastFrameReusedLight() const { return this->LastFrameReusedLight; }

  /// Whether the last frame reused the camera G-buffer (CacheCameraGBuffer: the camera G-buffer stage did not run).
  bool GetLastFrameReusedCamera() const { return this->LastFrameReusedCamera; }

  /// Whether the last frame only re-composed the kept radiance (no shading stage ran; see CacheCameraGBuffer).
  bool GetLastFrameReusedRadiance() const { return this->LastFrameReusedRadiance; }
  /**
   * The frame as a graph of stages (vtkPointGIFrameGraph): what each node reads,
   * writes and kept in the last frame, and any declaration errors. For tests and
   * inspection; PrintSelf lists it.
   */
  const vtkPointGIFrameGraph* GetFrameGraph() const;

  /// Indirect bounces the last frame ran (<= Bounces; fewer when BounceThreshold stopped it).
  int GetLastBouncesRun() const { return this->LastBouncesRun; }

  /**
   * Flux [W, luminance] each VPL set of the last frame carried into the scene,
   * newest order of reflection only: entry k is the light that had been
   * reflected k times when it reached set k+1 (entry 0: the spot's flux on the
   * lit surfaces). Its ratio to entry 0 is what BounceThreshold compares.
   */
  const std::vector<double>& GetLastBounceFlux() const { return this->LastBounceFlux; }

  /**
   * The automatic light placement (see LightMode) for world bounds and a view-up
   * direction: position, aim point, cutoff and beam (degrees), and the
   * intensity in W/sr for an irradiance `irradiance` [W/m^2] at the aim point.
   * Outside view (no `eye`, or an eye outside the bounds): the spot sits above
   * the bounds' centre at 1.5 x their diagonal, aimed at the centre, its cone
   * covering them (aerial scans, objects). Inside view (the eye inside the
   * bounds: a room, an indoor scan, which a spot outside would leave dark): the
   * spot hangs just under the top of the bounds (90% of the way from the centre
   * along the view-up), aimed at the centre of the bottom, its cone covering
   * the bounds' horizontal extent (at most 80 degrees).
   */
  static void ComputeAutomaticLight(const double bounds[6], const double viewUp[3],
    double irradiance, double position[3], double focalPoint[3], double& cutoffDeg,
    double& beamDeg, double& intensity, const double* eye = nullptr);

  /// The spot light used in the last frame, world coordinates (after LightMode).
  void GetLastLight(double position[3], double focalPoint[3], double& cutoffDeg,
    double& beamDeg, double& intensity) const;

  /**
   * Read the linear HDR radiance of the last GI frame: width x height RGB
   * floats, bottom row first (OpenGL order). Pixels without a GI point are 0.
   * Must be called with the renderer's context current, after Render().
   * Returns false if no GI frame was rendered.
   */
  bool ReadHDRImage(vtkRenderer* renderer, std::vector<float>& rgb, int& width, int& height);

  /**
   * Read a named GPU resource of the last frame as RGBA floats, bottom row
   * first: "camera-albedo", "camera-normal", "camera-position",
   * "light-position", "light-importance", "vpl-position", "vpl-normal",
   * "vpl-albedo", "vpl-flux", "vpl-incident", "ism", "ism-raw", "indirect",
   * "radiance". Positions are relative to GetPointBuffer()->GetOrigin(). For
   * tests and diagnostics; returns false if the resource does not exist.
   */
  bool ReadResource(vtkRenderer* renderer, const char* name, std::vector<float>& rgba, int& width,
    int& height);

protected:
  vtkPointGIPass();
  ~vtkPointGIPass() override;

  /// Collect visible GI props and fill the point buffer; returns the number of GI props.
  int GatherGIProps(const vtkRenderState* s, std::vector<vtkProp*>& others,
    std::vector<vtkProp*>& overlays);
  void ComputeLight(vtkRenderer* ren);
  /// The sun and the sky (LIGHT_SUN, and LIGHT_AUTOMATIC's open scenes) for an up direction.
  void ComputeSunAndSky(vtkRenderer* ren, const double up[3], double azimuth, double elevation,
    bool useDate);
  /// The up direction (UpDirection, else from the data) and the scene analysis, once per data change.
  void UpdateSceneAnalysis();
  /// `views` followed by the added spots' and point lights' views.
  std::vector<vtkPointGILightRecord> WithAddedLights(std::vector<vtkPointGILightRecord> views) const;
  /// The "CRS" string of the first GI input that has one (empty when none); distributed:
  /// the whole cloud's (GatherDataCRS at the last build).
  std::string FindDataCRS() const;
  std::string FindLocalDataCRS() const;
  /// Distributed: the CRS of the lowest rank whose inputs have one (collective).
  std::string GatherDataCRS() const;
  void ComputeView(vtkRenderer* ren);
  /// Run the GI stages of one frame (bounce loop included).
  void RenderStages(const vtkRenderState* s);
  /// The frame's node list (vtkPointGIFrameGraph), once.
  void BuildFrameGraph();
  /// The light side's stages (the "light-side" node): seeding, then per bounce ISM, pull-push, redistribution.
  void RunLightSide(std::uint64_t shared);
  /// Indirect shading with kept set `set` (set < 0: the set the light side just made).
  void ShadeSet(int set, bool accumulate);
  void RenderDelegate(const vtkRenderState* s, vtkProp** props, int count);

  vtkRenderPass* DelegatePass = nullptr;

  /// The generic setter behind every typed setter of a table setting.
  bool SetSettingValue(int id, double value);
  double GetSettingValue(int id) const;
  /// The values of the settings in the cache-key groups `groups` (PGI_LIGHT_SIDE, ...).
  void AppendSettings(std::vector<double>& key, unsigned groups) const;

  // The settings of the table (vtkPointGISettings.h), set to their defaults by
  // the constructor from the table, are the members without an initializer below.
  // So are the three-component settings (PGI_VECTOR_SETTINGS).
  int LightMode;
  double LightPosition[3];
  double LightFocalPoint[3];
  double LightCutoffAngle;
  double LightBeamAngle;
  double LightIntensity;
  double LightColor[3];
  double SunAzimuth;
  double SunElevation;
  double SunAngularDiameter;
  double SunIrradiance;
  double Latitude;
  double Longitude;
  bool LocationFromCRS;
  double LastLocation[2] = { 0.0, 0.0 };
  bool LastLocationFromCRS = false;
  std::string SunDate;
  double LastSunAngles[2] = { 0.0, 0.0 };
  bool WarnedSunDate = false;
  std::string LastUpSource;
  std::string LastAutomaticLight;
  double LastRoofedFraction = 0.0;
  double SkyIrradiance;
  int SkyModel;
  int SkySamples;
  int SkyMapResolution;
  double SkyColor[3];
  double SunDirection[3];
  double SunColor[3];
  double UpDirection[3];
  double LastSunDirection[3] = { 0.0, 0.0, 0.0 };
  struct PointLight
  {
    double Position[3];
    double Intensity;
    double Color[3];
  };
  std::vector<PointLight> PointLights;
  struct SpotLight
  {
    double Position[3];
    double FocalPoint[3];
    double Cutoff;
    double Beam;
    double Intensity;
    double Color[3];
  };
  std::vector<SpotLight> SpotLights;
  bool Shadows;
  bool TwoSided;
  int Bounces;
  double BounceThreshold;
  bool PreviousVPLOnly;
  bool CacheLightStages;
  bool PartialLightUpdates;
  bool CacheIndirectLight;
  int LastIndirectCacheMode = 0;
  vtkIdType LightSidePointBudget;
  bool ForceSpecularPath = false;
  bool PointSpriteSplats;
  bool ClipSplatsAtEdges;
  bool LastFrameReusedLight = false;
  bool CacheCameraGBuffer;
  bool LastFrameReusedCamera = false;
  bool LastFrameReusedRadiance = false;
  int LastBouncesRun = 0;
  std::vector<double> LastBounceFlux;
  int NumberOfVPLs;
  int ISMResolution;
  int ISMAtlasResolution;
  int Interleave;
  int PullPushIterations;
  double ISMBias;
  double GeometryClamp;
  bool Filter;
  bool DirectLighting;
  bool IndirectVisibility;
  int ShadowMapResolution;
  double ShadowBias;
  double Exposure;
  int ToneMapping;
  int ProgressiveFrames;
  vtkIdType RefinePoints;
  vtkIdType InteractivePointBudget;
  int InteractiveMode = INTERACTIVE_AUTOMATIC;
  bool LastFrameInteractive = false;
  vtkIdType LastCameraLODPoints = 0;
  vtkIdType LastCameraLODVisible = 0;
  double LastCameraLODPixelSpacing = 0.0;
  bool CollectTimings = false;
  bool SimulateMissingCapability = false;
  vtkIdType MaximumGPUPoints = 0;
  vtkIdType SimulatedGPUPointLimit = 0;
  /// Replace the inputs by stratified subsets where they exceed MaximumGPUPoints.
  void LimitInputsToGPU();
  bool LastFrameRanGI = false;

  double LastLight[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkPointGIPass(const vtkPointGIPass&) = delete;
  void operator=(const vtkPointGIPass&) = delete;
};

#endif
