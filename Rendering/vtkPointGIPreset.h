/**
 * @class   vtkPointGIPreset
 * @brief   Named quality presets of vtkPointGIPass: the one table of Fast, Balanced, Quality.
 *
 * A preset sets the settings that trade frame time against error on a
 * vtkPointGIPass; every other setting (light, materials, exposure, bias,
 * clamp, filter) is left alone. The values were picked from the measured
 * time-against-error front of `./pointgi bench accuracy` (Cornell and
 * cornell-glossy, 100k points, 256 x 192, Mitsuba references; README,
 * "### Presets", has the measured frame times and errors). Fast is the
 * cheapest point of the front; Quality the cheapest within 1% of its lowest
 * relMSE; Balanced the front point at the knee with at least 256 VPLs
 * (relMSE hardly sees the VPL count, the indirect part's error does). ISM
 * resolution and pull-push changed the error by under 1% there, so they stay
 * low:
 *
 * | setting                | FAST | BALANCED | QUALITY |
 * |------------------------|------|----------|---------|
 * | Bounces                | 1    | 2        | 3       |
 * | NumberOfVPLs           | 64   | 256      | 1024    |
 * | Interleave             | 4    | 4        | 4       |
 * | ISMResolution          | 32   | 32       | 64      |
 * | PullPushIterations     | 2    | 2        | 2       |
 * | ShadowMapResolution    | 512  | 1024     | 1024    |
 *
 * CUSTOM (0) is "no preset": Apply() changes nothing, so the individual
 * settings stay as they are. The CLI (`--preset fast|balanced|quality|custom`,
 * later flags override), the ParaView representation (GIPreset: while it is
 * not Custom the preset's values replace the individual properties it covers)
 * and pvpython (`display.GIPreset = 'Balanced'`) all read this table.
 */
#ifndef vtkPointGIPreset_h
#define vtkPointGIPreset_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkObject.h"

class vtkPointGIPass;

class POINTGIRENDERING_EXPORT vtkPointGIPreset : public vtkObject
{
public:
  static vtkPointGIPreset* New();
  vtkTypeMacro(vtkPointGIPreset, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Presets
  {
    CUSTOM = 0,   ///< leave the settings alone
    FAST = 1,     ///< interactive: about the direct-light cost plus one cheap bounce
    BALANCED = 2, ///< the knee of the front
    QUALITY = 3   ///< lowest error measured, several times slower
  };

  /// The values a preset sets (see the table above).
  struct Settings
  {
    int Bounces;
    int NumberOfVPLs;
    int Interleave;
    int ISMResolution;
    int PullPushIterations;
    int ShadowMapResolution;
  };

  /// The values of a preset; false (s untouched) for CUSTOM or an unknown value.
  static bool GetSettings(int preset, Settings& s);

  /**
   * Sets the preset's values on pass; returns false and changes nothing for
   * CUSTOM, an unknown value or a null pass.
   */
  static bool Apply(vtkPointGIPass* pass, int preset);

  /// True when pass holds exactly the preset's values (false for CUSTOM).
  static bool Matches(vtkPointGIPass* pass, int preset);

  /// "custom", "fast", "balanced", "quality" ("unknown" otherwise).
  static const char* GetPresetName(int preset);

  /// The preset of a name (case-insensitive), -1 when unknown.
  static int GetPresetFromName(const char* name);

  /// "fast, balanced, quality, custom" (for messages).
  static const char* GetPresetNames();

protected:
  vtkPointGIPreset() = default;
  ~vtkPointGIPreset() override = default;

private:
  vtkPointGIPreset(const vtkPointGIPreset&) = delete;
  void operator=(const vtkPointGIPreset&) = delete;
};

#endif
