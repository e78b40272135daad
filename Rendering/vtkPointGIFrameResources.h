/**
 * @class   vtkPointGIFrameResources
 * @brief   The textures, framebuffers, matrices and settings one PointGI frame shares.
 *
 * Owned by vtkPointGIPass; every stage (vtkPointGIStagePass subclass) reads and
 * writes the named resources below and nothing else, so the data flow of a
 * frame is visible in one place:
 *
 * | resource            | format   | written by            | read by                  |
 * |---------------------|----------|-----------------------|--------------------------|
 * | CameraAlbedo        | RGBA16F  | camera G-buffer       | direct, indirect         |
 * | CameraNormal        | RGBA16F  | camera G-buffer       | direct, indirect         |
 * | CameraPosition      | RGBA32F  | camera G-buffer       | direct, indirect         |
 * | CameraDepth         | DEPTH32F | camera G-buffer       | compose (gl_FragDepth)   |
 * | LightAlbedo/Normal  | RGBA16F  | light G-buffer        | VPL seeding              |
 * | LightPosition       | RGBA32F  | light G-buffer        | direct (shadow map)      |
 * | Radiance            | RGBA32F  | direct (+ indirect)   | compose, HDR read-back   |
 *
 * Float formats: positions and distances need 24 bits of mantissa (RGBA32F);
 * albedo, normals and material fit half floats; radiance is RGBA32F so HDR
 * values (1e4 dynamic range and more) neither overflow nor band.
 *
 * Positions in every resource are world coordinates relative to the point
 * buffer's origin (double precision on the CPU, float on the GPU).
 */
#ifndef vtkPointGIFrameResources_h
#define vtkPointGIFrameResources_h

#include "vtkObject.h"
#include "PointGIRenderingModule.h" // for export macro

#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderTimer;
class vtkOpenGLRenderWindow;
class vtkPointGIPointBuffer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class POINTGIRENDERING_EXPORT vtkPointGIFrameResources : public vtkObject
{
public:
  static vtkPointGIFrameResources* New();
  vtkTypeMacro(vtkPointGIFrameResources, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A G-buffer: three colour targets (albedo, normal, position) and depth.
  struct GBuffer
  {
    vtkOpenGLFramebufferObject* FBO = nullptr;
    vtkTextureObject* Albedo = nullptr;
    vtkTextureObject* Normal = nullptr;
    vtkTextureObject* Position = nullptr;
    vtkTextureObject* Depth = nullptr;
    int Size[2] = { 0, 0 };
  };

  /// Per-frame view data; matrices are column-major, world relative to the origin.
  struct View
  {
    float WorldToClip[16];
    float Eye[3];
    float ViewDirection[3];
    int Orthographic = 0;
  };

  /// The spot light of this frame, relative to the origin.
  struct Light
  {
    View LightView;
    float Position[3];
    float Direction[3];
    float Intensity[3]; ///< W/sr, intensity x colour
    float BeamAngle = 0.0f;   ///< radians, half-angle
    float CutoffAngle = 0.0f; ///< radians, half-angle
  };

  /// Settings of the frame (copied from vtkPointGIPass each frame).
  struct Settings
  {
    double Exposure = 1.0;
    int ToneMapping = 3;
    int ShadowMapResolution = 1024;
    double ShadowBias = 1.0;
    bool Shadows = true;
    bool TwoSided = false;
  };

  //@{
  /// Frame state filled by vtkPointGIPass before the stages run.
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkPointGIPointBuffer* Points = nullptr;
  View Camera;
  Light Spot;
  Settings Frame;
  int ViewportOrigin[2] = { 0, 0 };
  int ViewportSize[2] = { 0, 0 };
  //@}

  //@{
  /// Named textures and framebuffers (see the table above).
  GBuffer CameraGBuffer;
  GBuffer LightGBuffer;
  vtkOpenGLFramebufferObject* RadianceFBO = nullptr;
  vtkTextureObject* Radiance = nullptr;
  //@}

  /// Create or resize a G-buffer's textures (no-op when the size is unchanged).
  void EnsureGBuffer(GBuffer& g, int width, int height);

  /// Create or resize the radiance target.
  void EnsureRadiance(int width, int height);

  /**
   * Compile (once, cached by the context's shader cache) and bind a program
   * made of "#version 450", Shaders/pointgi_formulas.glsl and the given stage
   * sources. Returns nullptr (and reports the compiler log) on failure.
   */
  vtkShaderProgram* ReadyProgram(const char* vertexSource, const char* fragmentSource);

  /// Set the uniforms of a view (uWorldToClip, uEye, uViewDir, uOrtho).
  static void SetViewUniforms(vtkShaderProgram* program, const View& view);

  /// Draw all points as splats (6 vertices each) with the bound program.
  void DrawSplats();

  /**
   * Clear a G-buffer and rasterize all points into it as splats seen from
   * `view` (depthMode 0: view-axis depth, 1: distance to the eye; twoSided: flip
   * back-facing splats instead of culling them). Shared by the
   * camera and light G-buffer stages.
   */
  void RasterizeGBuffer(GBuffer& g, const View& view, int depthMode, bool twoSided);

  /// Draw one full-screen triangle with the bound program.
  void DrawFullScreen();

  //@{
  /// GPU timing of the stages (GL timer queries), active when CollectTimings is on.
  bool CollectTimings = false;
  void BeginStage(const char* name);
  void EndStage(const char* name);
  /// Collect the finished queries of this frame (blocks until they are ready).
  void GatherTimings();
  /// Stage name -> GPU milliseconds of the last gathered frame.
  std::map<std::string, double> StageTimes;
  /// Stage name -> number of times it ran since the resources were created.
  std::map<std::string, long> StageRuns;
  //@}

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkPointGIFrameResources();
  ~vtkPointGIFrameResources() override;

  void ReleaseGBuffer(GBuffer& g, vtkWindow* win);

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkPointGIFrameResources(const vtkPointGIFrameResources&) = delete;
  void operator=(const vtkPointGIFrameResources&) = delete;
};

#endif
