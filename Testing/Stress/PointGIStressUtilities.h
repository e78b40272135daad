// Shared set-up of the stress tests (ctest label `stress`): a small render rig
// around vtkPointGIPass, scene transforms in double precision, image metrics,
// a message catcher (errors and warnings are counted, so a flood is caught)
// and probes of host memory and live OpenGL objects.
#ifndef PointGIStressUtilities_h
#define PointGIStressUtilities_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

// Counts (and keeps) every error and warning VTK prints while installed.
class PointGIStressMessages : public vtkOutputWindow
{
public:
  static PointGIStressMessages* New()
  {
    auto* m = new PointGIStressMessages;
    m->InitializeObjectBase();
    return m;
  }
  vtkTypeMacro(PointGIStressMessages, vtkOutputWindow);
  void DisplayText(const char* t) override { this->Text += t ? t : ""; }
  void DisplayErrorText(const char* t) override
  {
    ++this->Errors;
    this->Text += t ? t : "";
    this->Text += "\n";
  }
  void DisplayWarningText(const char* t) override
  {
    ++this->Warnings;
    this->Text += t ? t : "";
    this->Text += "\n";
  }
  void DisplayGenericWarningText(const char* t) override { this->DisplayWarningText(t); }
  void DisplayDebugText(const char*) override {}
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->Text.clear();
  }
  bool Contains(const char* s) const { return this->Text.find(s) != std::string::npos; }
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
};

// Installs a PointGIStressMessages as VTK's output window for its lifetime.
struct PointGIStressCatch
{
  PointGIStressCatch()
  {
    this->Previous = vtkOutputWindow::GetInstance();
    this->Previous->Register(nullptr);
    vtkOutputWindow::SetInstance(this->Messages);
  }
  ~PointGIStressCatch()
  {
    vtkOutputWindow::SetInstance(this->Previous);
    this->Previous->UnRegister(nullptr);
  }
  /// Print what was caught (prefixed) to stdout and reset.
  void Dump(const char* what)
  {
    std::cout << "[" << what << "] " << this->Messages->Errors << " error(s), "
              << this->Messages->Warnings << " warning(s)";
    if (!this->Messages->Text.empty())
    {
      std::cout << ":\n  " << this->Messages->Text.substr(0, 600);
    }
    std::cout << "\n";
  }
  vtkNew<PointGIStressMessages> Messages;
  vtkOutputWindow* Previous = nullptr;
};

// One on-screen window shared by every rig of a test process: opening and
// closing dozens of X connections in a row races on Xvfb (XOpenDisplay then
// fails and VTK aborts).
inline vtkRenderWindow* PointGIStressSharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> win;
  if (!win)
  {
    win = vtkSmartPointer<vtkRenderWindow>::New();
    win->SetMultiSamples(0);
  }
  return win;
}

// A renderer with a vtkPointGIPass and one GI actor, in the shared window (or
// in an own off-screen one).
struct PointGIStressRig
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPointGIPass> GI;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;

  PointGIStressRig(int w, int h, bool offscreen = false)
  {
    if (offscreen)
    {
      this->Window = vtkSmartPointer<vtkRenderWindow>::New();
      this->Window->SetMultiSamples(0);
      this->Window->SetOffScreenRendering(1);
    }
    else
    {
      this->Window = PointGIStressSharedWindow();
    }
    this->Window->SetSize(w, h);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Renderer->SetPass(this->GI);
    this->Mapper->ScalarVisibilityOff();
    this->Actor->SetMapper(this->Mapper);
    vtkPointGIPass::MarkGIProp(this->Actor);
    this->Renderer->AddActor(this->Actor);
    // Small, fast defaults; each test overrides what it stresses.
    this->GI->SetBounces(0);
    this->GI->SetShadowMapResolution(512);
    this->GI->SetNumberOfVPLs(64);
    this->GI->SetISMResolution(32);
  }
  ~PointGIStressRig()
  {
    this->GI->ReleaseGraphicsResources(this->Window);
    this->Window->RemoveRenderer(this->Renderer);
  }

  void SetData(vtkDataObject* data) { this->Mapper->SetInputDataObject(0, data); }

  /// Render one frame and read the HDR image back; false if no GI frame ran.
  bool Render(std::vector<float>& hdr)
  {
    this->Window->Render();
    int w = 0, h = 0;
    return this->GI->GetLastFrameRanGI() && this->GI->ReadHDRImage(this->Renderer, hdr, w, h);
  }
};

// The built-in scene as polydata (double points).
inline vtkSmartPointer<vtkPolyData> PointGIStressScene(
  int scene, vtkIdType points, unsigned int seed = 1)
{
  vtkNew<vtkPointGISceneSource> src;
  src->SetScene(scene);
  src->SetNumberOfPoints(points);
  src->SetSeed(seed);
  src->Update();
  vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(src->GetOutput());
  return pd;
}

// A deep copy of `in` with every point mapped to s * p + t (in double).
inline vtkSmartPointer<vtkPolyData> PointGIStressTransformed(
  vtkPolyData* in, double s, const double t[3])
{
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(in);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const vtkIdType n = in->GetNumberOfPoints();
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    in->GetPoint(i, p);
    pts->SetPoint(i, s * p[0] + t[0], s * p[1] + t[1], s * p[2] + t[2]);
  }
  out->SetPoints(pts);
  return out;
}

// The scene's camera and spot, mapped by s * p + t; intensity times s^2 so
// that the radiance is unchanged (I / d^2 with d scaled by s).
inline void PointGIStressPlaceSceneView(int scene, PointGIStressRig& rig, double s, const double t[3])
{
  vtkNew<vtkPointGISceneSource> src;
  src->SetScene(scene);
  double cp[3], cf[3], up[3], angle, lp[3], lf[3], cutoff, beam, intensity;
  src->GetDefaultCamera(cp, cf, up, angle);
  src->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  for (int i = 0; i < 3; ++i)
  {
    cp[i] = s * cp[i] + t[i];
    cf[i] = s * cf[i] + t[i];
    lp[i] = s * lp[i] + t[i];
    lf[i] = s * lf[i] + t[i];
  }
  vtkCamera* cam = rig.Renderer->GetActiveCamera();
  cam->SetPosition(cp);
  cam->SetFocalPoint(cf);
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);
  cam->OrthogonalizeViewUp();
  // Near/far planes from the data: VTK's default range (0.01, 1000) would
  // clip a scene 1000 times smaller or larger.
  rig.Renderer->ResetCameraClippingRange();
  rig.GI->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  rig.GI->SetLightPosition(lp);
  rig.GI->SetLightFocalPoint(lf);
  rig.GI->SetLightCutoffAngle(cutoff);
  rig.GI->SetLightBeamAngle(beam);
  rig.GI->SetLightIntensity(intensity * s * s);
}

// sqrt(sum (a - r)^2 / sum r^2) over all channels.
inline double PointGIStressRelRMSE(const std::vector<float>& a, const std::vector<float>& r)
{
  if (a.size() != r.size() || r.empty())
  {
    return 1e30;
  }
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double d = static_cast<double>(a[i]) - r[i];
    num += d * d;
    den += static_cast<double>(r[i]) * r[i];
  }
  return den > 0.0 ? std::sqrt(num / den) : (num > 0.0 ? 1e30 : 0.0);
}

struct PointGIStressStats
{
  size_t NonFinite = 0;
  size_t Negative = 0;
  size_t Lit = 0; ///< pixels with some radiance
  double Max = 0.0;
  double Mean = 0.0;
  double MinLit = 0.0; ///< smallest non-zero luminance-ish value
};

inline PointGIStressStats PointGIStressImageStats(const std::vector<float>& rgb)
{
  PointGIStressStats s;
  double sum = 0.0;
  s.MinLit = 1e300;
  for (size_t p = 0; p + 2 < rgb.size(); p += 3)
  {
    double m = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const float v = rgb[p + c];
      if (!std::isfinite(v))
      {
        ++s.NonFinite;
        continue;
      }
      if (v < 0.0f)
      {
        ++s.Negative;
      }
      m = std::max(m, static_cast<double>(v));
    }
    if (m > 0.0)
    {
      ++s.Lit;
      s.MinLit = std::min(s.MinLit, m);
    }
    s.Max = std::max(s.Max, m);
    sum += m;
  }
  s.Mean = rgb.empty() ? 0.0 : sum / (rgb.size() / 3);
  if (s.Lit == 0)
  {
    s.MinLit = 0.0;
  }
  return s;
}

// Resident set size of this process in bytes (/proc/self/statm).
inline double PointGIStressRSS()
{
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (f)
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// Live OpenGL objects of the current context, probed over the names 1..maxId
// (names are small integers handed out in order on Mesa).
struct PointGIStressGLObjects
{
  int Textures = 0, Buffers = 0, Framebuffers = 0, Renderbuffers = 0, VertexArrays = 0,
      Programs = 0, Shaders = 0, Queries = 0;
  int Total() const
  {
    return Textures + Buffers + Framebuffers + Renderbuffers + VertexArrays + Programs + Shaders +
      Queries;
  }
  void Print(std::ostream& os, const char* what) const
  {
    os << what << ": " << Total() << " GL objects (textures " << Textures << ", buffers "
       << Buffers << ", framebuffers " << Framebuffers << ", renderbuffers " << Renderbuffers
       << ", vertex arrays " << VertexArrays << ", programs " << Programs << ", shaders "
       << Shaders << ", queries " << Queries << ")\n";
  }
};

inline PointGIStressGLObjects PointGIStressCountGLObjects(vtkRenderWindow* win, GLuint maxId = 8192)
{
  PointGIStressGLObjects c;
  win->MakeCurrent();
  for (GLuint id = 1; id <= maxId; ++id)
  {
    c.Textures += glIsTexture(id) ? 1 : 0;
    c.Buffers += glIsBuffer(id) ? 1 : 0;
    c.Framebuffers += glIsFramebuffer(id) ? 1 : 0;
    c.Renderbuffers += glIsRenderbuffer(id) ? 1 : 0;
    c.VertexArrays += glIsVertexArray(id) ? 1 : 0;
    c.Programs += glIsProgram(id) ? 1 : 0;
    c.Shaders += glIsShader(id) ? 1 : 0;
    c.Queries += glIsQuery(id) ? 1 : 0;
  }
  return c;
}

#define POINTGI_STRESS_CHECK(cond, msg)                                                            \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << "FAILED: " << msg << "  (" #cond ")\n";                                        \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (0)

#endif
