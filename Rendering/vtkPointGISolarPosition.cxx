#include "vtkPointGISolarPosition.h"

#include <libnova/julian_day.h>
#include <libnova/precession.h>
#include <libnova/solar.h>
#include <libnova/transform.h>

#include <cmath>
#include <cstdio>
#include <regex>

bool vtkPointGISolarPosition::ParseDateTime(
  const std::string& text, double& julianDayUT, std::string* why)
{
  static const std::regex iso(
    R"(^(\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2})(?::(\d{2}(?:\.\d+)?))?(Z|([+-])(\d{2}):?(\d{2}))$)");
  std::smatch m;
  auto fail = [&](const std::string& reason) {
    if (why)
    {
      *why = "'" + text + "': " + reason;
    }
    return false;
  };
  if (!std::regex_match(text, m, iso))
  {
    return fail("not a date and time YYYY-MM-DDTHH:MM[:SS]+HH:MM (an ISO 8601 local time with its "
                "UTC offset, or Z for UTC)");
  }
  const int year = std::stoi(m[1]), month = std::stoi(m[2]), day = std::stoi(m[3]);
  const int hour = std::stoi(m[4]), minute = std::stoi(m[5]);
  const double second = m[6].matched ? std::stod(m[6]) : 0.0;
  int offsetMinutes = 0;
  if (m[7] != "Z")
  {
    const int oh = std::stoi(m[9]), om = std::stoi(m[10]);
    if (oh > 14 || om > 59)
    {
      return fail("the UTC offset must be within +-14:00");
    }
    offsetMinutes = (m[8] == "-" ? -1 : 1) * (60 * oh + om);
  }
  static const int days[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (month < 1 || month > 12)
  {
    return fail("no month " + std::to_string(month));
  }
  if (day < 1 || day > days[month - 1] + (month == 2 && leap ? 1 : 0))
  {
    return fail("no day " + std::to_string(day) + " in that month");
  }
  if (hour > 23 || minute > 59 || second >= 60.0)
  {
    return fail("the time must be within 00:00:00 and 23:59:59");
  }
  ln_date d;
  d.years = year;
  d.months = month;
  d.days = day;
  d.hours = hour;
  d.minutes = minute;
  d.seconds = second;
  // The local time minus its offset is UT.
  julianDayUT = ln_get_julian_day(&d) - offsetMinutes / 1440.0;
  return true;
}

void vtkPointGISolarPosition::Compute(double julianDayUT, double latitudeDeg, double longitudeDeg,
  double& azimuthDeg, double& elevationDeg)
{
  // libnova's solar equatorial coordinates are referred to the equinox of
  // J2000; the hour angle needs those of the date: precess them (Meeus 21),
  // else the sun runs 0.33 degree (~80 s) late by 2024.
  ln_equ_posn j2000, equ;
  ln_get_solar_equ_coords(julianDayUT, &j2000);
  ln_get_equ_prec(&j2000, julianDayUT, &equ);
  ln_lnlat_posn observer;
  observer.lat = latitudeDeg;
  observer.lng = longitudeDeg; // libnova: east positive
  ln_hrz_posn hrz;
  ln_get_hrz_from_equ(&equ, &observer, julianDayUT, &hrz);
  // libnova: 0 = south, 90 = west; here clockwise from north: 180 = south, 270 = west.
  azimuthDeg = std::fmod(hrz.az + 180.0, 360.0);
  if (azimuthDeg < 0.0)
  {
    azimuthDeg += 360.0;
  }
  elevationDeg = hrz.alt;
}

bool vtkPointGISolarPosition::Compute(const std::string& dateTime, double latitudeDeg,
  double longitudeDeg, double& azimuthDeg, double& elevationDeg, std::string* why)
{
  if (!std::isfinite(latitudeDeg) || latitudeDeg < -90.0 || latitudeDeg > 90.0)
  {
    if (why)
    {
      *why = "the latitude must be in [-90, 90] degrees";
    }
    return false;
  }
  if (!std::isfinite(longitudeDeg) || longitudeDeg < -180.0 || longitudeDeg > 180.0)
  {
    if (why)
    {
      *why = "the longitude must be in [-180, 180] degrees";
    }
    return false;
  }
  double jd = 0.0;
  if (!ParseDateTime(dateTime, jd, why))
  {
    return false;
  }
  Compute(jd, latitudeDeg, longitudeDeg, azimuthDeg, elevationDeg);
  return true;
}
