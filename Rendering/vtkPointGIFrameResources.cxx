#include "vtkPointGIFrameResources.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pointgi_formulas.h"
#include "pointgi_light.h"
#include "vtkPointGIFaults.h"
#include "vtkPointGISettings.h"
#include "pointgi_fullscreen_vs.h"
#include "pointgi_gbuffer_fs.h"
#include "pointgi_gbuffer_outputs.h"
#include "pointgi_splat_clip.h"
#include "pointgi_splat_size.h"
#include "pointgi_splat_vs.h"
#include "pointgi_visbuf_fs.h"
#include "pointgi_visbuf_resolve_fs.h"
#include "pointgi_point_buffer.h"
#include "pointgi_visibility.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPointGIFrameResources);

struct vtkPointGIFrameResources::Internals
{
  GLuint EmptyVAO = 0;
  /// Large splats the sprite pass leaves to quads: indirect draw command + index list.
  GLuint LargeSplatCommand = 0;
  GLuint IndirectCache = 0;
  GLuint Sky = 0;           ///< each point's sky irradiance (SSBO binding 8; 7 holds the clip planes)
  vtkIdType SkySize = -1;
  GLuint SkyScratch = 0; ///< the other sky buffer (SelectSkyScratch), with its size and emitters
  vtkIdType SkyScratchSize = -1;
  SkyEmitterSet SkyScratchEmitters;
  bool SkyScratchSelected = false;
  vtkIdType IndirectCacheSize = 0;
  GLuint LargeSplatList = 0;
  vtkIdType LargeSplatListSize = 0;
  GLuint CameraLOD = 0;      ///< the interactive level of detail's list (SetCameraLOD)
  bool CameraLODBound = false; ///< BindPoints binds it at 10 (a camera G-buffer drawing through it)
  /// One query per run of the stage in a frame (stages of bounces run several times).
  struct Timer
  {
    std::vector<vtkOpenGLRenderTimer*> Queries;
    size_t Used = 0;
  };
  std::map<std::string, Timer> Timers;
  /// Compute programs (ReadyComputeProgram), by source.
  std::map<std::pair<const char*, const char*>, GLuint> ComputePrograms;
};

//------------------------------------------------------------------------------
vtkPointGIFrameResources::vtkPointGIFrameResources()
  : Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkPointGIFrameResources::~vtkPointGIFrameResources()
{
  if (this->CameraGBuffer.FBO || this->LightGBuffer.FBO || this->RadianceFBO || this->VPLs.FBO ||
    this->Impl->EmptyVAO)
  {
    vtkWarningMacro("vtkPointGIFrameResources destroyed before ReleaseGraphicsResources().");
  }
  for (auto& t : this->Impl->Timers)
  {
    for (vtkOpenGLRenderTimer* q : t.second.Queries)
    {
      delete q;
    }
  }
}

namespace
{
vtkTextureObject* MakeTarget(vtkOpenGLRenderWindow* ctx, int w, int h, unsigned int internal)
{
  vtkTextureObject* t = vtkTextureObject::New();
  t->SetContext(ctx);
  t->SetInternalFormat(internal);
  t->SetFormat(GL_RGBA);
  t->SetDataType(GL_FLOAT);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Allocate2D(w, h, 4, VTK_FLOAT);
  return t;
}
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureGBuffer(
  GBuffer& g, int width, int height, bool importance, bool sky)
{
  sky = sky && !importance; // attachment 3 holds one of them
  if (g.FBO && g.Size[0] == width && g.Size[1] == height && (g.Importance != nullptr) == importance &&
    (g.Sky != nullptr) == sky)
  {
    return;
  }
  this->ReleaseGBuffer(g, this->Context);
  vtkOpenGLRenderWindow* ctx = this->Context;
  g.Albedo = MakeTarget(ctx, width, height, GL_RGBA16F);
  g.Normal = MakeTarget(ctx, width, height, GL_RGBA16F);
  g.Position = MakeTarget(ctx, width, height, GL_RGBA32F);
  g.Depth = vtkTextureObject::New();
  g.Depth->SetContext(ctx);
  g.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
  g.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
  g.Depth->SetWrapS(vtkTextureObject::ClampToEdge);
  g.Depth->SetWrapT(vtkTextureObject::ClampToEdge);
  g.Depth->AllocateDepth(width, height, vtkTextureObject::Float32);

  g.FBO = vtkOpenGLFramebufferObject::New();
  g.FBO->SetContext(ctx);
  vtkOpenGLState* ostate = ctx->GetState();
  ostate->PushFramebufferBindings();
  g.FBO->Bind();
  g.FBO->AddColorAttachment(0, g.Albedo);
  g.FBO->AddColorAttachment(1, g.Normal);
  g.FBO->AddColorAttachment(2, g.Position);
  g.FBO->AddDepthAttachment(g.Depth);
  if (importance)
  {
    // Mipmapped for hierarchical warping; the resolution is a power of two.
    g.Importance = MakeTarget(ctx, width, height, GL_RGBA32F);
    g.Importance->SetMinificationFilter(vtkTextureObject::NearestMipmapNearest);
    int levels = 0;
    while ((1 << levels) < width)
    {
      ++levels;
    }
    g.Importance->SetMaxLevel(levels);
    g.Importance->Bind();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glGenerateMipmap(GL_TEXTURE_2D);
    g.FBO->AddColorAttachment(3, g.Importance);
  }
  else if (sky)
  {
    g.Sky = MakeTarget(ctx, width, height, GL_RGBA16F);
    g.FBO->AddColorAttachment(3, g.Sky);
  }
  g.FBO->ActivateDrawBuffers(importance || sky ? 4 : 3);
  if (!g.FBO->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    vtkErrorMacro("PointGI G-buffer framebuffer is incomplete (" << width << "x" << height << ").");
  }
  ostate->PopFramebufferBindings();
  g.Size[0] = width;
  g.Size[1] = height;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureTarget(
  Target& t, int width, int height, int count, unsigned int internalFormat, bool depth)
{
  if (t.FBO && t.Size[0] == width && t.Size[1] == height &&
    static_cast<int>(t.Textures.size()) == count && (t.Depth != nullptr) == depth)
  {
    return;
  }
  this->ReleaseTarget(t, this->Context);
  vtkOpenGLRenderWindow* ctx = this->Context;
  t.FBO = vtkOpenGLFramebufferObject::New();
  t.FBO->SetContext(ctx);
  vtkOpenGLState* ostate = ctx->GetState();
  ostate->PushFramebufferBindings();
  t.FBO->Bind();
  for (int i = 0; i < count; ++i)
  {
    vtkTextureObject* tex = MakeTarget(ctx, width, height, internalFormat);
    t.Textures.push_back(tex);
    t.FBO->AddColorAttachment(i, tex);
  }
  if (depth)
  {
    t.Depth = vtkTextureObject::New();
    t.Depth->SetContext(ctx);
    t.Depth->AllocateDepth(width, height, vtkTextureObject::Float32);
    t.FBO->AddDepthAttachment(t.Depth);
  }
  t.FBO->ActivateDrawBuffers(count);
  if (!t.FBO->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    vtkErrorMacro("PointGI framebuffer is incomplete (" << width << "x" << height << ").");
  }
  ostate->PopFramebufferBindings();
  t.Size[0] = width;
  t.Size[1] = height;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ReleaseTarget(Target& t, vtkWindow* win)
{
  for (vtkTextureObject* tex : t.Textures)
  {
    if (win)
    {
      tex->ReleaseGraphicsResources(win);
    }
    tex->Delete();
  }
  t.Textures.clear();
  if (t.Depth)
  {
    if (win)
    {
      t.Depth->ReleaseGraphicsResources(win);
    }
    t.Depth->Delete();
    t.Depth = nullptr;
  }
  if (t.FBO)
  {
    if (win)
    {
      t.FBO->ReleaseGraphicsResources(win);
    }
    t.FBO->Delete();
    t.FBO = nullptr;
  }
  t.Size[0] = t.Size[1] = 0;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::CopyTarget(Target& src, Target& dst, unsigned int internalFormat)
{
  const int count = static_cast<int>(src.Textures.size());
  this->EnsureTarget(dst, src.Size[0], src.Size[1], count, internalFormat, false);
  for (int i = 0; i < count; ++i)
  {
    glCopyImageSubData(src.Textures[i]->GetHandle(), GL_TEXTURE_2D, 0, 0, 0, 0,
      dst.Textures[i]->GetHandle(), GL_TEXTURE_2D, 0, 0, 0, 0, src.Size[0], src.Size[1], 1);
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::CopyTexture(
  vtkTextureObject* src, Target& dst, unsigned int internalFormat)
{
  const int w = static_cast<int>(src->GetWidth());
  const int h = static_cast<int>(src->GetHeight());
  this->EnsureTarget(dst, w, h, 1, internalFormat, false);
  glCopyImageSubData(src->GetHandle(), GL_TEXTURE_2D, 0, 0, 0, 0, dst.Textures[0]->GetHandle(),
    GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BindTarget(Target& t)
{
  t.FBO->Bind();
  t.FBO->ActivateDrawBuffers(static_cast<unsigned int>(t.Textures.size()));
  this->Context->GetState()->vtkglViewport(0, 0, t.Size[0], t.Size[1]);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureRadiance(int width, int height)
{
  if (this->RadianceFBO && this->Radiance && this->Radiance->GetWidth() == (unsigned)width &&
    this->Radiance->GetHeight() == (unsigned)height)
  {
    return;
  }
  if (this->RadianceFBO)
  {
    this->RadianceFBO->ReleaseGraphicsResources(this->Context);
    this->RadianceFBO->Delete();
    this->RadianceFBO = nullptr;
  }
  if (this->Radiance)
  {
    this->Radiance->ReleaseGraphicsResources(this->Context);
    this->Radiance->Delete();
    this->Radiance = nullptr;
  }
  this->Radiance = MakeTarget(this->Context, width, height, GL_RGBA32F);
  this->RadianceFBO = vtkOpenGLFramebufferObject::New();
  this->RadianceFBO->SetContext(this->Context);
  vtkOpenGLState* ostate = this->Context->GetState();
  ostate->PushFramebufferBindings();
  this->RadianceFBO->Bind();
  this->RadianceFBO->AddColorAttachment(0, this->Radiance);
  this->RadianceFBO->ActivateDrawBuffers(1);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
vtkPointGIFrameResources::Settings::Settings()
{
  this->Exposure = PGI_SETTING_DEFAULT_VALUE(Exposure);
  this->ToneMapping = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(ToneMapping));
  this->ShadowMapResolution = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(ShadowMapResolution));
  this->ShadowBias = PGI_SETTING_DEFAULT_VALUE(ShadowBias);
  this->Shadows = PGI_SETTING_DEFAULT_VALUE(Shadows) != 0.0;
  this->TwoSided = PGI_SETTING_DEFAULT_VALUE(TwoSided) != 0.0;
  this->Bounces = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(Bounces));
  this->NumberOfVPLs = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(NumberOfVPLs));
  this->Interleave = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(Interleave));
  this->PullPushIterations = static_cast<int>(PGI_SETTING_DEFAULT_VALUE(PullPushIterations));
  this->ISMBias = PGI_SETTING_DEFAULT_VALUE(ISMBias);
  this->GeometryClamp = PGI_SETTING_DEFAULT_VALUE(GeometryClamp);
  this->Filter = PGI_SETTING_DEFAULT_VALUE(Filter) != 0.0;
  this->Direct = PGI_SETTING_DEFAULT_VALUE(DirectLighting) != 0.0;
  this->IndirectVisibility = PGI_SETTING_DEFAULT_VALUE(IndirectVisibility) != 0.0;
  this->PointSprites = PGI_SETTING_DEFAULT_VALUE(PointSpriteSplats) != 0.0;
  this->ClipSplats = PGI_SETTING_DEFAULT_VALUE(ClipSplatsAtEdges) != 0.0;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPointGIFrameResources::ReadyProgram(
  const char* vs, const char* fs, const char* library, const char* fragmentLibrary)
{
  std::string header = "#version 450 core\n";
  if (this->Frame.DiffuseOnly)
  {
    header += "#define PGI_DIFFUSE_ONLY\n";
  }
  header += vtkPointGIFaultShaderDefines();
  header += pointgi_formulas;
  header += "\n";
  header += pointgi_point_buffer;
  header += "\n";
  header += pointgi_light; // before the visibility tests, which ask it for the light's depth
  header += "\n";
  header += pointgi_visibility;
  if (library)
  {
    header += "\n";
    header += library;
  }
  std::string v = header + "\n#line 1\n" + vs;
  std::string f = header + "\n" + (fragmentLibrary ? fragmentLibrary : "") + "\n#line 1\n" + fs;
  vtkShaderProgram* p = this->Context->GetShaderCache()->ReadyShaderProgram(v.c_str(), f.c_str(), "");
  if (!p)
  {
    vtkErrorMacro("A PointGI shader failed to compile or link; see the messages above.");
  }
  return p;
}

//------------------------------------------------------------------------------
unsigned int vtkPointGIFrameResources::ReadyComputeProgram(const char* cs, const char* library)
{
  this->Context->GetShaderCache()->ReleaseCurrentShader();
  auto it = this->Impl->ComputePrograms.find(std::make_pair(cs, library));
  if (it != this->Impl->ComputePrograms.end())
  {
    glUseProgram(it->second);
    return it->second;
  }
  std::string src = "#version 450 core\n";
  src += vtkPointGIFaultShaderDefines();
  src += pointgi_formulas;
  src += "\n";
  src += pointgi_point_buffer;
  src += "\n";
  src += pointgi_light; // before the visibility tests, which ask it for the light's depth
  src += "\n";
  src += pointgi_visibility;
  if (library)
  {
    src += "\n";
    src += library;
  }
  src += "\n#line 1\n";
  src += cs;
  const char* text = src.c_str();
  GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  GLuint program = 0;
  if (ok)
  {
    program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
  }
  if (!ok)
  {
    std::vector<char> log(8192, '\0');
    if (program)
    {
      glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
      glDeleteProgram(program);
      program = 0;
    }
    else
    {
      glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    }
    vtkErrorMacro("A PointGI compute shader failed to compile or link:\n" << log.data());
  }
  glDeleteShader(shader); // the program keeps it while attached
  this->Impl->ComputePrograms[std::make_pair(cs, library)] = program; // 0 too: do not retry every frame
  if (program)
  {
    glUseProgram(program);
  }
  return program;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIFrameResources::SetShadowUniforms(vtkShaderProgram* p)
{
  GBuffer& light = this->LightGBuffer;
  if (!light.Position)
  {
    return nullptr;
  }
  light.Position->Activate();
  p->SetUniformi("uShadowMap", light.Position->GetTextureUnit());
  p->SetUniformMatrix4x4("uLightWorldToClip", this->LightSource.LightView.WorldToClip);
  const int res = light.Size[0] > 0 ? light.Size[0] : 1;
  p->SetUniformf(
    "uShadowTexelSize", static_cast<float>(this->LightSource.GetShadowTexelSize(res)));
  p->SetUniformf("uShadowBias", static_cast<float>(this->Frame.ShadowBias));
  float eu[3], ev[3];
  this->LightSource.GetShadowTexelEdges(res, eu, ev);
  p->SetUniform3f("uShadowTexelU", eu);
  p->SetUniform3f("uShadowTexelV", ev);
  float sms[2] = { static_cast<float>(light.Size[0]), static_cast<float>(light.Size[1]) };
  p->SetUniform2f("uShadowMapSize", sms);
  return light.Position;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIFrameResources::SetISMUniforms(vtkShaderProgram* p)
{
  vtkTextureObject* ism = this->GetShadingISM();
  if (!ism)
  {
    return nullptr;
  }
  // The atlas's own layout: the kept copy's when shading a kept set.
  const ISMAtlasLayout& layout =
    this->ShadingISMOverride ? this->ShadingISMOverride->Layout : this->ISMLayout;
  ism->Activate();
  p->SetUniformi("uISM", ism->GetTextureUnit());
  p->SetUniformi("uTilesPerRow", layout.TilesPerRow);
  p->SetUniformf("uTileResolution", static_cast<float>(layout.TileResolution));
  p->SetUniformf("uISMBias", static_cast<float>(this->Frame.ISMBias));
  p->SetUniformf("uFilledScale", static_cast<float>(1 << layout.FilledLevels));
  p->SetUniformf("uISMSlack", static_cast<float>(this->Frame.MeanSpacing));
  return ism;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SetViewUniforms(vtkShaderProgram* program, const View& view)
{
  program->SetUniformMatrix4x4("uWorldToClip", const_cast<float*>(view.WorldToClip));
  program->SetUniform3f("uEye", view.Eye);
  program->SetUniform3f("uViewDir", view.ViewDirection);
  program->SetUniformi("uOrtho", view.Orthographic);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::DrawSplats(int stride, vtkIdType count)
{
  if (!this->Impl->EmptyVAO)
  {
    glGenVertexArrays(1, &this->Impl->EmptyVAO);
  }
  stride = std::max(1, stride);
  vtkIdType n = this->Points ? this->Points->GetNumberOfPoints() : 0;
  if (count >= 0 && count < n)
  {
    n = count;
  }
  n = (n + stride - 1) / stride;
  if (n <= 0)
  {
    return;
  }
  this->BindPoints();
  glBindVertexArray(this->Impl->EmptyVAO);
  // Draw in chunks so that 6 * n never overflows a GLsizei.
  const vtkIdType chunk = 1 << 24;
  for (vtkIdType first = 0; first < n; first += chunk)
  {
    vtkIdType count = std::min(chunk, n - first);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(6 * first), static_cast<GLsizei>(6 * count));
  }
  glBindVertexArray(0);
}

namespace
{
// Largest splat footprint drawn as a point sprite, in pixels (env POINTGI_SPRITE_LIMIT for
// measurements): above it a quad's tighter coverage costs less than a sprite's square.
double SpriteLimit()
{
  const char* e = std::getenv("POINTGI_SPRITE_LIMIT");
  return e ? std::max(1.0, std::atof(e)) : 16.0;
}

// Camera G-buffer path (env POINTGI_GBUFFER=direct|visibility, for measurements):
// the visibility buffer unless "direct", the measured faster one (RasterizeGBuffer in the header).
bool VisibilityBufferWanted()
{
  const char* e = std::getenv("POINTGI_GBUFFER");
  return !(e && std::string(e) == "direct");
}

// Draw buffers of a G-buffer's IdFBO: targets 0-2, importance (3, where the G-buffer has it), ids (4).
void IdDrawBuffers(vtkOpenGLState* ostate, bool targets, bool importance, bool ids)
{
  GLenum b[5] = { GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE };
  if (targets)
  {
    b[0] = GL_COLOR_ATTACHMENT0;
    b[1] = GL_COLOR_ATTACHMENT1;
    b[2] = GL_COLOR_ATTACHMENT2;
    b[3] = importance ? GL_COLOR_ATTACHMENT3 : GL_NONE;
  }
  b[4] = ids ? GL_COLOR_ATTACHMENT4 : GL_NONE;
  ostate->vtkglDrawBuffers(5, b);
}
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureIdTarget(GBuffer& g)
{
  if (g.IdFBO)
  {
    return; // released with the G-buffer (ReleaseGBuffer), so always its size
  }
  vtkOpenGLRenderWindow* ctx = this->Context;
  g.Ids = vtkTextureObject::New();
  g.Ids->SetContext(ctx);
  g.Ids->SetInternalFormat(GL_R32UI);
  g.Ids->SetFormat(GL_RED_INTEGER);
  g.Ids->SetDataType(GL_UNSIGNED_INT);
  g.Ids->SetMinificationFilter(vtkTextureObject::Nearest);
  g.Ids->SetMagnificationFilter(vtkTextureObject::Nearest);
  g.Ids->SetWrapS(vtkTextureObject::ClampToEdge);
  g.Ids->SetWrapT(vtkTextureObject::ClampToEdge);
  g.Ids->Allocate2D(g.Size[0], g.Size[1], 1, VTK_UNSIGNED_INT);
  g.IdFBO = vtkOpenGLFramebufferObject::New();
  g.IdFBO->SetContext(ctx);
  vtkOpenGLState* ostate = ctx->GetState();
  ostate->PushFramebufferBindings();
  g.IdFBO->Bind();
  g.IdFBO->AddColorAttachment(0, g.Albedo);
  g.IdFBO->AddColorAttachment(1, g.Normal);
  g.IdFBO->AddColorAttachment(2, g.Position);
  if (g.Importance || g.Sky)
  {
    g.IdFBO->AddColorAttachment(3, g.Importance ? g.Importance : g.Sky); // level 0; mipmapped after the resolve
  }
  g.IdFBO->AddColorAttachment(4, g.Ids);
  g.IdFBO->AddDepthAttachment(g.Depth);
  IdDrawBuffers(ostate, true, g.Importance != nullptr || g.Sky != nullptr, true);
  if (!g.IdFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    vtkErrorMacro("PointGI visibility-buffer framebuffer is incomplete (" << g.Size[0] << "x"
                                                                         << g.Size[1] << ").");
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::RasterizeGBuffer(GBuffer& g, const View& view, int depthMode,
  bool twoSided, const Light* importanceOf, bool spritesWanted, int stride, bool ownPoints)
{
  stride = std::max(1, stride);
  GLfloat sizeRange[2] = { 1.0f, 1.0f };
  glGetFloatv(GL_POINT_SIZE_RANGE, sizeRange);
  const float maxPointSize = std::min(sizeRange[1], static_cast<float>(SpriteLimit()));
  // The camera's interactive level of detail draws through its list (SetCameraLOD).
  const bool lod = ownPoints && this->Frame.CameraLOD > 0 && this->Impl->CameraLOD != 0;
  const bool ownList = lod || (ownPoints && this->Points && this->Points->HasOwnPointList());
  const vtkIdType n = !this->Points ? 0
    : lod ? this->Frame.CameraLOD
    : (ownPoints && this->Points->GetLocalCount() >= 0 ? this->Points->GetLocalCount()
                                                        : this->Points->GetNumberOfPoints());
  this->Impl->CameraLODBound = lod;
  if (lod)
  {
    stride = 1;
  }
  const bool useSprites = spritesWanted && this->Frame.PointSprites && maxPointSize >= 2.0f && n > 0;
  // Visibility buffer: the sprite and large-splat passes write point ids, a resolve the targets.
  // The light G-buffer uses sprites only through it (its direct sprites were slower than quads),
  // with the reversed depth near / w in the depth test.
  const bool light = (&g == &this->LightGBuffer);
  const bool visibility = useSprites && (light || VisibilityBufferWanted());
  // (A parallel light view has w = 1 everywhere: its depth is linear and needs no reversal.)
  const bool reversedDepth = visibility && light && !view.Orthographic;
  const bool importance = importanceOf && g.Importance;
  g.IdsValid = visibility;
  vtkOpenGLState* ostate = this->Context->GetState();
  ostate->PushFramebufferBindings();
  if (visibility)
  {
    this->EnsureIdTarget(g);
    g.IdFBO->Bind();
    IdDrawBuffers(ostate, true, g.Importance != nullptr || g.Sky != nullptr, true);
  }
  else
  {
    g.FBO->Bind();
    g.FBO->ActivateDrawBuffers(g.Importance || g.Sky ? 4 : 3);
  }
  vtkOpenGLState::ScopedglViewport vsaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask dmSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc dfSaver(ostate);
  vtkOpenGLState::ScopedglColorMask cmSaver(ostate);
  vtkOpenGLState::ScopedglClearColor ccSaver(ostate);
  ostate->vtkglViewport(0, 0, g.Size[0], g.Size[1]);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  // The light visibility path tests the reversed depth near / w (float
  // precision at every distance; Shaders/pointgi_splat_vs.glsl).
  ostate->vtkglDepthFunc(reversedDepth ? GL_GREATER : GL_LESS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClearDepth(reversedDepth ? 0.0 : 1.0);
  if (visibility)
  {
    // The quads and the resolve write every texel of targets 0-3; the ids clear to 0 (no point).
    ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
    const GLuint zero[4] = { 0, 0, 0, 0 };
    glClearBufferuiv(GL_COLOR, 4, zero); // draw buffer 4: the ids
  }
  else
  {
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  if (g.Sky)
  {
    this->BindSkyBuffer(); // each point's sky irradiance, for the splats' target 3
  }
  // The uniforms of both splat paths.
  float clipToWorld[16];
  {
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        m->SetElement(r, c, view.WorldToClip[c * 4 + r]);
      }
    }
    m->Invert();
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        clipToWorld[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
      }
    }
  }
  // Edge clipping (Shaders/pointgi_splat_clip.glsl): the splat programs get its
  // library after the footprint's; uClipSplats 0 keeps every splat whole.
  const bool clipSplats = this->Frame.ClipSplats && this->Points && this->Points->HasClipPlanes();
  const std::string splatLibrary = std::string(pointgi_splat_size) + "\n" + pointgi_splat_clip;
  auto setUniforms = [&](vtkShaderProgram* program, float minQuadSize) {
    SetViewUniforms(program, view);
    program->SetUniformf("uRadiusScale", static_cast<float>(std::sqrt(static_cast<double>(stride))));
    program->SetUniformi("uStride", stride);
    program->SetUniformi("uOwnList", ownList ? 1 : 0);
    program->SetUniformi("uLODList", lod ? 1 : 0);
    program->SetUniformf("uTargetHeight", static_cast<float>(g.Size[1]));
    float viewport[2] = { static_cast<float>(g.Size[0]), static_cast<float>(g.Size[1]) };
    program->SetUniform2f("uViewportSize", viewport);
    program->SetUniformMatrix4x4("uClipToWorld", clipToWorld);
    program->SetUniformf("uMaxPointSize", maxPointSize);
    program->SetUniformf("uDepthNear", view.Near);
    program->SetUniformf("uMinQuadSize", minQuadSize);
    program->SetUniformi("uDepthMode", depthMode);
    program->SetUniformi("uTwoSided", twoSided ? 1 : 0);
    program->SetUniformi("uImportance", importance ? 1 : 0);
    program->SetUniformi("uSkyTarget", g.Sky ? 1 : 0);
    if (g.Sky)
    {
      const float skyColor[3] = { static_cast<float>(this->Frame.SkyColor[0]),
        static_cast<float>(this->Frame.SkyColor[1]), static_cast<float>(this->Frame.SkyColor[2]) };
      program->SetUniform3f("uSkyColor", skyColor); // pgiSkyAt
    }
    program->SetUniformi("uClipSplats", clipSplats ? 1 : 0);
    if (importanceOf)
    {
      const float* I = importanceOf->Intensity;
      program->SetUniformf("uIntensityLum", 0.2126f * I[0] + 0.7152f * I[1] + 0.0722f * I[2]);
      program->SetUniformf("uTexelArea", static_cast<float>(importanceOf->GetTexelArea(g.Size[0])));
      importanceOf->SetUniforms(program);
    }
  };
  if (useSprites)
  {
    // Pass 1: point sprites; the points too large for them go to a list.
    Internals& im = *this->Impl;
    if (!im.LargeSplatCommand)
    {
      glGenBuffers(1, &im.LargeSplatCommand);
      glGenBuffers(1, &im.LargeSplatList);
    }
    const GLuint command[4] = { 0, 1, 0, 0 }; // vertex count, instances, first, base instance
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.LargeSplatCommand);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(command), command, GL_DYNAMIC_DRAW);
    if (im.LargeSplatListSize != n)
    {
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.LargeSplatList);
      glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(n * sizeof(GLuint)), nullptr,
        GL_DYNAMIC_DRAW);
      im.LargeSplatListSize = n;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, im.LargeSplatCommand);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, im.LargeSplatList);
    const char* fs = visibility ? pointgi_visbuf_fs : pointgi_gbuffer_fs;
    const std::string vis = visibility ? "#define PGI_VISIBILITY\n" : "";
    const std::string sprites = vis + (reversedDepth ? "#define PGI_REVERSED_DEPTH\n" : "") +
      "#define PGI_POINT_SPRITES\n" + splatLibrary;
    if (visibility)
    {
      IdDrawBuffers(ostate, false, false, true); // the ids only
    }
    if (vtkShaderProgram* program = this->ReadyProgram(
          pointgi_splat_vs, fs, sprites.c_str(), visibility ? nullptr : pointgi_gbuffer_outputs))
    {
      setUniforms(program, -1.0f);
      glEnable(GL_PROGRAM_POINT_SIZE);
      this->DrawPoints((n + stride - 1) / stride);
      glDisable(GL_PROGRAM_POINT_SIZE);
    }
    // Pass 2: the listed points as quads, through an indirect draw whose vertex
    // count the first pass wrote.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    if (visibility)
    {
      // The targets and the ids (bit 31: a quad wrote them).
      IdDrawBuffers(ostate, true, g.Importance != nullptr || g.Sky != nullptr, true);
    }
    const std::string large = vis + (reversedDepth ? "#define PGI_REVERSED_DEPTH\n" : "") +
      "#define PGI_LARGE_SPLATS\n" + splatLibrary;
    if (vtkShaderProgram* program = this->ReadyProgram(
          pointgi_splat_vs, pointgi_gbuffer_fs, large.c_str(), pointgi_gbuffer_outputs))
    {
      setUniforms(program, -1.0f);
      this->BindPoints();
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, im.LargeSplatCommand);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, im.LargeSplatList);
      if (!im.EmptyVAO)
      {
        glGenVertexArrays(1, &im.EmptyVAO);
      }
      glBindVertexArray(im.EmptyVAO);
      glBindBuffer(GL_DRAW_INDIRECT_BUFFER, im.LargeSplatCommand);
      glDrawArraysIndirect(GL_TRIANGLES, nullptr);
      glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
      glBindVertexArray(0);
    }
    if (visibility)
    {
      // Pass 3: the resolve writes the targets (3 or 4) of the pixels a sprite won from the ids.
      g.FBO->Bind();
      g.FBO->ActivateDrawBuffers(g.Importance || g.Sky ? 4 : 3);
      ostate->vtkglDisable(GL_DEPTH_TEST);
      ostate->vtkglDepthMask(GL_FALSE);
      if (vtkShaderProgram* program = this->ReadyProgram(
            pointgi_fullscreen_vs, pointgi_visbuf_resolve_fs, nullptr, pointgi_gbuffer_outputs))
      {
        setUniforms(program, -1.0f); // the view, depth mode, two-sided rule and importance
        g.Ids->Activate();
        program->SetUniformi("uIds", g.Ids->GetTextureUnit());
        this->BindPoints();
        this->DrawFullScreen();
        g.Ids->Deactivate();
      }
    }
    ++this->SpritePasses;
  }
  else if (vtkShaderProgram* program = this->ReadyProgram(
             pointgi_splat_vs, pointgi_gbuffer_fs, splatLibrary.c_str(), pointgi_gbuffer_outputs))
  {
    setUniforms(program, -1.0f); // quads for every point
    this->DrawSplats(stride, n);
  }
  ostate->PopFramebufferBindings();
  this->Impl->CameraLODBound = false;
  if (importanceOf && g.Importance)
  {
    g.Importance->Bind();
    glGenerateMipmap(GL_TEXTURE_2D);
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIFrameResources::GetShadingISM()
{
  if (this->ShadingISMOverride)
  {
    return this->ShadingISMOverride->Atlas.Textures.empty() ? nullptr
                                                            : this->ShadingISMOverride->Atlas.Textures[0];
  }
  if (!this->ISMFilled.empty() && !this->ISMFilled[0].Textures.empty())
  {
    return this->ISMFilled[0].Textures[0];
  }
  if (!this->ISMLevels.empty() && !this->ISMLevels[0].Textures.empty())
  {
    return this->ISMLevels[0].Textures[0];
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIFrameResources::GetNamedTexture(const std::string& name)
{
  const char* vplNames[NumberOfVPLTextures] = { "vpl-position", "vpl-normal", "vpl-albedo",
    "vpl-flux", "vpl-incident", "vpl-direct", "vpl-direct-incident" };
  for (int i = 0; i < NumberOfVPLTextures; ++i)
  {
    if (name == vplNames[i])
    {
      return static_cast<int>(this->VPLs.Textures.size()) > i ? this->VPLs.Textures[i] : nullptr;
    }
  }
  if (name == "camera-albedo")
    return this->CameraGBuffer.Albedo;
  if (name == "camera-normal")
    return this->CameraGBuffer.Normal;
  if (name == "camera-position")
    return this->CameraGBuffer.Position;
  if (name == "camera-sky")
    return this->CameraGBuffer.Sky;
  if (name == "sky-map")
    return this->SkyGBuffer.Position;
  if (name == "light-position")
    return this->LightGBuffer.Position;
  if (name == "light-importance")
    return this->LightGBuffer.Importance;
  if (name == "radiance")
    return this->Radiance;
  if (name == "indirect")
    return this->Indirect.Textures.empty() ? nullptr : this->Indirect.Textures[0];
  if (name == "accumulation")
  {
    Target& a = this->Accumulation[this->AccumulationCurrent];
    return a.Textures.empty() ? nullptr : a.Textures[0];
  }
  if (name == "ism")
    return this->GetShadingISM();
  if (name == "ism-raw")
    return (this->ISMLevels.empty() || this->ISMLevels[0].Textures.empty())
      ? nullptr
      : this->ISMLevels[0].Textures[0];
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::DrawPoints(vtkIdType count)
{
  if (!this->Impl->EmptyVAO)
  {
    glGenVertexArrays(1, &this->Impl->EmptyVAO);
  }
  vtkIdType n = this->Points ? this->Points->GetNumberOfPoints() : 0;
  if (count >= 0 && count < n)
  {
    n = count;
  }
  if (n <= 0)
  {
    return;
  }
  this->BindPoints();
  glBindVertexArray(this->Impl->EmptyVAO);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glBindVertexArray(0);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureIndirectCache(vtkIdType points)
{
  Internals& im = *this->Impl;
  if (!im.IndirectCache)
  {
    glGenBuffers(1, &im.IndirectCache);
  }
  if (im.IndirectCacheSize != points)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.IndirectCache);
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      static_cast<GLsizeiptr>(std::max<vtkIdType>(points, 1) * sizeof(GLuint)), nullptr,
      GL_DYNAMIC_COPY); // RGB9E5 (Shaders/pointgi_indirect_cache.glsl)
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    im.IndirectCacheSize = points;
    this->ClearIndirectCache();
  }
}

//------------------------------------------------------------------------------
double vtkPointGIFrameResources::GetPerPointGPUBytes() const
{
  const Internals& im = *this->Impl;
  return 4.0 * static_cast<double>(im.IndirectCacheSize) +
    4.0 * static_cast<double>(std::max<vtkIdType>(im.SkySize, 0)) +
    4.0 * static_cast<double>(std::max<vtkIdType>(im.SkyScratchSize, 0)) +
    4.0 * static_cast<double>(im.LargeSplatListSize);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SetCameraLOD(const std::vector<uint32_t>& list)
{
  if (!this->Impl->CameraLOD)
  {
    glGenBuffers(1, &this->Impl->CameraLOD);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Impl->CameraLOD);
  glBufferData(GL_SHADER_STORAGE_BUFFER,
    static_cast<GLsizeiptr>(std::max<size_t>(list.size(), 4) * sizeof(uint32_t)),
    list.empty() ? nullptr : list.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BindPoints()
{
  this->Points->Bind();
  if (this->Impl->CameraLODBound)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 10, this->Impl->CameraLOD);
  }
}

//------------------------------------------------------------------------------
double vtkPointGIFrameResources::GetIndirectCacheScale() const
{
  // An irradiance scale of the lights: the sun's W/m^2 as it is, a spot's or point
  // light's W/sr over the squared size of the cloud (so that scaling the scene by k and
  // the intensities by k^2 leaves the cached numbers as they are).
  double size2 = 1.0;
  if (this->Points)
  {
    const double* b = this->Points->GetSplatBounds();
    const double d2 = (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]);
    size2 = std::isfinite(d2) && d2 > 0.0 ? d2 : 1.0;
  }
  double strength = 0.0;
  for (const Light& l : this->Lights)
  {
    const double m = std::max({ 0.0f, l.Intensity[0], l.Intensity[1], l.Intensity[2] });
    strength += l.Type == Light::SUN ? m : m / size2;
  }
  if (this->Frame.Sky)
  {
    strength += std::max({ 0.0, this->Frame.SkyColor[0], this->Frame.SkyColor[1], this->Frame.SkyColor[2] });
  }
  return std::isfinite(strength) && strength > 1e-30 && strength < 1e37 ? 1.0 / strength : 1.0;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SkyEmitterSet::Add(uint32_t id, double weight)
{
  // The sums add the weights as stored (float), so that Find's walk meets them.
  const float w = static_cast<float>(weight);
  if (this->Weights.size() % BlockSize == 0)
  {
    this->BlockSums.push_back(this->Total() + w);
  }
  else
  {
    this->BlockSums.back() += w;
  }
  this->Ids.push_back(id);
  this->Weights.push_back(w);
}

size_t vtkPointGIFrameResources::SkyEmitterSet::Find(double u, double* weight) const
{
  const size_t n = this->Weights.size();
  if (n == 0)
  {
    *weight = 0.0;
    return 0;
  }
  const size_t b = std::min(this->BlockSums.size() - 1,
    static_cast<size_t>(std::lower_bound(this->BlockSums.begin(), this->BlockSums.end(), u) -
      this->BlockSums.begin()));
  double sum = b > 0 ? this->BlockSums[b - 1] : 0.0;
  const size_t end = std::min(n, (b + 1) * BlockSize);
  size_t k = b * BlockSize;
  for (; k + 1 < end; ++k)
  {
    sum += this->Weights[k];
    if (sum >= u)
    {
      break;
    }
  }
  *weight = this->Weights[k];
  return k;
}

//------------------------------------------------------------------------------
double vtkPointGIFrameResources::GetPerPointHostBytes() const
{
  double bytes = 0.0;
  const SkyEmitterSet* sets[2] = { &this->SkyEmitters, &this->Impl->SkyScratchEmitters };
  for (const SkyEmitterSet* e : sets)
  {
    bytes += 4.0 * static_cast<double>(e->Irradiance.capacity() + e->Ids.capacity() + e->Weights.capacity()) +
      8.0 * static_cast<double>(e->BlockSums.capacity());
  }
  return bytes;
}

//------------------------------------------------------------------------------
bool vtkPointGIFrameResources::HasSkyBuffer(vtkIdType points) const
{
  return this->Impl->Sky != 0 && this->Impl->SkySize == points;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EnsureSkyBuffer(vtkIdType points)
{
  Internals& im = *this->Impl;
  if (!im.Sky)
  {
    glGenBuffers(1, &im.Sky);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Sky);
  if (im.SkySize != points)
  {
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      static_cast<GLsizeiptr>(std::max<vtkIdType>(points, 1) * sizeof(float)), nullptr,
      GL_DYNAMIC_COPY);
    im.SkySize = points;
  }
  const GLuint none = 0; // no point cached (Shaders/pointgi_indirect_cache.glsl)
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SetLights(const std::vector<Light>& lights)
{
  this->SelectLight(0);
  const size_t n = std::max<size_t>(1, lights.size());
  for (size_t k = n; k < this->LightGBuffers.size(); ++k)
  {
    this->ReleaseGBuffer(this->LightGBuffers[k], this->Context);
  }
  this->LightGBuffers.resize(n);
  this->Lights = lights;
  if (this->Lights.empty())
  {
    this->Lights.push_back(this->LightSource);
  }
  this->LightSource = this->Lights[0];
  this->SelectedLight = 0;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SelectLight(int k)
{
  if (k < 0 || k >= static_cast<int>(this->Lights.size()) ||
    static_cast<int>(this->LightGBuffers.size()) != static_cast<int>(this->Lights.size()))
  {
    return;
  }
  if (k != this->SelectedLight)
  {
    // Park the selected view's G-buffer in its slot, take view k's out of its own.
    std::swap(this->LightGBuffer, this->LightGBuffers[static_cast<size_t>(this->SelectedLight)]);
    std::swap(this->LightGBuffer, this->LightGBuffers[static_cast<size_t>(k)]);
    this->SelectedLight = k;
  }
  this->LightSource = this->Lights[static_cast<size_t>(k)];
}

//------------------------------------------------------------------------------
bool vtkPointGIFrameResources::ReadSkyBuffer(vtkIdType first, vtkIdType count, float* irradiance)
{
  Internals& im = *this->Impl;
  if (!im.Sky || first < 0 || count < 0 || first + count > im.SkySize)
  {
    return false;
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, im.Sky);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(first * sizeof(float)),
    static_cast<GLsizeiptr>(count * sizeof(float)), irradiance);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::SelectSkyScratch(bool scratch)
{
  Internals& im = *this->Impl;
  if (scratch != im.SkyScratchSelected)
  {
    std::swap(im.Sky, im.SkyScratch);
    std::swap(im.SkySize, im.SkyScratchSize);
    std::swap(this->SkyEmitters, im.SkyScratchEmitters);
    im.SkyScratchSelected = scratch;
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BindSkyBuffer()
{
  if (!this->Impl->Sky)
  {
    this->EnsureSkyBuffer(0);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, this->Impl->Sky); // 7: the clip planes
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ClearIndirectCache()
{
  if (!this->Impl->IndirectCache)
  {
    return;
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Impl->IndirectCache);
  const GLuint none = 0; // no point cached (Shaders/pointgi_indirect_cache.glsl)
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BindIndirectCache()
{
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, this->Impl->IndirectCache);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::VertexFetchBarrier()
{
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::DrawFullScreen()
{
  if (!this->Impl->EmptyVAO)
  {
    glGenVertexArrays(1, &this->Impl->EmptyVAO);
  }
  glBindVertexArray(this->Impl->EmptyVAO);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::BeginStage(const char* name)
{
  this->StageRuns[name]++;
  if (!this->CollectTimings || !vtkOpenGLRenderTimer::IsSupported())
  {
    return;
  }
  Internals::Timer& t = this->Impl->Timers[name];
  if (t.Used == t.Queries.size())
  {
    t.Queries.push_back(new vtkOpenGLRenderTimer);
  }
  vtkOpenGLRenderTimer* q = t.Queries[t.Used];
  q->Reset();
  q->Start();
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::EndStage(const char* name)
{
  if (!this->CollectTimings || !vtkOpenGLRenderTimer::IsSupported())
  {
    return;
  }
  Internals::Timer& t = this->Impl->Timers[name];
  if (t.Used < t.Queries.size() && t.Queries[t.Used]->Started())
  {
    t.Queries[t.Used]->Stop();
    ++t.Used;
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::GatherTimings()
{
  this->StageTimes.clear();
  for (auto& it : this->Impl->Timers)
  {
    Internals::Timer& t = it.second;
    if (t.Used > 0)
    {
      double ms = 0.0;
      for (size_t q = 0; q < t.Used; ++q)
      {
        ms += t.Queries[q]->GetElapsedMilliseconds(); // waits for the query
      }
      this->StageTimes[it.first] = ms; // all runs of the stage in the frame
      t.Used = 0;
    }
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ReleaseGBuffer(GBuffer& g, vtkWindow* win)
{
  vtkOpenGLFramebufferObject** fbos[2] = { &g.IdFBO, &g.FBO };
  for (vtkOpenGLFramebufferObject** f : fbos)
  {
    if (*f)
    {
      if (win)
      {
        (*f)->ReleaseGraphicsResources(win);
      }
      (*f)->Delete();
      *f = nullptr;
    }
  }
  vtkTextureObject** texs[7] = { &g.Albedo, &g.Normal, &g.Position, &g.Depth, &g.Importance,
    &g.Ids, &g.Sky };
  for (vtkTextureObject** t : texs)
  {
    if (*t)
    {
      if (win)
      {
        (*t)->ReleaseGraphicsResources(win);
      }
      (*t)->Delete();
      *t = nullptr;
    }
  }
  g.Size[0] = g.Size[1] = 0;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::ReleaseGraphicsResources(vtkWindow* win)
{
  this->ReleaseGBuffer(this->CameraGBuffer, win);
  this->ReleaseGBuffer(this->LightGBuffer, win);
  this->ReleaseGBuffer(this->SkyGBuffer, win);
  for (GBuffer& g : this->LightGBuffers)
  {
    this->ReleaseGBuffer(g, win);
  }
  this->SelectSkyScratch(false);
  for (GLuint* b : { &this->Impl->Sky, &this->Impl->SkyScratch })
  {
    if (*b)
    {
      glDeleteBuffers(1, b);
      *b = 0;
    }
  }
  this->Impl->SkySize = this->Impl->SkyScratchSize = -1;
  this->Impl->SkyScratchEmitters = SkyEmitterSet();
  if (this->Impl->CameraLOD)
  {
    glDeleteBuffers(1, &this->Impl->CameraLOD);
    this->Impl->CameraLOD = 0;
  }
  if (this->RadianceFBO)
  {
    this->RadianceFBO->ReleaseGraphicsResources(win);
    this->RadianceFBO->Delete();
    this->RadianceFBO = nullptr;
  }
  if (this->Radiance)
  {
    this->Radiance->ReleaseGraphicsResources(win);
    this->Radiance->Delete();
    this->Radiance = nullptr;
  }
  this->ReleaseTarget(this->VPLs, win);
  this->ReleaseTarget(this->NextVPLs, win);
  for (Target& t : this->CachedVPLs)
  {
    this->ReleaseTarget(t, win);
  }
  for (ISMAtlas& t : this->CachedISMs)
  {
    this->ReleaseTarget(t.Atlas, win);
  }
  this->CachedVPLs.clear();
  this->CachedISMs.clear();
  this->ShadingVPLs = nullptr;
  this->ShadingISMOverride = nullptr;
  this->ReleaseTarget(this->RedistributionWeights, win);
  this->ReleaseTarget(this->RedistributionChoice, win);
  this->ReleaseTarget(this->Indirect, win);
  for (Target& t : this->ISMLevels)
  {
    this->ReleaseTarget(t, win);
  }
  for (Target& t : this->ISMFilled)
  {
    this->ReleaseTarget(t, win);
  }
  this->ISMLevels.clear();
  this->ISMFilled.clear();
  if (this->Impl->EmptyVAO)
  {
    glDeleteVertexArrays(1, &this->Impl->EmptyVAO);
    this->Impl->EmptyVAO = 0;
  }
  this->ReleaseTarget(this->IndirectNeed, win);
  this->ReleaseTarget(this->FilteredIndirect, win);
  this->ReleaseTarget(this->Accumulation[0], win);
  this->ReleaseTarget(this->Accumulation[1], win);
  this->AccumulatedFrames = 0;
  this->ComposeAccumulated = false;
  this->ReleaseTarget(this->PackedVPLs, win);
  if (this->Impl->IndirectCache)
  {
    glDeleteBuffers(1, &this->Impl->IndirectCache);
    this->Impl->IndirectCache = 0;
    this->Impl->IndirectCacheSize = 0;
  }
  if (this->Impl->LargeSplatCommand)
  {
    glDeleteBuffers(1, &this->Impl->LargeSplatCommand);
    glDeleteBuffers(1, &this->Impl->LargeSplatList);
    this->Impl->LargeSplatCommand = this->Impl->LargeSplatList = 0;
    this->Impl->LargeSplatListSize = 0;
  }
  for (auto& cp : this->Impl->ComputePrograms)
  {
    if (cp.second)
    {
      glDeleteProgram(cp.second);
    }
  }
  this->Impl->ComputePrograms.clear();
  for (auto& t : this->Impl->Timers)
  {
    for (vtkOpenGLRenderTimer* q : t.second.Queries)
    {
      q->ReleaseGraphicsResources();
      delete q;
    }
  }
  this->Impl->Timers.clear();
  if (this->Points)
  {
    this->Points->ReleaseGraphicsResources(win);
  }
}

//------------------------------------------------------------------------------
void vtkPointGIFrameResources::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Viewport: " << this->ViewportSize[0] << "x" << this->ViewportSize[1] << "\n";
}
