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
#include "vtkSmartPointer.h"
#include "vtkIntArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedShortArray.h"

#include <vtk_nlohmannjson.h>
#include VTK_NLOHMANN_JSON(json.hpp)
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <poll.h>     // poll
#include <signal.h>   // kill
#include <spawn.h>    // posix_spawn
#include <sys/wait.h> // waitpid
#include <unistd.h>   // pipe, read, close

extern char** environ;

vtkStandardNewMacro(vtkPointGILASReader);

void vtkPointGILASReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "COPCMaxLevel: " << this->COPCMaxLevel << "\n";
  os << indent << "COPCFirstPoints: " << this->COPCFirstPoints << "\n";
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
  vtkIdType PauseAfter = 0; ///< COPC: stop after the coarsest levels that hold at most this many (0: never)
  int PauseLevels = 0;      ///< ... that is, after this many levels (from the header's level_counts; 0: by count)
  bool Paused = false;      ///< stopped there (Parse goes on once it is cleared)
  int Levels = 0;           ///< COPC: the levels complete so far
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
    while (!this->Finished && !this->Paused)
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
          // The first levels to output at once: the coarsest that hold at most PauseAfter
          // points, at least level 0 (by the hierarchy's counts, known before any decoding).
          const std::vector<vtkIdType> counts =
            this->Meta.value("level_counts", std::vector<vtkIdType>());
          if (this->COPC && this->PauseAfter > 0 && !counts.empty())
          {
            vtkIdType sum = 0;
            size_t k = 0;
            for (; k < counts.size() && (k == 0 || sum + counts[k] <= this->PauseAfter); ++k)
            {
              sum += counts[k];
            }
            this->PauseLevels = k < counts.size() ? static_cast<int>(k) : -1; // -1: all fit
          }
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
      if (n == -1 && this->COPC)
      {
        // A level is complete: the points so far are the coarse levels, an even subset.
        this->Used += sizeof(n);
        ++this->Levels;
        this->Paused = this->PauseAfter > 0 &&
          (this->PauseLevels != 0 ? this->Levels == this->PauseLevels
                                  : this->Count >= this->PauseAfter);
        continue;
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

namespace
{
/**
 * The decoder process (Filters/pointgi_las2vtk.py --stream) and its stream.
 * Start, then Pump until the stream ends or pauses (a COPC level end past
 * LASStream::PauseAfter; Pump again after clearing Paused goes on), then
 * Finish. The destructor stops a decoder still running.
 */
struct LASDecoder
{
  pid_t Pid = -1;
  int Out = -1;
  int Err = -1;
  LASStream Stream;
  std::string Log;
  bool Aborted = false;
  std::string Command;

  ~LASDecoder()
  {
    if (this->Pid > 0)
    {
      ::kill(this->Pid, SIGTERM);
    }
    this->Close();
    this->Wait();
  }

  void Close()
  {
    for (int* fd : { &this->Out, &this->Err })
    {
      if (*fd >= 0)
      {
        ::close(*fd);
        *fd = -1;
      }
    }
  }

  int Wait()
  {
    int status = 0;
    if (this->Pid > 0)
    {
      while (::waitpid(this->Pid, &status, 0) < 0 && errno == EINTR)
      {
      }
      this->Pid = -1;
    }
    return status;
  }

  // "" once running, else why not.
  std::string Start(std::vector<std::string> args)
  {
    this->Command = args[0] + " " + args[1];
    std::vector<char*> argv;
    for (std::string& a : args)
    {
      argv.push_back(&a[0]);
    }
    argv.push_back(nullptr);
    int out[2] = { -1, -1 }, err[2] = { -1, -1 };
    if (::pipe(out) != 0 || ::pipe(err) != 0)
    {
      return std::string("cannot start the LAS/LAZ decoder: pipe: ") + std::strerror(errno);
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
    const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    ::close(err[1]);
    if (spawned != 0)
    {
      ::close(out[0]);
      ::close(err[0]);
      return "cannot start the LAS/LAZ decoder '" + args[0] + "': " + std::strerror(spawned);
    }
    this->Pid = pid;
    this->Out = out[0];
    this->Err = err[0];
    return "";
  }

  // Reads and parses until the stream has ended (both pipes closed) or paused.
  // progress(): after each chunk, false to abort; cancel: stop at once (a
  // background read that is no longer wanted). Read in 1 MiB blocks
  // (vtksysProcess reads pipes 1 KiB at a time, which costs more than the
  // decoding at LiDAR sizes).
  void Pump(const std::function<bool()>& progress, const std::atomic<bool>* cancel)
  {
    if (this->Stream.Error.empty() && !this->Aborted && !this->Stream.Parse())
    {
      ::kill(this->Pid, SIGTERM);
    }
    this->Stream.Compact();
    std::vector<char> block(1 << 20);
    while ((this->Out >= 0 || this->Err >= 0) && !this->Stream.Paused)
    {
      if (cancel && cancel->load())
      {
        return;
      }
      pollfd fds[2] = { { this->Out, POLLIN, 0 }, { this->Err, POLLIN, 0 } };
      const int ready = ::poll(fds, 2, cancel ? 100 : -1);
      if (ready < 0)
      {
        if (errno == EINTR)
        {
          continue;
        }
        break;
      }
      for (int k = 0; k < 2 && !this->Stream.Paused; ++k)
      {
        if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR)))
        {
          continue;
        }
        int& fd = k == 0 ? this->Out : this->Err;
        const ssize_t got = ::read(fd, block.data(), block.size());
        if (got <= 0)
        {
          if (got < 0 && errno == EINTR)
          {
            continue;
          }
          ::close(fd);
          fd = -1;
          continue;
        }
        if (k == 1)
        {
          this->Log.append(block.data(), static_cast<size_t>(got));
          continue;
        }
        if (!this->Stream.Error.empty() || this->Aborted)
        {
          continue; // drain
        }
        this->Stream.Buffer.append(block.data(), static_cast<size_t>(got));
        const vtkIdType before = this->Stream.Count;
        if (!this->Stream.Parse())
        {
          ::kill(this->Pid, SIGTERM);
        }
        this->Stream.Compact();
        if (this->Stream.Count != before && progress && !progress())
        {
          this->Aborted = true;
          ::kill(this->Pid, SIGTERM);
        }
      }
    }
  }

  // After Pump has seen the stream end: waits for the decoder; "" or the error.
  std::string Finish(const std::string& fileName)
  {
    this->Close();
    const int status = this->Wait();
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::string log = this->Log;
    if (WIFSIGNALED(status) && !this->Aborted && this->Stream.Error.empty())
    {
      log += "\nthe LAS/LAZ decoder was killed by signal " + std::to_string(WTERMSIG(status));
    }
    while (!log.empty() && (log.back() == '\n' || log.back() == '\r'))
    {
      log.pop_back();
    }
    if (this->Aborted)
    {
      return "reading '" + fileName + "' was aborted";
    }
    if (!this->Stream.Error.empty())
    {
      return this->Stream.Error + " ('" + fileName + "')";
    }
    if (rc != 0 || !this->Stream.Finished)
    {
      const std::string prefix = "pointgi-las: error: ";
      const size_t at = log.rfind(prefix);
      std::string msg = at != std::string::npos ? log.substr(at + prefix.size()) : log;
      if (msg.empty())
      {
        msg = "the LAS/LAZ decoder (" + this->Command + ") failed";
      }
      return msg;
    }
    return "";
  }
};

// The reader's output from the stream's Count points: "" or the error.
std::string BuildOutput(LASStream& stream, vtkPolyData* output, const std::string& fileName)
{
  const vtkIdType n = stream.Count;
  if (n == 0)
  {
    output->Initialize();
    return ""; // a valid file without points
  }
  const double* xyz = stream.Points->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    if (!std::isfinite(xyz[i]))
    {
      return std::string("'") + fileName +
        "' has non-finite coordinates (corrupt header scales/offsets?)";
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
    return std::string("the LAS/LAZ decoder's header is not valid: ") + e.what();
  }
  return "";
}
}

//------------------------------------------------------------------------------
// A COPC file's remaining levels, read by a background thread after the first
// update has output the coarse ones (COPCFirstPoints).
struct vtkPointGILASReader::Refinement
{
  std::string Key; // the settings it was started for (FileName, COPCMaxLevel, COPCFirstPoints)
  std::unique_ptr<LASDecoder> Decoder;
  std::thread Thread;
  std::atomic<bool> Done{ false };
  std::atomic<bool> Cancel{ false };
  std::string Error; // the decoder's, once Done
  vtkSmartPointer<vtkPolyData> Coarse; // what the first update output
  int CoarseLevels = 0;

  ~Refinement()
  {
    this->Cancel = true;
    if (this->Thread.joinable())
    {
      this->Thread.join();
    }
  }
};

//------------------------------------------------------------------------------
int vtkPointGILASReader::GetCOPCRefinementState()
{
  return !this->Pending ? 0 : (this->Pending->Done.load() ? 2 : 1);
}

//------------------------------------------------------------------------------
void vtkPointGILASReader::RefineCOPC()
{
  if (this->Pending)
  {
    if (this->Pending->Thread.joinable())
    {
      this->Pending->Thread.join(); // the rest of the file
    }
    this->Modified();
  }
}

//------------------------------------------------------------------------------
std::string vtkPointGILASReader::SettingsKey() const
{
  return std::string(this->FileName ? this->FileName : "") + "|" +
    std::to_string(this->COPCMaxLevel) + "|" + std::to_string(this->COPCFirstPoints);
}

//------------------------------------------------------------------------------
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
  const std::string fileName = this->FileName ? this->FileName : "";

  // A COPC file whose coarse levels came first: the same coarse output while the rest
  // is read, every level once it is there.
  if (this->Pending && this->Pending->Key != this->SettingsKey())
  {
    this->Pending.reset(); // other settings: stop that read
  }
  if (this->Pending)
  {
    Refinement& r = *this->Pending;
    if (!r.Done.load())
    {
      output->ShallowCopy(r.Coarse);
      return 1;
    }
    if (r.Thread.joinable())
    {
      r.Thread.join();
    }
    std::unique_ptr<Refinement> done = std::move(this->Pending);
    if (!done->Error.empty())
    {
      return fail(done->Error);
    }
    const std::string error = BuildOutput(done->Decoder->Stream, output, fileName);
    this->UpdateProgress(1.0);
    return error.empty() ? 1 : fail(error);
  }

  if (fileName.empty())
  {
    return fail("no FileName set");
  }
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    return fail("cannot read '" + fileName + "': no such file");
  }
  const std::string python = EnvOr("POINTGI_PYTHON", POINTGI_LIDAR_PYTHON);
  const std::string script = EnvOr("POINTGI_LAS2VTK", POINTGI_LAS2VTK_SCRIPT);
  if (!vtksys::SystemTools::FileExists(python, true))
  {
    return fail("LAS/LAZ input needs the project's Python with laspy, '" + python +
      "' is missing: run ./pointgi setup (or set POINTGI_PYTHON)");
  }

  // laspy decodes in the project's Python and streams its chunks through a pipe;
  // each chunk lands in the output's arrays and moves the progress bar.
  this->UpdateProgress(0.0);
  std::vector<std::string> args = { python, script, "--stream", fileName };
  if (this->COPCMaxLevel >= 0)
  {
    args.push_back("--max-level");
    args.push_back(std::to_string(this->COPCMaxLevel));
  }
  auto decoder = std::make_unique<LASDecoder>();
  const std::string started = decoder->Start(args);
  if (!started.empty())
  {
    return fail(started);
  }
  LASStream& stream = decoder->Stream;
  stream.PauseAfter = this->COPCFirstPoints;
  decoder->Pump(
    [&]() {
      // Towards the announced count, or the first levels when only they come now.
      const vtkIdType towards = stream.COPC && stream.PauseAfter > 0
        ? std::min(stream.Announced, stream.PauseAfter)
        : stream.Announced;
      if (towards > 0)
      {
        this->UpdateProgress(0.95 *
          std::min(1.0, static_cast<double>(stream.Count) / static_cast<double>(towards)));
      }
      return !this->GetAbortExecute();
    },
    nullptr);

  if (stream.Paused)
  {
    // The coarse levels are here and more follow: output a copy of these (the stream's
    // arrays grow on), and read the rest in the background.
    vtkNew<vtkPolyData> coarse;
    const std::string error = BuildOutput(stream, coarse, fileName);
    if (!error.empty())
    {
      return fail(error);
    }
    auto r = std::make_unique<Refinement>();
    r->Key = this->SettingsKey();
    r->Coarse = vtkSmartPointer<vtkPolyData>::New();
    r->Coarse->DeepCopy(coarse);
    r->CoarseLevels = stream.Levels;
    stream.PauseAfter = 0;
    stream.Paused = false;
    r->Decoder = std::move(decoder);
    Refinement* raw = r.get();
    r->Thread = std::thread([raw, fileName]() {
      raw->Decoder->Pump(nullptr, &raw->Cancel);
      if (!raw->Cancel.load())
      {
        raw->Error = raw->Decoder->Finish(fileName);
      }
      raw->Done = true;
    });
    output->ShallowCopy(r->Coarse);
    this->Pending = std::move(r);
    this->UpdateProgress(1.0);
    return 1;
  }

  const std::string error = decoder->Finish(fileName);
  if (!error.empty())
  {
    return fail(error);
  }
  const std::string built = BuildOutput(stream, output, fileName);
  this->UpdateProgress(1.0);
  return built.empty() ? 1 : fail(built);
}

//------------------------------------------------------------------------------
vtkPointGILASReader::vtkPointGILASReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPointGILASReader::~vtkPointGILASReader()
{
  this->Pending.reset(); // stops a background read
  this->SetFileName(nullptr);
}
