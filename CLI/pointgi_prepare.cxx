// pointgi-prepare: the preparation step of `./pointgi render` for raw point
// clouds (issue 7). Reads .las/.laz (vtkPointGILASReader: laspy in the project
// venv) or .vtp/.vtu/.vtk/.ply, optionally estimates normals, computes the
// per-point splat radius, derives albedo from attributes, and writes a binary
// legacy .vtk with double-precision points that pointgi-render reads.
#include "vtkPointGIAttributeAlbedo.h"
#include "vtkPointGILASReader.h"
#include "vtkPointGINormalEstimation.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkDataSetReader.h"
#include "vtkTimerLog.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
const char* kUsage = R"(usage: pointgi-prepare INPUT --output OUT.vtk [options]

Reads INPUT (.las/.laz via laspy, .vtp/.vtu, .vtk, .ply), adds what PointGI
needs and writes a binary legacy .vtk with double-precision points.

  --output FILE.vtk            the prepared file (required)
  --estimate-normals [K]       estimate normals from K nearest neighbours
                               (default 16); without it the input's normals are kept
  --search-radius R            neighbours within R instead of K nearest (PCL)
  --normals-backend pcl|vtk    PCL NormalEstimationOMP (default) or vtkPCANormalEstimation
  --orientation up|none|x,y,z  normal sign: +Z (default, aerial), as computed, or
                               towards the viewpoint x,y,z (scanner position)
  --albedo-from rgb|intensity|classification
                               write "albedo" (linear RGB) from that attribute
  --radius-scale S             splat radius = S x local spacing (default 1.3)
  --no-radius                  do not write the per-point "radius" array
  --copc-max-level L           COPC input: read the levels of detail 0 .. L only,
                               coarsest first (an even subset; default: every level)
  -h, --help                   this text
)";

struct UsageError
{
  std::string Message;
};

bool IsNumber(const std::string& s)
{
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}
}

int main(int argc, char* argv[])
{
  std::string input, output, albedoFrom, orientation = "up", backend = "pcl";
  bool estimate = false, radius = true;
  int k = 16;
  int copcMaxLevel = -1;
  double searchRadius = 0, radiusScale = 1.3, viewPoint[3] = { 0, 0, 0 };
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&](const char* what) -> std::string {
        if (i + 1 >= argc)
          throw UsageError{ a + " needs " + what };
        return argv[++i];
      };
      if (a == "-h" || a == "--help")
      {
        std::cout << kUsage;
        return 0;
      }
      else if (a == "--output" || a == "-o")
        output = value("a file name");
      else if (a == "--estimate-normals")
      {
        estimate = true;
        if (i + 1 < argc && IsNumber(argv[i + 1]))
        {
          k = std::atoi(argv[++i]);
          if (k < 3 || k > 1000)
            throw UsageError{ "--estimate-normals K must be in [3, 1000]" };
        }
      }
      else if (a == "--search-radius")
      {
        const std::string v = value("a number");
        if (!IsNumber(v) || std::atof(v.c_str()) <= 0)
          throw UsageError{ "--search-radius needs a positive number" };
        searchRadius = std::atof(v.c_str());
      }
      else if (a == "--normals-backend")
      {
        backend = value("pcl or vtk");
        if (backend != "pcl" && backend != "vtk")
          throw UsageError{ "unknown --normals-backend '" + backend + "' (pcl, vtk)" };
      }
      else if (a == "--orientation")
      {
        orientation = value("up, none or x,y,z");
        if (orientation != "up" && orientation != "none" &&
          std::sscanf(orientation.c_str(), "%lf,%lf,%lf", viewPoint, viewPoint + 1, viewPoint + 2) != 3)
          throw UsageError{ "--orientation needs up, none or x,y,z" };
      }
      else if (a == "--albedo-from")
      {
        albedoFrom = value("rgb, intensity or classification");
        const int s = vtkPointGIAttributeAlbedo::SourceFromString(albedoFrom.c_str());
        if (s < 0)
          throw UsageError{ "unknown --albedo-from '" + albedoFrom + "' (rgb, intensity, classification)" };
      }
      else if (a == "--radius-scale")
      {
        const std::string v = value("a number");
        if (!IsNumber(v) || std::atof(v.c_str()) <= 0)
          throw UsageError{ "--radius-scale needs a positive number" };
        radiusScale = std::atof(v.c_str());
      }
      else if (a == "--no-radius")
        radius = false;
      else if (a == "--copc-max-level")
      {
        const std::string v = value("a level");
        if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 2 ||
          std::atoi(v.c_str()) > 64)
          throw UsageError{ "--copc-max-level needs a level in [0, 64]" };
        copcMaxLevel = std::atoi(v.c_str());
      }
      else if (!a.empty() && a[0] == '-')
        throw UsageError{ "unknown option '" + a + "'" };
      else if (input.empty())
        input = a;
      else
        throw UsageError{ "more than one INPUT ('" + input + "', '" + a + "')" };
    }
    if (input.empty())
      throw UsageError{ "no INPUT given" };
    if (output.empty())
      throw UsageError{ "no --output given" };
  }
  catch (const UsageError& e)
  {
    std::cerr << "pointgi-prepare: " << e.Message << " (see --help)\n";
    return 2;
  }

  // VTK errors go to stderr as one line each, and fail the run.
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();
  if (!vtksys::SystemTools::FileExists(input, true))
  {
    std::cerr << "pointgi-prepare: cannot read '" << input << "': no such file\n";
    return 1;
  }
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(input));
  vtkSmartPointer<vtkPointSet> data;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  if (ext == ".las" || ext == ".laz")
  {
    vtkNew<vtkPointGILASReader> reader;
    reader->SetFileName(input.c_str());
    reader->SetCOPCMaxLevel(copcMaxLevel);
    vtkObject::GlobalWarningDisplayOff(); // the message is printed below, once
    reader->Update();
    vtkObject::GlobalWarningDisplayOn();
    if (*reader->GetLastErrorMessage())
    {
      std::cerr << "pointgi-prepare: " << reader->GetLastErrorMessage() << "\n";
      return 1;
    }
    data = reader->GetOutput();
    if (copcMaxLevel >= 0 && !data->GetPointData()->GetArray("COPCLevel"))
    {
      std::cerr << "pointgi-prepare: --copc-max-level: '" << input
                << "' is not a COPC file (no COPC info VLR); every point was read, nothing written\n";
      return 1;
    }
  }
  else if (copcMaxLevel >= 0)
  {
    std::cerr << "pointgi-prepare: --copc-max-level applies to COPC .laz input only, not '" << input
              << "'\n";
    return 1;
  }
  else if (ext == ".vtp" || ext == ".vtu")
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    data = vtkPointSet::SafeDownCast(reader->GetOutputDataObject(0));
    if (!data)
    {
      std::cerr << "pointgi-prepare: cannot read '" << input
                << "' (VTK 9.2 here fails on appended-data XML files: write them with inline "
                   "binary data, vtkXMLWriter::SetDataModeToBinary)\n";
      return 1;
    }
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkDataSetReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    data = vtkPointSet::SafeDownCast(reader->GetOutput());
  }
  else if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  else
  {
    std::cerr << "pointgi-prepare: unsupported file type '" << ext
              << "' (.las, .laz, .vtp, .vtu, .vtk, .ply)\n";
    return 1;
  }
  if (!data || data->GetNumberOfPoints() == 0)
  {
    std::cerr << "pointgi-prepare: '" << input << "' has no points\n";
    return 1;
  }
  timer->StopTimer();
  const double readSeconds = timer->GetElapsedTime();

  vtkNew<vtkPointGINormalEstimation> filter;
  filter->SetInputData(data);
  filter->SetComputeNormals(estimate);
  filter->SetNumberOfNeighbors(k);
  filter->SetSearchRadius(searchRadius);
  filter->SetBackend(backend == "vtk" || !vtkPointGINormalEstimation::HasPCL()
      ? vtkPointGINormalEstimation::VTK
      : vtkPointGINormalEstimation::PCL);
  if (orientation == "up")
    filter->SetOrientation(vtkPointGINormalEstimation::UP);
  else if (orientation == "none")
    filter->SetOrientation(vtkPointGINormalEstimation::NONE);
  else
  {
    filter->SetOrientation(vtkPointGINormalEstimation::VIEWPOINT);
    filter->SetViewPoint(viewPoint);
  }
  filter->SetComputeRadius(radius);
  filter->SetRadiusScale(radiusScale);
  if (!albedoFrom.empty())
  {
    const int s = vtkPointGIAttributeAlbedo::SourceFromString(albedoFrom.c_str());
    const char* names[] = { nullptr, "RGB", "Intensity", "Classification" };
    if (s > 0 && !data->GetPointData()->GetArray(names[s]))
    {
      std::cerr << "pointgi-prepare: --albedo-from " << albedoFrom << ": '" << input
                << "' has no point array '" << names[s] << "'\n";
      return 1;
    }
    filter->SetAlbedoFrom(s);
  }
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  if (!out || out->GetNumberOfPoints() != data->GetNumberOfPoints())
  {
    std::cerr << "pointgi-prepare: preparing '" << input << "' failed\n";
    return 1;
  }

  vtkNew<vtkPolyDataWriter> writer;
  writer->SetFileName(output.c_str());
  writer->SetInputData(out);
  writer->SetFileTypeToBinary();
  if (!writer->Write())
  {
    std::cerr << "pointgi-prepare: cannot write '" << output << "'\n";
    return 1;
  }
  std::cerr << "pointgi-prepare: " << out->GetNumberOfPoints() << " points from '" << input
            << "' (read " << readSeconds << " s"
            << (estimate ? std::string(", normals ") +
                    (filter->GetBackend() == vtkPointGINormalEstimation::PCL ? "PCL" : "VTK") +
                    " k=" + std::to_string(k)
                         : std::string())
            << (radius ? ", radius" : "") << (albedoFrom.empty() ? "" : ", albedo " + albedoFrom)
            << ", " << filter->GetLastNormalSeconds() << " s) -> '" << output << "'\n";
  return 0;
}
