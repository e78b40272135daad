/**
 * @file   vtkPointGISolarPosition.h
 * @brief  The sun's azimuth and elevation for a date, time and place (libnova).
 *
 * The sun's apparent position comes from libnova (VSOP87 with nutation and
 * aberration, Meeus' algorithms): ln_get_solar_equ_coords for the equatorial
 * coordinates at the Julian day (UT), precessed from J2000 to the date
 * (ln_get_equ_prec), ln_get_hrz_from_equ for the horizontal coordinates at the
 * observer. The elevation is geometric (no atmospheric
 * refraction, which raises a low sun by up to half a degree), as pvlib's
 * `elevation` (against which Testing/Python/check_solar_position.py checks it,
 * within 0.1 degree). The azimuth is converted from libnova's (0 = south,
 * westward) to the surveying convention of vtkPointGIPass::SetSunAzimuth:
 * degrees clockwise from north.
 */
#ifndef vtkPointGISolarPosition_h
#define vtkPointGISolarPosition_h

#include "PointGIRenderingModule.h" // for export macro

#include <string>

class POINTGIRENDERING_EXPORT vtkPointGISolarPosition
{
public:
  /**
   * Parse an ISO 8601 local date and time with its UTC offset,
   * "YYYY-MM-DDTHH:MM[:SS[.fff]]+HH:MM" (or -HH:MM, or Z for UTC), into the
   * Julian day (UT). False, with the reason in `why`, for anything else or an
   * impossible date (month 13, February 30, hour 24, offset beyond 14 h).
   */
  static bool ParseDateTime(const std::string& text, double& julianDayUT, std::string* why = nullptr);

  /**
   * The sun's azimuth (degrees clockwise from north, [0, 360)) and geometric
   * elevation (degrees above the horizon, negative at night) at the Julian day
   * (UT) seen from latitude and longitude in degrees (north and east positive).
   */
  static void Compute(double julianDayUT, double latitudeDeg, double longitudeDeg,
    double& azimuthDeg, double& elevationDeg);

  /// ParseDateTime and Compute in one call; false (with `why`) when the text does not parse or
  /// latitude/longitude are out of range or not finite.
  static bool Compute(const std::string& dateTime, double latitudeDeg, double longitudeDeg,
    double& azimuthDeg, double& elevationDeg, std::string* why = nullptr);
};

#endif
