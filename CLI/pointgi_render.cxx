// pointgi-render: render a point cloud (or a built-in scene) with PointGI, or
// with VTK's plain point mapper (--plain), to PNG, EXR and a timings JSON.
// `./pointgi render ...` runs it (under Xvfb when there is no display).
// Run with --help for the flags; they are a stable contract.

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationStringKey.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGIPreset.h"
#include "vtkPointGISceneSource.h"
#include "vtkPointGINormalEstimation.h"
#include "vtkPointGISceneAnalysis.h"
#include "vtkPointGISettings.h"
#include "vtkPointGISolarPosition.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cerrno>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <array>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// When the process started (the first picture's and the refined picture's times count from it).
const auto kProcessStart = std::chrono::steady_clock::now();

const char* kUsage =
  R"(usage: pointgi render [INPUT.vtp|.vtk|.ply] [options]

Renders a point cloud with PointGI (a spot, the sun and the sky, or point lights,
with shadows and global illumination) or, with --plain, with VTK's ordinary
point mapper.
Without INPUT, renders a built-in scene (--scene, default cornell).

Input
  INPUT                      .vtp/.vtu (VTK XML), .vtk (legacy), .ply, or .las/.laz
                             (prepared by pointgi-prepare first); points are used
                             whatever cells they have. Normals: the active normals
                             or an array named Normals.
  --scene NAME               built-in scene: cornell | sphere | plane |
                             cornell-glossy (the tall box glossy: Phong lobe) |
                             street (ground and two buildings: the outdoor case)
  --points N                 points of the built-in scene (default 100000)
  --seed S                   sampling seed of the built-in scene (default 1)

Preparation (INPUT goes through pointgi-prepare first when it is .las/.laz or
one of these is given; see pointgi-prepare --help)
  --estimate-normals [K]     estimate normals from K nearest neighbours (default 16)
  --search-radius R  --normals-backend pcl|vtk  --orientation up|none|x,y,z
  --albedo-from rgb|intensity|classification  --radius-scale S  --no-radius
  --copc-max-level L         COPC input: only the levels of detail 0 .. L

Image
  --width W  --height H      image size in pixels (default 800 x 600)
  --out FILE.png             tone-mapped LDR image (sRGB)
  --hdr FILE.exr             linear radiance, RGB float32 OpenEXR, top row first
  --timings FILE.json        median frame time over --frames, per-stage GPU times
  --frames F                 frames to render (default 1)
  --interactive              render every frame as an interactive one (as while the
                             camera moves in ParaView): the camera G-buffer from a
                             stratified subset of --interactive-budget points,
                             no accumulation
  (--accumulate N: each frame is the mean of N progressive still frames, written
                             to --out and --hdr; timings: the first one's time,
                             and accumulation_ms for all N)
  --plain                    VTK's plain point mapper instead of PointGI (the
                             baseline for speed ratios)
  --plain-point-size S       pixel size of --plain's points, [1, 64] (default 2)
  --orbit DEG                before each frame after the first, rotate the camera
                             about its focal point by DEG degrees (azimuth about
                             the view-up), for timing camera-only sequences
                             (default 0; [-360, 360])
  --light-orbit DEG          before each frame after the first, rotate the spot's
                             position about its focal point by DEG degrees (about
                             the camera's view-up, or about the camera's right axis
                             when the spot lies on that line), for timing frames
                             after a light change (default 0; [-360, 360])
  --point-light-step x,y,z   before each frame after the first, move the last
                             --point-light-position by x,y,z (world), for timing
                             frames after one of several lights changes

Camera (defaults: the scene's camera, or outside the data looking at it)
  --camera-position x,y,z  --camera-focal-point x,y,z  --camera-view-up x,y,z
  --camera-view-angle DEG    VTK's vertical view angle

Lights
  --lights LIST              spot (default), sun, sky, point, comma-separated, in any
                             combination (spot,sun,sky,point: all of them; a light
                             left out is off); a --sun-* or --sky-* flag without
                             --lights means sun,sky, a --point-light-position point
  --point-light-position x,y,z  --point-light-intensity W_PER_SR  --point-light-color r,g,b
                             a point light (repeat for several: the k-th intensity and
                             colour go with the k-th position; defaults 1 W/sr, white)
  --sun-date YYYY-MM-DDTHH:MM[:SS]+HH:MM
                             the sun's position at this local time (UTC offset, or
                             Z), at --latitude and --longitude (libnova; north +y)
  Sun: --sun-azimuth, --sun-elevation (or --sun-direction), --sun-irradiance
  (DNI, W/m^2), --sun-color, --latitude, --longitude, --up; sky: --sky-irradiance (DHI,
  W/m^2), --sky-model, --sky-color, --sky-samples, --sky-map-resolution: see Rendering settings

Spot light (defaults: the scene's spot, or above the data's centre covering it)
  --light-position x,y,z  --light-focal-point x,y,z  --light-color r,g,b
  --light-cutoff-angle, --light-beam-angle, --light-intensity: see Rendering settings
                             below; here their defaults are the scene's spot, or for
                             files the automatic spot with intensity pi d^2 (a white
                             surface at the aim point has radiance 1)

Material and splats
  --albedo-array NAME        float RGB array (linear [0,1]) or unsigned char RGB
                             (sRGB); default "albedo" when present, else solid
  --albedo-color r,g,b       solid albedo when there is no albedo array (default 0.7)
  --splat-scale S            multiplies the splat radius (default 1)

Presets
  --preset NAME              fast | balanced | quality | custom: sets --bounces,
                             --vpls, --interleave, --ism-resolution, --pull-push and
                             --shadow-map-resolution from the measured presets
                             (README, Presets); flags after it override, custom
                             changes nothing

  --settings-json            print the settings table (below) as JSON
  -h, --help                 this text
)";

struct Options
{
  std::string Input;
  std::vector<std::string> Prepare; // pointgi-prepare's flags
  std::string Self;                 // argv[0], to find pointgi-prepare beside it
  std::string Scene;
  long Points = 100000;
  long Seed = 1;
  int Width = 800;
  int Height = 600;
  std::string Out, Hdr, Timings;
  int Frames = 1;
  bool Interactive = false;
  bool Plain = false;
  double PlainPointSize = 2.0;
  double Orbit = 0.0;      // camera azimuth per frame, degrees
  double LightOrbit = 0.0; // spot position rotation per frame, degrees
  double PointLightStep[3] = { 0.0, 0.0, 0.0 }; // the last point light's move per frame
  bool PointLightSteps = false;
  bool HasCamPos = false, HasCamFocal = false, HasCamUp = false, HasCamAngle = false;
  double CamPos[3], CamFocal[3], CamUp[3], CamAngle = 30;
  std::string AlbedoArray;
  bool HasAlbedoColor = false;
  double AlbedoColor[3] = { 0.7, 0.7, 0.7 };
  double SplatScale = 1.0;
  std::string Preset = "custom";
  // The rendering settings of the table (Rendering/vtkPointGISettings.h) given
  // by a flag or a preset: setting index -> value; the others keep the pass's
  // defaults, which come from the same table.
  std::map<int, double> Settings;
  // The three-component settings given by a flag (PGI_VECTOR_SETTINGS): index -> x, y, z.
  std::map<int, std::array<double, 3>> Vectors;
  // --lights: the light types asked for (spot, sun); empty: the light mode's default (the spot).
  std::vector<std::string> Lights;
  bool SunFlags = false; // a --sun-* flag was given
  std::string SunDate;    // --sun-date (validated while parsing)
  // --point-light-position / -intensity / -color: the k-th of each make point light k.
  std::vector<std::array<double, 3>> PointPositions, PointColors;
  std::vector<double> PointIntensities;
};

struct UsageError
{
  std::string Message;
};

bool ParseDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

bool ParseLong(const std::string& s, long& v)
{
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && end && *end == '\0';
}

// A flag of the settings table (Rendering/vtkPointGISettings.h) at argv[i]:
// parsed into o.Settings by the setting's type and range; false when `a` is
// not a table flag.
bool ParseSettingFlag(Options& o, const std::string& a, int& i, int argc, char* argv[])
{
  for (int k = 0; k < pointgi::NumberOfSettings; ++k)
  {
    const pointgi::SettingId id = static_cast<pointgi::SettingId>(k);
    const pointgi::SettingInfo& info = pointgi::GetSettingInfo(id);
    if (info.Type == pointgi::SettingType::BOOL)
    {
      if ((*info.Flag && a == info.Flag) || (*info.OffFlag && a == info.OffFlag))
      {
        o.Settings[k] = (*info.Flag && a == info.Flag) ? 1.0 : 0.0;
        return true;
      }
      continue;
    }
    if (!*info.Flag || a != info.Flag)
    {
      continue;
    }
    if (i + 1 >= argc)
    {
      throw UsageError{ "option " + a + " needs a value" };
    }
    const std::string v = argv[++i];
    std::ostringstream range;
    if (info.Type == pointgi::SettingType::DOUBLE)
    {
      range << "[" << info.Min << ", " << info.Max << "]";
    }
    else
    {
      range << "[" << static_cast<long long>(info.Min) << ", " << static_cast<long long>(info.Max) << "]";
    }
    if (info.Type == pointgi::SettingType::ENUM)
    {
      const int index = pointgi::GetSettingChoiceIndex(id, v);
      if (index < 0 || index >= pointgi::GetSettingUserChoices(id))
      {
        std::string names;
        for (int c = 0; c < pointgi::GetSettingUserChoices(id); ++c)
        {
          names += (c ? ", " : "") + pointgi::GetSettingChoice(id, c);
        }
        throw UsageError{ "unknown " + a + " '" + v + "' (choose " + names + ")" };
      }
      o.Settings[k] = index;
      return true;
    }
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    const bool integer = info.Type != pointgi::SettingType::DOUBLE;
    if (v.empty() || !end || *end != '\0' || !std::isfinite(d) || (integer && d != std::floor(d)))
    {
      throw UsageError{ "option " + a + (integer ? " needs an integer" : " needs a number") +
        ", got '" + v + "'" };
    }
    if (d < info.Min || d > info.Max)
    {
      throw UsageError{ "option " + a + " must be in " + range.str() + ", got " + v };
    }
    if (integer && *info.Choices && pointgi::GetSettingChoiceIndex(id, v) < 0)
    {
      throw UsageError{ "option " + a + " must be one of " + std::string(info.Choices) + ", got " + v };
    }
    if (id == pointgi::SettingId::ISMResolution && d > 0 && d < 8)
    {
      throw UsageError{ "--ism-resolution must be 0 (automatic) or in [8, 512]" };
    }
    o.Settings[k] = d;
    return true;
  }
  return false;
}

// The value "x,y,z" of option `flag`: three finite numbers, or a UsageError.
void ParseVec3(const std::string& flag, const std::string& v, double out[3])
{
  std::stringstream ss(v);
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ','))
  {
    double d;
    if (n >= 3 || !ParseDouble(part, d) || !std::isfinite(d))
    {
      n = -1;
      break;
    }
    out[n++] = d;
  }
  if (n != 3)
  {
    throw UsageError{ "option " + flag + " needs three numbers x,y,z, got '" + v + "'" };
  }
}

// A flag of the three-component settings (PGI_VECTOR_SETTINGS) at argv[i],
// "x,y,z": parsed into o.Vectors (finite numbers; colours non-negative); false
// when `a` is not one of their flags.
bool ParseVectorFlag(Options& o, const std::string& a, int& i, int argc, char* argv[])
{
  for (int k = 0; k < pointgi::NumberOfVectorSettings; ++k)
  {
    const pointgi::VectorSettingId id = static_cast<pointgi::VectorSettingId>(k);
    const pointgi::VectorSettingInfo& info = pointgi::GetVectorSettingInfo(id);
    if (!*info.Flag || a != info.Flag)
    {
      continue;
    }
    if (i + 1 >= argc)
    {
      throw UsageError{ "option " + a + " needs a value" };
    }
    std::array<double, 3> out{};
    ParseVec3(a, argv[++i], out.data());
    std::string why;
    if (!pointgi::ValidateVectorSetting(id, out.data(), &why))
    {
      throw UsageError{ "option " + a + ": " + why };
    }
    o.Vectors[k] = out;
    return true;
  }
  return false;
}

// One --help entry: the flags in a 29-column field, the text wrapped at 92 columns.
std::string WrapUsage(const std::string& flags, const std::string& text)
{
  std::string line = "  " + flags;
  line += line.size() < 29 ? std::string(29 - line.size(), ' ') : std::string("\n") + std::string(29, ' ');
  std::istringstream words(text);
  std::string word;
  size_t col = line.size() - line.rfind('\n') - 1;
  if (line.find('\n') == std::string::npos)
  {
    col = line.size();
  }
  bool first = true;
  while (words >> word)
  {
    if (!first && col + 1 + word.size() > 92)
    {
      line += "\n" + std::string(29, ' ');
      col = 29;
      first = true;
    }
    line += (first ? "" : " ") + word;
    col += (first ? 0 : 1) + word.size();
    first = false;
  }
  return line + "\n";
}

// The settings table's flags for --help: one entry per setting, with its
// documentation, default and range, wrapped at 92 columns.
std::string SettingsUsage()
{
  std::ostringstream out;
  out << "\nRendering settings (one table: Rendering/vtkPointGISettings.h; defaults and ranges)\n";
  for (int k = 0; k < pointgi::NumberOfSettings; ++k)
  {
    const pointgi::SettingId id = static_cast<pointgi::SettingId>(k);
    const pointgi::SettingInfo& info = pointgi::GetSettingInfo(id);
    std::string flags;
    std::ostringstream what;
    // Integers without an exponent (1000000, not 1e+06).
    auto number = [&info](double v) {
      std::ostringstream n;
      if (info.Type != pointgi::SettingType::DOUBLE)
      {
        n << static_cast<long long>(v);
      }
      else
      {
        n << v;
      }
      return n.str();
    };
    if (info.Type == pointgi::SettingType::BOOL)
    {
      flags = std::string(info.Flag) + (*info.Flag && *info.OffFlag ? " | " : "") + info.OffFlag;
      if (flags.empty())
      {
        continue;
      }
      what << (*info.Flag && *info.OffFlag ? "on | off: " : (*info.Flag ? "on: " : "off: "))
           << info.Doc << " (" << (info.Default != 0.0 ? "on" : "off") << " by default)";
    }
    else
    {
      if (!*info.Flag)
      {
        continue;
      }
      if (info.Type == pointgi::SettingType::ENUM)
      {
        std::string names;
        for (int c = 0; c < pointgi::GetSettingUserChoices(id); ++c)
        {
          names += (c ? "|" : "") + pointgi::GetSettingChoice(id, c);
        }
        flags = std::string(info.Flag) + " " + names;
        what << info.Doc << " (default " << pointgi::GetSettingChoice(id, static_cast<int>(info.Default)) << ")";
      }
      else
      {
        flags = std::string(info.Flag) + (info.Type == pointgi::SettingType::DOUBLE ? " X" : " N");
        what << info.Doc << " (default " << number(info.Default) << "; ";
        if (*info.Choices)
        {
          what << "one of " << info.Choices << ")";
        }
        else
        {
          what << "[" << number(info.Min) << ", " << number(info.Max) << "])";
        }
      }
    }
    out << WrapUsage(flags, what.str());
  }
  // The three-component settings (PGI_VECTOR_SETTINGS).
  for (int k = 0; k < pointgi::NumberOfVectorSettings; ++k)
  {
    const pointgi::VectorSettingInfo& info =
      pointgi::GetVectorSettingInfo(static_cast<pointgi::VectorSettingId>(k));
    if (!*info.Flag)
    {
      continue;
    }
    std::ostringstream what;
    what << info.Doc << " (default " << info.Default[0] << "," << info.Default[1] << ","
         << info.Default[2] << ")";
    out << WrapUsage(std::string(info.Flag) + (info.Kind == pointgi::VectorKind::COLOR ? " r,g,b" : " x,y,z"),
      what.str());
  }
  return out.str();
}

Options Parse(int argc, char* argv[])
{
  Options o;
  o.Self = argc > 0 ? argv[0] : "";
  auto need = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc)
    {
      throw UsageError{ "option " + flag + " needs a value" };
    }
    return argv[++i];
  };
  auto num = [&](int& i, const std::string& flag, double lo, double hi) {
    std::string v = need(i, flag);
    double d;
    if (!ParseDouble(v, d) || !std::isfinite(d))
    {
      throw UsageError{ "option " + flag + " needs a number, got '" + v + "'" };
    }
    if (d < lo || d > hi)
    {
      std::ostringstream m;
      m << "option " << flag << " must be in [" << lo << ", " << hi << "], got " << v;
      throw UsageError{ m.str() };
    }
    return d;
  };
  auto integer = [&](int& i, const std::string& flag, long lo, long hi) {
    std::string v = need(i, flag);
    long d;
    if (!ParseLong(v, d))
    {
      throw UsageError{ "option " + flag + " needs an integer, got '" + v + "'" };
    }
    if (d < lo || d > hi)
    {
      std::ostringstream m;
      m << "option " << flag << " must be in [" << lo << ", " << hi << "], got " << v;
      throw UsageError{ m.str() };
    }
    return d;
  };
  auto vec3 = [&](int& i, const std::string& flag, double out[3]) { ParseVec3(flag, need(i, flag), out); };
  for (int i = 1; i < argc; ++i)
  {
    std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      std::cout << kUsage << SettingsUsage();
      std::exit(0);
    }
    else if (a == "--settings-json")
    {
      // The settings table, for checks of the ServerManager XML and the CLI.
      std::cout << pointgi::GetSettingsTableJSON() << "\n";
      std::exit(0);
    }
    else if (ParseSettingFlag(o, a, i, argc, argv))
    {
      if (a.rfind("--sun-", 0) == 0 || a.rfind("--sky-", 0) == 0)
      {
        o.SunFlags = true;
      }
    }
    else if (a == "--estimate-normals")
    {
      o.Prepare.push_back(a);
      // An optional K: the next argument when it is a whole number.
      if (i + 1 < argc && *argv[i + 1] && std::string(argv[i + 1]).find_first_not_of("0123456789") == std::string::npos)
      {
        o.Prepare.push_back(argv[++i]);
      }
    }
    else if (a == "--search-radius" || a == "--normals-backend" || a == "--orientation" ||
      a == "--albedo-from" || a == "--radius-scale" || a == "--copc-max-level")
    {
      o.Prepare.push_back(a);
      o.Prepare.push_back(need(i, a));
    }
    else if (a == "--no-radius")
    {
      o.Prepare.push_back(a);
    }
    else if (a == "--scene")
    {
      o.Scene = need(i, a);
    }
    else if (a == "--points")
    {
      o.Points = integer(i, a, 1, 100000000);
    }
    else if (a == "--seed")
    {
      o.Seed = integer(i, a, 0, 4294967295L);
    }
    else if (a == "--width")
    {
      o.Width = static_cast<int>(integer(i, a, 1, 16384));
    }
    else if (a == "--height")
    {
      o.Height = static_cast<int>(integer(i, a, 1, 16384));
    }
    else if (a == "--out")
    {
      o.Out = need(i, a);
    }
    else if (a == "--hdr")
    {
      o.Hdr = need(i, a);
    }
    else if (a == "--timings")
    {
      o.Timings = need(i, a);
    }
    else if (a == "--frames")
    {
      o.Frames = static_cast<int>(integer(i, a, 1, 1000000));
    }
    else if (a == "--plain")
    {
      o.Plain = true;
    }
    else if (a == "--interactive")
    {
      o.Interactive = true;
    }
    else if (a == "--plain-point-size")
    {
      o.PlainPointSize = num(i, a, 1.0, 64.0);
    }
    else if (a == "--orbit")
    {
      o.Orbit = num(i, a, -360.0, 360.0);
    }
    else if (a == "--light-orbit")
    {
      o.LightOrbit = num(i, a, -360.0, 360.0);
    }
    else if (a == "--point-light-step")
    {
      vec3(i, a, o.PointLightStep);
      o.PointLightSteps = true;
    }
    else if (a == "--camera-position")
    {
      vec3(i, a, o.CamPos);
      o.HasCamPos = true;
    }
    else if (a == "--camera-focal-point")
    {
      vec3(i, a, o.CamFocal);
      o.HasCamFocal = true;
    }
    else if (a == "--camera-view-up")
    {
      vec3(i, a, o.CamUp);
      o.HasCamUp = true;
    }
    else if (a == "--camera-view-angle")
    {
      o.CamAngle = num(i, a, 0.01, 179.0);
      o.HasCamAngle = true;
    }
    else if (a == "--lights")
    {
      o.Lights.clear();
      std::stringstream list(need(i, a));
      std::string t;
      while (std::getline(list, t, ','))
      {
        if (t != "spot" && t != "sun" && t != "sky" && t != "point")
        {
          throw UsageError{ "--lights: unknown light '" + t + "' (choose spot, sun, sky, point)" };
        }
        if (std::find(o.Lights.begin(), o.Lights.end(), t) == o.Lights.end())
        {
          o.Lights.push_back(t);
        }
      }
      if (o.Lights.empty())
      {
        throw UsageError{ "--lights needs spot, sun, sky or point" };
      }
    }
    else if (a == "--point-light-position" || a == "--point-light-color")
    {
      double v[3];
      vec3(i, a, v);
      const bool color = a == "--point-light-color";
      if (color && (v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0))
      {
        throw UsageError{ "option --point-light-color needs non-negative components" };
      }
      (color ? o.PointColors : o.PointPositions).push_back({ v[0], v[1], v[2] });
    }
    else if (a == "--point-light-intensity")
    {
      o.PointIntensities.push_back(num(i, a, 0.0, 1e30));
    }
    else if (a == "--sun-date")
    {
      o.SunDate = need(i, a);
      double jd;
      std::string why;
      if (!vtkPointGISolarPosition::ParseDateTime(o.SunDate, jd, &why))
      {
        throw UsageError{ "--sun-date " + why };
      }
      o.SunFlags = true;
    }
    else if (ParseVectorFlag(o, a, i, argc, argv))
    {
      if (a.rfind("--sun-", 0) == 0 || a.rfind("--sky-", 0) == 0)
      {
        o.SunFlags = true;
      }
    }
    else if (a == "--albedo-array")
    {
      o.AlbedoArray = need(i, a);
    }
    else if (a == "--albedo-color")
    {
      vec3(i, a, o.AlbedoColor);
      o.HasAlbedoColor = true;
    }
    else if (a == "--splat-scale")
    {
      o.SplatScale = num(i, a, 1e-3, 100.0);
    }
    else if (a == "--preset")
    {
      std::string v = need(i, a);
      const int preset = vtkPointGIPreset::GetPresetFromName(v.c_str());
      if (preset < 0)
      {
        throw UsageError{ "unknown --preset '" + v + "' (choose " +
          vtkPointGIPreset::GetPresetNames() + ")" };
      }
      o.Preset = vtkPointGIPreset::GetPresetName(preset);
      vtkPointGIPreset::Settings ps;
      if (vtkPointGIPreset::GetSettings(preset, ps))
      {
        using pointgi::SettingId;
        o.Settings[static_cast<int>(SettingId::Bounces)] = ps.Bounces;
        o.Settings[static_cast<int>(SettingId::NumberOfVPLs)] = ps.NumberOfVPLs;
        o.Settings[static_cast<int>(SettingId::Interleave)] = ps.Interleave;
        o.Settings[static_cast<int>(SettingId::ISMResolution)] = ps.ISMResolution;
        o.Settings[static_cast<int>(SettingId::PullPushIterations)] = ps.PullPushIterations;
        o.Settings[static_cast<int>(SettingId::ShadowMapResolution)] = ps.ShadowMapResolution;
      }
    }
    else if (!a.empty() && a[0] == '-')
    {
      throw UsageError{ "unknown option '" + a + "'" };
    }
    else if (o.Input.empty())
    {
      o.Input = a;
    }
    else
    {
      throw UsageError{ "more than one INPUT given ('" + o.Input + "' and '" + a + "')" };
    }
  }
  if (!o.Input.empty() && !o.Scene.empty())
  {
    throw UsageError{ "give either INPUT or --scene, not both" };
  }
  if (!o.Prepare.empty() && o.Input.empty())
  {
    throw UsageError{ o.Prepare.front() + " needs an INPUT file" };
  }
  // Point lights: as many intensities and colours as positions, at most.
  if (o.PointIntensities.size() > o.PointPositions.size() || o.PointColors.size() > o.PointPositions.size())
  {
    throw UsageError{ "each --point-light-intensity and --point-light-color needs a --point-light-position" };
  }
  if (o.PointLightSteps && o.PointPositions.empty())
  {
    throw UsageError{ "--point-light-step moves the last --point-light-position; none was given" };
  }
  const bool pointListed = std::find(o.Lights.begin(), o.Lights.end(), "point") != o.Lights.end();
  if (pointListed && o.PointPositions.empty())
  {
    throw UsageError{ "--lights point needs a --point-light-position" };
  }
  if (!o.PointPositions.empty() && !o.Lights.empty() && !pointListed)
  {
    throw UsageError{ "--point-light-position needs --lights point" };
  }
  // --lights sun / sky: a light left out of the list is off (irradiance 0).
  auto listed = [&o](const char* t) { return std::find(o.Lights.begin(), o.Lights.end(), t) != o.Lights.end(); };
  if (!o.Lights.empty() && (listed("sun") || listed("sky")))
  {
    if (!listed("sun"))
    {
      o.Settings[static_cast<int>(pointgi::SettingId::SunIrradiance)] = 0.0;
    }
    if (!listed("sky"))
    {
      o.Settings[static_cast<int>(pointgi::SettingId::SkyIrradiance)] = 0.0;
    }
  }
  return o;
}

// Collects VTK error messages of a reader.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (data)
    {
      this->Messages += static_cast<const char*>(data);
      this->Messages += "\n";
    }
  }
  std::string Messages;
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

vtkSmartPointer<vtkPointSet> ReadInput(const std::string& path)
{
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
  {
    throw std::runtime_error("cannot read '" + path + "': no such file or not readable");
  }
  std::string head(4096, '\0');
  probe.read(&head[0], head.size());
  head.resize(probe.gcount());
  probe.close();
  std::string ext = Lower(path.substr(path.find_last_of('.') == std::string::npos ? path.size()
                                                                                   : path.find_last_of('.')));
  vtkNew<ErrorCatcher> errors;
  vtkSmartPointer<vtkDataObject> out;
  if (ext == ".vtp" || ext == ".vtu" || ext == ".vts" || ext == ".vtm")
  {
    vtkNew<vtkXMLGenericDataObjectReader> r;
    r->AddObserver(vtkCommand::ErrorEvent, errors);
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutputDataObject(0);
    if (!errors->Messages.empty())
    {
      std::ifstream all(path, std::ios::binary);
      std::string content((std::istreambuf_iterator<char>(all)), std::istreambuf_iterator<char>());
      if (content.find("<AppendedData") != std::string::npos)
      {
        throw std::runtime_error("cannot read '" + path +
          "': it stores its arrays as XML 'appended data', which the VTK 9.2 XML parser of "
          "Debian's ParaView 5.11 rejects ('not well-formed'). Save it with inline binary data "
          "(vtkXMLPolyDataWriter::SetDataModeToBinary(), or ParaView's 'Data Mode: Binary'), "
          "or as .vtk or .ply.");
      }
      throw std::runtime_error("cannot read '" + path + "': " + errors->Messages);
    }
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> r;
    r->AddObserver(vtkCommand::ErrorEvent, errors);
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  else if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> r;
    r->AddObserver(vtkCommand::ErrorEvent, errors);
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  else
  {
    throw std::runtime_error("cannot read '" + path + "': unsupported file type '" + ext +
      "' (use .vtp, .vtu, .vtk or .ply)");
  }
  if (!errors->Messages.empty())
  {
    throw std::runtime_error("cannot read '" + path + "': " + errors->Messages);
  }
  vtkPointSet* ps = vtkPointSet::SafeDownCast(out);
  if (!ps)
  {
    throw std::runtime_error("'" + path + "' holds no point set (polydata or unstructured grid)");
  }
  if (ps->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("'" + path + "' has no points: nothing to render");
  }
  return ps;
}

void WriteEXR(const std::string& path, const std::vector<float>& rgbBottomUp, int w, int h)
{
  // OpenEXR wants the top row first.
  std::vector<float> r(static_cast<size_t>(w) * h), g(r.size()), b(r.size());
  for (int y = 0; y < h; ++y)
  {
    const float* src = &rgbBottomUp[static_cast<size_t>(h - 1 - y) * w * 3];
    for (int x = 0; x < w; ++x)
    {
      size_t o = static_cast<size_t>(y) * w + x;
      r[o] = src[3 * x];
      g[o] = src[3 * x + 1];
      b[o] = src[3 * x + 2];
    }
  }
  Imf::Header header(w, h);
  header.channels().insert("R", Imf::Channel(Imf::FLOAT));
  header.channels().insert("G", Imf::Channel(Imf::FLOAT));
  header.channels().insert("B", Imf::Channel(Imf::FLOAT));
  Imf::OutputFile file(path.c_str(), header);
  Imf::FrameBuffer fb;
  const size_t xs = sizeof(float), ys = sizeof(float) * w;
  fb.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(r.data()), xs, ys));
  fb.insert("G", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(g.data()), xs, ys));
  fb.insert("B", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(b.data()), xs, ys));
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

// Bounds of the finite points only: vtkPointSet::GetBounds() takes NaN/Inf
// coordinates in, and a camera or light placed from such bounds showed a
// black image (PointGI itself drops those points).
void FiniteBounds(vtkPointSet* data, double b[6])
{
  b[0] = b[2] = b[4] = VTK_DOUBLE_MAX;
  b[1] = b[3] = b[5] = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int c = 0; c < 3; ++c)
      {
        b[2 * c] = std::min(b[2 * c], p[c]);
        b[2 * c + 1] = std::max(b[2 * c + 1], p[c]);
      }
    }
  }
  if (b[0] > b[1])
  {
    b[0] = b[2] = b[4] = -1.0; // no finite point: a unit box
    b[1] = b[3] = b[5] = 1.0;
  }
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The inside of a JSON string for s (quotes, backslashes and control
// characters escaped; bytes that are not UTF-8 replaced by U+FFFD), through
// VTK's vendored nlohmann json.
std::string JsonEscape(const std::string& s)
{
  const std::string quoted =
    nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return quoted.substr(1, quoted.size() - 2);
}

// Runs pointgi-prepare (beside this executable) on o.Input with o.Prepare into
// a temporary .vtk; returns its path (removed at exit) or throws.
std::string Prepare(const Options& o)
{
  std::string dir = ".";
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n > 0)
  {
    self[n] = '\0';
    dir = self;
  }
  else
  {
    dir = o.Self;
  }
  dir = dir.substr(0, dir.find_last_of('/') == std::string::npos ? 0 : dir.find_last_of('/'));
  const std::string exe = (dir.empty() ? std::string(".") : dir) + "/pointgi-prepare";
  const char* tmp = std::getenv("TMPDIR");
  std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/pointgi-prepared-XXXXXX.vtk";
  std::vector<char> name(templ.begin(), templ.end());
  name.push_back('\0');
  const int fd = mkstemps(name.data(), 4);
  if (fd < 0)
  {
    throw std::runtime_error("cannot create a temporary file in " + templ.substr(0, templ.rfind('/')));
  }
  close(fd);
  static std::string prepared;
  prepared = name.data();
  std::atexit([] { std::remove(prepared.c_str()); });
  std::vector<std::string> args = { exe, o.Input, "--output", prepared };
  args.insert(args.end(), o.Prepare.begin(), o.Prepare.end());
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
  {
    throw std::runtime_error("cannot run " + exe);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    throw std::runtime_error("pointgi-prepare failed on '" + o.Input + "' (see its message above)");
  }
  return prepared;
}

/// The scene analysis of a file's points (vtkPointGISceneAnalysis), with --up when given.
vtkPointGISceneAnalysis::Result AnalyseFile(const Options& o, vtkPointSet* data)
{
  double givenUp[3] = { 0.0, 0.0, 0.0 };
  auto upFlag = o.Vectors.find(static_cast<int>(pointgi::VectorSettingId::UpDirection));
  if (upFlag != o.Vectors.end())
  {
    std::copy_n(upFlag->second.data(), 3, givenUp);
  }
  vtkPointGISceneAnalysis::Input ain;
  ain.Data = data;
  return vtkPointGISceneAnalysis::Analyse({ ain }, givenUp);
}

int Run(const Options& o)
{
  // Data
  vtkSmartPointer<vtkPointSet> data;
  vtkNew<vtkPointGISceneSource> scene;
  bool builtin = o.Input.empty();
  if (builtin)
  {
    std::string name = o.Scene.empty() ? "cornell" : o.Scene;
    if (!scene->SetSceneByName(name.c_str()))
    {
      throw UsageError{ "unknown --scene '" + name + "' (choose " +
        vtkPointGISceneSource::GetSceneNames() + ")" };
    }
    scene->SetNumberOfPoints(o.Points);
    scene->SetSeed(static_cast<unsigned int>(o.Seed));
    scene->Update();
    data = scene->GetOutput();
  }
  else
  {
    const std::string in = Lower(o.Input);
    const bool las = in.size() > 4 &&
      (in.compare(in.size() - 4, 4, ".las") == 0 || in.compare(in.size() - 4, 4, ".laz") == 0);
    data = ReadInput(las || !o.Prepare.empty() ? Prepare(o) : o.Input);
    // No normals (and no --estimate-normals asked for above): estimated here, as the
    // "Point Cloud GI" representation does, oriented by the data's up direction.
    vtkPointData* pd = data->GetPointData();
    vtkDataArray* n = pd->GetNormals() ? pd->GetNormals() : pd->GetArray("Normals");
    if (!o.Plain && data->GetNumberOfPoints() > 0 && !(n && n->GetNumberOfComponents() == 3))
    {
      vtkNew<vtkPolyData> cloud;
      cloud->SetPoints(data->GetPoints());
      cloud->GetPointData()->ShallowCopy(pd);
      cloud->GetFieldData()->ShallowCopy(data->GetFieldData());
      const vtkPointGISceneAnalysis::Result scene = AnalyseFile(o, cloud);
      vtkSmartPointer<vtkPolyData> est =
        vtkPointGINormalEstimation::EstimateMissing(cloud, scene.Up, scene.Enclosed);
      if (est)
      {
        est->GetFieldData()->ShallowCopy(data->GetFieldData());
        data = est;
        std::cerr << "pointgi render: " << o.Input << " has no normals: estimated normals and splat "
                  << "radii for " << data->GetNumberOfPoints() << " points (oriented by the up direction)\n";
      }
    }
  }
  // A file's up direction and enclosure, for its default camera and automatic spot.
  const vtkPointGISceneAnalysis::Result fileScene =
    builtin ? vtkPointGISceneAnalysis::Result() : AnalyseFile(o, data);
  std::string albedoArray = o.AlbedoArray.empty() ? "albedo" : o.AlbedoArray;
  if (!o.AlbedoArray.empty())
  {
    vtkDataArray* a = data->GetPointData()->GetArray(o.AlbedoArray.c_str());
    if (!a || a->GetNumberOfComponents() < 3)
    {
      throw std::runtime_error("--albedo-array '" + o.AlbedoArray +
        "': the input has no point array of that name with 3 or 4 components");
    }
  }

  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(o.Width, o.Height);
  win->AddRenderer(ren);
  ren->SetBackground(0.0, 0.0, 0.0);

  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(data);
  if (!poly || poly->GetNumberOfVerts() == 0)
  {
    // The plain mapper needs vertex cells; PointGI uses the points directly.
    vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(data->GetPoints());
    pd->GetPointData()->ShallowCopy(data->GetPointData());
    vtkNew<vtkCellArray> verts;
    const vtkIdType n = data->GetNumberOfPoints();
    verts->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    pd->SetVerts(verts);
    poly = pd;
  }
  mapper->SetInputData(poly);
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(o.AlbedoColor[0], o.AlbedoColor[1], o.AlbedoColor[2]);
  actor->GetProperty()->SetPointSize(static_cast<float>(o.PlainPointSize));
  ren->AddActor(actor);

  vtkNew<vtkPointGIPass> gi;
  if (o.Plain)
  {
    vtkDataArray* a = poly->GetPointData()->GetArray(albedoArray.c_str());
    if (a && a->GetNumberOfComponents() >= 3)
    {
      mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectColorArray(albedoArray.c_str());
      mapper->SetColorModeToDirectScalars();
      mapper->ScalarVisibilityOn();
    }
    else
    {
      mapper->ScalarVisibilityOff();
    }
  }
  else
  {
    mapper->ScalarVisibilityOff();
    vtkPointGIPass::MarkGIProp(actor);
    actor->GetPropertyKeys()->Set(vtkPointGIPass::ALBEDO_ARRAY(), albedoArray.c_str());
    actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), o.SplatScale);
    ren->SetPass(gi);
  }

  // Camera
  double finiteBounds[6];
  FiniteBounds(data, finiteBounds);
  vtkCamera* cam = ren->GetActiveCamera();
  if (builtin)
  {
    double p[3], f[3], u[3], angle;
    scene->GetDefaultCamera(p, f, u, angle);
    cam->SetPosition(p);
    cam->SetFocalPoint(f);
    cam->SetViewUp(u);
    cam->SetViewAngle(angle);
  }
  else
  {
    // A file: a view that fits the data's up direction (vtkPointGISceneAnalysis, or --up):
    // an oblique view from 40 degrees above the ground for open scenes, from inside for
    // enclosed ones (a room, an indoor scan).
    const vtkPointGISceneAnalysis::Result& scene = fileScene;
    const double* up = scene.Up;
    double north[3], east[3];
    vtkPointGIPass::ComputeSunDirection(up, 0.0, 0.0, north);
    vtkPointGIPass::ComputeSunDirection(up, 90.0, 0.0, east);
    const double c[3] = { 0.5 * (finiteBounds[0] + finiteBounds[1]), 0.5 * (finiteBounds[2] + finiteBounds[3]),
      0.5 * (finiteBounds[4] + finiteBounds[5]) };
    cam->SetViewUp(up[0], up[1], up[2]);
    if (scene.Enclosed)
    {
      // Inside: from the centre at mid height, looking along the longer horizontal extent.
      double extentN = 0.0, extentE = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        extentN += std::fabs(north[a]) * (finiteBounds[2 * a + 1] - finiteBounds[2 * a]);
        extentE += std::fabs(east[a]) * (finiteBounds[2 * a + 1] - finiteBounds[2 * a]);
      }
      const double* along = extentN >= extentE ? north : east;
      const double reach = 0.45 * std::max(extentN, extentE);
      cam->SetPosition(c[0] - reach * along[0], c[1] - reach * along[1], c[2] - reach * along[2]);
      cam->SetFocalPoint(c);
      cam->SetViewAngle(70.0);
    }
    else
    {
      // From the south-south-west (azimuth 200 degrees), 40 degrees above the ground.
      const double az = vtkMath::RadiansFromDegrees(200.0), el = vtkMath::RadiansFromDegrees(40.0);
      double dir[3];
      for (int a = 0; a < 3; ++a)
      {
        dir[a] = std::cos(el) * (std::cos(az) * north[a] + std::sin(az) * east[a]) + std::sin(el) * up[a];
      }
      cam->SetFocalPoint(c);
      cam->SetPosition(c[0] + dir[0], c[1] + dir[1], c[2] + dir[2]);
      ren->ResetCamera(finiteBounds);
    }
  }
  if (o.HasCamPos)
  {
    cam->SetPosition(o.CamPos);
  }
  if (o.HasCamFocal)
  {
    cam->SetFocalPoint(o.CamFocal);
  }
  if (o.HasCamUp)
  {
    cam->SetViewUp(o.CamUp);
  }
  if (o.HasCamAngle)
  {
    cam->SetViewAngle(o.CamAngle);
  }
  cam->OrthogonalizeViewUp();
  // Near/far planes from the data (VTK does not reset them when the camera moves;
  // stale ones would let the frustum culler drop the cloud).
  ren->ResetCameraClippingRange(finiteBounds);

  // Light
  double lp[3], lf[3], cutoff, beam, intensity;
  if (builtin)
  {
    scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  }
  else
  {
    // --lights spot on a file: the automatic spot over the data, along the data's up.
    double eye[3];
    cam->GetPosition(eye);
    vtkPointGIPass::ComputeAutomaticLight(
      finiteBounds, fileScene.Up, vtkMath::Pi(), lp, lf, cutoff, beam, intensity, eye);
  }
  // The vector flags (--light-position, --sun-direction, --up, ...) go to the pass as given.
  for (const auto& kv : o.Vectors)
  {
    const auto id = static_cast<pointgi::VectorSettingId>(kv.first);
    const double* v = kv.second.data();
    // The spot's position and aim replace the scene's or the automatic ones (set below); the
    // others go to their setter.
    if (id == pointgi::VectorSettingId::LightPosition)
    {
      std::copy(v, v + 3, lp);
      continue;
    }
    if (id == pointgi::VectorSettingId::LightFocalPoint)
    {
      std::copy(v, v + 3, lf);
      continue;
    }
    switch (id)
    {
#define PGI_CLI_SET_VECTOR(Name, ...)                                                              \
  case pointgi::VectorSettingId::Name:                                                             \
    gi->Set##Name(v[0], v[1], v[2]);                                                               \
    break;
      PGI_VECTOR_SETTINGS(PGI_CLI_SET_VECTOR)
#undef PGI_CLI_SET_VECTOR
      case pointgi::VectorSettingId::Count:
        break;
    }
  }
  // The spot's table settings given as flags replace the scene's or the automatic values.
  auto given = [&o](pointgi::SettingId id, double& v) {
    auto it = o.Settings.find(static_cast<int>(id));
    if (it != o.Settings.end())
    {
      v = it->second;
    }
  };
  given(pointgi::SettingId::LightCutoffAngle, cutoff);
  given(pointgi::SettingId::LightBeamAngle, beam);
  given(pointgi::SettingId::LightIntensity, intensity);
  // --lights sun and/or sky (or a --sun-* or --sky-* flag without --lights): the sun and the sky
  // (LIGHT_SUN); a light left out of the list is off (irradiance 0). Otherwise the spot, placed as above.
  // (Parse turned the lights left out of --lights off.)
  // Point lights (and with the sun or sky, the spot) join the mode's light
  // (--lights spot,point, sun,sky,point, spot,sun,sky), or light alone (--lights point,
  // or --point-light-position without --lights).
  auto listed = [&o](const char* t) { return std::find(o.Lights.begin(), o.Lights.end(), t) != o.Lights.end(); };
  const bool sun = listed("sun") || listed("sky") || (o.Lights.empty() && o.SunFlags);
  const bool pointOnly = !sun && !listed("spot") && !o.PointPositions.empty();
  gi->SetSunDate(o.SunDate.c_str());
  // A file with no light flag: the light that fits the scene (LIGHT_AUTOMATIC: sun and sky
  // outdoors, a spot indoors), as in ParaView.
  const bool spotGiven = listed("spot") ||
    o.Vectors.count(static_cast<int>(pointgi::VectorSettingId::LightPosition)) ||
    o.Vectors.count(static_cast<int>(pointgi::VectorSettingId::LightFocalPoint));
  const bool automatic = !builtin && o.Lights.empty() && !sun && !spotGiven && o.PointPositions.empty();
  gi->SetLightMode(pointOnly ? vtkPointGIPass::LIGHT_POINT
                             : (sun ? vtkPointGIPass::LIGHT_SUN
                                    : (automatic ? vtkPointGIPass::LIGHT_AUTOMATIC
                                                 : vtkPointGIPass::LIGHT_EXPLICIT)));
  // The point lights; at frame f (--point-light-step) the last one moved by f steps.
  auto addPointLights = [&](int frame) {
    gi->RemoveAllPointLights();
    for (size_t k = 0; k < o.PointPositions.size(); ++k)
    {
      const double white[3] = { 1.0, 1.0, 1.0 };
      std::array<double, 3> p = o.PointPositions[k];
      if (k + 1 == o.PointPositions.size())
      {
        for (int c = 0; c < 3; ++c)
        {
          p[c] += frame * o.PointLightStep[c];
        }
      }
      gi->AddPointLight(p.data(), k < o.PointIntensities.size() ? o.PointIntensities[k] : 1.0,
        k < o.PointColors.size() ? o.PointColors[k].data() : white);
    }
  };
  addPointLights(0);
  gi->SetLightPosition(lp);
  gi->SetLightFocalPoint(lf);
  gi->SetLightCutoffAngle(cutoff);
  gi->SetLightBeamAngle(std::min(beam, cutoff));
  gi->SetLightIntensity(intensity);
  gi->RemoveAllSpotLights();
  if (sun && listed("spot"))
  {
    // --lights spot,sun[,sky]: the spot (as placed above) joins the sun and the sky.
    double spotColor[3] = { 1.0, 1.0, 1.0 };
    gi->GetLightColor(spotColor);
    gi->AddSpotLight(lp, lf, cutoff, std::min(beam, cutoff), intensity, spotColor);
  }
  gi->SetCollectTimings(!o.Timings.empty());
  for (const auto& kv : o.Settings)
  {
    const pointgi::SettingId id = static_cast<pointgi::SettingId>(kv.first);
    if (id == pointgi::SettingId::LightCutoffAngle || id == pointgi::SettingId::LightBeamAngle ||
      id == pointgi::SettingId::LightIntensity)
    {
      continue; // applied above, with the beam kept within the cutoff
    }
    gi->SetSetting(pointgi::GetSettingInfo(static_cast<pointgi::SettingId>(kv.first)).Name, kv.second);
  }

  // --light-orbit: the spot's position turns about its focal point, about the
  // camera's view-up (or, when the spot lies on that line through its focal
  // point, about the camera's right axis), by f x DEG at frame f.
  double lightAxis[3] = { 0, 1, 0 };
  if (o.LightOrbit != 0.0)
  {
    double up[3], dop[3], arm[3], c[3];
    cam->GetViewUp(up);
    cam->GetDirectionOfProjection(dop);
    vtkMath::Normalize(up);
    for (int k = 0; k < 3; ++k)
    {
      arm[k] = lp[k] - lf[k];
    }
    vtkMath::Cross(arm, up, c);
    if (vtkMath::Norm(c) > 1e-6 * vtkMath::Norm(arm))
    {
      std::copy(up, up + 3, lightAxis);
    }
    else
    {
      vtkMath::Cross(dop, up, lightAxis);
      vtkMath::Normalize(lightAxis);
    }
  }

  if (o.Interactive)
  {
    gi->SetInteractiveMode(vtkPointGIPass::INTERACTIVE_ALWAYS);
  }
  // Frames
  std::vector<double> frameMs;
  std::vector<double> accumulationMs; // --accumulate: all N frames of each mean
  int accumulated = 0;
  double firstPictureS = 0.0, refinedPictureS = 0.0; // since the process started
  std::map<std::string, std::vector<double>> stageMs;
  std::map<std::string, std::vector<double>> laterStageMs; // the frames after the first
  for (int f = 0; f < o.Frames; ++f)
  {
    if (f > 0 && o.Orbit != 0.0)
    {
      cam->Azimuth(o.Orbit); // about the view-up through the focal point
      cam->OrthogonalizeViewUp();
      ren->ResetCameraClippingRange(finiteBounds);
    }
    if (f > 0 && o.PointLightSteps && !o.PointPositions.empty())
    {
      addPointLights(f);
    }
    if (f > 0 && o.LightOrbit != 0.0)
    {
      // Rodrigues' rotation of the arm focal point -> spot by f x DEG (no drift).
      const double t = vtkMath::RadiansFromDegrees(f * o.LightOrbit);
      const double* k = lightAxis;
      double v[3] = { lp[0] - lf[0], lp[1] - lf[1], lp[2] - lf[2] }, kxv[3];
      vtkMath::Cross(k, v, kxv);
      const double kv = vtkMath::Dot(k, v);
      double moved[3];
      for (int c = 0; c < 3; ++c)
      {
        moved[c] = lf[c] + v[c] * std::cos(t) + kxv[c] * std::sin(t) + k[c] * kv * (1.0 - std::cos(t));
      }
      gi->SetLightPosition(moved);
    }
    auto t0 = std::chrono::steady_clock::now();
    win->Render();
    win->WaitForCompletion();
    auto t1 = std::chrono::steady_clock::now();
    frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (f == 0)
    {
      firstPictureS = std::chrono::duration<double>(t1 - kProcessStart).count();
    }
    if (!o.Plain)
    {
      for (const auto& st : gi->GetLastStageTimes())
      {
        stageMs[st.first].push_back(st.second);
        if (f > 0)
        {
          laterStageMs[st.first].push_back(st.second);
        }
      }
      // --accumulate N, and a large cloud's sky refined over frames (RefinePoints):
      // render again, nothing changed, while that refines the image.
      int extra = 0;
      while (gi->GetAccumulationPending() && gi->GetLastFrameRanGI() &&
        extra < gi->GetProgressiveFrames() + 64) // never loop forever
      {
        if (gi->GetRefinementInBackground())
        {
          gi->WaitForBackgroundWork(); // the clip planes of a large cloud
        }
        win->Render();
        win->WaitForCompletion();
        ++extra;
      }
      accumulated = gi->GetAccumulatedFrames();
      if (f == 0)
      {
        refinedPictureS = std::chrono::duration<double>(std::chrono::steady_clock::now() - kProcessStart).count();
      }
      accumulationMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  if (!o.Plain && !gi->GetLastFrameRanGI())
  {
    throw std::runtime_error("PointGI did not run (see the messages above); nothing to write");
  }

  if (!o.Out.empty())
  {
    vtkNew<vtkWindowToImageFilter> w2i;
    w2i->SetInput(win);
    w2i->SetInputBufferTypeToRGB();
    w2i->ReadFrontBufferOff();
    w2i->ShouldRerenderOff();
    w2i->Update();
    vtkNew<vtkPNGWriter> png;
    png->SetFileName(o.Out.c_str());
    png->SetInputConnection(w2i->GetOutputPort());
    png->Write();
    if (png->GetErrorCode())
    {
      throw std::runtime_error("cannot write '" + o.Out + "'");
    }
  }
  if (!o.Hdr.empty())
  {
    if (o.Plain)
    {
      throw UsageError{ "--hdr needs PointGI; --plain renders no radiance" };
    }
    std::vector<float> rgb;
    int w = 0, h = 0;
    if (!gi->ReadHDRImage(ren, rgb, w, h))
    {
      throw std::runtime_error("no HDR image to write");
    }
    for (float v : rgb)
    {
      if (!std::isfinite(v))
      {
        throw std::runtime_error("the HDR image holds a non-finite value (a bug: please report)");
      }
    }
    WriteEXR(o.Hdr, rgb, w, h);
  }
  if (!o.Timings.empty())
  {
    std::ofstream js(o.Timings);
    if (!js)
    {
      throw std::runtime_error("cannot write '" + o.Timings + "'");
    }
    js << "{\n";
    js << "  \"mode\": \"" << (o.Plain ? "plain" : "pointgi") << "\",\n";
    js << "  \"input\": \"" << JsonEscape(builtin ? ("scene:" + (o.Scene.empty() ? std::string("cornell") : o.Scene)) : o.Input) << "\",\n";
    js << "  \"points\": " << data->GetNumberOfPoints() << ",\n";
    js << "  \"width\": " << o.Width << ",\n  \"height\": " << o.Height << ",\n";
    js << "  \"frames\": " << o.Frames << ",\n";
    js << "  \"interactive\": " << (!o.Plain && gi->GetLastFrameInteractive() ? "true" : "false") << ",\n";
    if (!o.Plain && gi->GetLastCameraLODPoints() > 0)
    {
      // A COPC cloud's interactive level of detail (vtkPointGILevelOfDetail).
      js << "  \"camera_lod_points\": " << gi->GetLastCameraLODPoints() << ",\n";
      js << "  \"camera_lod_visible\": " << gi->GetLastCameraLODVisible() << ",\n";
      js << "  \"camera_lod_pixel_spacing\": " << gi->GetLastCameraLODPixelSpacing() << ",\n";
    }
    js << "  \"accumulated_frames\": " << accumulated << ",\n";
    // The first picture (end of the first frame) and the refined one (pending refinement and
    // --accumulate done), in seconds since the process started: read, preparation, upload included.
    js << "  \"first_picture_s\": " << firstPictureS << ",\n";
    js << "  \"refined_picture_s\": " << (o.Plain ? firstPictureS : refinedPictureS) << ",\n";
    {
      // Memory (issue 20): the GI data's bytes for the points, GPU and host, and the process's
      // peak resident set.
      const double n = std::max<double>(1.0, static_cast<double>(data->GetNumberOfPoints()));
      const double gpu = o.Plain ? 0.0 : gi->GetPointGPUBytes();
      const double host = o.Plain ? 0.0 : gi->GetPointHostBytes();
      const long peakKB = vtkPointGIPass::GetProcessMemoryKB("VmHWM");
      js << "  \"gi_gpu_bytes\": " << static_cast<long long>(gpu) << ",\n";
      js << "  \"gi_host_bytes\": " << static_cast<long long>(host) << ",\n";
      js << "  \"gi_gpu_bytes_per_point\": " << gpu / n << ",\n";
      js << "  \"gi_host_bytes_per_point\": " << host / n << ",\n";
      js << "  \"peak_rss_kb\": " << peakKB << ",\n";
    }
    {
      std::vector<double> a = accumulationMs;
      std::sort(a.begin(), a.end());
      js << "  \"accumulation_ms\": " << (a.empty() ? 0.0 : a[a.size() / 2]) << ",\n";
    }
    js << "  \"orbit_deg\": " << o.Orbit << ",\n";
    js << "  \"light_orbit_deg\": " << o.LightOrbit << ",\n";
    js << "  \"point_light_step\": [" << o.PointLightStep[0] << ", " << o.PointLightStep[1] << ", "
       << o.PointLightStep[2] << "],\n";
    js << "  \"indirect_cache_mode\": " << (o.Plain ? 0 : gi->GetLastIndirectCacheMode()) << ",\n";
    {
      // Fraction of the covered pixels whose indirect light the last frame
      // shaded (the raw indirect target's alpha; below 1 when the per-point
      // indirect cache skipped pixels).
      std::vector<float> ind, pos;
      int iw = 0, ih = 0;
      double fraction = 0.0;
      if (!o.Plain && gi->GetBounces() > 0 && gi->ReadResource(ren, "indirect", ind, iw, ih) &&
        gi->ReadResource(ren, "camera-position", pos, iw, ih))
      {
        long covered = 0, shadedPixels = 0;
        for (size_t i = 3; i < ind.size() && i < pos.size(); i += 4)
        {
          covered += pos[i] > 0.0f ? 1 : 0;
          shadedPixels += (pos[i] > 0.0f && ind[i] > 0.0f) ? 1 : 0;
        }
        fraction = covered > 0 ? static_cast<double>(shadedPixels) / covered : 0.0;
      }
      js << "  \"indirect_shaded_fraction\": " << fraction << ",\n";
    }
    js << "  \"bounces_run\": " << (o.Plain ? 0 : gi->GetLastBouncesRun()) << ",\n";
    js << "  \"camera_gbuffer_reused\": " << (!o.Plain && gi->GetLastFrameReusedCamera() ? "true" : "false") << ",\n";
    js << "  \"radiance_reused\": " << (!o.Plain && gi->GetLastFrameReusedRadiance() ? "true" : "false") << ",\n";
    {
      vtkPointGIPointBuffer* pb = gi->GetPointBuffer();
      js << "  \"clipped_points\": " << (o.Plain ? 0 : pb->GetNumberOfClippedPoints()) << ",\n";
      js << "  \"clip_plane_seconds\": " << (o.Plain ? 0.0 : pb->GetLastClipPlaneSeconds())
         << ",\n";
      js << "  \"build_seconds\": " << (o.Plain ? 0.0 : pb->GetLastBuildSeconds()) << ",\n";
      js << "  \"upload_seconds\": " << (o.Plain ? 0.0 : pb->GetLastUploadSeconds()) << ",\n";
    }
    js << "  \"bounce_flux\": [";
    for (size_t b = 0; !o.Plain && b < gi->GetLastBounceFlux().size(); ++b)
    {
      js << (b ? ", " : "") << gi->GetLastBounceFlux()[b];
    }
    js << "],\n";
    // the values the pass holds (after --preset and the flags)
    js << "  \"preset\": \"" << o.Preset << "\",\n";
    // Every setting of the table under its JSON key, as the pass has it.
    for (int k = 0; k < pointgi::NumberOfSettings; ++k)
    {
      const pointgi::SettingId id = static_cast<pointgi::SettingId>(k);
      const pointgi::SettingInfo& info = pointgi::GetSettingInfo(id);
      const double v = gi->GetSetting(info.Name);
      js << "  \"" << info.JSONKey << "\": ";
      switch (info.Type)
      {
        case pointgi::SettingType::BOOL:
          js << (v != 0.0 ? "true" : "false");
          break;
        case pointgi::SettingType::ENUM:
          js << "\"" << pointgi::GetSettingChoice(id, static_cast<int>(v)) << "\"";
          break;
        case pointgi::SettingType::DOUBLE:
        {
          const std::streamsize precision = js.precision(15); // the value as the pass has it
          js << v;
          js.precision(precision);
          break;
        }
        default:
          js << static_cast<long long>(v);
          break;
      }
      js << ",\n";
    }
    // The three-component settings, as the pass has them.
    for (int k = 0; k < pointgi::NumberOfVectorSettings; ++k)
    {
      const auto id = static_cast<pointgi::VectorSettingId>(k);
      const pointgi::VectorSettingInfo& info = pointgi::GetVectorSettingInfo(id);
      double v[3] = { 0, 0, 0 };
      switch (id)
      {
#define PGI_CLI_VECTOR(Name, ...)                                                                  \
  case pointgi::VectorSettingId::Name:                                                             \
    gi->Get##Name(v);                                                                              \
    break;
        PGI_VECTOR_SETTINGS(PGI_CLI_VECTOR)
#undef PGI_CLI_VECTOR
        case pointgi::VectorSettingId::Count:
          break;
      }
      const std::streamsize precision = js.precision(15);
      js << "  \"" << info.JSONKey << "\": [" << v[0] << ", " << v[1] << ", " << v[2] << "],\n";
      js.precision(precision);
    }
    if (!o.Plain && (gi->GetLightMode() == vtkPointGIPass::LIGHT_SUN ||
                      std::string(gi->GetLastAutomaticLight()) == "sun and sky"))
    {
      double d[3];
      gi->GetLastSunDirection(d);
      js << "  \"sun_direction_used\": [" << d[0] << ", " << d[1] << ", " << d[2] << "],\n";
      double az, el;
      gi->GetLastSunAngles(az, el);
      const std::streamsize precision = js.precision(10);
      js << "  \"sun_date\": \"" << JsonEscape(gi->GetSunDate()) << "\",\n";
      js << "  \"sun_azimuth_used\": " << az << ",\n  \"sun_elevation_used\": " << el << ",\n";
      double lat, lon;
      bool fromCRS;
      gi->GetLastLocation(lat, lon, fromCRS);
      js << "  \"latitude_used\": " << lat << ",\n  \"longitude_used\": " << lon << ",\n";
      js << "  \"location_source\": \"" << (fromCRS ? "crs" : "settings") << "\",\n";
      js.precision(precision);
    }
    js << "  \"light_views\": " << (o.Plain ? 0 : gi->GetNumberOfLightViews()) << ",\n";
    if (!o.Plain)
    {
      double u[3];
      gi->GetLastUpDirection(u);
      js << "  \"up_direction_used\": [" << u[0] << ", " << u[1] << ", " << u[2] << "],\n";
      js << "  \"up_source\": \"" << gi->GetLastUpSource() << "\",\n";
      js << "  \"automatic_light\": \"" << gi->GetLastAutomaticLight() << "\",\n";
      js << "  \"roofed_fraction\": " << gi->GetLastRoofedFraction() << ",\n";
      js << "  \"exposure_applied\": " << gi->GetLastExposure() << ",\n";
      js << "  \"exposure_automatic\": " << (gi->GetExposure() > 0.0 ? "false" : "true") << ",\n";
    }
    js << "  \"ism_tile_resolution\": " << gi->GetEffectiveISMResolution() << ",\n";
    js << "  \"median_frame_ms\": " << Median(frameMs) << ",\n";
    js << "  \"first_frame_ms\": " << frameMs.front() << ",\n";
    js << "  \"frame_ms\": [";
    for (size_t i = 0; i < frameMs.size(); ++i)
    {
      js << (i ? ", " : "") << frameMs[i];
    }
    js << "],\n  \"stages_gpu_ms\": {";
    bool first = true;
    for (const auto& st : stageMs)
    {
      js << (first ? "" : ",") << "\n    \"" << st.first << "\": " << Median(st.second);
      first = false;
    }
    js << (first ? "" : "\n  ") << "},\n  \"later_stages_gpu_ms\": {";
    first = true;
    for (const auto& st : laterStageMs)
    {
      js << (first ? "" : ",") << "\n    \"" << st.first << "\": " << Median(st.second);
      first = false;
    }
    js << (first ? "" : "\n  ") << "},\n  \"stage_runs\": {";
    first = true;
    for (const auto& st : gi->GetStageRuns())
    {
      js << (first ? "" : ",") << "\n    \"" << st.first << "\": " << st.second;
      first = false;
    }
    js << (first ? "" : "\n  ") << "}\n}\n";
  }
  std::cerr << "pointgi render: " << data->GetNumberOfPoints() << " points, " << o.Width << "x"
            << o.Height << ", median frame " << Median(frameMs) << " ms ("
            << (o.Plain ? "plain" : "PointGI") << ")";
  if (!o.Plain)
  {
    std::cerr << ", exposure " << gi->GetLastExposure()
              << (gi->GetExposure() > 0.0 ? "" : " (automatic)");
    std::cerr << ", " << gi->GetNumberOfLightViews() << " light view(s)"
              << (gi->GetLastFrameHadSky() ? " and the sky" : "");
    if (*gi->GetLastAutomaticLight())
    {
      std::cerr << " (automatic: " << gi->GetLastAutomaticLight() << ")";
    }
  }
  std::cerr << "\n";
  gi->ReleaseGraphicsResources(win);
  return 0;
}
}

int main(int argc, char* argv[])
{
  try
  {
    Options o = Parse(argc, argv);
    return Run(o);
  }
  catch (const UsageError& e)
  {
    std::cerr << "pointgi render: error: " << e.Message << " (see --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "pointgi render: error: " << e.what() << "\n";
    return 1;
  }
}
