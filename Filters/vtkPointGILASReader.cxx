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
#include "vtkIntArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedShortArray.h"

#include <vtk_nlohmannjson.h>
#include VTK_NLOHMANN_JSON(json.hpp)
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include <poll.h>     // poll
#include <signal.h>   // kill
#include <spawn.h>    // posix_spawn
#include <sys/wait.h> // waitpid
#include <unistd.h>   // pipe, read, close

extern char** environ;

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
  os << indent << "COPCMaxLevel: " << this->COPCMaxLevel << "\n";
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

/**
 * The decoder's stream (Filters/pointgi_las2vtk.py --stream), parsed as it
 * arrives: a JSON line, then chunks of n points (int64 n, n x 3 float64 x y
 * z, n uint16 intensity, n x 3 uint8 classification / return number / number
 * of returns, with colour n x 3 uint16), then int64 0. Each chunk goes
 * straight into the output's arrays.
 */
struct LASStream
{
  std::string Buffer;
  size_t Used = 0;
  bool HaveHeader = false;
  bool Finished = false;
  std::string Error;
  nlohmann::json Meta;
  bool RGB = false;
  bool COPC = false; ///< a COPC file: each point's octree level follows (coarsest first)
  vtkIdType Announced = 0;
  vtkIdType Count = 0;
  vtkNew<vtkDoubleArray> Points;
  vtkNew<vtkUnsignedShortArray> Intensity;
  vtkNew<vtkUnsignedCharArray> Classification;
  vtkNew<vtkUnsignedCharArray> ReturnNumber;
  vtkNew<vtkUnsignedCharArray> NumberOfReturns;
  vtkNew<vtkUnsignedCharArray> Level;
  vtkNew<vtkUnsignedShortArray> Color16;

  size_t Available() const { return this->Buffer.size() - this->Used; }
  const char* Head() const { return this->Buffer.data() + this->Used; }

  void Reserve(vtkIdType n)
  {
    this->Points->SetNumberOfComponents(3);
    this->Points->Allocate(3 * n);
    this->Intensity->Allocate(n);
    this->Classification->Allocate(n);
    this->ReturnNumber->Allocate(n);
    this->NumberOfReturns->Allocate(n);
    if (this->COPC)
    {
      this->Level->Allocate(n);
    }
    this->Color16->SetNumberOfComponents(3);
    if (this->RGB)
    {
      this->Color16->Allocate(3 * n);
    }
  }

  // Consumes what it can of the buffer; false on a protocol error.
  bool Parse()
  {
    while (!this->Finished)
    {
      if (!this->HaveHeader)
      {
        const size_t eol = this->Buffer.find('\n', this->Used);
        if (eol == std::string::npos)
        {
          return true;
        }
        try
        {
          this->Meta = nlohmann::json::parse(this->Buffer.substr(this->Used, eol - this->Used));
          this->Announced = this->Meta.at("count").get<vtkIdType>();
          this->RGB = this->Meta.at("rgb").get<bool>();
          this->COPC = this->Meta.value("copc", false);
        }
        catch (const std::exception& e)
        {
          this->Error = std::string("the LAS/LAZ decoder's header is not valid: ") + e.what();
          return false;
        }
        this->Used = eol + 1;
        this->HaveHeader = true;
        // Arrays for what the header announces (a corrupt count only up to 64M points ahead).
        this->Reserve(std::min<vtkIdType>(std::max<vtkIdType>(this->Announced, 0), 64 << 20));
        continue;
      }
      if (this->Available() < sizeof(std::int64_t))
      {
        return true;
      }
      std::int64_t n = 0;
      std::memcpy(&n, this->Head(), sizeof(n));
      if (n == 0)
      {
        this->Used += sizeof(n);
        this->Finished = true;
        break;
      }
      const size_t perPoint = 24 + 2 + 3 + (this->COPC ? 1 : 0) + (this->RGB ? 6 : 0);
      if (n < 0 || static_cast<std::uint64_t>(n) > (std::uint64_t(1) << 40) / perPoint)
      {
        this->Error = "the LAS/LAZ decoder sent a chunk of " + std::to_string(n) + " points";
        return false;
      }
      const size_t bytes = sizeof(n) + static_cast<size_t>(n) * perPoint;
      if (this->Available() < bytes)
      {
        return true;
      }
      const char* p = this->Head() + sizeof(n);
      const vtkIdType at = this->Count;
      const vtkIdType m = static_cast<vtkIdType>(n);
      // Grown with Resize, which keeps the values (SetNumberOfTuples past the allocation does
      // not, nor does setting the components again: VTK 9.2), to twice what is there.
      auto append = [&](auto* array, int comps, size_t size) {
        if (static_cast<vtkIdType>(at + m) * comps > array->GetSize())
        {
          array->Resize(std::max<vtkIdType>(at + m, 2 * at));
        }
        array->SetNumberOfTuples(at + m);
        std::memcpy(array->GetPointer(static_cast<vtkIdType>(at) * comps), p,
          static_cast<size_t>(m) * comps * size);
        p += static_cast<size_t>(m) * comps * size;
      };
      append(this->Points.Get(), 3, sizeof(double));
      append(this->Intensity.Get(), 1, sizeof(unsigned short));
      append(this->Classification.Get(), 1, 1);
      append(this->ReturnNumber.Get(), 1, 1);
      append(this->NumberOfReturns.Get(), 1, 1);
      if (this->COPC)
      {
        append(this->Level.Get(), 1, 1);
      }
      if (this->RGB)
      {
        append(this->Color16.Get(), 3, sizeof(unsigned short));
      }
      this->Count += m;
      this->Used += bytes;
    }
    return true;
  }

  // Drops what was parsed from the buffer (keeps it small).
  void Compact()
  {
    if (this->Used > 0)
    {
      this->Buffer.erase(0, this->Used);
      this->Used = 0;
    }
  }
};
}

namespace
{
// verts <- one vertex cell per point, offsets and connectivity in ArrayT.
template <typename ArrayT>
void SetVertices(vtkCellArray* verts, vtkIdType n)
{
  vtkNew<ArrayT> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  using V = typename ArrayT::ValueType;
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, static_cast<V>(i));
    connectivity->SetValue(i, static_cast<V>(i));
  }
  offsets->SetValue(n, static_cast<V>(n));
  verts->SetData(offsets, connectivity);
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

  // laspy decodes in the project's Python and streams its chunks through a pipe;
  // each chunk lands in the output's arrays and moves the progress bar. (Read in
  // 1 MiB blocks: vtksysProcess reads pipes 1 KiB at a time, which costs more than
  // the decoding at LiDAR sizes.)
  this->UpdateProgress(0.0);
  std::vector<std::string> args = { python, script, "--stream", this->FileName };
  if (this->COPCMaxLevel >= 0)
  {
    args.push_back("--max-level");
    args.push_back(std::to_string(this->COPCMaxLevel));
  }
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  int out[2] = { -1, -1 }, err[2] = { -1, -1 };
  if (::pipe(out) != 0 || ::pipe(err) != 0)
  {
    return fail(std::string("cannot start the LAS/LAZ decoder: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  for (int fd : { out[0], out[1], err[0], err[1] })
  {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (spawned != 0)
  {
    ::close(out[0]);
    ::close(err[0]);
    return fail("cannot start the LAS/LAZ decoder '" + python + "': " + std::strerror(spawned));
  }
  LASStream stream;
  std::string log;
  bool aborted = false;
  std::vector<char> block(1 << 20);
  pollfd fds[2] = { { out[0], POLLIN, 0 }, { err[0], POLLIN, 0 } };
  int open = 2;
  while (open > 0)
  {
    if (::poll(fds, 2, -1) < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      break;
    }
    for (int k = 0; k < 2; ++k)
    {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR)))
      {
        continue;
      }
      const ssize_t got = ::read(fds[k].fd, block.data(), block.size());
      if (got <= 0)
      {
        if (got < 0 && errno == EINTR)
        {
          continue;
        }
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open;
        continue;
      }
      if (k == 1)
      {
        log.append(block.data(), static_cast<size_t>(got));
        continue;
      }
      if (!stream.Error.empty() || aborted)
      {
        continue; // drain
      }
      stream.Buffer.append(block.data(), static_cast<size_t>(got));
      const vtkIdType before = stream.Count;
      if (!stream.Parse())
      {
        ::kill(pid, SIGTERM);
      }
      stream.Compact();
      if (stream.Count != before && stream.Announced > 0)
      {
        this->UpdateProgress(
          0.95 * static_cast<double>(stream.Count) / static_cast<double>(stream.Announced));
        if (this->GetAbortExecute())
        {
          aborted = true;
          ::kill(pid, SIGTERM);
        }
      }
    }
  }
  for (const pollfd& f : fds)
  {
    if (f.fd >= 0)
    {
      ::close(f.fd);
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (WIFSIGNALED(status) && !aborted && stream.Error.empty())
  {
    log += "\nthe LAS/LAZ decoder was killed by signal " + std::to_string(WTERMSIG(status));
  }
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r'))
  {
    log.pop_back();
  }
  if (aborted)
  {
    return fail(std::string("reading '") + this->FileName + "' was aborted");
  }
  if (!stream.Error.empty())
  {
    return fail(stream.Error + " ('" + this->FileName + "')");
  }
  if (rc != 0 || !stream.Finished)
  {
    const std::string prefix = "pointgi-las: error: ";
    const size_t at = log.rfind(prefix);
    std::string msg = at != std::string::npos ? log.substr(at + prefix.size()) : log;
    if (msg.empty())
    {
      msg = "the LAS/LAZ decoder (" + python + " " + script + ") failed";
    }
    return fail(msg);
  }

  const vtkIdType n = stream.Count;
  if (n == 0)
  {
    output->Initialize();
    this->UpdateProgress(1.0);
    return 1; // a valid file without points
  }
  const double* xyz = stream.Points->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    if (!std::isfinite(xyz[i]))
    {
      return fail(std::string("'") + this->FileName +
        "' has non-finite coordinates (corrupt header scales/offsets?)");
    }
  }
  vtkNew<vtkPoints> points;
  points->SetData(stream.Points);
  output->SetPoints(points);
  // One vertex per point, in 32-bit storage where the count allows (8 bytes a point).
  vtkNew<vtkCellArray> verts;
  if (n < (vtkIdType(1) << 31) - 1)
  {
    SetVertices<vtkTypeInt32Array>(verts, n);
  }
  else
  {
    SetVertices<vtkTypeInt64Array>(verts, n);
  }
  output->SetVerts(verts);
  vtkPointData* pd = output->GetPointData();
  if (stream.RGB)
  {
    // LAS colour is 16-bit; files that store 8-bit values in it are kept as they are.
    const unsigned short* c16 = stream.Color16->GetPointer(0);
    const bool wide = std::any_of(c16, c16 + 3 * n, [](unsigned short v) { return v > 255; });
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("RGB");
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(n);
    unsigned char* c8 = rgb->GetPointer(0);
    for (vtkIdType i = 0; i < 3 * n; ++i)
    {
      c8[i] = static_cast<unsigned char>(wide ? c16[i] >> 8 : c16[i]);
    }
    pd->AddArray(rgb);
  }
  stream.Intensity->SetName("Intensity");
  stream.Classification->SetName("Classification");
  stream.ReturnNumber->SetName("ReturnNumber");
  stream.NumberOfReturns->SetName("NumberOfReturns");
  pd->AddArray(stream.Intensity);
  pd->AddArray(stream.Classification);
  pd->AddArray(stream.ReturnNumber);
  pd->AddArray(stream.NumberOfReturns);
  if (stream.COPC)
  {
    stream.Level->SetName("COPCLevel");
    pd->AddArray(stream.Level);
  }

  // Field data: the file's scale, offset, point format, version and CRS.
  vtkFieldData* fd = output->GetFieldData();
  try
  {
    vtkNew<vtkDoubleArray> scale, offset;
    scale->SetName("LASScale");
    offset->SetName("LASOffset");
    for (int k = 0; k < 3; ++k)
    {
      scale->InsertNextValue(stream.Meta.at("scales").at(k).get<double>());
      offset->InsertNextValue(stream.Meta.at("offsets").at(k).get<double>());
    }
    fd->AddArray(scale);
    fd->AddArray(offset);
    vtkNew<vtkIntArray> format, version;
    format->SetName("LASPointFormat");
    format->InsertNextValue(stream.Meta.at("point_format").get<int>());
    version->SetName("LASVersion");
    const std::string v = stream.Meta.at("version").get<std::string>();
    const size_t dot = v.find('.');
    version->InsertNextValue(std::atoi(v.substr(0, dot).c_str()));
    version->InsertNextValue(dot == std::string::npos ? 0 : std::atoi(v.substr(dot + 1).c_str()));
    fd->AddArray(format);
    fd->AddArray(version);
    if (stream.COPC)
    {
      // How many points the file holds (more than the output when COPCMaxLevel stops early).
      vtkNew<vtkDoubleArray> all;
      all->SetName("COPCPoints");
      all->InsertNextValue(stream.Meta.value("copc_points", 0.0));
      fd->AddArray(all);
    }
    const std::pair<const char*, const char*> texts[] = { { "crs", "CRS" },
      { "crs_source", "CRSSource" } };
    for (const auto& t : texts)
    {
      const std::string text = stream.Meta.value(t.first, std::string());
      if (!text.empty())
      {
        vtkNew<vtkStringArray> a;
        a->SetName(t.second);
        a->InsertNextValue(text);
        fd->AddArray(a);
      }
    }
  }
  catch (const std::exception& e)
  {
    return fail(std::string("the LAS/LAZ decoder's header is not valid: ") + e.what());
  }
  this->UpdateProgress(1.0);
  return 1;
}
