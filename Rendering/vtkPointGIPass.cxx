#include "vtkPointGIFaults.h"
#include "vtkPointGISettings.h"
#include "vtkPointGISolarPosition.h"
#include "vtkPointGISceneAnalysis.h"
#include "vtkPointGIGeoLocation.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkPointGIPass.h"

#include "vtkPointGIAccumulatePass.h"
#include "vtkPointGIFormulas.h"
#include "vtkSMPTools.h"
#include <cstring>
#include <cstdio>
#include <sstream>
#include "vtkPointData.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationStringKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPointGICameraGBufferPass.h"
#include "vtkPointGIComposePass.h"
#include "vtkPointGIDirectLightingPass.h"
#include "vtkPointGIFilterPass.h"
#include "vtkPointGIISMPass.h"
#include "vtkPointGIIndirectCachePass.h"
#include "vtkPointGIIndirectShadingPass.h"
#include "vtkPointGIPullPushPass.h"
#include "vtkPointGIRedistributionPass.h"
#include "vtkPointGIVPLSeedingPass.h"
#include "vtkPointGIFrameGraph.h"
#include "vtkPointGIFrameResources.h"
#include "vtkPointGILevelOfDetail.h"
#include "vtkPointGILightGBufferPass.h"
#include "vtkPointGISkyPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointSet.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkScalarsToColors.h"
#include "vtkRenderStepsPass.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

vtkStandardNewMacro(vtkPointGIPass);
vtkCxxSetObjectMacro(vtkPointGIPass, DelegatePass, vtkRenderPass);

vtkInformationKeyMacro(vtkPointGIPass, GI_PROP, Integer);
vtkInformationKeyMacro(vtkPointGIPass, ALBEDO_ARRAY, String);
vtkInformationKeyMacro(vtkPointGIPass, RADIUS_ARRAY, String);
vtkInformationKeyMacro(vtkPointGIPass, SPLAT_SCALE, Double);

struct vtkPointGIPass::Internals
{
  vtkNew<vtkPointGIFrameResources> Resources;
  vtkNew<vtkPointGIPointBuffer> Points;
  vtkNew<vtkPointGICameraGBufferPass> CameraGBuffer;
  vtkNew<vtkPointGILightGBufferPass> LightGBuffer;
  vtkNew<vtkPointGISkyPass> Sky;
  vtkNew<vtkPointGIDirectLightingPass> DirectLighting;
  vtkNew<vtkPointGIVPLSeedingPass> VPLSeeding;
  vtkNew<vtkPointGIISMPass> ISM;
  vtkNew<vtkPointGIPullPushPass> PullPush;
  vtkNew<vtkPointGIIndirectShadingPass> IndirectShading;
  vtkNew<vtkPointGIIndirectCachePass> IndirectCache;
  vtkNew<vtkPointGIRedistributionPass> Redistribution;
  vtkNew<vtkPointGIFilterPass> Filter;
  vtkNew<vtkPointGIAccumulatePass> Accumulate;
  vtkPointGILevelOfDetail::Selection CameraLODSelection; // the last interactive COPC frame's, with its work arrays
  bool LastFrameBuilt = false; // the last frame rebuilt the point buffer (GetLastFrameCommunicationBytes)
  vtkNew<vtkPointGIComposePass> Compose;
  std::vector<vtkPointGIPointBuffer::Input> Inputs;
  /// The frame as a graph of stages (BuildFrameGraph), and what it keeps.
  vtkNew<vtkPointGIFrameGraph> Graph;
  bool GraphBuilt = false;
  bool WarnedGraph = false;
  const vtkRenderState* State = nullptr; ///< this frame's, for the graph's nodes
  /// What the progressive mean is of (the radiance's stand key).
  std::uint64_t AccumulationStand = 0;
  bool Progressive = false; ///< this frame is one of a progressive mean
  int Sample = 0;           ///< its sample
  /// The sky's directions' arguments (ComputeSunAndSky), for progressive frames' own sets.
  struct SkyArguments
  {
    int Model = 0;
    double Up[3] = { 0, 0, 1 };
    double Toward[3] = { 0, 0, 1 };
    int Count = 0;
    double DHI = 0.0;
  } SkyArgs;
  bool LightSideStreams = false;  ///< the light side shades each set as it is made (not kept)
  bool LightSideStreamed = false; ///< ... and did so this frame
  /// What the kept light-side sets were made of, per range of VPL slots (PartialLightUpdates).
  struct KeptSlots
  {
    bool Valid = false;
    std::uint64_t Shared = 0; ///< the light-side node's key without the light views and the sky
    std::vector<vtkPointGIFrameResources::SlotRange> Ranges;
    std::vector<std::uint64_t> Keys; ///< per range: its light view's (the sky's) content key
    double Calibration = 0.0;        ///< the area calibration (from light view 0)
  };
  KeptSlots Kept;
  /// LimitInputsToGPU's subsets: input -> (its MTime, stride, the subset).
  struct Subset
  {
    vtkMTimeType MTime = 0;
    int Stride = 1;
    vtkSmartPointer<vtkPointSet> Data;
  };
  std::map<vtkPointSet*, Subset> Subsets;
  std::string WarnedGPULimit;
  vtkOpenGLRenderWindow* Context = nullptr;
  bool HaveHDR = false;
  bool WarnedUnsupported = false;
  bool WarnedBadLight = false;
  bool SkyValid = false;
  bool WarnedNoPointLight = false;
  std::string GeoCRS; ///< the CRS whose location GeoLatLon holds
  std::string DistributedCRS; ///< distributed: the whole cloud's CRS (first rank that has one)
  double GeoCentre[3] = { 0.0, 0.0, 0.0 };
  double GeoLatLon[2] = { 0.0, 0.0 };
  bool GeoValid = false;
  int SkyBatch = 0;   ///< the sky's batches done (of SkyBatches) for the sky's key
  int SkyBatches = 1;
  std::vector<int> SkyPlan; ///< the directions of each batch (vtkPointGISkyPass::PlanBatches)
  int SkyTaken = 0;         ///< directions taken so far
  // The scene analysis (up direction, enclosure), once per data and UpDirection change.
  bool AnalysisValid = false;
  double AnalysisUpKey[3] = { 0.0, 0.0, 0.0 };
  vtkPointGISceneAnalysis::Result Analysis;
  // LIGHT_AUTOMATIC's choice, fixed in the world until the analysis changes.
  enum AutoKinds { AUTO_NONE, AUTO_SUN, AUTO_CEILING_SPOT, AUTO_CAMERA_SPOT };
  int AutoKind = AUTO_NONE;
  double AutoSunAzimuth = 0.0;
  double AutoSpot[5] = { 0, 0, 0, 0, 0 }; // eye-side spot: cutoff, beam, unused
  double AutoSpotPosition[3] = { 0, 0, 0 };
  double AutoSpotFocalPoint[3] = { 0, 0, 0 };

  /// All stages, in frame order.
  std::vector<vtkPointGIStagePass*> Stages()
  {
    return { this->Sky, this->CameraGBuffer, this->LightGBuffer, this->VPLSeeding, this->ISM, this->PullPush,
      this->IndirectCache, this->IndirectShading, this->Redistribution, this->DirectLighting,
      this->Filter, this->Accumulate,
      this->Compose };
  }
};

//------------------------------------------------------------------------------
vtkPointGIPass::vtkPointGIPass()
  : Impl(new Internals)
{
  // Every table setting starts at its default (vtkPointGISettings.h).
#define PGI_SETTING_DEFAULT(Name, TYPE, ...)                                                         \
  this->Name = static_cast<PGI_SETTING_CTYPE_##TYPE>(                                                \
    pointgi::GetSettingInfo(pointgi::SettingId::Name).Default);
  PGI_SETTINGS(PGI_SETTING_DEFAULT)
#undef PGI_SETTING_DEFAULT
#define PGI_VECTOR_DEFAULT(Name, ...)                                                              \
  std::copy_n(pointgi::GetVectorSettingInfo(pointgi::VectorSettingId::Name).Default, 3, this->Name);
  PGI_VECTOR_SETTINGS(PGI_VECTOR_DEFAULT)
#undef PGI_VECTOR_DEFAULT
  this->Impl->Resources->Points = this->Impl->Points;
  for (vtkPointGIStagePass* st : this->Impl->Stages())
  {
    st->SetResources(this->Impl->Resources);
  }
}

//------------------------------------------------------------------------------
vtkPointGIPass::~vtkPointGIPass()
{
  this->SetDelegatePass(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::MarkGIProp(vtkProp* prop, bool gi)
{
  if (!prop)
  {
    return;
  }
  vtkInformation* keys = prop->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> info;
    prop->SetPropertyKeys(info);
    keys = info;
  }
  if (gi)
  {
    keys->Set(GI_PROP(), 1);
  }
  else
  {
    keys->Remove(GI_PROP());
  }
  prop->Modified();
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::IsGIProp(vtkProp* prop)
{
  vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
  return keys && keys->Has(GI_PROP()) && keys->Get(GI_PROP()) != 0;
}


//------------------------------------------------------------------------------
// The typed setters of the table's numeric settings (booleans use vtkSetMacro):
// all go through SetSettingValue, which clamps to the table's range and refuses
// NaN with an error (unlike vtkSetClampMacro, which passes NaN through: a NaN
// shadow bias shadowed every pixel).
#define PGI_SETTER_BOOL(Name)
#define PGI_SETTER_NUMBER(Name, CType)                                                             \
  void vtkPointGIPass::Set##Name(CType value)                                                      \
  {                                                                                                \
    this->SetSettingValue(static_cast<int>(pointgi::SettingId::Name), static_cast<double>(value)); \
  }
#define PGI_SETTER_INT(Name) PGI_SETTER_NUMBER(Name, int)
#define PGI_SETTER_ENUM(Name) PGI_SETTER_NUMBER(Name, int)
#define PGI_SETTER_BIGINT(Name) PGI_SETTER_NUMBER(Name, vtkIdType)
#define PGI_SETTER_DOUBLE(Name) PGI_SETTER_NUMBER(Name, double)
#define PGI_SETTER(Name, TYPE, ...) PGI_SETTER_##TYPE(Name)
PGI_SETTINGS(PGI_SETTER)
#undef PGI_SETTER
#undef PGI_SETTER_NUMBER

//------------------------------------------------------------------------------
bool vtkPointGIPass::SetSettingValue(int id, double value)
{
  const pointgi::SettingId sid = static_cast<pointgi::SettingId>(id);
  const pointgi::SettingInfo& info = pointgi::GetSettingInfo(sid);
  if (!pointgi::ValidateSetting(sid, value))
  {
    vtkErrorMacro(<< info.Name << " must be a number in [" << info.Min << ", " << info.Max
                  << "]; got " << value << ". Keeping " << this->GetSettingValue(id) << ".");
    return false;
  }
  switch (sid)
  {
#define PGI_SETTING_ASSIGN(Name, TYPE, ...)                                                          \
  case pointgi::SettingId::Name:                                                                   \
    if (this->Name != static_cast<PGI_SETTING_CTYPE_##TYPE>(value))                                \
    {                                                                                              \
      this->Name = static_cast<PGI_SETTING_CTYPE_##TYPE>(value);                                   \
      this->Modified();                                                                            \
    }                                                                                              \
    break;
    PGI_SETTINGS(PGI_SETTING_ASSIGN)
#undef PGI_SETTING_ASSIGN
    case pointgi::SettingId::Count:
      return false;
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetSettingValue(int id) const
{
  switch (static_cast<pointgi::SettingId>(id))
  {
#define PGI_SETTING_READ(Name, ...)                                                                  \
  case pointgi::SettingId::Name:                                                                   \
    return static_cast<double>(this->Name);
    PGI_SETTINGS(PGI_SETTING_READ)
#undef PGI_SETTING_READ
    case pointgi::SettingId::Count:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::SetSetting(const char* name, double value)
{
  pointgi::SettingId id;
  if (!name || !pointgi::FindSettingInfo(name, &id))
  {
    vtkErrorMacro("no setting named '" << (name ? name : "(null)") << "' (see vtkPointGISettings.h)");
    return false;
  }
  return this->SetSettingValue(static_cast<int>(id), value);
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetSetting(const char* name)
{
  pointgi::SettingId id;
  if (!name || !pointgi::FindSettingInfo(name, &id))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return this->GetSettingValue(static_cast<int>(id));
}

//------------------------------------------------------------------------------
void vtkPointGIPass::AppendSettings(std::vector<double>& key, unsigned groups) const
{
  const bool except = (groups & PGI_EXCEPT_LIGHT_VIEWS) != 0;
  groups &= ~PGI_EXCEPT_LIGHT_VIEWS;
  for (int i = 0; i < pointgi::NumberOfSettings; ++i)
  {
    const pointgi::SettingId id = static_cast<pointgi::SettingId>(i);
    if (id == pointgi::SettingId::LightIntensity && vtkPointGIFaultActive("cache-key"))
    {
      continue; // a planted fault (vtkPointGIFaults.h): the intensity left out of the keys
    }
    const unsigned g = pointgi::GetSettingInfo(id).Groups;
    if ((g & groups) && !(except && (g & PGI_LIGHT_VIEW)))
    {
      key.push_back(this->GetSettingValue(i));
    }
  }
#define PGI_VECTOR_KEY(Name, ...)                                                                  \
  if ((pointgi::GetVectorSettingInfo(pointgi::VectorSettingId::Name).Groups & groups) &&          \
    !(except && (pointgi::GetVectorSettingInfo(pointgi::VectorSettingId::Name).Groups & PGI_LIGHT_VIEW))) \
  {                                                                                                \
    key.insert(key.end(), this->Name, this->Name + 3);                                             \
  }
  PGI_VECTOR_SETTINGS(PGI_VECTOR_KEY)
#undef PGI_VECTOR_KEY
}

//------------------------------------------------------------------------------
const char* vtkPointGIPass::GetToneMappingName(int op)
{
  switch (op)
  {
    case TONEMAP_CLAMP:
      return "clamp";
    case TONEMAP_REINHARD:
      return "reinhard";
    case TONEMAP_EXPONENTIAL:
      return "exponential";
    case TONEMAP_ACES:
      return "aces";
    case TONEMAP_NONE:
      return "none";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GetToneMappingFromName(const char* name)
{
  if (!name)
  {
    return -1;
  }
  for (int op = TONEMAP_CLAMP; op <= TONEMAP_NONE; ++op)
  {
    if (std::string(name) == GetToneMappingName(op))
    {
      return op;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
const std::map<std::string, double>& vtkPointGIPass::GetLastStageTimes() const
{
  return this->Impl->Resources->StageTimes;
}

//------------------------------------------------------------------------------
const std::map<std::string, long>& vtkPointGIPass::GetStageRuns() const
{
  return this->Impl->Resources->StageRuns;
}

//------------------------------------------------------------------------------
vtkIdType vtkPointGIPass::GetNumberOfGIPoints() const
{
  return this->Impl->Points->GetNumberOfPoints();
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GetNumberOfSpritePasses() const
{
  return this->Impl->Resources->SpritePasses;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::SetController(vtkMultiProcessController* controller)
{
  if (this->Impl->Points->GetController() != controller)
  {
    this->Impl->Points->SetController(controller);
    this->Impl->AnalysisValid = false;
    this->Modified();
  }
}

vtkMultiProcessController* vtkPointGIPass::GetController() const
{
  return this->Impl->Points->GetController();
}

vtkPointGIPointBuffer* vtkPointGIPass::GetPointBuffer() const
{
  return this->Impl->Points;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::GetLastLight(
  double position[3], double focalPoint[3], double& cutoffDeg, double& beamDeg, double& intensity) const
{
  for (int i = 0; i < 3; ++i)
  {
    position[i] = this->LastLight[i];
    focalPoint[i] = this->LastLight[3 + i];
  }
  cutoffDeg = this->LastLight[6];
  beamDeg = this->LastLight[7];
  intensity = this->LastLight[8];
}

//------------------------------------------------------------------------------
void vtkPointGIPass::RenderDelegate(const vtkRenderState* s, vtkProp** props, int count)
{
  if (!this->DelegatePass)
  {
    vtkNew<vtkRenderStepsPass> steps;
    this->SetDelegatePass(steps);
  }
  vtkRenderState s2(s->GetRenderer());
  s2.SetPropArrayAndCount(props, count);
  s2.SetFrameBuffer(s->GetFrameBuffer());
  s2.SetRequiredKeys(s->GetRequiredKeys());
  this->DelegatePass->Render(&s2);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GatherGIProps(
  const vtkRenderState* s, std::vector<vtkProp*>& others, std::vector<vtkProp*>& overlays)
{
  this->Impl->Inputs.clear();
  int count = 0;
  // GI props come from the renderer's view props, not only from the culled list
  // of the render state: the frustum culler drops a cloud whose mapper bounds
  // are invalid (no cells: vtkPolyDataMapper bounds only the points of cells; a
  // NaN/Inf coordinate), and a cloud outside the view still lights the scene.
  std::vector<vtkProp*> props(s->GetPropArray(), s->GetPropArray() + s->GetPropArrayCount());
  vtkCollectionSimpleIterator pit;
  vtkPropCollection* viewProps = s->GetRenderer()->GetViewProps();
  for (viewProps->InitTraversal(pit); vtkProp* vp = viewProps->GetNextProp(pit);)
  {
    if (IsGIProp(vp) && vp->GetVisibility() && std::find(props.begin(), props.end(), vp) == props.end())
    {
      props.push_back(vp);
    }
  }
  for (vtkProp* p : props)
  {
    if (!IsGIProp(p))
    {
      if (p->IsA("vtkActor2D"))
      {
        overlays.push_back(p);
      }
      else
      {
        others.push_back(p);
      }
      continue;
    }
    vtkActor* actor = vtkActor::SafeDownCast(p);
    if (!actor || !actor->GetVisibility() || !actor->GetMapper())
    {
      continue;
    }
    vtkMapper* mapper = actor->GetMapper();
    mapper->Update();
    vtkDataObject* dobj = mapper->GetInputDataObject(0, 0);
    if (!dobj)
    {
      continue;
    }
    vtkPointGIPointBuffer::Input in;
    vtkMatrix4x4* m = actor->GetMatrix();
    in.Matrix = (m && !m->IsIdentity()) ? m : nullptr;
    vtkProperty* prop = actor->GetProperty();
    prop->GetDiffuseColor(in.Color);
    in.Specular = prop->GetSpecular();
    in.SpecularPower = prop->GetSpecularPower();
    vtkInformation* keys = p->GetPropertyKeys();
    if (keys->Has(ALBEDO_ARRAY()))
    {
      in.AlbedoArray = keys->Get(ALBEDO_ARRAY()) ? keys->Get(ALBEDO_ARRAY()) : "";
    }
    if (keys->Has(RADIUS_ARRAY()))
    {
      in.RadiusArray = keys->Get(RADIUS_ARRAY()) ? keys->Get(RADIUS_ARRAY()) : "";
    }
    if (keys->Has(SPLAT_SCALE()))
    {
      double sc = keys->Get(SPLAT_SCALE());
      in.SplatScale = (std::isfinite(sc) && sc > 0.0) ? std::min(sc, 100.0) : 1.0;
    }
    // Colouring by a point array (what the plain mapper shows): the albedo where
    // there is no albedo array (vtkPointGIPointBuffer::Input::ColorMap).
    const int scalarMode = mapper->GetScalarMode();
    if (mapper->GetScalarVisibility() &&
      (scalarMode == VTK_SCALAR_MODE_DEFAULT || scalarMode == VTK_SCALAR_MODE_USE_POINT_DATA ||
        scalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA))
    {
      vtkScalarsToColors* lut = mapper->GetLookupTable();
      in.ColorMap = lut;
      in.ColorArray = (scalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA && mapper->GetArrayName())
        ? mapper->GetArrayName()
        : "";
      in.ColorMode = mapper->GetColorMode();
      in.ColorMapMTime = std::max(lut ? lut->GetMTime() : 0, mapper->GetMTime());
    }
    ++count;
    if (auto ps = vtkPointSet::SafeDownCast(dobj))
    {
      in.Data = ps;
      this->Impl->Inputs.push_back(in);
    }
    else if (auto cds = vtkCompositeDataSet::SafeDownCast(dobj))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(cds->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        if (auto leaf = vtkPointSet::SafeDownCast(it->GetCurrentDataObject()))
        {
          in.Data = leaf;
          this->Impl->Inputs.push_back(in);
        }
      }
    }
  }
  return count;
}

namespace
{
/// Every stride-th point of `in` (from the first) with its point data, no cells: what
/// vtkMaskPoints(OnRatio = stride) gives, copied tuple-block by tuple-block in parallel
/// (vtkMaskPoints copies through vtkDataSetAttributes::CopyData, one tuple at a time: seconds
/// at 10M points).
vtkSmartPointer<vtkPolyData> StridedSubset(vtkPointSet* in, int stride)
{
  const vtkIdType n = in->GetNumberOfPoints();
  const vtkIdType m = stride > 0 ? (n + stride - 1) / stride : 0;
  auto copy = [n, m, stride](vtkAbstractArray* src) -> vtkSmartPointer<vtkAbstractArray> {
    vtkSmartPointer<vtkAbstractArray> dst;
    dst.TakeReference(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(src->GetNumberOfComponents());
    dst->SetNumberOfTuples(m);
    auto* from = vtkDataArray::SafeDownCast(src);
    // Contiguous tuples (not, e.g., a struct-of-arrays layout, whose GetVoidPointer is a
    // copy): a memcpy each.
    if (from && src->GetNumberOfTuples() >= n && src->HasStandardMemoryLayout() &&
      dst->HasStandardMemoryLayout())
    {
      const size_t bytes =
        static_cast<size_t>(from->GetDataTypeSize()) * static_cast<size_t>(from->GetNumberOfComponents());
      const auto* s = static_cast<const unsigned char*>(from->GetVoidPointer(0));
      auto* d = static_cast<unsigned char*>(vtkDataArray::SafeDownCast(dst)->GetVoidPointer(0));
      vtkSMPTools::For(0, m, [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType i = b; i < e; ++i)
        {
          std::memcpy(d + static_cast<size_t>(i) * bytes, s + static_cast<size_t>(i * stride) * bytes, bytes);
        }
      });
    }
    else
    {
      for (vtkIdType i = 0; i < m; ++i)
      {
        dst->SetTuple(i, i * stride, src);
      }
    }
    return dst;
  };
  vtkNew<vtkPolyData> out;
  if (in->GetPoints())
  {
    vtkNew<vtkPoints> pts;
    pts->SetData(vtkDataArray::SafeDownCast(copy(in->GetPoints()->GetData())));
    out->SetPoints(pts);
  }
  vtkPointData* from = in->GetPointData();
  vtkPointData* to = out->GetPointData();
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    if (vtkAbstractArray* array = from->GetAbstractArray(a))
    {
      to->AddArray(copy(array));
    }
  }
  for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
  {
    vtkAbstractArray* active = from->GetAbstractAttribute(t);
    for (int a = 0; active && a < from->GetNumberOfArrays(); ++a)
    {
      if (from->GetAbstractArray(a) == active)
      {
        to->SetActiveAttribute(a, t);
      }
    }
  }
  out->SetFieldData(in->GetFieldData());
  return out;
}
}

//------------------------------------------------------------------------------
void vtkPointGIPass::LimitInputsToGPU()
{
  Internals& im = *this->Impl;
  GLint64 block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
  double limit = block > 0 ? static_cast<double>(block) / 16.0 : 1e18;
  const char* why = "the largest shader storage block";
  if (GLEW_NVX_gpu_memory_info)
  {
    GLint kb = 0;
    glGetIntegerv(GL_GPU_MEMORY_INFO_TOTAL_AVAILABLE_MEMORY_NVX, &kb);
    const double byMemory = 0.5 * 1024.0 * static_cast<double>(kb) / 100.0;
    if (kb > 0 && byMemory < limit)
    {
      limit = byMemory;
      why = "half the GPU's memory";
    }
  }
  if (this->SimulatedGPUPointLimit > 0)
  {
    limit = static_cast<double>(this->SimulatedGPUPointLimit);
    why = "the simulated limit";
  }
  this->MaximumGPUPoints = static_cast<vtkIdType>(std::min(limit, 1e18));
  double total = 0.0;
  for (const auto& in : im.Inputs)
  {
    total += in.Data ? static_cast<double>(in.Data->GetNumberOfPoints()) : 0.0;
  }
  // Distributed, every rank holds the whole cloud for the light side and the ranks would
  // have to agree on the subset: not limited here (see the README's cluster section).
  if (im.Points->IsDistributed() || !(total > limit) || limit < 1.0)
  {
    im.Subsets.clear();
    return;
  }
  const int stride = static_cast<int>(std::ceil(total / limit));
  std::map<vtkPointSet*, Internals::Subset> kept;
  for (auto& in : im.Inputs)
  {
    if (!in.Data)
    {
      continue;
    }
    auto it = im.Subsets.find(in.Data);
    Internals::Subset sub;
    if (it != im.Subsets.end() && it->second.MTime == in.Data->GetMTime() && it->second.Stride == stride)
    {
      sub = it->second;
    }
    else
    {
      sub.MTime = in.Data->GetMTime();
      sub.Stride = stride;
      sub.Data = StridedSubset(in.Data, stride);
    }
    kept[in.Data] = sub;
    in.Data = sub.Data;
  }
  im.Subsets.swap(kept);
  std::ostringstream key;
  key << total << " " << stride;
  if (im.WarnedGPULimit != key.str())
  {
    im.WarnedGPULimit = key.str();
    vtkWarningMacro("PointGI: the cloud's " << static_cast<long long>(total)
      << " points exceed what this GPU holds (at most " << this->MaximumGPUPoints << " points: "
      << why << "); drawing a stratified subset, every " << stride << "th point ("
      << static_cast<long long>(total / stride) << " points), with larger splats.");
  }
}

//------------------------------------------------------------------------------
std::string vtkPointGIPass::GatherDataCRS() const
{
  // Distributed: the CRS of the lowest rank that has one (collective, once per build).
  vtkMultiProcessController* ctrl = this->Impl->Points->GetController();
  std::string crs = this->FindLocalDataCRS();
  int me = crs.empty() ? VTK_INT_MAX : ctrl->GetLocalProcessId();
  int src = VTK_INT_MAX;
  ctrl->AllReduce(&me, &src, 1, vtkCommunicator::MIN_OP);
  if (src == VTK_INT_MAX)
  {
    return std::string();
  }
  double length = static_cast<double>(crs.size());
  ctrl->Broadcast(&length, 1, src);
  std::vector<char> text(static_cast<size_t>(length) + 1, '\0');
  std::copy(crs.begin(), crs.end(), text.begin());
  ctrl->Broadcast(text.data(), static_cast<vtkIdType>(text.size()), src);
  return std::string(text.data(), static_cast<size_t>(length));
}

std::string vtkPointGIPass::FindDataCRS() const
{
  return this->Impl->Points->IsDistributed() ? this->Impl->DistributedCRS
                                             : this->FindLocalDataCRS();
}

std::string vtkPointGIPass::FindLocalDataCRS() const
{
  // The first GI input whose field data carry a "CRS" string (vtkPointGILASReader).
  for (const vtkPointGIPointBuffer::Input& in : this->Impl->Inputs)
  {
    vtkFieldData* fd = in.Data ? in.Data->GetFieldData() : nullptr;
    auto crs = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("CRS")) : nullptr;
    if (crs && crs->GetNumberOfValues() > 0 && !crs->GetValue(0).empty())
    {
      return crs->GetValue(0);
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkPointGIPass::GetLastLocation(double& latitude, double& longitude, bool& fromCRS) const
{
  latitude = this->LastLocation[0];
  longitude = this->LastLocation[1];
  fromCRS = this->LastLocationFromCRS;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ComputeView(vtkRenderer* ren)
{
  vtkPointGIFrameResources* r = this->Impl->Resources;
  const double* origin = this->Impl->Points->GetOrigin();
  r->Camera.SetFromCamera(ren->GetActiveCamera(), ren->GetTiledAspectRatio(), origin);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ComputeAutomaticLight(const double b[6], const double viewUp[3],
  double irradiance, double pos[3], double fp[3], double& cutoff, double& beam, double& intensity,
  const double* eye)
{
  double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  if (!(diag > 0.0) || !std::isfinite(diag))
  {
    diag = 1.0; // a single point (or all coincident): a unit-sized light placement
  }
  double up[3] = { viewUp[0], viewUp[1], viewUp[2] };
  if (vtkMath::Normalize(up) <= 0.0)
  {
    up[0] = 0.0;
    up[1] = 1.0;
    up[2] = 0.0;
  }
  const bool inside = eye && eye[0] > b[0] && eye[0] < b[1] && eye[1] > b[2] && eye[1] < b[3] &&
    eye[2] > b[4] && eye[2] < b[5];
  if (inside)
  {
    double hu = 0.0, hh2 = 0.0; // half extents along the view-up and across it
    for (int i = 0; i < 3; ++i)
    {
      const double e = b[2 * i + 1] - b[2 * i];
      hu += 0.5 * std::fabs(up[i]) * e;
      hh2 += 0.25 * (1.0 - up[i] * up[i]) * e * e;
    }
    hu = hu > 0.0 ? hu : 0.5 * diag;
    for (int i = 0; i < 3; ++i)
    {
      pos[i] = c[i] + 0.9 * hu * up[i];
      fp[i] = c[i] - hu * up[i];
    }
    const double dist = 1.9 * hu;
    cutoff = std::min(80.0, 1.15 * vtkMath::DegreesFromRadians(std::atan(std::sqrt(hh2) / dist)));
    cutoff = std::max(cutoff, 1.0);
    beam = 0.8 * cutoff;
    intensity = irradiance * dist * dist;
    return;
  }
  const double d = 1.5 * diag;
  for (int i = 0; i < 3; ++i)
  {
    pos[i] = c[i] + d * up[i];
    fp[i] = c[i];
  }
  cutoff = std::min(89.0, 1.15 * vtkMath::DegreesFromRadians(std::atan(0.5 * diag / d)));
  beam = 0.8 * cutoff;
  intensity = irradiance * d * d;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ComputeSunDirection(
  const double upIn[3], double azimuthDeg, double elevationDeg, double towardSun[3])
{
  double up[3] = { upIn[0], upIn[1], upIn[2] };
  if (!(vtkMath::Normalize(up) > 0.0))
  {
    up[0] = 0.0;
    up[1] = 0.0;
    up[2] = 1.0;
  }
  // North: +y projected on the ground plane; -z where up is (nearly) along y.
  double north[3] = { 0.0, 1.0, 0.0 };
  if (std::fabs(up[1]) > 0.999)
  {
    north[1] = 0.0;
    north[2] = -1.0;
  }
  const double along = vtkMath::Dot(north, up);
  for (int i = 0; i < 3; ++i)
  {
    north[i] -= along * up[i];
  }
  vtkMath::Normalize(north);
  double east[3];
  vtkMath::Cross(north, up, east);
  // A planted fault (vtkPointGIFaults.h) turns the azimuth the wrong way.
  const double az = vtkMath::RadiansFromDegrees(vtkPointGIFaultActive("azimuth") ? -azimuthDeg : azimuthDeg);
  const double el = vtkMath::RadiansFromDegrees(elevationDeg);
  for (int i = 0; i < 3; ++i)
  {
    towardSun[i] =
      std::cos(el) * (std::sin(az) * east[i] + std::cos(az) * north[i]) + std::sin(el) * up[i];
  }
  vtkMath::Normalize(towardSun);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::SetSunDate(const char* isoDateTime)
{
  const std::string d = isoDateTime ? isoDateTime : "";
  if (d != this->SunDate)
  {
    this->SunDate = d;
    this->WarnedSunDate = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPointGIPass::GetLastSunAngles(double& azimuthDeg, double& elevationDeg) const
{
  azimuthDeg = this->LastSunAngles[0];
  elevationDeg = this->LastSunAngles[1];
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::AddPointLight(const double position[3], double intensity, const double color[3])
{
  const double c[3] = { color ? color[0] : 1.0, color ? color[1] : 1.0, color ? color[2] : 1.0 };
  bool finite = position && std::isfinite(intensity);
  for (int i = 0; finite && i < 3; ++i)
  {
    finite = std::isfinite(position[i]) && std::isfinite(c[i]) && c[i] >= 0.0;
  }
  if (!finite || intensity < 0.0)
  {
    vtkErrorMacro("AddPointLight needs a finite position, a finite intensity >= 0 W/sr and a "
                  "colour of finite non-negative components; the light is not added.");
    return false;
  }
  PointLight pl;
  std::copy_n(position, 3, pl.Position);
  pl.Intensity = intensity;
  std::copy_n(c, 3, pl.Color);
  this->PointLights.push_back(pl);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::AddSpotLight(const double position[3], const double focalPoint[3],
  double cutoffDeg, double beamDeg, double intensity, const double color[3])
{
  const double c[3] = { color ? color[0] : 1.0, color ? color[1] : 1.0, color ? color[2] : 1.0 };
  bool finite = position && focalPoint && std::isfinite(intensity) && std::isfinite(cutoffDeg) &&
    std::isfinite(beamDeg);
  for (int i = 0; finite && i < 3; ++i)
  {
    finite = std::isfinite(position[i]) && std::isfinite(focalPoint[i]) && std::isfinite(c[i]) && c[i] >= 0.0;
  }
  if (!finite || intensity < 0.0)
  {
    vtkErrorMacro("AddSpotLight needs a finite position, aim, angles, an intensity >= 0 W/sr and a "
                  "colour of finite non-negative components; the light is not added.");
    return false;
  }
  SpotLight sl;
  std::copy_n(position, 3, sl.Position);
  std::copy_n(focalPoint, 3, sl.FocalPoint);
  sl.Cutoff = std::max(0.1, std::min(89.0, cutoffDeg));
  sl.Beam = std::max(0.0, std::min(sl.Cutoff, beamDeg));
  sl.Intensity = intensity;
  std::copy_n(c, 3, sl.Color);
  this->SpotLights.push_back(sl);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::RemoveAllSpotLights()
{
  if (!this->SpotLights.empty())
  {
    this->SpotLights.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
std::vector<vtkPointGILightRecord> vtkPointGIPass::WithAddedLights(
  std::vector<vtkPointGILightRecord> views) const
{
  const double* origin = this->Impl->Points->GetOrigin();
  const double* b = this->Impl->Points->GetSplatBounds();
  for (const SpotLight& sl : this->SpotLights)
  {
    views.push_back(vtkPointGILightRecord::MakeSpot(
      sl.Position, sl.FocalPoint, sl.Cutoff, sl.Beam, sl.Intensity, sl.Color, b, origin));
  }
  std::vector<vtkPointGILightRecord> faces;
  for (const PointLight& pl : this->PointLights)
  {
    // Six face views each (vtkPointGILightRecord::MakePointFaces).
    vtkPointGILightRecord::MakePointFaces(pl.Position, pl.Intensity, pl.Color, b, origin, faces);
    views.insert(views.end(), faces.begin(), faces.end());
  }
  return views;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::RemoveAllPointLights()
{
  if (!this->PointLights.empty())
  {
    this->PointLights.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GetNumberOfLightViews() const
{
  return this->Impl->Resources->GetNumberOfLights();
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::GetLastFrameHadSky() const
{
  return this->Impl->Resources->GetFrame().Sky;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::GetLastSunDirection(double towardSun[3]) const
{
  std::copy_n(this->LastSunDirection, 3, towardSun);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ComputeSunAndSky(vtkRenderer* ren, const double upDirection[3],
  double azimuthDeg, double elevationDeg, bool useDate)
{
  (void)ren;
  vtkPointGIFrameResources* r = this->Impl->Resources;
  vtkPointGIPointBuffer* pts = this->Impl->Points;
  const double* origin = pts->GetOrigin();
  const double* b = pts->GetSplatBounds(); // the light views fit the splats
  // The sun: from SunDirection, or from the azimuth and elevation in the up direction's frame.
  double toward[3] = { this->SunDirection[0], this->SunDirection[1], this->SunDirection[2] };
  double color[3] = { this->SunColor[0], this->SunColor[1], this->SunColor[2] };
  bool finite = std::isfinite(toward[0]) && std::isfinite(toward[1]) && std::isfinite(toward[2]) &&
    std::isfinite(color[0]) && std::isfinite(color[1]) && std::isfinite(color[2]);
  double up[3] = { upDirection[0], upDirection[1], upDirection[2] };
  if (!finite)
  {
    if (!this->Impl->WarnedBadLight)
    {
      vtkErrorMacro("PointGI: the sun has a NaN or Inf direction, up direction or colour; "
                    "using the default sun (white, from the azimuth and elevation) until it is fixed.");
      this->Impl->WarnedBadLight = true;
    }
    toward[0] = toward[1] = toward[2] = 0.0;
    color[0] = color[1] = color[2] = 1.0;
  }
  else
  {
    this->Impl->WarnedBadLight = false;
  }
  double irradiance = this->SunIrradiance;
  double azimuth = azimuthDeg, elevation = elevationDeg;
  if (useDate && !this->SunDate.empty())
  {
    // The place: from the data's CRS (vtkPointGIGeoLocation) where it has one, else the settings.
    double lat = this->Latitude, lon = this->Longitude;
    this->LastLocationFromCRS = false;
    const std::string crs = this->LocationFromCRS ? this->FindDataCRS() : std::string();
    if (!crs.empty())
    {
      const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      Internals& im = *this->Impl;
      if (crs != im.GeoCRS || !std::equal(c, c + 3, im.GeoCentre))
      {
        std::string whyCRS;
        im.GeoValid = vtkPointGIGeoLocation::LatitudeLongitude(crs, c, im.GeoLatLon[0], im.GeoLatLon[1], &whyCRS);
        if (!im.GeoValid)
        {
          vtkWarningMacro("PointGI: " << whyCRS << "; the sun's position uses Latitude and Longitude.");
        }
        im.GeoCRS = crs;
        std::copy(c, c + 3, im.GeoCentre);
      }
      if (im.GeoValid)
      {
        lat = im.GeoLatLon[0];
        lon = im.GeoLatLon[1];
        this->LastLocationFromCRS = true;
      }
    }
    this->LastLocation[0] = lat;
    this->LastLocation[1] = lon;
    // The sun's position at the date and place (vtkPointGISolarPosition).
    std::string why;
    double az = 0.0, el = 0.0;
    if (vtkPointGISolarPosition::Compute(this->SunDate, lat, lon, az, el, &why))
    {
      azimuth = az;
      elevation = el;
      if (el < 0.0)
      {
        if (!this->WarnedSunDate)
        {
          vtkWarningMacro("PointGI: at " << this->SunDate << " (latitude " << lat
                                         << ", longitude " << lon
                                         << ") the sun is below the horizon (elevation " << el
                                         << " degrees): no sunlight.");
          this->WarnedSunDate = true;
        }
        irradiance = 0.0;
        this->LastSunAngles[1] = el; // reported as computed
        elevation = 0.0;
      }
      else
      {
        this->WarnedSunDate = false;
      }
    }
    else if (!this->WarnedSunDate)
    {
      vtkErrorMacro("PointGI: SunDate " << why << "; using SunAzimuth and SunElevation.");
      this->WarnedSunDate = true;
    }
  }
  this->LastSunAngles[0] = azimuth;
  this->LastSunAngles[1] = irradiance > 0.0 || !useDate || this->SunDate.empty() ? elevation : this->LastSunAngles[1];
  if (!useDate || !(vtkMath::Norm(toward) > 0.0))
  {
    ComputeSunDirection(up, azimuth, elevation, toward);
  }
  vtkMath::Normalize(toward);
  std::copy_n(toward, 3, this->LastSunDirection);
  r->SetLights(this->WithAddedLights({ vtkPointGILightRecord::MakeSun(toward, irradiance, color, b, origin, this->SunAngularDiameter) }));
  // The sky dome over the same up direction (vtkPointGISkyPass, vtkPointGISkyModel).
  bool skyColorOk = true;
  for (int i = 0; i < 3; ++i)
  {
    skyColorOk = skyColorOk && std::isfinite(this->SkyColor[i]);
  }
  r->Frame.Sky = this->SkyIrradiance > 0.0;
  r->Frame.SkySamples = r->Frame.Sky
    ? vtkPointGISkyModel::MakeSamples(this->SkyModel, up, toward, this->SkySamples, this->SkyIrradiance)
    : std::vector<vtkPointGISkyModel::Sample>();
  Internals::SkyArguments& args = this->Impl->SkyArgs;
  args.Model = this->SkyModel;
  std::copy_n(up, 3, args.Up);
  std::copy_n(toward, 3, args.Toward);
  args.Count = this->SkySamples;
  args.DHI = this->SkyIrradiance;
  for (int i = 0; i < 3; ++i)
  {
    r->Frame.SkyColor[i] = skyColorOk ? std::max(0.0, this->SkyColor[i]) : 1.0;
  }
  r->Frame.SkyMapResolution = this->SkyMapResolution;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::UpdateSceneAnalysis()
{
  Internals& im = *this->Impl;
  double key[3] = { this->UpDirection[0], this->UpDirection[1], this->UpDirection[2] };
  const bool finite = std::isfinite(key[0]) && std::isfinite(key[1]) && std::isfinite(key[2]);
  if (!finite || !(vtkMath::Norm(key) > 0.0))
  {
    key[0] = key[1] = key[2] = 0.0; // automatic
  }
  if (im.AnalysisValid && std::equal(key, key + 3, im.AnalysisUpKey))
  {
    return;
  }
  std::vector<vtkPointGISceneAnalysis::Input> inputs;
  vtkNew<vtkPolyData> whole;
  vtkPointGIPointBuffer* pts = im.Points;
  if (pts->IsDistributed())
  {
    // The whole cloud, as every rank holds it (world positions and normals from the
    // point buffer), with this rank's field data (an UpDirection array, a CRS).
    const vtkIdType n = pts->GetNumberOfPoints();
    const double* o = pts->GetOrigin();
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->SetNumberOfPoints(n);
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      float x[4], nk[4], m[4];
      pts->GetPointEntries(i, x, nk, m);
      p->SetPoint(i, x[0] + o[0], x[1] + o[1], x[2] + o[2]);
      normals->SetTuple3(i, nk[0], nk[1], nk[2]);
    }
    whole->SetPoints(p);
    if (pts->GetNumberOfPointsWithoutNormals() < n)
    {
      whole->GetPointData()->SetNormals(normals);
    }
    for (const vtkPointGIPointBuffer::Input& in : im.Inputs)
    {
      if (in.Data && in.Data->GetFieldData()->GetNumberOfArrays() > 0)
      {
        whole->GetFieldData()->ShallowCopy(in.Data->GetFieldData());
        break;
      }
    }
    inputs.push_back({ whole, nullptr });
  }
  else
  {
    for (const vtkPointGIPointBuffer::Input& in : im.Inputs)
    {
      inputs.push_back({ in.Data, in.Matrix });
    }
  }
  im.Analysis = vtkPointGISceneAnalysis::Analyse(inputs, key);
  if (pts->IsDistributed())
  {
    // One decision for all ranks: rank 0's (the same cloud everywhere; only the
    // field data may differ between pieces).
    static const char* sources[] = { "field", "crs", "normals", "shape", "default", "setting" };
    vtkPointGISceneAnalysis::Result& a = im.Analysis;
    double packed[24] = { a.Valid ? 1.0 : 0.0, a.Up[0], a.Up[1], a.Up[2], a.Enclosed ? 1.0 : 0.0,
      a.RoofedFraction, a.Outwardness, a.InwardNormals ? 1.0 : 0.0, -1.0 };
    for (int k = 0; k < 6; ++k)
    {
      if (a.UpSource == sources[k])
      {
        packed[8] = k;
      }
      packed[9 + k] = a.Bounds[k];
      packed[15 + k] = a.AxisFractions[k];
    }
    pts->GetController()->Broadcast(packed, 24, 0);
    a.Valid = packed[0] != 0.0;
    std::copy_n(packed + 1, 3, a.Up);
    a.Enclosed = packed[4] != 0.0;
    a.RoofedFraction = packed[5];
    a.Outwardness = packed[6];
    a.InwardNormals = packed[7] != 0.0;
    if (packed[8] >= 0.0)
    {
      a.UpSource = sources[static_cast<int>(packed[8])];
    }
    std::copy_n(packed + 9, 6, a.Bounds);
    std::copy_n(packed + 15, 6, a.AxisFractions);
  }
  im.AnalysisValid = true;
  std::copy_n(key, 3, im.AnalysisUpKey);
  im.AutoKind = Internals::AUTO_NONE; // LIGHT_AUTOMATIC chooses again
  this->LastUpSource = im.Analysis.UpSource;
  this->LastRoofedFraction = im.Analysis.RoofedFraction;
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetLastExposure() const
{
  return this->Impl->Compose->GetLastExposure();
}

//------------------------------------------------------------------------------
void vtkPointGIPass::GetLastUpDirection(double up[3]) const
{
  std::copy_n(this->Impl->Analysis.Up, 3, up);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ComputeLight(vtkRenderer* ren)
{
  vtkPointGIFrameResources* r = this->Impl->Resources;
  vtkPointGIPointBuffer* pts = this->Impl->Points;
  const double* origin = pts->GetOrigin();
  const double* b = pts->GetSplatBounds(); // the light views fit the splats
  this->UpdateSceneAnalysis(); // the up direction, and what LIGHT_AUTOMATIC needs
  this->LastAutomaticLight.clear();
  if (this->LightMode == LIGHT_POINT && (!this->PointLights.empty() || !this->SpotLights.empty()))
  {
    // The added lights alone (no light of the mode's own).
    r->SetLights(this->WithAddedLights({}));
    this->LastSunDirection[0] = this->LastSunDirection[1] = this->LastSunDirection[2] = 0.0;
    r->Frame.Sky = false;
    r->Frame.SkySamples.clear();
    return;
  }
  if (this->LightMode == LIGHT_FOLLOW_ALL)
  {
    // Every switched-on light of the renderer (scene lights, the light kit, the
    // headlight; the ones that move with the camera through their transformed
    // position): a positional light with a cone below 90 degrees is a spot, a
    // wider one a point light, a directional one a sun. vtkLight's intensity
    // (dimensionless) times LightIntensity [W/sr] for spots and point lights, times
    // SunIrradiance [W/m^2] for directional lights; its diffuse colour.
    std::vector<vtkPointGILightRecord> views, faces;
    vtkLightCollection* lights = ren->GetLights();
    lights->InitTraversal();
    while (vtkLight* l = lights->GetNextItem())
    {
      if (!l->GetSwitch() || !(l->GetIntensity() > 0.0))
      {
        continue;
      }
      double lp[3], lf[3], c[3];
      l->GetTransformedPosition(lp);
      l->GetTransformedFocalPoint(lf);
      l->GetDiffuseColor(c);
      bool finite = std::isfinite(l->GetIntensity()) && std::isfinite(l->GetConeAngle());
      for (int i = 0; i < 3; ++i)
      {
        finite = finite && std::isfinite(lp[i]) && std::isfinite(lf[i]) && std::isfinite(c[i]);
      }
      if (!finite)
      {
        continue;
      }
      if (!l->GetPositional())
      {
        const double toward[3] = { lp[0] - lf[0], lp[1] - lf[1], lp[2] - lf[2] };
        views.push_back(vtkPointGILightRecord::MakeSun(
          toward, l->GetIntensity() * this->SunIrradiance, c, b, origin, this->SunAngularDiameter));
      }
      else if (l->GetConeAngle() < 90.0)
      {
        const double cutoff = std::max(0.1, std::min(89.0, l->GetConeAngle()));
        views.push_back(vtkPointGILightRecord::MakeSpot(lp, lf, cutoff,
          std::min(this->LightBeamAngle, cutoff), l->GetIntensity() * this->LightIntensity, c, b, origin));
      }
      else
      {
        vtkPointGILightRecord::MakePointFaces(lp, l->GetIntensity() * this->LightIntensity, c, b, origin, faces);
        views.insert(views.end(), faces.begin(), faces.end());
      }
    }
    if (!views.empty())
    {
      r->SetLights(this->WithAddedLights(views));
      this->LastSunDirection[0] = this->LastSunDirection[1] = this->LastSunDirection[2] = 0.0;
      r->Frame.Sky = false;
      r->Frame.SkySamples.clear();
      return;
    }
  }
  if (this->LightMode == LIGHT_POINT && !this->Impl->WarnedNoPointLight)
  {
    vtkWarningMacro("PointGI: LightMode is point lights but no light was added (AddPointLight, "
                    "AddSpotLight); using the automatic spot.");
    this->Impl->WarnedNoPointLight = true;
  }
  Internals& im = *this->Impl;
  const double* up = im.Analysis.Up;
  if (this->LightMode == LIGHT_AUTOMATIC && im.AutoKind == Internals::AUTO_NONE)
  {
    // Choose once per data (and up) change, with this frame's camera; then fixed in the world.
    vtkCamera* cam = ren->GetActiveCamera();
    double eye[3], focal[3], viewUp[3];
    cam->GetPosition(eye);
    cam->GetFocalPoint(focal);
    cam->GetViewUp(viewUp);
    if (!im.Analysis.Enclosed)
    {
      // Over the camera's shoulder: the ground-plane direction from the focal point to the
      // camera, turned 35 degrees clockwise seen from above (the sun behind the camera's right).
      double back[3] = { eye[0] - focal[0], eye[1] - focal[1], eye[2] - focal[2] };
      double dist = vtkMath::Normalize(back);
      double flat[3];
      const double along = vtkMath::Dot(back, up);
      for (int a = 0; a < 3; ++a)
      {
        flat[a] = back[a] - along * up[a];
      }
      if (!(dist > 0.0) || vtkMath::Norm(flat) < 0.2)
      {
        // Looking (nearly) straight down: light from the top left of the picture.
        double right[3];
        vtkMath::Cross(back, viewUp, right);
        for (int a = 0; a < 3; ++a)
        {
          flat[a] = viewUp[a] + right[a] - vtkMath::Dot(viewUp, up) * up[a] - vtkMath::Dot(right, up) * up[a];
        }
        if (!(vtkMath::Norm(flat) > 0.0))
        {
          double v2[3];
          vtkMath::Perpendiculars(up, flat, v2, 0.0);
        }
      }
      vtkMath::Normalize(flat);
      // Its azimuth in the data's frame (ComputeSunDirection's north and east).
      double north[3], east[3];
      ComputeSunDirection(up, 0.0, 0.0, north);
      ComputeSunDirection(up, 90.0, 0.0, east);
      double az = vtkMath::DegreesFromRadians(std::atan2(vtkMath::Dot(flat, east), vtkMath::Dot(flat, north)));
      az = std::fmod(az + 35.0 + 720.0, 360.0);
      im.AutoSunAzimuth = az;
      im.AutoKind = Internals::AUTO_SUN;
    }
    else if (vtkPointGISceneAnalysis::Inside(im.Analysis, eye) || im.Analysis.InwardNormals)
    {
      im.AutoKind = Internals::AUTO_CEILING_SPOT; // inside, or seen from outside through its walls
    }
    else
    {
      // A spot at the camera, a little above it, aimed at the focal point, covering the view.
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(eye, focal));
      for (int a = 0; a < 3; ++a)
      {
        im.AutoSpotPosition[a] = eye[a] + 0.05 * d * up[a];
        im.AutoSpotFocalPoint[a] = focal[a];
      }
      const double aspect = std::max(1e-3, ren->GetTiledAspectRatio());
      const double halfV = vtkMath::RadiansFromDegrees(0.5 * cam->GetViewAngle());
      const double halfDiag =
        vtkMath::DegreesFromRadians(std::atan(std::tan(halfV) * std::sqrt(1.0 + aspect * aspect)));
      im.AutoSpot[0] = std::max(5.0, std::min(80.0, halfDiag + 5.0));
      im.AutoSpot[1] = std::max(0.0, im.AutoSpot[0] - 10.0);
      im.AutoKind = Internals::AUTO_CAMERA_SPOT;
    }
  }
  if (this->LightMode == LIGHT_SUN)
  {
    this->ComputeSunAndSky(ren, up, this->SunAzimuth, this->SunElevation, true);
    return;
  }
  if (this->LightMode == LIGHT_AUTOMATIC && im.AutoKind == Internals::AUTO_SUN)
  {
    this->LastAutomaticLight = "sun and sky";
    this->ComputeSunAndSky(ren, up, im.AutoSunAzimuth, this->SunElevation, false);
    return;
  }
  this->LastSunDirection[0] = this->LastSunDirection[1] = this->LastSunDirection[2] = 0.0;
  r->Frame.Sky = false; // the sky comes with the sun (LIGHT_SUN)
  r->Frame.SkySamples.clear();
  double pos[3], fp[3], cutoff, beam, intensity;
  double color[3] = { this->LightColor[0], this->LightColor[1], this->LightColor[2] };
  int mode = (this->LightMode == LIGHT_POINT || this->LightMode == LIGHT_FOLLOW_ALL)
    ? static_cast<int>(LIGHT_AUTOMATIC_SPOT)
    : this->LightMode;
  vtkLight* follow = nullptr;
  if (mode == LIGHT_FOLLOW)
  {
    vtkLightCollection* lights = ren->GetLights();
    lights->InitTraversal();
    while (vtkLight* l = lights->GetNextItem())
    {
      if (l->GetSwitch() && l->GetPositional() && l->GetConeAngle() < 90.0)
      {
        follow = l;
        break;
      }
    }
    if (!follow)
    {
      mode = LIGHT_AUTOMATIC_SPOT;
    }
  }
  if (mode == LIGHT_AUTOMATIC)
  {
    // LIGHT_AUTOMATIC in an enclosed scene (the open one returned above with the sun).
    if (im.AutoKind == Internals::AUTO_CAMERA_SPOT)
    {
      this->LastAutomaticLight = "spot at the camera";
    }
    else
    {
      this->LastAutomaticLight = "spot under the ceiling";
    }
  }
  if (mode == LIGHT_FOLLOW)
  {
    follow->GetTransformedPosition(pos);
    follow->GetTransformedFocalPoint(fp);
    cutoff = std::max(0.1, std::min(89.0, follow->GetConeAngle()));
    beam = std::min(this->LightBeamAngle, cutoff);
    intensity = follow->GetIntensity() * this->LightIntensity;
    follow->GetDiffuseColor(color);
  }
  else if (mode == LIGHT_AUTOMATIC && im.AutoKind == Internals::AUTO_CEILING_SPOT)
  {
    // The inside placement whatever the camera (the centre of the bounds as the eye).
    const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    ComputeAutomaticLight(b, up, this->LightIntensity, pos, fp, cutoff, beam, intensity, centre);
  }
  else if (mode == LIGHT_AUTOMATIC)
  {
    std::copy_n(im.AutoSpotPosition, 3, pos);
    std::copy_n(im.AutoSpotFocalPoint, 3, fp);
    cutoff = im.AutoSpot[0];
    beam = im.AutoSpot[1];
    intensity = this->LightIntensity * vtkMath::Distance2BetweenPoints(pos, fp); // E at the aim point
  }
  else if (mode == LIGHT_AUTOMATIC_SPOT)
  {
    double eye[3];
    ren->GetActiveCamera()->GetPosition(eye);
    ComputeAutomaticLight(b, up, this->LightIntensity, pos, fp, cutoff, beam, intensity, eye);
  }
  else
  {
    std::copy(this->LightPosition, this->LightPosition + 3, pos);
    std::copy(this->LightFocalPoint, this->LightFocalPoint + 3, fp);
    cutoff = this->LightCutoffAngle;
    beam = std::min(this->LightBeamAngle, cutoff);
    intensity = this->LightIntensity;
  }
  // A NaN or Inf in the light (position, aim, angles, colour: their setters do
  // not check; or a followed vtkLight) would put NaN into every pixel. Report it
  // once and use the automatic placement, white, until it is fixed.
  bool finiteLight = std::isfinite(cutoff) && std::isfinite(beam) && std::isfinite(intensity);
  for (int i = 0; i < 3; ++i)
  {
    finiteLight = finiteLight && std::isfinite(pos[i]) && std::isfinite(fp[i]) && std::isfinite(color[i]);
  }
  if (!finiteLight)
  {
    if (!this->Impl->WarnedBadLight)
    {
      vtkErrorMacro("PointGI: the spot light has a NaN or Inf position, focal point, angle, "
                    "colour or intensity; using the automatic light (white) until it is fixed.");
      this->Impl->WarnedBadLight = true;
    }
    ComputeAutomaticLight(b, up, this->LightIntensity, pos, fp, cutoff, beam, intensity);
    color[0] = color[1] = color[2] = 1.0;
  }
  else
  {
    this->Impl->WarnedBadLight = false;
  }
  std::copy(pos, pos + 3, this->LastLight);
  std::copy(fp, fp + 3, this->LastLight + 3);
  this->LastLight[6] = cutoff;
  this->LastLight[7] = beam;
  this->LastLight[8] = intensity;

  // The spot's record: its uniforms and its light-G-buffer view (vtkPointGILightRecord).
  r->SetLights(this->WithAddedLights({ vtkPointGILightRecord::MakeSpot(pos, fp, cutoff, beam, intensity, color, b, origin) }));
}

//------------------------------------------------------------------------------
void vtkPointGIPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  this->LastFrameRanGI = false;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());

  // Selection and picking: the actors' own mappers draw everything.
  if (ren->GetSelector() || !win)
  {
    this->RenderDelegate(s, s->GetPropArray(), s->GetPropArrayCount());
    return;
  }

  std::vector<vtkProp*> others;
  std::vector<vtkProp*> overlays;
  const int giProps = this->GatherGIProps(s, others, overlays);
  vtkPointGIPointBuffer* pts = this->Impl->Points;
  bool rebuild = false;
  if (pts->IsDistributed())
  {
    // One agreement per frame: any GI points anywhere, any rank's data changed. A rank
    // without GI props of its own still takes part (its piece may be empty).
    int flags[2] = { giProps > 0 ? 1 : 0, pts->NeedsBuild(this->Impl->Inputs) ? 1 : 0 };
    int any[2] = { 0, 0 };
    pts->GetController()->AllReduce(flags, any, 2, vtkCommunicator::MAX_OP);
    if (!any[0])
    {
      this->RenderDelegate(s, s->GetPropArray(), s->GetPropArrayCount());
      return;
    }
    rebuild = any[1] != 0;
  }
  else if (giProps == 0)
  {
    this->RenderDelegate(s, s->GetPropArray(), s->GetPropArrayCount());
    return;
  }

  // Capabilities: SSBOs (OpenGL 4.3) for vertex pulling.
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 43 || this->SimulateMissingCapability)
  {
    if (!this->Impl->WarnedUnsupported)
    {
      vtkErrorMacro("PointGI needs OpenGL 4.3 (shader storage buffers); this context has "
        << major << "." << minor
        << (this->SimulateMissingCapability ? " (SimulateMissingCapability: treated as lacking it)"
                                            : "")
        << ". Falling back to plain point rendering.");
      this->Impl->WarnedUnsupported = true;
    }
    this->RenderDelegate(s, s->GetPropArray(), s->GetPropArrayCount());
    return;
  }

  this->RenderDelegate(s, others.data(), static_cast<int>(others.size()));
  this->LimitInputsToGPU();

  vtkPointGIFrameResources* r = this->Impl->Resources;
  if (this->Impl->Context && this->Impl->Context != win)
  {
    this->ReleaseGraphicsResources(this->Impl->Context);
  }
  this->Impl->Context = win;
  r->Context = win;

  // Distributed, the agreement above already compared the inputs: rebuild only on its word.
  const bool built =
    pts->IsDistributed() ? (rebuild && pts->Update(this->Impl->Inputs, true)) : pts->Update(this->Impl->Inputs);
  this->Impl->LastFrameBuilt = built;
  if (built)
  {
    this->Impl->AnalysisValid = false; // the up direction and the automatic light are found again
    if (pts->IsDistributed())
    {
      this->Impl->DistributedCRS = this->GatherDataCRS();
    }
    if (pts->GetNumberOfDroppedPoints() > 0)
    {
      vtkWarningMacro("PointGI: dropped " << pts->GetNumberOfDroppedPoints()
                                          << " point(s) with NaN or Inf coordinates.");
    }
    if (pts->GetNumberOfPoints() > 0 && pts->GetNumberOfPointsWithoutNormals() > 0)
    {
      vtkWarningMacro("PointGI: " << pts->GetNumberOfPointsWithoutNormals() << " of "
        << pts->GetNumberOfPoints()
        << " point(s) have no usable normal (no 'Normals' array, or zero/NaN vectors); they are "
           "drawn as disks facing the viewer and lit as such. Estimate normals first (for "
           "example with vtkPCANormalEstimation).");
    }
  }
  int size[2], origin[2];
  if (auto fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
  {
    fbo->GetLastSize(size);
    origin[0] = origin[1] = 0;
  }
  else
  {
    ren->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  }
  if (pts->GetNumberOfPoints() > 0 && size[0] > 0 && size[1] > 0)
  {
    if (this->ClipSplatsAtEdges)
    {
      // Two-sided clouds may have normals of mixed orientation: edges are then
      // found with the normals compared up to their sign.
      pts->SetClipIgnoresNormalSign(this->TwoSided);
      // Once per data change (and per TwoSided change); large clouds in the background.
      const vtkIdType refine = this->RefinePoints;
      pts->UpdateClipPlanes(refine > 0 && pts->GetNumberOfPoints() > refine);
    }
    pts->Upload(win);
    r->ViewportOrigin[0] = origin[0];
    r->ViewportOrigin[1] = origin[1];
    r->ViewportSize[0] = size[0];
    r->ViewportSize[1] = size[1];
    r->Frame.Exposure = this->Exposure;
    r->Frame.ToneMapping = this->ToneMapping;
    r->Frame.ShadowMapResolution = this->ShadowMapResolution;
    r->Frame.ShadowBias = this->ShadowBias;
    r->Frame.Shadows = this->Shadows;
    r->Frame.TwoSided = this->TwoSided;
    r->Frame.Bounces = this->Bounces;
    r->Frame.NumberOfVPLs = this->NumberOfVPLs;
    r->Frame.ISMResolution = this->GetEffectiveISMResolution();
    r->Frame.Interleave = this->Interleave;
    r->Frame.PullPushIterations = this->PullPushIterations;
    r->Frame.ISMBias = this->ISMBias;
    r->Frame.GeometryClamp = this->GeometryClamp;
    r->Frame.Filter = this->Filter && !vtkPointGIFaultActive("filter"); // planted fault: off
    r->Frame.Direct = this->DirectLighting;
    r->Frame.IndirectVisibility = this->IndirectVisibility;
    r->Frame.DiffuseOnly = pts->GetMaximumSpecular() <= 0.0 && !this->ForceSpecularPath;
    r->Frame.PointSprites = this->PointSpriteSplats;
    r->Frame.ClipSplats = this->ClipSplatsAtEdges;
    const vtkIdType budget = this->LightSidePointBudget;
    r->Frame.LightSideStride = (budget > 0 && pts->GetNumberOfPoints() > budget)
      ? static_cast<int>((pts->GetNumberOfPoints() + budget - 1) / budget)
      : 1;
    // The light G-buffer resolves at most its texels: past two points per
    // shadow-map texel it draws a subset (vtkPointGILightGBufferPass).
    const double texels = static_cast<double>(this->ShadowMapResolution) * this->ShadowMapResolution;
    r->Frame.LightGBufferStride = budget > 0
      ? std::max(1, static_cast<int>(std::ceil(static_cast<double>(pts->GetNumberOfPoints()) / (2.0 * texels))))
      : 1;
    // Each sky direction's depth map likewise: at most two points per texel of its map.
    const double skyTexels = static_cast<double>(this->SkyMapResolution) * this->SkyMapResolution;
    r->Frame.SkyMapStride = budget > 0
      ? std::max(r->Frame.LightGBufferStride,
          static_cast<int>(std::ceil(static_cast<double>(pts->GetNumberOfPoints()) / (2.0 * skyTexels))))
      : 1;
    r->Frame.MeanSpacing = pts->GetLastMeanSpacing() > 0.0 ? pts->GetLastMeanSpacing()
                                                           : pts->GetMaximumRadius() / 1.3;
    {
      // A degenerate cloud, all of it within a few splats (every point at one place): each
      // splat fills the light views, so a few of them draw the same maps.
      const double* sb = pts->GetSplatBounds();
      const double extent = std::max({ sb[1] - sb[0], sb[3] - sb[2], sb[5] - sb[4] });
      if (pts->GetNumberOfPoints() > 16 && extent <= 4.0 * pts->GetMaximumRadius())
      {
        const int few = static_cast<int>((pts->GetNumberOfPoints() + 15) / 16);
        r->Frame.LightGBufferStride = std::max(r->Frame.LightGBufferStride, few);
      }
    }
    // Hierarchical warping needs a power-of-two light G-buffer.
    if (this->Bounces > 0)
    {
      int res = 64;
      while (res * 2 <= this->ShadowMapResolution)
      {
        res *= 2;
      }
      r->Frame.ShadowMapResolution = res;
    }
    // Interactive renders (the camera moving): a stratified subset of the points in the
    // camera G-buffer (InteractiveMode, InteractivePointBudget).
    this->LastFrameInteractive = this->InteractiveMode == INTERACTIVE_ALWAYS ||
      (this->InteractiveMode == INTERACTIVE_AUTOMATIC && win->GetDesiredUpdateRate() >= 1.0);
    const vtkIdType ownPoints = pts->GetLocalCount() >= 0 ? pts->GetLocalCount() : pts->GetNumberOfPoints();
    const vtkIdType ibudget = this->InteractivePointBudget;
    r->Frame.CameraStride = (this->LastFrameInteractive && ibudget > 0 && ownPoints > ibudget)
      ? static_cast<int>((ownPoints + ibudget - 1) / ibudget)
      : 1;
    r->CollectTimings = this->CollectTimings;
    this->ComputeView(ren);
    // A COPC cloud's interactive frames: the level of detail of the view (vtkPointGILevelOfDetail).
    r->Frame.CameraLOD = 0;
    this->LastCameraLODPoints = this->LastCameraLODVisible = 0;
    this->LastCameraLODPixelSpacing = 0.0;
    if (!this->LastFrameInteractive)
    {
      // A still frame ends the interaction: its work arrays go (kept only while it lasts).
      this->Impl->CameraLODSelection = vtkPointGILevelOfDetail::Selection();
    }
    if (this->LastFrameInteractive && pts->GetLevels() && ibudget > 0)
    {
      vtkPointGILevelOfDetail::Options o;
      o.Budget = ibudget;
      o.ViewportHeight = r->ViewportSize[1];
      o.Spacing = r->Frame.MeanSpacing;
      vtkPointGILevelOfDetail::Selection& sel = this->Impl->CameraLODSelection; // kept: no per-frame allocation
      const uint32_t* own = pts->GetOwnPointList();
      if (vtkPointGILevelOfDetail::Select(pts->GetHostArray(0), pts->GetLevels(), own,
            own ? pts->GetLocalCount() : pts->GetNumberOfPoints(), r->Camera, o, sel) &&
        !sel.List.empty())
      {
        r->SetCameraLOD(sel.List);
        r->Frame.CameraLOD = static_cast<vtkIdType>(sel.List.size());
        r->Frame.CameraStride = 1;
        this->LastCameraLODPoints = r->Frame.CameraLOD;
        this->LastCameraLODVisible = sel.Visible;
        this->LastCameraLODPixelSpacing = sel.PixelSpacing;
      }
    }
    this->ComputeLight(ren);

    this->RenderStages(s);
    if (this->CollectTimings)
    {
      r->GatherTimings();
    }
    this->Impl->HaveHDR = true;
    this->LastFrameRanGI = true;
    this->NumberOfRenderedProps += 1;
  }

  if (!overlays.empty())
  {
    vtkOpenGLState* ostate = win->GetState();
    vtkOpenGLState::ScopedglViewport vsaver(ostate);
    vtkOpenGLState::ScopedglScissor ssaver(ostate);
    ostate->vtkglViewport(origin[0], origin[1], size[0], size[1]);
    ostate->vtkglScissor(origin[0], origin[1], size[0], size[1]);
    // 2D props prepare their geometry (e.g. text textures) in the opaque step.
    for (vtkProp* p : overlays)
    {
      if (p->GetVisibility())
      {
        p->RenderOpaqueGeometry(ren);
      }
    }
    for (vtkProp* p : overlays)
    {
      if (p->GetVisibility())
      {
        this->NumberOfRenderedProps += p->RenderOverlay(ren);
      }
    }
  }
}

//------------------------------------------------------------------------------
namespace
{
// Sum of the newest-order luminance flux of a VPL set (target 5, alpha).
double NewestFlux(vtkPointGIFrameResources* r)
{
  vtkPointGIFrameResources::Target& v = r->VPLs;
  if (static_cast<int>(v.Textures.size()) != vtkPointGIFrameResources::NumberOfVPLTextures)
  {
    return 0.0;
  }
  std::vector<float> texels(static_cast<size_t>(v.Size[0]) * v.Size[1] * 4, 0.0f);
  v.Textures[5]->Bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
  double sum = 0.0;
  for (size_t i = 3; i < texels.size(); i += 4)
  {
    if (std::isfinite(texels[i]))
    {
      sum += texels[i];
    }
  }
  return sum;
}
}

//------------------------------------------------------------------------------
void vtkPointGIPass::BuildFrameGraph()
{
  // The frame, as nodes in frame order. Each node runs stages; what a node reads,
  // writes and depends on is what its stages declare (vtkPointGIStagePass::Declare)
  // plus the node's policy below; vtkPointGIFrameGraph keeps a node's outputs while
  // that is unchanged. Adding a stage: its class, its Declare, one entry here.
  Internals& im = *this->Impl;
  vtkPointGIFrameResources* r = im.Resources;
  using Graph = vtkPointGIFrameGraph;
  std::vector<Graph::Node> nodes;

  // Each point's sky irradiance, in batches of directions for large clouds (RefinePoints).
  Graph::Node sky;
  sky.Name = "sky";
  sky.Stages = { im.Sky };
  sky.Always = true;
  auto skyPending = [this, &im](const Graph::Run& run) {
    return run.Unchanged && im.SkyBatch < im.SkyBatches && !this->LastFrameInteractive;
  };
  sky.Plan = [skyPending](const Graph::Run& run) {
    return (!run.Unchanged || skyPending(run)) ? Graph::Result::Changed : Graph::Result::Kept;
  };
  sky.Execute = [this, &im, r, skyPending](const Graph::Run& run) {
    // Progressive still frame s > 0 of a sky taken in one batch: its own directions
    // (vtkPointGISkyModel::MakeSamples), into the scratch buffer; frame 0's sky stays the
    // node's output (Skipped) for the frames after the mean. Large clouds, whose sky comes
    // in batches, keep frame 0's directions.
    // PGI_FAULT_SKY_RESAMPLE: a planted fault (vtkPointGIFaults.h): every frame frame 0's.
    const int s = r->GetFrame().SampleIndex;
    const bool resample = s > 0 && run.Unchanged && r->GetFrame().Sky && im.SkyPlan.size() == 1 &&
      im.SkyBatch >= im.SkyBatches && !vtkPointGIFaultActive("sky-resample");
    r->SelectSkyScratch(resample);
    if (resample)
    {
      const Internals::SkyArguments& a = im.SkyArgs;
      std::vector<vtkPointGISkyModel::Sample> own =
        vtkPointGISkyModel::MakeSamples(a.Model, a.Up, a.Toward, a.Count, a.DHI, s);
      r->Frame.SkySamples.swap(own);
      im.Sky->SetBatch(0, 0);
      im.Sky->Render(im.State);
      r->Frame.SkySamples.swap(own);
      return Graph::Result::Skipped;
    }
    const bool refine = skyPending(run);
    if (run.Unchanged && !refine)
    {
      return Graph::Result::Kept;
    }
    const bool on = r->GetFrame().Sky;
    if (!run.Unchanged)
    {
      const vtkIdType n = im.Points->GetNumberOfPoints();
      const int k = static_cast<int>(r->GetFrame().SkySamples.size());
      im.SkyPlan = on ? vtkPointGISkyPass::PlanBatches(n, this->RefinePoints, k) : std::vector<int>{ k };
      im.SkyBatches = static_cast<int>(im.SkyPlan.size());
      im.SkyBatch = 0;
      im.SkyTaken = 0;
    }
    const int take = im.SkyBatch < im.SkyBatches ? im.SkyPlan[static_cast<size_t>(im.SkyBatch)] : 0;
    if (on)
    {
      im.Sky->SetBatch(im.SkyTaken, im.SkyTaken + take);
      im.Sky->Render(im.State);
    }
    im.SkyTaken += take;
    ++im.SkyBatch;
    im.SkyValid = true;
    return Graph::Result::Changed;
  };
  nodes.push_back(sky);

  // The camera G-buffer (CacheCameraGBuffer).
  Graph::Node camera;
  camera.Name = "camera-gbuffer";
  camera.Stages = { im.CameraGBuffer };
  camera.Setup = [this, r](Graph::Builder& b) {
    b.Retain(this->CacheCameraGBuffer, r->CameraGBuffer.FBO != nullptr);
  };
  camera.Execute = [&im](const Graph::Run&) {
    im.CameraGBuffer->Render(im.State);
    return Graph::Result::Done;
  };
  nodes.push_back(camera);

  // Each light view's G-buffer and shadow map: changing one light redraws only its views.
  Graph::Node light;
  light.Name = "light-gbuffer";
  light.Stages = { im.LightGBuffer };
  light.Instances = [r]() { return r->GetNumberOfLights(); };
  light.Setup = [this, r](Graph::Builder& b) {
    b.Retain(this->CacheLightStages, r->HasLightGBuffer(b.GetInstance()));
  };
  light.Execute = [&im, r](const Graph::Run& run) {
    r->SelectLight(run.Instance);
    im.LightGBuffer->Render(im.State);
    r->SelectLight(0);
    return Graph::Result::Done;
  };
  nodes.push_back(light);

  // The light side: the first VPL set, then per bounce its ISMs, pull-push and the next
  // set. Its outputs, every shading set with its ISM atlas, are kept while they fit
  // CacheBudget; otherwise (and for progressive frames s > 0, whose sets are their own)
  // each set is shaded as it is made.
  Graph::Node side;
  side.Name = "light-side";
  side.Stages = { im.VPLSeeding, im.ISM, im.PullPush, im.Redistribution };
  side.Setup = [this, &im, r](Graph::Builder& b) {
    // Each light view's (and the sky's) range of slots can be remade alone (RunLightSide).
    b.Partial("light-gbuffer/");
    b.Partial("sky-irradiance");
    const vtkPointGIFrameResources::Settings& f = r->GetFrame();
    const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(f.NumberOfVPLs))));
    const double atlasBytes = 4.0 * std::pow(static_cast<double>(tiles) * f.ISMResolution, 2.0);
    const int shadings = this->PreviousVPLOnly ? this->Bounces : std::min(this->Bounces, 2);
    b.Retain(this->CacheLightStages && shadings * atlasBytes <= CacheBudget);
    b.Transient(f.SampleIndex > 0);
    im.LightSideStreams = !(this->CacheLightStages && shadings * atlasBytes <= CacheBudget) ||
      f.SampleIndex > 0;
    b.Write("vpl-sets", { static_cast<double>(f.Bounces), static_cast<double>(f.NumberOfVPLs) });
    b.Write("ism-atlases", { static_cast<double>(tiles), static_cast<double>(f.ISMResolution) });
  };
  side.Execute = [this](const Graph::Run& run) {
    this->RunLightSide(run.Shared);
    return Graph::Result::Done;
  };
  nodes.push_back(side);

  // Whether each point's cached indirect light (CacheIndirectLight) still holds for this
  // light side: kept (mode 2: read it), or cleared and filled again (mode 1).
  Graph::Node cache;
  cache.Name = "indirect-cache-validity";
  cache.Always = true;
  cache.Setup = [r](Graph::Builder& b) {
    b.Read("vpl-sets");
    b.Read("ism-atlases");
    b.Read("points");
    b.Settings(PGI_INDIRECT);
    b.Key(r->GetIndirectCacheScale()); // what the cached values are scaled by
    b.Write("indirect-cache", { static_cast<double>(r->Points ? r->Points->GetNumberOfPoints() : 0) });
  };
  cache.Execute = [this, &im, r](const Graph::Run& run) {
    const int sample = r->GetFrame().SampleIndex;
    r->Frame.IndirectCacheMode = 0;
    const bool enabled = sample == 0 && this->CacheIndirectLight && this->Bounces > 0 &&
      r->GetFrame().DiffuseOnly && r->CameraGBuffer.IdsValid;
    if (!enabled)
    {
      // Progressive frames s > 0 shade every pixel and leave frame 0's cache as it is.
      return sample == 0 ? Graph::Result::Forgotten : Graph::Result::Skipped;
    }
    r->EnsureIndirectCache(im.Points->GetNumberOfPoints());
    if (run.Unchanged)
    {
      r->Frame.IndirectCacheMode = 2;
      return Graph::Result::Kept;
    }
    r->ClearIndirectCache();
    r->Frame.IndirectCacheMode = 1;
    return Graph::Result::Refined;
  };
  nodes.push_back(cache);

  // The radiance: indirect shading from every kept (or just shaded) set, direct light,
  // the merge-filter, and the per-point indirect cache's spread and display.
  Graph::Node shading;
  shading.Name = "shading";
  shading.Stages = { im.IndirectCache, im.IndirectShading, im.DirectLighting, im.Filter };
  shading.Execute = [this, &im, r](const Graph::Run&) {
    if (this->Bounces > 0)
    {
      im.Filter->BeginFrame(); // several ranks: the nearest depth over them, first
    }
    if (r->GetFrame().IndirectCacheMode == 2)
    {
      im.IndirectCache->Render(im.State); // the blocks whose points have no cached light
    }
    if (this->Bounces > 0 && !im.LightSideStreamed)
    {
      for (size_t t = 0; t < r->CachedVPLs.size(); ++t)
      {
        this->ShadeSet(static_cast<int>(t), t > 0);
      }
    }
    im.DirectLighting->Render(im.State);
    if (this->Bounces > 0)
    {
      im.Filter->Render(im.State);
      if (r->GetFrame().IndirectCacheMode > 0)
      {
        im.IndirectCache->Spread();
        im.IndirectCache->Display();
      }
    }
    return Graph::Result::Done;
  };
  nodes.push_back(shading);

  // The progressive mean (ProgressiveFrames).
  Graph::Node accumulate;
  accumulate.Name = "accumulate";
  accumulate.Stages = { im.Accumulate };
  accumulate.Always = true;
  accumulate.Execute = [&im, r](const Graph::Run&) {
    if (!im.Progressive)
    {
      return Graph::Result::Kept;
    }
    // Frame s + 1 of the mean; frame 0 shows its own radiance (the single frame's image).
    im.Accumulate->SetFrame(im.Sample + 1);
    im.Accumulate->Render(im.State);
    r->ComposeAccumulated = im.Sample > 0;
    return Graph::Result::Changed;
  };
  nodes.push_back(accumulate);

  Graph::Node compose;
  compose.Name = "compose";
  compose.Stages = { im.Compose };
  compose.Always = true;
  compose.Execute = [&im](const Graph::Run&) {
    im.Compose->Render(im.State);
    return Graph::Result::Changed;
  };
  nodes.push_back(compose);

  im.Graph->SetSettingsSource(
    [this](std::vector<double>& key, unsigned groups) { this->AppendSettings(key, groups); });
  im.Graph->SetNodes(nodes);
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ShadeSet(int set, bool accumulate)
{
  // One VPL set's indirect light (vtkPointGIIndirectShadingPass): kept set `set` and its
  // atlas, or (set < 0) the set and atlas the light side just made.
  Internals& im = *this->Impl;
  vtkPointGIFrameResources* r = im.Resources;
  r->ShadingVPLs = set >= 0 ? &r->CachedVPLs[static_cast<size_t>(set)] : nullptr;
  r->ShadingISMOverride = set >= 0 ? &r->CachedISMs[static_cast<size_t>(set)] : nullptr;
  im.IndirectShading->SetAccumulate(accumulate);
  im.IndirectShading->Render(im.State);
  r->ShadingVPLs = nullptr;
  r->ShadingISMOverride = nullptr;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::RunLightSide(std::uint64_t shared)
{
  Internals& im = *this->Impl;
  vtkPointGIFrameResources* r = im.Resources;
  const vtkRenderState* s = im.State;
  this->LastBouncesRun = 0;
  this->LastBounceFlux.clear();
  // Kept: each shading set and its ISM atlas is copied into the kept slots (the node's
  // outputs), shaded by the shading node. Streamed: shaded here, as it is made.
  const bool stream = im.LightSideStreams;
  const bool transient = r->GetFrame().SampleIndex > 0;
  im.LightSideStreamed = stream && this->Bounces > 0;
  // Several light views (point lights): the previous-VPL-only chain, whose VPLs pass on
  // only their previous VPL's light (full transport's direct term knows one view).
  const bool chain = this->PreviousVPLOnly || r->GetNumberOfLights() > 1;
  // PartialLightUpdates: in the chain slot j's sets depend only on slot j's first VPL,
  // so the ranges of the light views (and of the sky) that did not change keep their
  // slots of every kept set and ISM atlas.
  // Several light views only: one view and the sky gain little (the view calibrates
  // every range past the first set), and their split then follows each frame's fluxes
  // exactly (the sky's batches of RefinePoints converge to the one-frame image).
  const bool several = chain && r->GetNumberOfLights() > 1;
  const bool canPartial = several && !stream && !transient && this->PartialLightUpdates &&
    this->CacheLightStages && this->Bounces > 0;
  std::vector<vtkPointGIFrameResources::SlotRange> ranges;
  std::vector<std::uint64_t> keys;
  std::vector<char> dirty;
  bool partial = false;
  bool view0Dirty = true;
  // Whether the area calibration (from light view 0; rounded, so a small move of that
  // light keeps it) differs from the kept sets': then every range from the second set on.
  bool recalibrated = true;
  const size_t keptSets = r->CachedVPLs.size();
  if (this->Bounces > 0)
  {
    // The split is sticky while the chain's sets are kept (with or without partial
    // updates: a full recompute then gives what a partial update gives).
    // (Progressive frames s > 0 keep frame 0's split.)
    im.VPLSeeding->PlanRanges(several && !stream && this->CacheLightStages);
    ranges = r->SlotRanges;
    const int views = static_cast<int>(ranges.size()) - 1;
    for (int v = 0; v <= views; ++v)
    {
      const std::uint64_t content = v < views
        ? im.Graph->GetContentKey("light-gbuffer/" + std::to_string(v))
        : (r->GetFrame().Sky ? im.Graph->GetContentKey("sky-irradiance") : 0);
      const int where[2] = { ranges[v].First, ranges[v].Count };
      keys.push_back(vtkPointGIFrameGraph::Hash(content, where, sizeof(where)));
    }
    const Internals::KeptSlots& kept = im.Kept;
    partial = canPartial && kept.Valid && kept.Shared == shared && kept.Keys.size() == keys.size() &&
      keptSets > 0 && r->CachedISMs.size() == keptSets;
    dirty.assign(keys.size(), 1);
    if (partial)
    {
      // PGI_FAULT_PARTIAL_STALE: a planted fault (vtkPointGIFaults.h) remakes no range.
      const bool stale = vtkPointGIFaultActive("partial-stale");
      bool any = false;
      bool all = true;
      for (size_t v = 0; v < keys.size(); ++v)
      {
        dirty[v] = keys[v] != kept.Keys[v] && !stale ? 1 : 0;
        any = any || (dirty[v] && ranges[v].Count > 0);
        all = all && (dirty[v] || ranges[v].Count == 0);
      }
      view0Dirty = dirty[0] != 0;
      // Every range changed: the whole set, without the partial update's copies.
      partial = !(all && any);
      if (!partial)
      {
        dirty.assign(keys.size(), 1);
        view0Dirty = true;
      }
    }
  }
  // The ranges a stage makes anew: those dirty (every range from the second set on when
  // the calibration from light view 0 changed), neighbours merged (a point light's six).
  auto dirtyRanges = [&](int set) {
    std::vector<vtkPointGIFrameResources::SlotRange> out;
    for (size_t v = 0; v < ranges.size(); ++v)
    {
      if ((dirty[v] || (set > 1 && recalibrated)) && ranges[v].Count > 0)
      {
        if (!out.empty() && out.back().First + out.back().Count == ranges[v].First)
        {
          out.back().Count += ranges[v].Count;
        }
        else
        {
          out.push_back(ranges[v]);
        }
      }
    }
    return out;
  };
  // Set `set` (1-based) in part: only where its kept set exists and not everything changed.
  auto beginPartial = [&](int set, vtkPointGIFrameResources::Target* vpls,
                        vtkPointGIFrameResources::Target* ism) {
    vtkPointGIFrameResources::PartialUpdate& u = r->Partial;
    u = vtkPointGIFrameResources::PartialUpdate();
    if (!partial || static_cast<size_t>(set) > keptSets || (set > 1 && recalibrated))
    {
      return false;
    }
    u.Active = true;
    u.Ranges = dirtyRanges(set);
    u.BaseVPLs = vpls;
    u.BaseISM = ism;
    for (size_t v = 0; v + 1 < ranges.size(); ++v)
    {
      u.Views.push_back(dirty[v] != 0);
    }
    u.Sky = dirty.back() != 0;
    return true;
  };
  auto endPartial = [r]() { r->Partial = vtkPointGIFrameResources::PartialUpdate(); };
  size_t slot = 0;
  auto emit = [&](bool accumulate, bool unchanged) {
    if (stream)
    {
      this->ShadeSet(-1, accumulate);
      return;
    }
    if (r->CachedVPLs.size() <= slot)
    {
      r->CachedVPLs.resize(slot + 1);
      r->CachedISMs.resize(slot + 1);
    }
    if (!unchanged)
    {
      r->CopyTarget(r->VPLs, r->CachedVPLs[slot], GL_RGBA32F);
      r->CopyTexture(r->GetShadingISM(), r->CachedISMs[slot].Atlas, GL_R32F);
      r->CachedISMs[slot].Layout = r->ISMLayout; // the atlas's own descriptor
    }
    ++slot;
  };
  if (this->Bounces > 0)
  {
    // Bounce k: ISMs of set k, shading with set k (every set for the previous-
    // VPL-only chain; the first and the last for full transport, see
    // Shaders/pointgi_redistribute.glsl), then set k + 1 from set k.
    // The first set: seeded in part from the kept first set.
    const bool seededInPart = beginPartial(1, keptSets > 0 ? &r->CachedVPLs[0] : nullptr, nullptr);
    im.VPLSeeding->Render(s);
    endPartial();
    this->LastBounceFlux.push_back(NewestFlux(r));
    // The area calibration compares the light's own flux (the sky's VPLs left out).
    // With several light views: the first view's own flux (the redistribution's direct
    // term and its area calibration use view 0; see PreviousVPLOnly).
    im.Redistribution->SetCalibrationStep(several ? 1.0 / 128.0 : 0.0);
    im.Redistribution->BeginFrame(r->GetNumberOfLights() > 1 && !r->SeededLightFlux.empty()
        ? r->SeededLightFlux.front()
        : std::max(0.0, this->LastBounceFlux.front() - r->SkyEmitters.SeededFlux));
    if (partial && !view0Dirty)
    {
      im.Redistribution->SetAreaCalibration(im.Kept.Calibration); // light view 0 stands
      recalibrated = false;
    }
    int k = 1;
    bool shadedLast = false;
    bool setInPart = seededInPart;
    for (;;)
    {
      // Set k's ISMs: in part (from its kept atlas) where set k was made in part.
      const bool ismInPart = setInPart &&
        beginPartial(k, nullptr, &r->CachedISMs[static_cast<size_t>(k - 1)].Atlas);
      const bool unchanged = ismInPart && r->Partial.Ranges.empty();
      {
        // Per set, the slots whose VPLs and ISM tiles are made anew, and those kept.
        int made = r->GetFrame().NumberOfVPLs;
        if (ismInPart)
        {
          made = 0;
          for (const auto& range : r->Partial.Ranges)
          {
            made += range.Count;
          }
        }
        r->StageRuns["light-side-slots"] += made;
        r->StageRuns["light-side-slots-kept"] += r->GetFrame().NumberOfVPLs - made;
      }
      im.ISM->Render(s);
      endPartial();
      im.PullPush->Render(s);
      shadedLast = chain || k == 1;
      if (shadedLast)
      {
        emit(k > 1, unchanged);
      }
      // PGI_FAULT_BOUNCE: a planted fault (vtkPointGIFaults.h) drops the last bounce.
      if (k >= this->Bounces - (this->Bounces > 1 && vtkPointGIFaultActive("bounce") ? 1 : 0))
      {
        break;
      }
      im.Redistribution->SetBounce(k);
      im.Redistribution->SetCarryDirect(!chain);
      if (k == 1 && ismInPart && view0Dirty)
      {
        // Light view 0 changed: its calibration, measured now, decides whether the other
        // ranges keep their later sets.
        recalibrated = im.Redistribution->MeasureAreaCalibration(s) != im.Kept.Calibration;
      }
      // Set k + 1: in part (from its kept set) where set k was.
      setInPart = ismInPart &&
        beginPartial(k + 1, static_cast<size_t>(k) < keptSets ? &r->CachedVPLs[static_cast<size_t>(k)] : nullptr,
          nullptr);
      im.Redistribution->Render(s);
      endPartial();
      std::swap(r->VPLs, r->NextVPLs);
      const double flux = NewestFlux(r);
      const double first = this->LastBounceFlux.front();
      if (!(flux > 0.0) || !(first > 0.0) || flux < this->BounceThreshold * first)
      {
        std::swap(r->VPLs, r->NextVPLs); // the set that would add too little is dropped
        break;
      }
      this->LastBounceFlux.push_back(flux);
      ++k;
    }
    if (!shadedLast)
    {
      emit(true, false);
    }
    this->LastBouncesRun = k;
  }
  // Drop kept sets beyond this frame's (fewer bounces than before, or none kept); a
  // progressive frame s > 0 leaves frame 0's sets as they are.
  if (!transient)
  {
    for (size_t t = slot; t < r->CachedVPLs.size(); ++t)
    {
      r->ReleaseTarget(r->CachedVPLs[t], r->Context);
      r->ReleaseTarget(r->CachedISMs[t].Atlas, r->Context);
    }
    r->CachedVPLs.resize(slot);
    r->CachedISMs.resize(slot);
    // What the kept sets are made of, per range (for the next partial update).
    im.Kept.Valid = canPartial && slot > 0;
    im.Kept.Shared = shared;
    im.Kept.Ranges = ranges;
    im.Kept.Keys = keys;
    im.Kept.Calibration = im.Redistribution->GetAreaCalibration();
  }
}

//------------------------------------------------------------------------------
void vtkPointGIPass::RenderStages(const vtkRenderState* s)
{
  Internals& im = *this->Impl;
  vtkPointGIFrameResources* r = im.Resources;
  const double* origin = im.Points->GetOrigin();
  im.State = s;
  // Set by this frame's merge-filter where it composites across the ranks.
  r->CompositedPosition = r->CompositedNormal = r->CompositedDepth = nullptr;
  if (!im.GraphBuilt)
  {
    this->BuildFrameGraph();
    im.GraphBuilt = true;
  }

  // What the graph's nodes read from outside it: the points, the view, each light view.
  vtkPointGIFrameGraph* graph = im.Graph;
  graph->BeginFrame();
  {
    std::vector<double> points = { static_cast<double>(im.Points->GetNumberOfBuilds()),
      static_cast<double>(im.Points->GetNumberOfPoints()), im.Points->HasClipPlanes() ? 1.0 : 0.0 };
    points.insert(points.end(), origin, origin + 3);
    graph->Import("points", points);
    std::vector<double> view = { static_cast<double>(r->ViewportSize[0]),
      static_cast<double>(r->ViewportSize[1]), static_cast<double>(r->Camera.Orthographic),
      r->Camera.Near };
    view.insert(view.end(), r->Camera.WorldToClip, r->Camera.WorldToClip + 16);
    view.insert(view.end(), r->Camera.Eye, r->Camera.Eye + 3);
    view.insert(view.end(), r->Camera.ViewDirection, r->Camera.ViewDirection + 3);
    graph->Import("view", view);
    for (int k = 0; k < r->GetNumberOfLights(); ++k)
    {
      std::vector<double> key;
      r->GetLight(k).AppendKey(key); // the view's type, matrices and intensity
      graph->Import("light/" + std::to_string(k), key);
    }
  }

  // Progressive still frames (ProgressiveFrames): the frame's sample s, the number of
  // still frames of this image (the radiance's stand key: all it depends on but the
  // sample) before it.
  int sample = 0;
  im.Progressive = this->ProgressiveFrames > 1 && !this->LastFrameInteractive;
  if (im.Progressive)
  {
    const std::uint64_t stand = graph->PlanStandKey("radiance");
    bool restart = r->AccumulatedFrames <= 0 || stand != im.AccumulationStand;
    if (im.Points->IsDistributed())
    {
      // The ranks add their frames together (vtkPointGIAccumulatePass composites each one
      // across them): they restart together, e.g. when one rank's background clip planes
      // arrive, so that none finishes its mean, and leaves the compositing, before another.
      int mine = restart ? 1 : 0, any = 0;
      im.Points->GetController()->AllReduce(&mine, &any, 1, vtkCommunicator::MAX_OP);
      restart = any != 0;
    }
    if (restart)
    {
      r->AccumulatedFrames = 0;
      im.AccumulationStand = stand;
    }
    if (r->AccumulatedFrames >= this->ProgressiveFrames)
    {
      // The mean is complete: it is composed as it is.
      this->LastFrameReusedCamera = this->LastFrameReusedLight = this->LastFrameReusedRadiance = true;
      r->ComposeAccumulated = true;
      im.Compose->Render(s);
      return;
    }
    sample = r->AccumulatedFrames;
  }
  else
  {
    r->AccumulatedFrames = 0;
    im.AccumulationStand = 0;
  }
  im.Sample = sample;
  r->ComposeAccumulated = false;
  // PGI_FAULT_PROGRESSIVE_SAMPLE: a planted fault (vtkPointGIFaults.h): every frame frame 0's sample.
  r->Frame.SampleIndex = vtkPointGIFaultActive("progressive-sample") ? 0 : sample;
  r->Frame.Jitter[0] = r->Frame.Jitter[1] = 0.0;
  // On several ranks the accumulation composites each frame across them first (a jittered
  // edge pixel's nearest rank changes from frame to frame; vtkPointGIAccumulatePass).
  im.Accumulate->SetController(im.Points->IsDistributed() ? this->GetController() : nullptr);
  if (sample > 0)
  {
    // A sub-pixel offset of the camera, Halton (2, 3) in [-1/2, 1/2) pixels (the view
    // import above is the unjittered one; the stages declare the sample).
    const glm::vec2 h = r->Frame.SampleIndex > 0 ? pointgi::pgiHalton2D(r->Frame.SampleIndex)
                                                 : glm::vec2(0.5f, 0.5f); // Shaders/pointgi_formulas.glsl
    r->Frame.Jitter[0] = h.x - 0.5;
    r->Frame.Jitter[1] = h.y - 0.5;
    const double jx = 2.0 * r->Frame.Jitter[0] / std::max(1, r->ViewportSize[0]);
    const double jy = 2.0 * r->Frame.Jitter[1] / std::max(1, r->ViewportSize[1]);
    float* m = r->Camera.WorldToClip; // column-major: element (row, col) at col * 4 + row
    for (int c = 0; c < 4; ++c)
    {
      m[c * 4 + 0] += static_cast<float>(jx * m[c * 4 + 3]);
      m[c * 4 + 1] += static_cast<float>(jy * m[c * 4 + 3]);
    }
  }
  r->Frame.IndirectCacheMode = 0;
  im.LightSideStreamed = false;

  graph->Execute();
  if (!graph->GetErrors().empty() && !im.WarnedGraph)
  {
    im.WarnedGraph = true;
    for (const std::string& e : graph->GetErrors())
    {
      vtkErrorMacro("PointGI frame graph: " << e);
    }
  }
  this->LastFrameReusedCamera = graph->WasKept("camera-gbuffer");
  this->LastFrameReusedLight = graph->WasKept("light-side");
  this->LastFrameReusedRadiance = graph->WasKept("shading");
  this->LastIndirectCacheMode = r->Frame.IndirectCacheMode;
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::ReadHDRImage(
  vtkRenderer* ren, std::vector<float>& rgb, int& width, int& height)
{
  vtkPointGIFrameResources* r = this->Impl->Resources;
  if (!this->Impl->HaveHDR || !r->RadianceFBO || !r->Radiance || !ren)
  {
    return false;
  }
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win)
  {
    return false;
  }
  win->MakeCurrent();
  width = static_cast<int>(r->Radiance->GetWidth());
  height = static_cast<int>(r->Radiance->GetHeight());
  rgb.assign(static_cast<size_t>(width) * height * 3, 0.0f);
  const vtkPointGIFrameResources::Target& mean = r->Accumulation[r->AccumulationCurrent];
  if (r->ComposeAccumulated && !mean.Textures.empty() &&
    static_cast<int>(mean.Textures[0]->GetWidth()) == width &&
    static_cast<int>(mean.Textures[0]->GetHeight()) == height)
  {
    // Progressive frames: their mean (uncovered frames counted as 0 radiance).
    mean.Textures[0]->Bind();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, rgb.data());
    return true;
  }
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushReadFramebufferBinding();
  r->RadianceFBO->Bind(GL_READ_FRAMEBUFFER);
  r->RadianceFBO->ActivateReadBuffer(0);
  ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_FLOAT, rgb.data());
  ostate->PopReadFramebufferBinding();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::ReadResource(
  vtkRenderer* ren, const char* name, std::vector<float>& rgba, int& width, int& height)
{
  vtkTextureObject* t = name ? this->Impl->Resources->GetNamedTexture(name) : nullptr;
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!t || !win || !this->Impl->HaveHDR)
  {
    return false;
  }
  win->MakeCurrent();
  width = static_cast<int>(t->GetWidth());
  height = static_cast<int>(t->GetHeight());
  rgba.assign(static_cast<size_t>(width) * height * 4, 0.0f);
  t->Bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, rgba.data());
  return true;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Impl->Resources->ReleaseGraphicsResources(w);
  for (vtkPointGIStagePass* st : this->Impl->Stages())
  {
    st->ReleaseGraphicsResources(w);
  }
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  this->Impl->HaveHDR = false;
  this->Impl->SkyValid = false;
  this->Impl->Graph->Forget(); // nothing it kept exists any more
  this->Impl->Context = nullptr;
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetPointGPUBytes() const
{
  return this->Impl->Points->GetGPUBytes() + this->Impl->Resources->GetPerPointGPUBytes();
}

//------------------------------------------------------------------------------
long vtkPointGIPass::GetProcessMemoryKB(const char* field)
{
  long kb = 0;
  if (FILE* st = std::fopen("/proc/self/status", "r"))
  {
    const std::string key = std::string(field) + ": %ld";
    char line[256];
    while (std::fgets(line, sizeof(line), st))
    {
      if (std::sscanf(line, key.c_str(), &kb) == 1)
      {
        break;
      }
    }
    std::fclose(st);
  }
  return kb;
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetLastFrameCommunicationBytes() const
{
  const Internals& im = *this->Impl;
  if (!im.Points->IsDistributed())
  {
    return 0.0;
  }
  // Each part only where this frame ran it (the depth composite: the merge-filter's, set
  // for the frame; the mask: frames that reuse the cache; the mean: progressive frames).
  const bool composited = im.Resources->CompositedDepth != nullptr;
  return 2.0 * sizeof(int) + im.Compose->GetLastReduceBytes() +
    (composited ? im.Filter->GetLastCompositeBytes() : 0.0) +
    (composited && im.Resources->GetFrame().IndirectCacheMode == 2 ? im.IndirectCache->GetLastReduceBytes() : 0.0) +
    (im.Progressive ? im.Accumulate->GetLastReduceBytes() : 0.0) +
    (im.LastFrameBuilt ? im.Points->GetLastGatherBytes() : 0.0);
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetLastFrameCompositeSeconds() const
{
  const Internals& im = *this->Impl;
  if (!im.Points->IsDistributed())
  {
    return 0.0;
  }
  return (im.Resources->CompositedDepth ? im.Filter->GetLastCompositeSeconds() : 0.0) +
    (im.Progressive ? im.Accumulate->GetLastReduceSeconds() : 0.0);
}

//------------------------------------------------------------------------------
double vtkPointGIPass::GetPointHostBytes() const
{
  const vtkPointGILevelOfDetail::Selection& lod = this->Impl->CameraLODSelection;
  return this->Impl->Points->GetHostBytes() + this->Impl->Resources->GetPerPointHostBytes() +
    4.0 * static_cast<double>(lod.List.capacity() + lod.Thresholds.capacity() + lod.Sorted.capacity());
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GetAccumulatedFrames() const
{
  const vtkPointGIFrameResources* r = this->Impl->Resources;
  if (!this->LastFrameRanGI)
  {
    return 0;
  }
  return (this->ProgressiveFrames > 1 && !this->LastFrameInteractive) ? r->AccumulatedFrames : 1;
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::GetAccumulationPending() const
{
  const bool sky = this->Impl->SkyValid && this->Impl->SkyBatch < this->Impl->SkyBatches;
  const bool clip = this->ClipSplatsAtEdges && this->Impl->Points->IsComputingClipPlanes();
  return this->LastFrameRanGI &&
    (clip ||
      (!this->LastFrameInteractive &&
        (sky || (this->ProgressiveFrames > 1 && this->Impl->Resources->AccumulatedFrames < this->ProgressiveFrames))));
}

//------------------------------------------------------------------------------
bool vtkPointGIPass::GetRefinementInBackground() const
{
  return this->ClipSplatsAtEdges && this->Impl->Points->IsComputingClipPlanes();
}

//------------------------------------------------------------------------------
void vtkPointGIPass::WaitForBackgroundWork()
{
  this->Impl->Points->WaitForClipPlanes();
}

//------------------------------------------------------------------------------
int vtkPointGIPass::GetEffectiveISMResolution() const
{
  int want = this->ISMResolution;
  if (want <= 0)
  {
    const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(this->NumberOfVPLs))));
    want = this->ISMAtlasResolution / std::max(1, tiles);
  }
  int res = 8;
  while (res * 2 <= std::min(want, 512))
  {
    res *= 2;
  }
  // The atlas stays within 8192^2 texels: the tile shrinks to fit. Every
  // stage, and a frame replaying the cached light side, reads this one value.
  const int tiles = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(this->NumberOfVPLs))));
  while (tiles * res > 8192 && res > 8)
  {
    res /= 2;
  }
  return res;
}

//------------------------------------------------------------------------------
void vtkPointGIPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SunDate: " << (this->SunDate.empty() ? "(none)" : this->SunDate) << "\n";
#define PGI_VECTOR_PRINT(Name, ...)                                                                \
  os << indent << #Name ": " << this->Name[0] << " " << this->Name[1] << " " << this->Name[2] << "\n";
  PGI_VECTOR_SETTINGS(PGI_VECTOR_PRINT)
#undef PGI_VECTOR_PRINT
  for (int i = 0; i < pointgi::NumberOfSettings; ++i)
  {
    const pointgi::SettingId id = static_cast<pointgi::SettingId>(i);
    const pointgi::SettingInfo& info = pointgi::GetSettingInfo(id);
    os << indent << info.Name << ": ";
    if (info.Type == pointgi::SettingType::ENUM)
    {
      os << pointgi::GetSettingChoice(id, static_cast<int>(this->GetSettingValue(i))) << "\n";
    }
    else
    {
      os << this->GetSettingValue(i) << "\n";
    }
  }
  os << indent << "EffectiveISMResolution: " << this->GetEffectiveISMResolution() << "\n";
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  if (this->Impl->GraphBuilt)
  {
    os << indent << "FrameGraph:\n";
    this->Impl->Graph->PrintSelf(os, indent.GetNextIndent());
  }
}

//------------------------------------------------------------------------------
const vtkPointGIFrameGraph* vtkPointGIPass::GetFrameGraph() const
{
  return this->Impl->Graph;
}
