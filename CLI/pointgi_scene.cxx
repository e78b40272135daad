// pointgi-scene: print or write the analytic description (JSON) of a built-in
// scene: the one source of truth that path-traced references are built from
// (pointgi_accuracy/reference.py). Camera and light flags match pointgi-render.

#include "vtkNew.h"
#include "vtkPointGISceneSource.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* kUsage = R"(usage: pointgi-scene [--scene NAME] [options]

Prints (or writes with --out) the analytic description of a built-in scene as
JSON: rectangles (origin, edge vectors u, v, normal, albedo), spheres (centre,
radius, inward, albedo), the spot light and the camera.

  --scene NAME               cornell | sphere | plane | cornell-glossy | street (default cornell)
  --no-occluder              plane: without the occluder square
  --width W  --height H      image size to record with the camera
  --out FILE.json            write to FILE instead of stdout
  --camera-position x,y,z  --camera-focal-point x,y,z  --camera-view-up x,y,z
  --camera-view-angle DEG
  --light-position x,y,z  --light-focal-point x,y,z  --light-cutoff-angle DEG
  --light-beam-angle DEG  --light-intensity W_PER_SR  --light-color r,g,b
  -h, --help                 this text
)";

int Fail(const std::string& msg)
{
  std::cerr << "pointgi-scene: " << msg << "\n";
  return 2;
}

bool ParseVec(const char* s, double v[3])
{
  std::string t(s);
  for (char& c : t)
  {
    if (c == ',')
    {
      c = ' ';
    }
  }
  std::istringstream is(t);
  if (!(is >> v[0] >> v[1] >> v[2]))
  {
    return false;
  }
  std::string rest;
  return !(is >> rest);
}

bool ParseNum(const char* s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end != s && *end == '\0';
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkPointGISceneSource> scene;
  std::string sceneName = "cornell", out;
  int width = 0, height = 0;
  bool occluder = true;
  double cp[3], cf[3], cu[3], angle, lp[3], lf[3], cutoff, beam, intensity;
  double color[3] = { 1, 1, 1 };
  struct Pending
  {
    std::string flag, value;
  };
  std::vector<Pending> overrides;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--no-occluder")
    {
      occluder = false;
      continue;
    }
    if (a.rfind("--", 0) != 0)
    {
      return Fail("unexpected argument '" + a + "'");
    }
    if (i + 1 >= argc)
    {
      return Fail(a + " needs a value");
    }
    const char* v = argv[++i];
    if (a == "--scene")
    {
      sceneName = v;
    }
    else if (a == "--out")
    {
      out = v;
    }
    else if (a == "--width" || a == "--height")
    {
      double d;
      if (!ParseNum(v, d) || d < 1 || d != static_cast<int>(d))
      {
        return Fail(a + " needs a positive integer");
      }
      (a == "--width" ? width : height) = static_cast<int>(d);
    }
    else
    {
      overrides.push_back({ a, v });
    }
  }
  if (!scene->SetSceneByName(sceneName.c_str()))
  {
    return Fail("unknown scene '" + sceneName + "' (" + vtkPointGISceneSource::GetSceneNames() + ")");
  }
  scene->SetOccluder(occluder);
  scene->GetDefaultCamera(cp, cf, cu, angle);
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  for (const Pending& p : overrides)
  {
    const char* v = p.value.c_str();
    bool ok = true;
    if (p.flag == "--camera-position")
      ok = ParseVec(v, cp);
    else if (p.flag == "--camera-focal-point")
      ok = ParseVec(v, cf);
    else if (p.flag == "--camera-view-up")
      ok = ParseVec(v, cu);
    else if (p.flag == "--camera-view-angle")
      ok = ParseNum(v, angle) && angle > 0 && angle < 180;
    else if (p.flag == "--light-position")
      ok = ParseVec(v, lp);
    else if (p.flag == "--light-focal-point")
      ok = ParseVec(v, lf);
    else if (p.flag == "--light-cutoff-angle")
      ok = ParseNum(v, cutoff) && cutoff > 0 && cutoff < 90;
    else if (p.flag == "--light-beam-angle")
      ok = ParseNum(v, beam) && beam >= 0 && beam < 90;
    else if (p.flag == "--light-intensity")
      ok = ParseNum(v, intensity) && intensity >= 0;
    else if (p.flag == "--light-color")
      ok = ParseVec(v, color);
    else
      return Fail("unknown option '" + p.flag + "'");
    if (!ok)
    {
      return Fail("bad value '" + p.value + "' for " + p.flag);
    }
  }
  const std::string json = scene->GetSceneDescriptionJSON(
    width, height, cp, cf, cu, angle, lp, lf, cutoff, beam, intensity, color);
  if (out.empty())
  {
    std::cout << json;
    return 0;
  }
  std::ofstream f(out);
  if (!(f << json))
  {
    std::cerr << "pointgi-scene: cannot write '" << out << "'\n";
    return 1;
  }
  return 0;
}
