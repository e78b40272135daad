#include "vtkPointGIGeoLocation.h"

#include <proj.h>

#include <cmath>

bool vtkPointGIGeoLocation::LatitudeLongitude(const std::string& crs, const double xyz[3],
  double& latitude, double& longitude, std::string* why)
{
  auto fail = [why](const std::string& reason) {
    if (why)
    {
      *why = reason;
    }
    return false;
  };
  if (crs.empty())
  {
    return fail("the data has no CRS");
  }
  PJ_CONTEXT* ctx = proj_context_create();
  proj_log_level(ctx, PJ_LOG_NONE);
  PJ* transform = proj_create_crs_to_crs(ctx, crs.c_str(), "EPSG:4326", nullptr);
  PJ* normalized = transform ? proj_normalize_for_visualization(ctx, transform) : nullptr;
  bool ok = false;
  std::string reason;
  if (!normalized)
  {
    reason = std::string("PROJ cannot transform the CRS to WGS 84: ") +
      proj_context_errno_string(ctx, proj_context_errno(ctx));
  }
  else
  {
    PJ_COORD c = proj_coord(xyz[0], xyz[1], xyz[2], 0.0);
    PJ_COORD g = proj_trans(normalized, PJ_FWD, c);
    // Normalised for visualisation: x = longitude, y = latitude, in degrees.
    longitude = g.xy.x;
    latitude = g.xy.y;
    ok = std::isfinite(latitude) && std::isfinite(longitude) && std::fabs(latitude) <= 90.0 &&
      std::fabs(longitude) <= 360.0;
    if (!ok)
    {
      reason = "PROJ could not transform the data's centre to latitude and longitude";
    }
    if (longitude > 180.0)
    {
      longitude -= 360.0;
    }
  }
  if (normalized)
  {
    proj_destroy(normalized);
  }
  if (transform)
  {
    proj_destroy(transform);
  }
  proj_context_destroy(ctx);
  return ok ? true : fail(reason);
}
