/**
 * @file   vtkPointGISettings.h
 * @brief  The one table of vtkPointGIPass's rendering settings.
 *
 * Every rendering setting of vtkPointGIPass is one row of PGI_SETTINGS below:
 * its name (vtkPointGIPass::Set<Name>/Get<Name>), type, default, range, the
 * command-line flag(s) of pointgi-render, the ParaView property of the "Point
 * Cloud GI" representation (Plugin/Representation/PointGI.xml), the key in
 * pointgi-render's timings JSON, what a change invalidates, and its
 * documentation. From this table come: the pass's defaults (its constructor),
 * its clamping setters and PrintSelf, its generic GetSetting/SetSetting, the
 * settings part of its light-side and shading cache keys, pointgi-render's
 * flags, their --help text, their JSON keys, and `pointgi-render
 * --settings-json`, against which PointGI.CLI.SettingsTable checks the
 * ServerManager XML (each property's default and range) and the CLI.
 *
 * Three-component settings (positions, directions, colours) are the rows of
 * PGI_VECTOR_SETTINGS, with the same columns where they apply.
 *
 * Columns of X(Name, TYPE, Default, Min, Max, Choices, Flag, OffFlag, JSONKey, Groups, Doc):
 * - TYPE: BOOL, INT, BIGINT (vtkIdType), DOUBLE, ENUM (an int indexing Choices).
 * - Min, Max: the range values are clamped to (a NaN is refused with an error);
 *   for ENUM the indices 0 .. Max.
 * - Choices: ENUM names, comma-separated (the first UserChoices are offered to
 *   users; see PGI_SETTING_USER_CHOICES), or a list of allowed INT values
 *   ("1,2,4,8": others round down to one of them); "" otherwise.
 * - Flag: pointgi-render's flag (BOOL: the flag that turns it on); OffFlag: the
 *   flag that turns a BOOL off; "" when there is none.
 * - Groups: the cache keys a setting is part of, i.e. what a change of it
 *   recomputes. PGI_LIGHT_SIDE: the light G-buffer, VPL sets and ISMs, and so
 *   everything downstream; PGI_CAMERA: the camera G-buffer, and the radiance;
 *   PGI_INDIRECT: each point's cached indirect light (vtkPointGIIndirectCachePass),
 *   and the radiance; PGI_SHADING: the radiance (direct and indirect shading);
 *   PGI_DISPLAY: only the displayed image (compose); PGI_SKY: each point's sky
 *   irradiance (vtkPointGISkyPass), and so the camera G-buffer that carries it;
 *   PGI_LIGHT_VIEW: besides PGI_LIGHT_SIDE, a light's own value, carried by its
 *   light views' keys (see below); 0: nothing.
 */
#ifndef vtkPointGISettings_h
#define vtkPointGISettings_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkType.h"                // for vtkIdType

#include <string>

#define PGI_LIGHT_SIDE 1u
#define PGI_CAMERA 2u
#define PGI_INDIRECT 4u
#define PGI_SHADING 8u
#define PGI_DISPLAY 16u
#define PGI_SKY 32u
/// A light's own value (its position, aim, cone, intensity, colour, the sun's direction
/// and irradiance): it reaches the light side only through that light's views, whose
/// records are imported with their values ("light/k"), so it is in their keys.
#define PGI_LIGHT_VIEW 64u
/// With a group in Builder::Settings: leave the PGI_LIGHT_VIEW settings out (a stage
/// that reads the light views, whose content keys carry them: the light side keeps its
/// slots per light view, vtkPointGIPass::PartialLightUpdates).
#define PGI_EXCEPT_LIGHT_VIEWS (1u << 31)

// clang-format off
#define PGI_SETTINGS(X)                                                                                       \
  X(LightMode, ENUM, 1, 0, 6, "explicit,automatic,follow view's first spot light,sun and sky,point lights,follow view's lights,automatic spot", "", "", "light_mode", \
    PGI_LIGHT_SIDE | PGI_SKY, "the light: a spot as set, the light that fits the scene (sun and sky outdoors, a spot indoors), the view's first spot, the sun and the sky, point lights, all the view's lights, or a spot placed over the data") \
  X(SunAzimuth, DOUBLE, 135, 0, 360, "", "--sun-azimuth", "", "sun_azimuth", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY,                 \
    "sun azimuth in degrees, clockwise from north (+y projected on the ground) seen from above")             \
  X(SunElevation, DOUBLE, 45, 0, 90, "", "--sun-elevation", "", "sun_elevation", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY,            \
    "sun elevation in degrees above the ground plane (normal to the up direction)")                          \
  X(SunAngularDiameter, DOUBLE, 0.53, 0, 10, "", "--sun-angular-diameter", "", "sun_angular_diameter", PGI_LIGHT_SIDE | PGI_SHADING, \
    "the sun's angular diameter in degrees: shadows whose penumbra widens with the distance to the occluder, 0.53 for the real sun (0: hard shadows)") \
  X(SunIrradiance, DOUBLE, 3.14159265358979, 0, 1e30, "", "--sun-irradiance", "", "sun_irradiance",           \
    PGI_LIGHT_SIDE | PGI_LIGHT_VIEW, "sun's direct normal irradiance (DNI) in W/m^2 on a surface facing it (negative values refused)") \
  X(SkyIrradiance, DOUBLE, 0.8, 0, 1e30, "", "--sky-irradiance", "", "sky_irradiance",                         \
    PGI_SKY, "sky's diffuse horizontal irradiance (DHI) in W/m^2 on an open horizontal surface (0: no sky)") \
  X(SkyModel, ENUM, 2, 0, 2, "uniform,cie-overcast,cie-clear", "--sky-model", "", "sky_model",                  \
    PGI_SKY, "the sky's luminance distribution (CIE S 011 overcast and clear follow the sun)") \
  X(SkySamples, INT, 64, 8, 1024, "", "--sky-samples", "", "sky_samples", PGI_SKY,          \
    "sky directions whose visibility each point gets, once per geometry or sky change: smoother sky shadows, cost linear") \
  X(SkyMapResolution, INT, 256, 64, 4096, "", "--sky-map-resolution", "", "sky_map_resolution",                  \
    PGI_SKY, "side in texels of each sky direction's depth map: finer sky occlusion, cost grows with its square") \
  X(Latitude, DOUBLE, 0, -90, 90, "", "--latitude", "", "latitude", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY,                           \
    "the data's latitude in degrees (north positive), for the sun's position at --sun-date")                \
  X(LocationFromCRS, BOOL, 1, 0, 1, "", "", "--no-crs-location", "location_from_crs", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY, \
    "with --sun-date: the place from the data's CRS (LAS/LAZ), through PROJ, where it has one (off: --latitude, --longitude)") \
  X(Longitude, DOUBLE, 0, -180, 180, "", "--longitude", "", "longitude", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY,                       \
    "the data's longitude in degrees (east positive), for the sun's position at --sun-date")                \
  X(LightCutoffAngle, DOUBLE, 45, 0.1, 89, "", "--light-cutoff-angle", "", "light_cutoff_angle", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW, \
    "spot half-angle in degrees beyond which there is no light")                                            \
  X(LightBeamAngle, DOUBLE, 35, 0, 89, "", "--light-beam-angle", "", "light_beam_angle", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW,      \
    "spot half-angle in degrees of full intensity, linear in angle to 0 at the cutoff")                      \
  X(LightIntensity, DOUBLE, 3.14159265358979, 0, 1e30, "", "--light-intensity", "", "light_intensity",        \
    PGI_LIGHT_SIDE | PGI_LIGHT_VIEW, "spot radiant intensity in W/sr (negative values refused; automatic mode: irradiance in W/m^2 at the aim point)") \
  X(Shadows, BOOL, 1, 0, 1, "", "", "--no-shadows", "shadows", PGI_LIGHT_SIDE,      \
    "shadows from the shadow map (the light G-buffer)")                                                       \
  X(ShadowMapResolution, INT, 1024, 64, 8192, "", "--shadow-map-resolution", "",      \
    "shadow_map_resolution", PGI_LIGHT_SIDE,                                                    \
    "shadow-map (light G-buffer) side in texels; cost grows with its square")                                \
  X(ShadowBias, DOUBLE, 1.5, 0, 100, "", "--shadow-bias", "", "shadow_bias", PGI_LIGHT_SIDE,                                                                             \
    "slope-scaled shadow bias in shadow-map texels: raise against acne, lower against light leaking")        \
  X(TwoSided, BOOL, 0, 0, 1, "", "--two-sided", "", "two_sided", PGI_CAMERA | PGI_LIGHT_SIDE | PGI_SKY,             \
    "draw back-facing splats flipped instead of culling them (clouds without consistently oriented normals)") \
  X(Bounces, INT, 3, 0, 8, "", "--bounces", "", "bounces_requested", PGI_LIGHT_SIDE,              \
    "indirect bounces: 0 is direct light only, K the light reflected up to K times")                        \
  X(BounceThreshold, DOUBLE, 0.01, 0, 1, "", "--bounce-threshold", "", "bounce_threshold", PGI_LIGHT_SIDE, "stop bouncing once the next bounce would carry under this fraction of the first's flux") \
  X(PreviousVPLOnly, BOOL, 1, 0, 1, "", "--previous-vpl-only", "--direct-and-previous",   \
    "previous_vpl_only", PGI_LIGHT_SIDE,                                                                      \
    "VPLs pass on only their previous VPL's light and every bounce shades the image (off: the paper's "      \
    "figure 3, 2 shading passes)")                                                                            \
  X(NumberOfVPLs, INT, 256, 1, 1024, "", "--vpls", "", "vpls", PGI_LIGHT_SIDE,                       \
    "virtual point lights per bounce: smoother indirect light, shading cost grows linearly")                 \
  X(ISMResolution, INT, 0, 0, 512, "", "--ism-resolution", "", "ism_resolution", PGI_LIGHT_SIDE,                                                                             \
    "imperfect-shadow-map tile side, 8..512, or 0: automatic, the VPLs share the ISM atlas")                 \
  X(ISMAtlasResolution, INT, 1024, 64, 8192, "", "--ism-atlas", "",                   \
    "ism_atlas_resolution", PGI_LIGHT_SIDE, "ISM atlas side the automatic tile size fills")    \
  X(Interleave, INT, 4, 1, 8, "1,2,4,8", "--interleave", "", "interleave", PGI_INDIRECT,       \
    "S x S interleaved sub-images, each shaded by 1/S^2 of the VPLs")                                         \
  X(PullPushIterations, INT, 2, 0, 8, "", "--pull-push", "", "pull_push", PGI_LIGHT_SIDE, \
    "pull-push iterations filling the ISMs' holes")                                                           \
  X(ISMBias, DOUBLE, 0.03, 0, 1, "", "--ism-bias", "", "ism_bias", PGI_LIGHT_SIDE,  \
    "ISM depth bias relative to the distance: higher, less false self-shadowing and thinner indirect shadows") \
  X(GeometryClamp, DOUBLE, 8, 0, 1000, "", "--clamp", "", "geometry_clamp", PGI_LIGHT_SIDE,                                                                             \
    "the 1/d^2 term uses at least this many mean point spacings (0: none): no fireflies next to VPLs")      \
  X(Filter, BOOL, 1, 0, 1, "", "", "--no-filter", "filter", PGI_INDIRECT,                           \
    "the geometry-aware filter merging the interleaved sub-images")                                           \
  X(DirectLighting, BOOL, 1, 0, 1, "", "", "--no-direct", "direct", PGI_SHADING,                   \
    "direct light in the output (off: indirect light only)")                                                  \
  X(IndirectVisibility, BOOL, 1, 0, 1, "", "", "--no-indirect-visibility", "indirect_visibility", PGI_LIGHT_SIDE, "ISM visibility for indirect light (off: every VPL visible, for references)") \
  X(Exposure, DOUBLE, 0, 0, 1e6, "", "--exposure", "", "exposure", PGI_DISPLAY,                  \
    "linear multiplier before tone mapping, or 0: automatic, from the image's log-average luminance (negative values refused); the HDR values are never changed")                               \
  X(ToneMapping, ENUM, 3, 0, 4, "clamp,reinhard,exponential,aces,none", "--tone-mapping", "", \
    "tone_mapping", PGI_DISPLAY,                                                                              \
    "tone-mapping operator, then sRGB encoding (none: linear values for the view's own tone mapping)")       \
  X(CacheLightStages, BOOL, 1, 0, 1, "", "", "--no-light-cache", "cache_light_stages", 0u,                 \
    "keep the light side (light G-buffer, VPLs, ISMs) while the light, points and GI settings stand")        \
  X(PartialLightUpdates, BOOL, 1, 0, 1, "", "", "--no-partial-light-updates",                            \
    "partial_light_updates", 0u,                                                                             \
    "several light views (previous-VPL-only chain): a light change remakes only that light's VPLs and ISMs, the other lights' kept") \
  X(CacheCameraGBuffer, BOOL, 1, 0, 1, "", "", "--no-camera-cache",                    \
    "cache_camera_gbuffer", 0u, "keep the camera G-buffer while the camera, viewport, points and splats stand") \
  X(CacheIndirectLight, BOOL, 1, 0, 1, "", "", "--no-indirect-cache",                  \
    "cache_indirect_light", PGI_SHADING, "diffuse scenes: each point keeps its filtered indirect light while only the camera moves") \
  X(LightSidePointBudget, BIGINT, 1000000, 0, 1e9, "", "--light-side-budget", "",                          \
    "light_side_point_budget", PGI_LIGHT_SIDE,                                                                \
    "ISM and redistribution stages on a stratified subset of at most this many points (0: all)")             \
  X(PointSpriteSplats, BOOL, 1, 0, 1, "", "", "--quad-splats", "point_sprite_splats", PGI_CAMERA,           \
    "draw small camera G-buffer splats as point sprites (off: every splat a quad)")                          \
  X(ClipSplatsAtEdges, BOOL, 1, 0, 1, "", "", "--no-edge-clip", "clip_splats_at_edges", PGI_LIGHT_SIDE | PGI_CAMERA | PGI_SKY, "cut each splat by the planes of the surfaces meeting its own at a sharp edge") \
  X(ProgressiveFrames, INT, 1, 1, 1024, "", "--accumulate", "", "progressive_frames", 0u,                 \
    "still frames averaged while nothing changes, each with new VPLs, interleave pattern and sub-pixel offset: the image converges and its edges are anti-aliased; each costs one full frame (1: no accumulation)") \
  X(RefinePoints, BIGINT, 500000, 0, 1e9, "", "--refine-points", "", "refine_points", 0u, \
    "clouds of more points get a first picture in seconds, refined while nothing changes: the sky's per-point visibility in batches of directions over still frames (vtkPointGISkyPass::PlanBatches), the edge clip planes computed in the background (0: everything in the first frame)") \
  X(InteractivePointBudget, BIGINT, 1000000, 0, 1e9, "", "--interactive-budget", "", "interactive_point_budget", 0u, \
    "while the camera moves (interactive renders): the camera G-buffer draws a stratified subset of at most this many points with larger splats; still renders draw every point (0: all points always)")
// clang-format on

/**
 * The settings ParaView shows: X(Name, Property, CType). The "Point Cloud GI"
 * representation has the property Property (Plugin/Representation/PointGI.xml),
 * its member Property and setter SetProperty(CType) (vtkPointGIRepresentation),
 * which validate as the pass does and forward to vtkPointGIPass::Set<Name>.
 */
#define PGI_SETTING_PROPERTIES(X)                                                                  \
  X(LightMode, GILightMode, int)                                                                   \
  X(LightCutoffAngle, GILightCutoffAngle, double)                                                  \
  X(LightBeamAngle, GILightBeamAngle, double)                                                      \
  X(LightIntensity, GILightIntensity, double)                                                      \
  X(SunAzimuth, GISunAzimuth, double)                                                              \
  X(SunElevation, GISunElevation, double)                                                          \
  X(SunAngularDiameter, GISunAngularDiameter, double)                                              \
  X(SunIrradiance, GISunIrradiance, double)                                                        \
  X(SkyIrradiance, GISkyIrradiance, double)                                                        \
  X(SkyModel, GISkyModel, int)                                                                     \
  X(SkySamples, GISkySamples, int)                                                                 \
  X(SkyMapResolution, GISkyMapResolution, int)                                                     \
  X(Latitude, GILatitude, double)                                                                  \
  X(LocationFromCRS, GILocationFromCRS, int)                                                      \
  X(Longitude, GILongitude, double)                                                                \
  X(Shadows, GIShadows, int)                                                                       \
  X(ShadowMapResolution, GIShadowMapResolution, int)                                               \
  X(ShadowBias, GIShadowBias, double)                                                              \
  X(Bounces, GIBounces, int)                                                                       \
  X(BounceThreshold, GIBounceThreshold, double)                                                    \
  X(PreviousVPLOnly, GIPreviousVPLOnly, int)                                                       \
  X(NumberOfVPLs, GIVPLs, int)                                                                     \
  X(ISMResolution, GIISMResolution, int)                                                           \
  X(ISMAtlasResolution, GIISMAtlasResolution, int)                                                 \
  X(Interleave, GIInterleave, int)                                                                 \
  X(PullPushIterations, GIPullPush, int)                                                           \
  X(ISMBias, GIISMBias, double)                                                                    \
  X(GeometryClamp, GIGeometryClamp, double)                                                        \
  X(Filter, GIFilter, int)                                                                         \
  X(DirectLighting, GIDirect, int)                                                                 \
  X(Exposure, GIExposure, double)                                                                  \
  X(ToneMapping, GIToneMapping, int)                                                               \
  X(CacheCameraGBuffer, GICacheCameraGBuffer, int)                                                 \
  X(CacheIndirectLight, GICacheIndirectLight, int)                                                 \
  X(ClipSplatsAtEdges, GIClipSplatsAtEdges, int)                                                   \
  X(ProgressiveFrames, GIProgressiveFrames, int)                                                   \
  X(InteractivePointBudget, GIInteractivePointBudget, int)                                       \
  X(RefinePoints, GIRefinePoints, int)

/**
 * The three-component settings: X(Name, X0, Y0, Z0, KIND, Flag, Property,
 * JSONKey, Groups, Doc). KIND: POINT (world coordinates), DIRECTION (world, any
 * length; (0, 0, 0) means automatic where the Doc says so), COLOR (linear RGB,
 * no negative component). Flag takes "x,y,z"; Property is the "Point Cloud GI"
 * representation's 3-element property ("" when ParaView does not show it). The
 * pass has Set<Name>(x, y, z), Set<Name>(const double[3]) and Get<Name>.
 */
#define PGI_VECTOR_SETTINGS(X)                                                                     \
  X(LightPosition, 0, 0, 1, POINT, "--light-position", GILightPosition, "light_position",           \
    PGI_LIGHT_SIDE | PGI_LIGHT_VIEW, "spot position (explicit light mode), world coordinates")                        \
  X(LightFocalPoint, 0, 0, 0, POINT, "--light-focal-point", GILightFocalPoint, "light_focal_point", \
    PGI_LIGHT_SIDE | PGI_LIGHT_VIEW, "the point the spot aims at (explicit light mode), world coordinates")           \
  X(LightColor, 1, 1, 1, COLOR, "--light-color", GILightColor, "light_color", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW,       \
    "spot colour, linear RGB multiplying its intensity")                                              \
  X(SunDirection, 0, 0, 0, DIRECTION, "--sun-direction", GISunDirection, "sun_direction",           \
    PGI_LIGHT_SIDE | PGI_LIGHT_VIEW | PGI_SKY, "direction towards the sun, world (0,0,0: from the sun's azimuth and elevation)") \
  X(SunColor, 1, 1, 1, COLOR, "--sun-color", GISunColor, "sun_color", PGI_LIGHT_SIDE | PGI_LIGHT_VIEW,               \
    "sun colour, linear RGB multiplying its irradiance")                                              \
  X(SkyColor, 1, 1, 1, COLOR, "--sky-color", GISkyColor, "sky_color", PGI_SKY,   \
    "sky colour, linear RGB multiplying its irradiance")                                              \
  X(UpDirection, 0, 0, 0, DIRECTION, "--up", GIUpDirection, "up_direction", PGI_LIGHT_SIDE | PGI_SKY, \
    "the data's up direction, world (0,0,0: automatic, from the data: +z for LAS/LAZ, else the normals or the shape)")

/// A setting's default from the table, e.g. PGI_SETTING_DEFAULT_VALUE(Bounces).
#define PGI_SETTING_DEFAULT_VALUE(Name) (pointgi::GetSettingInfo(pointgi::SettingId::Name).Default)

/// The C++ type of each TYPE (vtkPointGIPass's members).
#define PGI_SETTING_CTYPE_BOOL bool
#define PGI_SETTING_CTYPE_INT int
#define PGI_SETTING_CTYPE_BIGINT vtkIdType
#define PGI_SETTING_CTYPE_DOUBLE double
#define PGI_SETTING_CTYPE_ENUM int

/// Settings whose values below Min are refused (an error), not clamped: a
/// negative exposure or intensity would give a silently black image.
#define PGI_SETTING_REFUSES_BELOW_MIN(id)                                                          \
  (id == SettingId::Exposure || id == SettingId::LightIntensity || id == SettingId::SunIrradiance ||   \
    id == SettingId::SkyIrradiance)
/// Settings whose infinite values are refused, not clamped (an infinite intensity).
#define PGI_SETTING_REFUSES_INFINITE(id)                                                           \
  (id == SettingId::LightIntensity || id == SettingId::SunIrradiance || id == SettingId::SkyIrradiance)

/// How many of ToneMapping's choices users pick from (the last, none, is set by the representation).
#define PGI_SETTING_USER_CHOICES_ToneMapping 4

namespace pointgi
{
enum class SettingType
{
  BOOL,
  INT,
  BIGINT,
  DOUBLE,
  ENUM
};

enum class SettingId
{
#define PGI_SETTING_ID(Name, ...) Name,
  PGI_SETTINGS(PGI_SETTING_ID)
#undef PGI_SETTING_ID
    Count
};
constexpr int NumberOfSettings = static_cast<int>(SettingId::Count);

struct SettingInfo
{
  const char* Name;
  SettingType Type;
  double Default;
  double Min;
  double Max;
  const char* Choices;
  const char* Flag;
  const char* OffFlag;
  const char* Property; ///< from PGI_SETTING_PROPERTIES; "" when ParaView does not show it
  const char* JSONKey;
  unsigned Groups;
  const char* Doc;
};

/// The row of a setting.
POINTGIRENDERING_EXPORT const SettingInfo& GetSettingInfo(SettingId id);
/// The row named `name` (vtkPointGIPass's name, e.g. "Bounces"), or nullptr.
POINTGIRENDERING_EXPORT const SettingInfo* FindSettingInfo(const std::string& name, SettingId* id = nullptr);

/**
 * A value made valid for the setting: clamped to [Min, Max], rounded for the
 * integer types (INT with Choices: down to the largest allowed value not above
 * it; ISMResolution: 1..7 become 8), 0/1 for BOOL. False (value untouched) for NaN, and for a value below Min
 * of a setting that refuses it rather than clamping it
 * (PGI_SETTING_REFUSES_BELOW_MIN: Exposure, LightIntensity), and for an
 * infinite one of a setting that refuses that (PGI_SETTING_REFUSES_INFINITE).
 */
POINTGIRENDERING_EXPORT bool ValidateSetting(SettingId id, double& value);

/// The name of ENUM choice `index` (INT: the allowed value); empty when out of range.
POINTGIRENDERING_EXPORT std::string GetSettingChoice(SettingId id, int index);
/// Index of `name` in the ENUM choices; -1 when it is not one.
POINTGIRENDERING_EXPORT int GetSettingChoiceIndex(SettingId id, const std::string& name);
/// Choices offered to users (ToneMapping: not "none").
POINTGIRENDERING_EXPORT int GetSettingUserChoices(SettingId id);

enum class VectorKind
{
  POINT,
  DIRECTION,
  COLOR
};

enum class VectorSettingId
{
#define PGI_VECTOR_SETTING_ID(Name, ...) Name,
  PGI_VECTOR_SETTINGS(PGI_VECTOR_SETTING_ID)
#undef PGI_VECTOR_SETTING_ID
    Count
};
constexpr int NumberOfVectorSettings = static_cast<int>(VectorSettingId::Count);

struct VectorSettingInfo
{
  const char* Name;
  double Default[3];
  VectorKind Kind;
  const char* Flag;
  const char* Property;
  const char* JSONKey;
  unsigned Groups;
  const char* Doc;
};

/// The row of a three-component setting.
POINTGIRENDERING_EXPORT const VectorSettingInfo& GetVectorSettingInfo(VectorSettingId id);
/// The row named `name` (e.g. "SunDirection"), or nullptr.
POINTGIRENDERING_EXPORT const VectorSettingInfo* FindVectorSettingInfo(
  const std::string& name, VectorSettingId* id = nullptr);
/**
 * False (value untouched) when a component is NaN or infinite, or, for a
 * COLOR, negative: such a light would put NaN or negative light into the
 * image. An error message for users in `why`.
 */
POINTGIRENDERING_EXPORT bool ValidateVectorSetting(
  VectorSettingId id, const double value[3], std::string* why = nullptr);

/// The table as JSON (name, type, default, min, max, choices, flags, property, JSON key, groups,
/// doc); the three-component settings follow with type "vec3", a 3-element default and kind.
POINTGIRENDERING_EXPORT std::string GetSettingsTableJSON();
}

#endif
