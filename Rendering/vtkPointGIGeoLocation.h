/**
 * @file   vtkPointGIGeoLocation.h
 * @brief  Latitude and longitude of a point of georeferenced data, from its CRS (PROJ).
 *
 * LAS/LAZ data carry their coordinate reference system (vtkPointGILASReader's
 * "CRS" field data: OGC or ESRI WKT). PROJ (Debian libproj-dev) transforms a
 * point of the data's coordinates to WGS 84 (EPSG:4326, normalised to
 * longitude, latitude), so that the sun's position at a date
 * (vtkPointGIPass::SetSunDate) needs no latitude and longitude from the user.
 */
#ifndef vtkPointGIGeoLocation_h
#define vtkPointGIGeoLocation_h

#include "PointGIRenderingModule.h" // for export macro

#include <string>

class POINTGIRENDERING_EXPORT vtkPointGIGeoLocation
{
public:
  /**
   * Latitude and longitude (degrees, north and east positive) of `xyz` in the
   * CRS `crs` (WKT, PROJ string or "EPSG:n"). False, with the reason in `why`,
   * when PROJ cannot read the CRS or transform the point.
   */
  static bool LatitudeLongitude(const std::string& crs, const double xyz[3], double& latitude,
    double& longitude, std::string* why = nullptr);
};

#endif
