// pointgi-prepare on its own (issue 15): runs it on one input and checks the
// file it writes.
//   PointGIPrepareTest PREPARE_EXE PYTHON|- OUTPUT.vtk POINTS [checks] -- ARGS...
// runs `PREPARE_EXE ARGS... --output OUTPUT.vtk` after deleting OUTPUT.vtk (an
// output of an earlier run cannot pass), then requires exit code 0 and:
//   - exactly POINTS points;
//   - a "Normals" array of unit vectors (| |n| - 1 | <= 1e-3, finite);
//   - a "radius" array of positive finite values whose median, over the
//     distance to the nearest other point (vtkStaticPointLocator, computed here
//     independently of the filter), lies in [RMIN, RMAX];
// optional checks:
//   --albedo          an "albedo" array, 3 components in [0, 1], not constant
//   --no-albedo       no "albedo" array (none was asked for)
//   --up              every normal has n_z >= 0 (--orientation up, the default)
//   --cornell N SEED  the input was vtkPointGISceneSource's Cornell box (N points,
//                     SEED) without its normals: the estimated normals match the
//                     generator's to |cos| >= 0.9 on at least MINFRAC of the points
//   --minfrac F       (default 0.9)
//   --radius-band RMIN RMAX   (default 1 3; measured about 2 at the default --radius-scale 1.3)
// PYTHON: the LAS/LAZ decoder's Python; when it is missing or lacks laspy and
// lazrs the test reports the missing dependency and exits 77 (SKIP_RETURN_CODE).
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkStaticPointLocator.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace
{
std::string Quote(const std::string& s)
{
  std::string q = "'";
  for (char c : s)
  {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

// Runs a shell command line; returns its exit code and its stdout + stderr.
int Run(const std::string& cmd, std::string& out)
{
  out.clear();
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p)
    return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0)
    out.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}

int main(int argc, char* argv[])
{
  int sep = -1;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--"))
    {
      sep = i;
      break;
    }
  }
  if (argc < 5 || sep < 5)
  {
    std::cerr << "usage: PointGIPrepareTest PREPARE_EXE PYTHON|- OUTPUT.vtk POINTS [checks] -- ARGS...\n";
    return EXIT_FAILURE;
  }
  const std::string exe = argv[1], python = argv[2], output = argv[3];
  const long wantPoints = std::atol(argv[4]);
  bool albedo = false, noAlbedo = false, up = false;
  long cornellN = 0;
  unsigned int cornellSeed = 1;
  double minFrac = 0.9, rMin = 1.0, rMax = 3.0;
  for (int i = 5; i < sep; ++i)
  {
    const std::string a = argv[i];
    if (a == "--albedo")
      albedo = true;
    else if (a == "--no-albedo")
      noAlbedo = true;
    else if (a == "--up")
      up = true;
    else if (a == "--cornell" && i + 2 < sep)
    {
      cornellN = std::atol(argv[++i]);
      cornellSeed = static_cast<unsigned int>(std::atol(argv[++i]));
    }
    else if (a == "--minfrac" && i + 1 < sep)
      minFrac = std::atof(argv[++i]);
    else if (a == "--radius-band" && i + 2 < sep)
    {
      rMin = std::atof(argv[++i]);
      rMax = std::atof(argv[++i]);
    }
    else
    {
      std::cerr << "unknown check '" << a << "'\n";
      return EXIT_FAILURE;
    }
  }

  std::string log;
  if (python != "-")
  {
    if (!vtksys::SystemTools::FileExists(python, true))
    {
      std::cout << "SKIPPED: missing dependency: the LAS/LAZ decoder's Python '" << python
                << "' does not exist (run ./pointgi setup)\n";
      return 77;
    }
    if (Run(Quote(python) + " -c 'import laspy, lazrs'", log) != 0)
    {
      std::cout << "SKIPPED: missing dependency: '" << python
                << "' cannot import laspy and lazrs (run ./pointgi setup):\n"
                << log << "\n";
      return 77;
    }
  }

  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok)
    {
      std::cerr << "FAILED: " << what << "\n";
      ++failures;
    }
  };

  if (vtksys::SystemTools::FileExists(output, true))
  {
    vtksys::SystemTools::RemoveFile(output);
    std::cout << "removed the stale output " << output << "\n";
  }
  if (vtksys::SystemTools::FileExists(output, true))
  {
    std::cerr << "FAILED: cannot remove the stale output " << output << "\n";
    return EXIT_FAILURE;
  }

  std::string cmd = Quote(exe);
  for (int i = sep + 1; i < argc; ++i)
    cmd += " " + Quote(argv[i]);
  cmd += " --output " + Quote(output);
  std::cout << "running: " << cmd << "\n";
  const int rc = Run(cmd, log);
  std::cout << "exit code " << rc << "\n--- output ---\n" << log << "---\n";
  check(rc == 0, "pointgi-prepare exited with " + std::to_string(rc) + ", expected 0");
  check(log.find("pointgi-prepare: " + std::to_string(wantPoints) + " points") != std::string::npos,
    "no summary line 'pointgi-prepare: " + std::to_string(wantPoints) + " points'");
  if (!vtksys::SystemTools::FileExists(output, true))
  {
    std::cerr << "FAILED: " << output << " was not written\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(output.c_str());
  reader->ReadAllScalarsOn();
  reader->ReadAllVectorsOn();
  reader->ReadAllNormalsOn();
  reader->ReadAllFieldsOn();
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  const vtkIdType n = pd ? pd->GetNumberOfPoints() : 0;
  std::cout << output << ": " << n << " points (expected " << wantPoints << ")\n";
  check(n == wantPoints, "wrong number of points");
  if (n == 0)
    return EXIT_FAILURE;
  vtkPointData* ptd = pd->GetPointData();

  // Normals: unit vectors.
  vtkDataArray* nrm = ptd->GetArray("Normals");
  check(nrm && nrm->GetNumberOfComponents() == 3 && nrm->GetNumberOfTuples() == n,
    "no 'Normals' array of 3-vectors, one per point");
  if (nrm && nrm->GetNumberOfComponents() == 3 && nrm->GetNumberOfTuples() == n)
  {
    double worst = 0.0, minZ = 1.0;
    vtkIdType bad = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double v[3];
      nrm->GetTuple(i, v);
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-3)
        ++bad;
      worst = std::isfinite(len) ? std::max(worst, std::abs(len - 1.0)) : 1e30;
      minZ = std::min(minZ, v[2]);
    }
    std::cout << "Normals: max | |n| - 1 | " << worst << " (bound 1e-3), " << bad
              << " not unit; smallest n_z " << minZ << "\n";
    check(bad == 0, std::to_string(bad) + " normals are not unit vectors");
    if (up)
      check(minZ >= 0.0, "a normal points down (n_z < 0) with --orientation up");

    if (cornellN > 0)
    {
      vtkNew<vtkPointGISceneSource> src;
      src->SetScene(vtkPointGISceneSource::CORNELL);
      src->SetNumberOfPoints(cornellN);
      src->SetSeed(cornellSeed);
      src->Update();
      vtkPolyData* ref = src->GetOutput();
      vtkDataArray* refN = ref->GetPointData()->GetNormals();
      check(ref->GetNumberOfPoints() == n && refN, "the Cornell reference does not match the input");
      if (ref->GetNumberOfPoints() == n && refN)
      {
        vtkIdType good = 0;
        double maxMove = 0.0;
        for (vtkIdType i = 0; i < n; ++i)
        {
          double a[3], b[3], p[3], q[3];
          nrm->GetTuple(i, a);
          refN->GetTuple(i, b);
          pd->GetPoint(i, p);
          ref->GetPoint(i, q);
          maxMove = std::max(
            maxMove, std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]));
          const double c = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
          good += c >= 0.9 ? 1 : 0;
        }
        const double frac = static_cast<double>(good) / n;
        std::cout << "Normals against the generator's: " << frac
                  << " of the points within |cos| >= 0.9 (at least " << minFrac
                  << "); points moved at most " << maxMove << "\n";
        check(maxMove <= 1e-6, "the points are not the input's, in order");
        check(frac >= minFrac, "the estimated normals do not match the surfaces");
      }
    }
  }

  // radius: positive, finite, and about a spacing.
  vtkDataArray* rad = ptd->GetArray("radius");
  check(rad && rad->GetNumberOfComponents() == 1 && rad->GetNumberOfTuples() == n,
    "no 'radius' array, one value per point");
  if (rad && rad->GetNumberOfComponents() == 1 && rad->GetNumberOfTuples() == n)
  {
    vtkIdType bad = 0;
    double lo = 1e300, hi = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double r = rad->GetTuple1(i);
      if (!std::isfinite(r) || r <= 0.0)
        ++bad;
      else
      {
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
    }
    vtkNew<vtkStaticPointLocator> loc;
    loc->SetDataSet(pd);
    loc->BuildLocator();
    vtkNew<vtkIdList> ids;
    std::vector<double> ratio;
    const vtkIdType step = std::max<vtkIdType>(1, n / 5000);
    for (vtkIdType i = 0; i < n; i += step)
    {
      double p[3], q[3];
      pd->GetPoint(i, p);
      loc->FindClosestNPoints(2, p, ids);
      if (ids->GetNumberOfIds() < 2)
        continue;
      const vtkIdType j = ids->GetId(0) == i ? ids->GetId(1) : ids->GetId(0);
      pd->GetPoint(j, q);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      const double r = rad->GetTuple1(i);
      if (d > 0.0 && std::isfinite(r))
        ratio.push_back(r / d);
    }
    const double med = Median(ratio);
    std::cout << "radius: " << bad << " not positive and finite; range [" << lo << ", " << hi
              << "]; median radius / nearest-neighbour distance " << med << " (band [" << rMin
              << ", " << rMax << "])\n";
    check(bad == 0, std::to_string(bad) + " radius values are not positive and finite");
    check(med >= rMin && med <= rMax, "the radius is not about the point spacing");
  }

  vtkDataArray* alb = ptd->GetArray("albedo");
  if (noAlbedo)
    check(!alb, "an 'albedo' array was written though none was asked for");
  if (albedo)
  {
    check(alb && alb->GetNumberOfComponents() == 3 && alb->GetNumberOfTuples() == n,
      "no 'albedo' array of RGB, one per point");
    if (alb && alb->GetNumberOfComponents() == 3 && alb->GetNumberOfTuples() == n)
    {
      vtkIdType bad = 0;
      double lo = 1e300, hi = -1e300, sum = 0.0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double v = alb->GetComponent(i, c);
          if (!std::isfinite(v) || v < 0.0 || v > 1.0)
            ++bad;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          sum += v;
        }
      }
      std::cout << "albedo: range [" << lo << ", " << hi << "], mean " << sum / (3.0 * n) << ", "
                << bad << " values outside [0, 1]\n";
      check(bad == 0, "albedo values outside [0, 1] or not finite");
      check(hi - lo > 0.05, "the albedo is constant: the attribute was not used");
    }
  }
  std::cout << (failures ? "FAILED" : "passed") << " (" << failures << " failure(s))\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
