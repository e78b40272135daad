#include "vtkPointGILASReader.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"

#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <atomic>
#include <cstdlib>
#include <string>
#include <vector>

#include <unistd.h> // getpid

vtkStandardNewMacro(vtkPointGILASReader);

vtkPointGILASReader::vtkPointGILASReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPointGILASReader::~vtkPointGILASReader()
{
  this->SetFileName(nullptr);
}

void vtkPointGILASReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

int vtkPointGILASReader::CanReadFile(const char* fname)
{
  if (!fname)
  {
    return 0;
  }
  std::string ext = vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(fname));
  return (ext == ".las" || ext == ".laz") ? 1 : 0;
}

namespace
{
std::string EnvOr(const char* name, const char* fallback)
{
  const char* v = std::getenv(name);
  return (v && *v) ? std::string(v) : std::string(fallback);
}

// Runs argv, returns the exit code (-1 when it could not run) and stderr+stdout.
int RunProcess(const std::vector<std::string>& args, std::string& output)
{
  std::vector<const char*> argv;
  for (const auto& a : args)
  {
    argv.push_back(a.c_str());
  }
  argv.push_back(nullptr);
  vtksysProcess* p = vtksysProcess_New();
  vtksysProcess_SetCommand(p, argv.data());
  vtksysProcess_SetOption(p, vtksysProcess_Option_HideWindow, 1);
  vtksysProcess_Execute(p);
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(p, &data, &length, nullptr)) != 0)
  {
    if (pipe == vtksysProcess_Pipe_STDOUT || pipe == vtksysProcess_Pipe_STDERR)
    {
      output.append(data, length);
    }
  }
  vtksysProcess_WaitForExit(p, nullptr);
  int rc = -1;
  switch (vtksysProcess_GetState(p))
  {
    case vtksysProcess_State_Exited:
      rc = vtksysProcess_GetExitValue(p);
      break;
    case vtksysProcess_State_Error:
      output += vtksysProcess_GetErrorString(p);
      break;
    case vtksysProcess_State_Exception:
      output += vtksysProcess_GetExceptionString(p);
      break;
    default:
      break;
  }
  vtksysProcess_Delete(p);
  return rc;
}
}

int vtkPointGILASReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto fail = [&](const std::string& msg) {
    this->LastError = msg;
    vtkErrorMacro(<< msg);
    output->Initialize();
    return 1;
  };
  if (!this->FileName || !*this->FileName)
  {
    return fail("no FileName set");
  }
  if (!vtksys::SystemTools::FileExists(this->FileName, true))
  {
    return fail(std::string("cannot read '") + this->FileName + "': no such file");
  }
  const std::string python = EnvOr("POINTGI_PYTHON", POINTGI_LIDAR_PYTHON);
  const std::string script = EnvOr("POINTGI_LAS2VTK", POINTGI_LAS2VTK_SCRIPT);
  if (!vtksys::SystemTools::FileExists(python, true))
  {
    return fail("LAS/LAZ input needs the project's Python with laspy, '" + python +
      "' is missing: run ./pointgi setup (or set POINTGI_PYTHON)");
  }
  static std::atomic<int> counter{ 0 };
  const std::string tmp = vtksys::SystemTools::GetEnv("TMPDIR") ? vtksys::SystemTools::GetEnv("TMPDIR") : "/tmp";
  const std::string tmpFile = tmp + "/pointgi-las-" + std::to_string(getpid()) + "-" +
    std::to_string(counter++) + ".vtk";

  this->UpdateProgress(0.05);
  std::string log;
  const int rc = RunProcess({ python, script, this->FileName, tmpFile }, log);
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r'))
  {
    log.pop_back();
  }
  if (rc != 0)
  {
    vtksys::SystemTools::RemoveFile(tmpFile);
    const std::string prefix = "pointgi-las: error: ";
    const size_t at = log.rfind(prefix);
    std::string msg = at != std::string::npos ? log.substr(at + prefix.size()) : log;
    if (msg.empty())
    {
      msg = "the LAS/LAZ decoder (" + python + " " + script + ") failed";
    }
    return fail(msg);
  }
  this->UpdateProgress(0.7);
  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(tmpFile.c_str());
  reader->Update();
  vtksys::SystemTools::RemoveFile(tmpFile);
  vtkPolyData* data = reader->GetOutput();
  if (!data || !data->GetPoints())
  {
    if (data && data->GetNumberOfPoints() == 0)
    {
      output->Initialize();
      return 1; // a valid file without points
    }
    return fail(std::string("could not read back the decoded '") + this->FileName + "'");
  }
  // The CRS travels as UTF-8 bytes (legacy .vtk strings are fragile): make strings of them.
  if (vtkFieldData* fd = data->GetFieldData())
  {
    const char* names[2][2] = { { "CRSBytes", "CRS" }, { "CRSSourceBytes", "CRSSource" } };
    for (const auto& n : names)
    {
      if (auto bytes = vtkUnsignedCharArray::SafeDownCast(fd->GetAbstractArray(n[0])))
      {
        vtkNew<vtkStringArray> text;
        text->SetName(n[1]);
        text->InsertNextValue(std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
          static_cast<size_t>(bytes->GetNumberOfValues())));
        fd->RemoveArray(n[0]);
        fd->AddArray(text);
      }
    }
  }
  output->ShallowCopy(data);
  this->UpdateProgress(1.0);
  return 1;
}
