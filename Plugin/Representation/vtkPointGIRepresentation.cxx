#include "vtkPointGIRepresentation.h"

#include "vtkProcessModule.h"
#include "vtkPointGIPointBuffer.h"

#include "vtkIceTCompositePass.h"
#include "vtkMultiProcessController.h"
#include "vtkPointGISettings.h"
#include "vtkPointGIFaults.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTree.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPointGINormalEstimation.h"
#include "vtkPointGISceneAnalysis.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkTrivialProducer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkCameraPass.h"
#include "vtkCommand.h"
#include "vtkImageProcessingPass.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationStringKey.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPVView.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPreset.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <cmath>
#include <map>
#include <vector>

//============================================================================
// The representation's actor. vtkPVDefaultPass (the camera pass's delegate in
// ParaView) renders all of the renderer's props whatever the render state
// says, so while the GI pass draws this actor's points the actor itself
// draws nothing -- except during hardware selection, when ParaView's mapper
// must draw pickable points.
class vtkPointGIActor : public vtkPVLODActor
{
public:
  static vtkPointGIActor* New();
  vtkTypeMacro(vtkPointGIActor, vtkPVLODActor);

  bool GIActive = false;
  vtkWeakPointer<vtkRenderer> GIRenderer;

  bool Suppressed(vtkViewport* vp)
  {
    if (!this->GIActive)
    {
      return false;
    }
    vtkRenderer* ren = vtkRenderer::SafeDownCast(vp);
    if (!ren)
    {
      ren = this->GIRenderer;
    }
    if (!ren || ren != this->GIRenderer || ren->GetSelector())
    {
      return false;
    }
    return true;
  }

  int RenderOpaqueGeometry(vtkViewport* vp) override
  {
    return this->Suppressed(vp) ? 0 : this->Superclass::RenderOpaqueGeometry(vp);
  }
  int RenderTranslucentPolygonalGeometry(vtkViewport* vp) override
  {
    return this->Suppressed(vp) ? 0 : this->Superclass::RenderTranslucentPolygonalGeometry(vp);
  }
  vtkTypeBool HasTranslucentPolygonalGeometry() override
  {
    return this->Suppressed(nullptr) ? 0 : this->Superclass::HasTranslucentPolygonalGeometry();
  }

protected:
  vtkPointGIActor() = default;
  ~vtkPointGIActor() override = default;

private:
  vtkPointGIActor(const vtkPointGIActor&) = delete;
  void operator=(const vtkPointGIActor&) = delete;
};
vtkStandardNewMacro(vtkPointGIActor);

//============================================================================
// One GI pass per renderer (i.e. per render view), shared by every visible GI
// representation in it.
struct vtkPointGIRepresentationRegistry
{
  struct Entry
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    vtkSmartPointer<vtkPointGIPass> Pass;
    std::vector<vtkPointGIRepresentation*> Users; // in the order they were shown
    vtkSmartPointer<vtkCallbackCommand> Observer;
    unsigned long ObserverTag = 0;
    bool Installed = false;
    bool Warned = false;
  };

  static std::map<vtkRenderer*, Entry>& Entries()
  {
    static std::map<vtkRenderer*, Entry> entries;
    return entries;
  }

  static Entry* Find(vtkRenderer* ren)
  {
    auto& m = Entries();
    auto it = m.find(ren);
    return it == m.end() ? nullptr : &it->second;
  }

  static void OnStart(vtkObject* caller, unsigned long, void*, void*)
  {
    if (Entry* e = Find(static_cast<vtkRenderer*>(caller)))
    {
      Install(*e);
    }
  }

  /// Walk renderer -> image-processing passes -> camera pass.
  static vtkCameraPass* FindCameraPass(vtkRenderer* ren, bool& toneMappingAbove)
  {
    toneMappingAbove = false;
    vtkRenderPass* p = ren ? ren->GetPass() : nullptr;
    for (int guard = 0; p && guard < 32; ++guard)
    {
      if (auto cam = vtkCameraPass::SafeDownCast(p))
      {
        return cam;
      }
      if (p->IsA("vtkToneMappingPass"))
      {
        toneMappingAbove = true;
      }
      auto ip = vtkImageProcessingPass::SafeDownCast(p);
      if (!ip)
      {
        return nullptr;
      }
      p = ip->GetDelegatePass();
    }
    return nullptr;
  }

  static void Install(Entry& e)
  {
    vtkRenderer* ren = e.Renderer;
    if (!ren || e.Users.empty())
    {
      return;
    }
    bool toneAbove = false;
    vtkCameraPass* cam = FindCameraPass(ren, toneAbove);
    bool ok = false;
    std::string why;
    vtkMultiProcessController* controller = nullptr;
    if (!cam)
    {
      why = "the renderer's pass chain has no vtkCameraPass reachable through image-processing "
            "passes";
    }
    else if (cam->GetDelegatePass() == e.Pass)
    {
      ok = true;
    }
    else if (cam->GetDelegatePass() && cam->GetDelegatePass()->IsA("vtkPVDefaultPass"))
    {
      e.Pass->SetDelegatePass(cam->GetDelegatePass());
      cam->SetDelegatePass(e.Pass);
      ok = true;
    }
    else if (auto icet = vtkIceTCompositePass::SafeDownCast(cam->GetDelegatePass()))
    {
      // Several render ranks (pvserver / pvbatch under MPI): IceT draws each rank's
      // image with its render pass, then composites them by depth. The GI pass takes
      // the default pass's place there and shares IceT's controller: the light side is
      // built from the whole cloud on every rank (vtkPointGIPass::SetController).
      vtkRenderPass* inner = icet->GetRenderPass();
      if (inner == e.Pass)
      {
        ok = true;
      }
      else if (inner && inner->IsA("vtkPVDefaultPass"))
      {
        e.Pass->SetDelegatePass(inner);
        icet->SetRenderPass(e.Pass);
        ok = true;
      }
      else
      {
        why = std::string("the IceT compositor's render pass is ") +
          (inner ? inner->GetClassName() : "nothing") + " (for example a value pass is on)";
      }
      controller = icet->GetController();
    }
    else
    {
      why = std::string("the view's camera pass delegates to ") +
        (cam->GetDelegatePass() ? cam->GetDelegatePass()->GetClassName() : "nothing") +
        " (for example a value pass is on)";
    }
    e.Installed = ok;
    // One process: the process's own controller (a dummy one in the client), so that
    // the cloud is in the same canonical order as on N ranks (vtkPointGIPass::SetController).
    e.Pass->SetController(
      ok ? (controller ? controller : vtkMultiProcessController::GetGlobalController()) : nullptr);
    if (!ok && !e.Warned)
    {
      vtkGenericWarningMacro("Point Cloud GI: global illumination is off in this view because "
        << why << "; the points are drawn as plain points.");
      e.Warned = true;
    }
    if (ok)
    {
      e.Warned = false;
    }

    // Pass-level settings: the most recently shown GI representation wins.
    vtkPointGIRepresentation* o = e.Users.back();
    vtkPointGIPass* pass = e.Pass;
    // The three-component settings (PGI_VECTOR_SETTINGS).
#define PGI_REP_APPLY_VECTOR(Name, X0, Y0, Z0, Kind, Flag, Property, ...) pass->Set##Name(o->Property);
    PGI_VECTOR_SETTINGS(PGI_REP_APPLY_VECTOR)
#undef PGI_REP_APPLY_VECTOR
    pass->SetSunDate(o->GISunDate.c_str());
    pass->SetCollectTimings(o->GICollectTimings);
    // The point light of the "Point lights" mode (added lights join every mode's light).
    pass->RemoveAllPointLights();
    if (o->GILightMode == vtkPointGIPass::LIGHT_POINT)
    {
      pass->AddPointLight(o->GIPointLightPosition, o->GIPointLightIntensity, o->GIPointLightColor);
    }
    // Every setting ParaView shows, to the pass (PGI_SETTING_PROPERTIES).
#define PGI_REP_APPLY(Name, Property, CType) pass->SetSetting(#Name, static_cast<double>(o->Property));
    PGI_SETTING_PROPERTIES(PGI_REP_APPLY)
#undef PGI_REP_APPLY
    // pvbatch has no client that renders again: a large cloud's sky and clip planes come in
    // its first frame (RefinePoints 0, whatever GIRefinePoints says), so its screenshots are
    // the refined picture.
    if (vtkProcessModule::GetProcessType() == vtkProcessModule::PROCESS_BATCH)
    {
      pass->SetRefinePoints(0);
    }
    if (toneAbove)
    {
      pass->SetToneMapping(vtkPointGIPass::TONEMAP_NONE); // the view tone-maps the linear values
    }
    // A preset other than Custom replaces the individual settings it covers.
    vtkPointGIPreset::Apply(pass, o->GIPreset);

    for (vtkPointGIRepresentation* u : e.Users)
    {
      if (auto a = vtkPointGIActor::SafeDownCast(u->GetActor()))
      {
        a->GIActive = ok;
        a->GIRenderer = ren;
      }
    }
  }

  static void Uninstall(Entry& e)
  {
    vtkRenderer* ren = e.Renderer;
    if (ren)
    {
      bool toneAbove = false;
      vtkCameraPass* cam = FindCameraPass(ren, toneAbove);
      if (cam && cam->GetDelegatePass() == e.Pass)
      {
        cam->SetDelegatePass(e.Pass->GetDelegatePass());
      }
      else if (auto icet = cam ? vtkIceTCompositePass::SafeDownCast(cam->GetDelegatePass()) : nullptr)
      {
        if (icet->GetRenderPass() == e.Pass)
        {
          icet->SetRenderPass(e.Pass->GetDelegatePass());
        }
      }
      if (vtkRenderWindow* win = ren->GetRenderWindow())
      {
        if (vtkOpenGLRenderWindow::SafeDownCast(win))
        {
          win->MakeCurrent();
        }
        e.Pass->ReleaseGraphicsResources(win);
      }
      if (e.ObserverTag)
      {
        ren->RemoveObserver(e.ObserverTag);
      }
    }
    e.Pass->SetDelegatePass(nullptr);
    e.Installed = false;
  }

  static void Add(vtkPointGIRepresentation* rep, vtkRenderer* ren)
  {
    auto& m = Entries();
    auto it = m.find(ren);
    if (it == m.end())
    {
      Entry e;
      e.Renderer = ren;
      e.Pass = vtkSmartPointer<vtkPointGIPass>::New();
      e.Observer = vtkSmartPointer<vtkCallbackCommand>::New();
      e.Observer->SetCallback(&vtkPointGIRepresentationRegistry::OnStart);
      // High priority: before anything else looks at the pass chain.
      e.ObserverTag = ren->AddObserver(vtkCommand::StartEvent, e.Observer, 10.0f);
      it = m.emplace(ren, std::move(e)).first;
    }
    Entry& e = it->second;
    e.Users.erase(std::remove(e.Users.begin(), e.Users.end(), rep), e.Users.end());
    e.Users.push_back(rep);
    Install(e);
  }

  static void Remove(vtkPointGIRepresentation* rep, vtkRenderer* ren)
  {
    auto& m = Entries();
    auto it = m.find(ren);
    if (it == m.end())
    {
      return;
    }
    Entry& e = it->second;
    e.Users.erase(std::remove(e.Users.begin(), e.Users.end(), rep), e.Users.end());
    if (auto a = vtkPointGIActor::SafeDownCast(rep->GetActor()))
    {
      a->GIActive = false;
      a->GIRenderer = nullptr;
    }
    if (e.Users.empty())
    {
      Uninstall(e);
      m.erase(it);
    }
    else
    {
      Install(e);
    }
  }
};

//============================================================================
vtkStandardNewMacro(vtkPointGIRepresentation);

//----------------------------------------------------------------------------
vtkPointGIRepresentation::vtkPointGIRepresentation()
{
  // Replace the superclass's actor by one that steps aside while the GI pass
  // draws its points, then redo the wiring (mappers, property, keys).
  this->Actor->Delete();
  this->Actor = vtkPointGIActor::New();
  this->SetupDefaults();
  // The GI settings of the table start at its defaults (vtkPointGISettings.h).
#define PGI_REP_DEFAULT(Name, Property, CType)                                                     \
  this->Property = static_cast<CType>(pointgi::GetSettingInfo(pointgi::SettingId::Name).Default);
  PGI_SETTING_PROPERTIES(PGI_REP_DEFAULT)
#undef PGI_REP_DEFAULT
#define PGI_REP_DEFAULT_VECTOR(Name, X0, Y0, Z0, Kind, Flag, Property, ...)                        \
  std::copy_n(pointgi::GetVectorSettingInfo(pointgi::VectorSettingId::Name).Default, 3, this->Property);
  PGI_VECTOR_SETTINGS(PGI_REP_DEFAULT_VECTOR)
#undef PGI_REP_DEFAULT_VECTOR

  this->Representation = POINTS;
  this->SuppressLOD = true;
  this->UpdatePropKeys();
}

//----------------------------------------------------------------------------
vtkPointGIRepresentation::~vtkPointGIRepresentation()
{
  this->Detach();
}

//----------------------------------------------------------------------------
namespace
{
bool HasNormals(vtkPointSet* ps)
{
  vtkPointData* pd = ps->GetPointData();
  vtkDataArray* n = pd->GetNormals() ? pd->GetNormals() : pd->GetArray("Normals");
  return n && n->GetNumberOfComponents() == 3;
}

/// One vertex cell per point, as a cell array.
vtkSmartPointer<vtkCellArray> Vertices(vtkIdType n)
{
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  return verts;
}

/// A point set as a point cloud of the same kind (a vtkPolyData with verts, or a
/// vtkUnstructuredGrid of vertex cells: ParaView's pipeline keeps its data type):
/// its points, one vertex each, its point and field data, plus estimated normals
/// and radii where it has no normals. `estimated` counts the points estimated.
vtkSmartPointer<vtkDataObject> PointCloudOf(
  vtkDataObject* in, vtkAlgorithm* progress, vtkIdType& estimated)
{
  auto ps = vtkPointSet::SafeDownCast(in);
  if (!ps || (!vtkPolyData::SafeDownCast(ps) && !vtkUnstructuredGrid::SafeDownCast(ps)))
  {
    return in; // image data, structured grids, ...: ParaView's geometry filter as usual
  }
  const vtkIdType n = ps->GetNumberOfPoints();
  auto poly = vtkPolyData::SafeDownCast(ps);
  const bool isCloud = poly && n > 0 && poly->GetNumberOfVerts() == n && poly->GetNumberOfCells() == n;
  const bool normals = n == 0 || HasNormals(ps);
  if (isCloud && normals)
  {
    return in;
  }
  vtkSmartPointer<vtkCellArray> verts = Vertices(n);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(ps->GetPoints());
  cloud->SetVerts(verts);
  cloud->GetPointData()->ShallowCopy(ps->GetPointData());
  cloud->GetFieldData()->ShallowCopy(ps->GetFieldData());
  vtkPointData* pointData = cloud->GetPointData();
  vtkSmartPointer<vtkPolyData> estimatedCloud;
  if (!normals)
  {
    // Normals (and per-point radii) for a cloud that has none, oriented by the data's up.
    vtkPointGISceneAnalysis::Input ain;
    ain.Data = cloud;
    const vtkPointGISceneAnalysis::Result scene = vtkPointGISceneAnalysis::Analyse({ ain });
    vtkSmartPointer<vtkPolyData> out =
      vtkPointGINormalEstimation::EstimateMissing(cloud, scene.Up, scene.Enclosed, progress);
    if (out)
    {
      estimatedCloud = out;
      pointData = out->GetPointData();
      estimated += n;
    }
  }
  if (poly)
  {
    vtkNew<vtkPolyData> result;
    result->SetPoints(ps->GetPoints());
    result->SetVerts(verts);
    result->GetPointData()->ShallowCopy(pointData);
    result->GetFieldData()->ShallowCopy(ps->GetFieldData());
    return result;
  }
  vtkNew<vtkUnstructuredGrid> result;
  result->SetPoints(ps->GetPoints());
  result->SetCells(VTK_VERTEX, verts);
  result->GetPointData()->ShallowCopy(pointData);
  result->GetFieldData()->ShallowCopy(ps->GetFieldData());
  return result;
}
} // namespace

//----------------------------------------------------------------------------
int vtkPointGIRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input =
    inputVector[0]->GetNumberOfInformationObjects() == 1 ? vtkDataObject::GetData(inputVector[0], 0) : nullptr;
  vtkAlgorithmOutput* port = input ? this->GetInternalOutputPort() : nullptr;
  auto producer = vtkTrivialProducer::SafeDownCast(port ? port->GetProducer() : nullptr);
  if (producer && producer->GetOutputDataObject(0))
  {
    vtkDataObject* copy = producer->GetOutputDataObject(0); // the input's shallow copy
    if (copy != this->PointCloud)
    {
      if (copy != this->PointCloudSource || copy->GetMTime() != this->PointCloudSourceMTime)
      {
        vtkIdType estimated = 0;
        if (auto cds = vtkCompositeDataSet::SafeDownCast(copy))
        {
          vtkSmartPointer<vtkCompositeDataSet> out;
          out.TakeReference(cds->NewInstance());
          out->CopyStructure(cds);
          vtkSmartPointer<vtkCompositeDataIterator> it;
          it.TakeReference(cds->NewIterator());
          for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
          {
            out->SetDataSet(it, PointCloudOf(it->GetCurrentDataObject(), this, estimated));
          }
          this->PointCloud = out;
        }
        else
        {
          this->PointCloud = PointCloudOf(copy, this, estimated);
        }
        if (estimated > 0)
        {
          vtkWarningMacro("PointGI: the data have no normals; estimated normals (PCA of 16 "
            "neighbours, oriented by the up direction) and splat radii for "
            << estimated << " point(s). Add a 'Normals' array to use your own.");
        }
        this->PointCloudSource = copy;
        this->PointCloudSourceMTime = copy->GetMTime();
      }
      if (this->PointCloud && this->PointCloud != copy)
      {
        producer->SetOutput(this->PointCloud);
      }
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SetRepresentation(int)
{
  this->Superclass::SetRepresentation(POINTS);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SetRepresentation(const char*)
{
  this->Superclass::SetRepresentation(POINTS);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SetSuppressLOD(bool)
{
  this->SuppressLOD = true;
}

//----------------------------------------------------------------------------
bool vtkPointGIRepresentation::AddToView(vtkView* view)
{
  if (!this->Superclass::AddToView(view))
  {
    return false;
  }
  if (this->GetVisibility())
  {
    this->Attach();
  }
  return true;
}

//----------------------------------------------------------------------------
bool vtkPointGIRepresentation::RemoveFromView(vtkView* view)
{
  this->Detach();
  return this->Superclass::RemoveFromView(view);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SetVisibility(bool val)
{
  this->Superclass::SetVisibility(val);
  if (val)
  {
    this->Attach();
  }
  else
  {
    this->Detach();
  }
}

//----------------------------------------------------------------------------
int vtkPointGIRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // Distributed, every rank takes part in the GI pass's collective steps (the
    // whole cloud's gather, the exposure histogram): IceT must call the render pass
    // on ranks whose own points are out of view (as vtkSurfaceLICRepresentation).
    // PGI_FAULT_EMPTY_IMAGES: a planted fault (vtkPointGIFaults.h): IceT skips those ranks.
    if (!vtkPointGIFaultActive("empty-images"))
    {
      outInfo->Set(vtkPVRenderView::RENDER_EMPTY_IMAGES(), 1);
    }
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // The pass chain may have been rebuilt (FXAA / tone mapping toggled).
    if (!this->AttachedRenderer)
    {
      this->Attach();
    }
    else if (auto e = vtkPointGIRepresentationRegistry::Find(this->AttachedRenderer))
    {
      vtkPointGIRepresentationRegistry::Install(*e);
    }
  }
  return 1;
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::Attach()
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(this->GetView());
  vtkRenderer* ren = rview ? rview->GetRenderer() : nullptr;
  if (!ren || !this->GetVisibility())
  {
    return;
  }
  if (this->AttachedRenderer && this->AttachedRenderer != ren)
  {
    this->Detach();
  }
  if (this->AttachedRenderer == ren)
  {
    return;
  }
  vtkPointGIPass::MarkGIProp(this->Actor, true);
  this->UpdatePropKeys();
  this->AttachedRenderer = ren;
  vtkPointGIRepresentationRegistry::Add(this, ren);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::Detach()
{
  if (!this->AttachedRenderer)
  {
    return;
  }
  vtkRenderer* ren = this->AttachedRenderer;
  this->AttachedRenderer = nullptr;
  vtkPointGIPass::MarkGIProp(this->Actor, false);
  vtkPointGIRepresentationRegistry::Remove(this, ren);
}

//----------------------------------------------------------------------------
vtkPointGIPass* vtkPointGIRepresentation::GetGIPass()
{
  auto e = this->AttachedRenderer
    ? vtkPointGIRepresentationRegistry::Find(this->AttachedRenderer)
    : nullptr;
  return e ? e->Pass.GetPointer() : nullptr;
}

//----------------------------------------------------------------------------
bool vtkPointGIRepresentation::GetGIPassInstalled()
{
  auto e = this->AttachedRenderer
    ? vtkPointGIRepresentationRegistry::Find(this->AttachedRenderer)
    : nullptr;
  return e && e->Installed;
}

//----------------------------------------------------------------------------
int* vtkPointGIRepresentation::GetGIAppliedSettings()
{
  vtkPointGIPass* p = this->GetGIPass();
  const int v[6] = { p ? p->GetBounces() : 0, p ? p->GetNumberOfVPLs() : 0,
    p ? p->GetInterleave() : 0, p ? p->GetISMResolution() : 0,
    p ? p->GetPullPushIterations() : 0, p ? p->GetShadowMapResolution() : 0 };
  std::copy(v, v + 6, this->GIAppliedSettings);
  return this->GIAppliedSettings;
}

//----------------------------------------------------------------------------
int* vtkPointGIRepresentation::GetGIAccumulation()
{
  vtkPointGIPass* p = this->GetGIPass();
  this->GIAccumulation[0] = p ? p->GetAccumulatedFrames() : 0;
  // 1: render again now; 2: background work (a large cloud's clip planes) first, render later.
  this->GIAccumulation[1] =
    p && p->GetAccumulationPending() ? (p->GetRefinementInBackground() ? 2 : 1) : 0;
  this->GIAccumulation[2] =
    p ? static_cast<int>(std::min<vtkIdType>(p->GetRefinePoints(), VTK_INT_MAX)) : 0;
  return this->GIAccumulation;
}

//----------------------------------------------------------------------------
int* vtkPointGIRepresentation::GetGIPassState()
{
  vtkPointGIPass* p = this->GetGIPass();
  auto runs = [p](const char* stage) -> int {
    if (!p)
    {
      return 0;
    }
    auto it = p->GetStageRuns().find(stage);
    return it == p->GetStageRuns().end() ? 0 : static_cast<int>(it->second);
  };
  const int v[8] = { this->GetGIPassInstalled() ? 1 : 0, p && p->GetLastFrameRanGI() ? 1 : 0,
    p && p->GetCacheCameraGBuffer() ? 1 : 0, p && p->GetLastFrameReusedCamera() ? 1 : 0,
    runs("camera-gbuffer"), runs("light-gbuffer"),
    p ? static_cast<int>(p->GetNumberOfGIPoints()) : 0, p && p->GetTwoSided() ? 1 : 0 };
  std::copy(v, v + 8, this->GIPassState);
  return this->GIPassState;
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::WriteGIHDR(const char* prefix)
{
  if (!prefix || !*prefix)
  {
    return;
  }
  vtkPointGIPass* p = this->GetGIPass();
  vtkRenderer* ren = this->AttachedRenderer;
  if (!p || !ren || !ren->GetRenderWindow())
  {
    vtkErrorMacro("WriteGIHDR: no GI frame to write (the representation is not shown with GI).");
    return;
  }
  if (!p->GetLastFrameRanGI())
  {
    return; // e.g. the client of a remote-rendering session: the servers render
  }
  ren->GetRenderWindow()->MakeCurrent();
  std::vector<float> rgb, position;
  int w = 0, h = 0, pw = 0, ph = 0;
  if (!p->ReadHDRImage(ren, rgb, w, h) || !p->ReadResource(ren, "camera-position", position, pw, ph) ||
    pw != w || ph != h)
  {
    vtkErrorMacro("WriteGIHDR: the last frame has no GI image.");
    return;
  }
  vtkMultiProcessController* c = p->GetController();
  const int rank = c ? c->GetLocalProcessId() : 0;
  // Portable float maps (bottom row first, little-endian): radiance (RGB) and the
  // camera G-buffer's view depth (0: no GI point), so that a test can composite
  // the ranks' HDR images by depth.
  auto write = [&](const std::string& name, int channels, const std::vector<float>& v, int stride, int first) {
    FILE* f = std::fopen(name.c_str(), "wb");
    if (!f)
    {
      vtkErrorMacro("WriteGIHDR: cannot write " << name);
      return;
    }
    std::fprintf(f, "%s\n%d %d\n-1.0\n", channels == 3 ? "PF" : "Pf", w, h);
    std::vector<float> out(static_cast<size_t>(w) * h * channels);
    for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i)
    {
      for (int k = 0; k < channels; ++k)
      {
        out[i * channels + k] = v[i * stride + first + k];
      }
    }
    std::fwrite(out.data(), sizeof(float), out.size(), f);
    std::fclose(f);
  };
  const std::string base = std::string(prefix) + ".rank" + std::to_string(rank);
  write(base + ".pfm", 3, rgb, 3, 0);
  write(base + ".depth.pfm", 1, position, 4, 3);
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SetGICollectTimings(int on)
{
  this->GICollectTimings = on != 0;
  if (vtkPointGIPass* p = this->GetGIPass())
  {
    p->SetCollectTimings(this->GICollectTimings);
  }
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::WriteGIStats(const char* path)
{
  if (!path || !*path)
  {
    return;
  }
  vtkPointGIPass* p = this->GetGIPass();
  if (!p || !p->GetLastFrameRanGI())
  {
    return;
  }
  vtkMultiProcessController* c = p->GetController();
  const int rank = c ? c->GetLocalProcessId() : 0;
  vtkPointGIPointBuffer* b = p->GetPointBuffer();
  const long rssKB = vtkPointGIPass::GetProcessMemoryKB("VmRSS");
  const std::string name = std::string(path) + ".rank" + std::to_string(rank) + ".json";
  FILE* f = std::fopen(name.c_str(), "w");
  if (!f)
  {
    vtkErrorMacro("WriteGIStats: cannot write " << name);
    return;
  }
  // The GI data's bytes for the points, on the GPU and in RAM (vtkPointGIPass::GetPointGPUBytes).
  std::fprintf(f,
    "{\"rank\": %d, \"ranks\": %d, \"own_points\": %lld, \"whole_points\": %lld, "
    "\"gather_bytes\": %.0f, \"gather_seconds\": %.6f, \"builds\": %d, \"rss_kb\": %ld, "
    "\"point_buffer_bytes\": %.0f, \"point_host_bytes\": %.0f, \"frame_comm_bytes\": %.0f, "
    "\"frame_composite_ms\": %.3f, \"clip_plane_seconds\": %.3f, \"clip_gather_bytes\": %.0f, "
    "\"stages_ms\": {",
    rank, c ? c->GetNumberOfProcesses() : 1, static_cast<long long>(b->GetLocalCount()),
    static_cast<long long>(b->GetNumberOfPoints()), b->GetLastGatherBytes(),
    b->GetLastGatherSeconds(), b->GetNumberOfBuilds(), rssKB, p->GetPointGPUBytes(),
    p->GetPointHostBytes(), p->GetLastFrameCommunicationBytes(),
    1000.0 * p->GetLastFrameCompositeSeconds(), b->GetLastClipPlaneSeconds(),
    b->GetLastClipGatherBytes());
  bool first = true;
  for (const auto& kv : p->GetLastStageTimes())
  {
    std::fprintf(f, "%s\"%s\": %.3f", first ? "" : ", ", kv.first.c_str(), kv.second);
    first = false;
  }
  std::fprintf(f, "}}\n");
  std::fclose(f);
}

//----------------------------------------------------------------------------
double* vtkPointGIRepresentation::GetGIDistributed()
{
  std::fill(this->GIDistributed, this->GIDistributed + 6, 0.0);
  this->GIDistributed[0] = 1.0;
  if (vtkPointGIPass* p = this->GetGIPass())
  {
    vtkPointGIPointBuffer* b = p->GetPointBuffer();
    vtkMultiProcessController* c = p->GetController();
    this->GIDistributed[0] = c ? c->GetNumberOfProcesses() : 1;
    this->GIDistributed[1] = static_cast<double>(b->GetLocalCount());
    this->GIDistributed[2] = static_cast<double>(b->GetNumberOfPoints());
    this->GIDistributed[3] = b->GetLastGatherBytes();
    this->GIDistributed[4] = b->GetLastGatherSeconds();
    this->GIDistributed[5] = b->GetNumberOfBuilds();
  }
  return this->GIDistributed;
}

//----------------------------------------------------------------------------
double* vtkPointGIRepresentation::GetGILastFrame()
{
  std::fill(this->GILastFrame, this->GILastFrame + 6, 0.0);
  this->GILastUpSource.clear();
  this->GILastAutomaticLight.clear();
  if (vtkPointGIPass* p = this->GetGIPass())
  {
    this->GILastFrame[0] = p->GetLastExposure();
    this->GILastFrame[1] = p->GetExposure() > 0.0 ? 0.0 : 1.0;
    p->GetLastUpDirection(this->GILastFrame + 2);
    this->GILastFrame[5] = p->GetLastRoofedFraction();
    this->GILastUpSource = p->GetLastUpSource();
    this->GILastAutomaticLight = p->GetLastAutomaticLight();
  }
  return this->GILastFrame;
}

//----------------------------------------------------------------------------
const char* vtkPointGIRepresentation::GetGILastUpSource()
{
  this->GetGILastFrame();
  return this->GILastUpSource.c_str();
}

//----------------------------------------------------------------------------
const char* vtkPointGIRepresentation::GetGILastAutomaticLight()
{
  this->GetGILastFrame();
  return this->GILastAutomaticLight.c_str();
}

//----------------------------------------------------------------------------
double* vtkPointGIRepresentation::GetGILastLight()
{
  std::fill(this->GILastLight, this->GILastLight + 9, 0.0);
  if (vtkPointGIPass* p = this->GetGIPass())
  {
    p->GetLastLight(this->GILastLight, this->GILastLight + 3, this->GILastLight[6],
      this->GILastLight[7], this->GILastLight[8]);
  }
  return this->GILastLight;
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::UpdatePropKeys()
{
  vtkInformation* keys = this->Actor->GetPropertyKeys();
  if (!keys)
  {
    return;
  }
  auto isNone = [](const std::string& s) {
    return s.empty() || s == "Solid Color" || s == "None" || s == "Automatic";
  };
  // Automatic: "albedo" where present, else the pass falls back to the colour
  // mapping, an RGB array, the solid colour (vtkPointGIPointBuffer::Input).
  keys->Set(vtkPointGIPass::ALBEDO_ARRAY(),
    isNone(this->GIAlbedoArray) ? "albedo" : this->GIAlbedoArray.c_str());
  keys->Set(vtkPointGIPass::RADIUS_ARRAY(),
    isNone(this->GIRadiusArray) ? "" : this->GIRadiusArray.c_str());
  keys->Set(vtkPointGIPass::SPLAT_SCALE(), this->GISplatScale);
  this->Actor->Modified();
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::SettingsChanged()
{
  this->Modified();
  if (auto e = this->AttachedRenderer
        ? vtkPointGIRepresentationRegistry::Find(this->AttachedRenderer)
        : nullptr)
  {
    vtkPointGIRepresentationRegistry::Install(*e);
  }
}

//----------------------------------------------------------------------------
namespace
{
template <typename T>
bool Assign(T& dst, T v)
{
  if (dst == v)
  {
    return false;
  }
  dst = v;
  return true;
}

bool Assign3(double dst[3], double x, double y, double z)
{
  if (dst[0] == x && dst[1] == y && dst[2] == z)
  {
    return false;
  }
  dst[0] = x;
  dst[1] = y;
  dst[2] = z;
  return true;
}
}

void vtkPointGIRepresentation::SetGILightPosition(double x, double y, double z)
{
  if (Assign3(this->GILightPosition, x, y, z))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGILightFocalPoint(double x, double y, double z)
{
  if (Assign3(this->GILightFocalPoint, x, y, z))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGILightColor(double r, double g, double b)
{
  auto c = [](double v) { return std::isfinite(v) ? std::max(0.0, std::min(1.0, v)) : 1.0; };
  if (Assign3(this->GILightColor, c(r), c(g), c(b)))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGISkyColor(double r, double g, double b)
{
  auto c = [](double v) { return std::isfinite(v) ? std::max(0.0, std::min(1.0, v)) : 1.0; };
  if (Assign3(this->GISkyColor, c(r), c(g), c(b)))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIPointLightPosition(double x, double y, double z)
{
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
  {
    vtkErrorMacro("GIPointLightPosition needs three finite numbers; keeping the previous value.");
    return;
  }
  if (Assign3(this->GIPointLightPosition, x, y, z))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIPointLightIntensity(double v)
{
  if (!std::isfinite(v) || v < 0.0)
  {
    vtkErrorMacro("GIPointLightIntensity must be a finite value >= 0 W/sr; got " << v
                                                                             << ". Keeping "
                                                                             << this->GIPointLightIntensity << ".");
    return;
  }
  if (Assign(this->GIPointLightIntensity, v))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIPointLightColor(double r, double g, double b)
{
  auto c = [](double v) { return std::isfinite(v) ? std::max(0.0, std::min(1.0, v)) : 1.0; };
  if (Assign3(this->GIPointLightColor, c(r), c(g), c(b)))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGISunColor(double r, double g, double b)
{
  auto c = [](double v) { return std::isfinite(v) ? std::max(0.0, std::min(1.0, v)) : 1.0; };
  if (Assign3(this->GISunColor, c(r), c(g), c(b)))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGISunDate(const char* isoDateTime)
{
  // A text that does not parse reaches the pass, which reports it once (with the
  // reason) and keeps the azimuth and elevation.
  if (Assign(this->GISunDate, std::string(isoDateTime ? isoDateTime : "")))
  {
    this->SettingsChanged();
  }
}

// Directions: a NaN or Inf component is refused (error, previous value kept).
void vtkPointGIRepresentation::SetGISunDirection(double x, double y, double z)
{
  const double v[3] = { x, y, z };
  std::string why;
  if (!pointgi::ValidateVectorSetting(pointgi::VectorSettingId::SunDirection, v, &why))
  {
    vtkErrorMacro("GISunDirection: " << why << "; keeping the previous value.");
    return;
  }
  if (Assign3(this->GISunDirection, x, y, z))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIUpDirection(double x, double y, double z)
{
  const double v[3] = { x, y, z };
  std::string why;
  if (!pointgi::ValidateVectorSetting(pointgi::VectorSettingId::UpDirection, v, &why))
  {
    vtkErrorMacro("GIUpDirection: " << why << "; keeping the previous value.");
    return;
  }
  if (Assign3(this->GIUpDirection, x, y, z))
  {
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIPreset(int preset)
{
  preset = std::max(static_cast<int>(vtkPointGIPreset::CUSTOM),
    std::min(static_cast<int>(vtkPointGIPreset::QUALITY), preset));
  if (Assign(this->GIPreset, preset))
  {
    this->SettingsChanged();
  }
}

// The setters of the settings ParaView shows (PGI_SETTING_PROPERTIES of
// vtkPointGISettings.h): validated as the pass validates them; a refused value
// (NaN, a negative exposure) is reported and the previous value kept.
#define PGI_REP_SETTER(Name, Property, CType)                                                      \
  void vtkPointGIRepresentation::Set##Property(CType v)                                            \
  {                                                                                                \
    double d = static_cast<double>(v);                                                             \
    if (pointgi::SettingId::Name == pointgi::SettingId::ToneMapping)                               \
    {                                                                                              \
      /* the operators users pick; "none" is set on the pass when the view tone-maps */           \
      d = std::min(d, pointgi::GetSettingUserChoices(pointgi::SettingId::ToneMapping) - 1.0);      \
    }                                                                                              \
    if (!pointgi::ValidateSetting(pointgi::SettingId::Name, d))                                    \
    {                                                                                              \
      vtkErrorMacro(#Property " cannot be " << v << "; keeping " << this->Property << ".");        \
      return;                                                                                      \
    }                                                                                              \
    if (Assign(this->Property, static_cast<CType>(d)))                                             \
    {                                                                                              \
      this->SettingsChanged();                                                                     \
    }                                                                                              \
  }
PGI_SETTING_PROPERTIES(PGI_REP_SETTER)
#undef PGI_REP_SETTER

void vtkPointGIRepresentation::SetGIAlbedoArray(const char* name)
{
  if (Assign(this->GIAlbedoArray, std::string(name ? name : "")))
  {
    this->UpdatePropKeys();
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGIRadiusArray(const char* name)
{
  if (Assign(this->GIRadiusArray, std::string(name ? name : "")))
  {
    this->UpdatePropKeys();
    this->SettingsChanged();
  }
}

void vtkPointGIRepresentation::SetGISplatScale(double s)
{
  if (!std::isfinite(s) || s <= 0.0)
  {
    vtkErrorMacro("GISplatScale must be a finite value > 0; got " << s << ". Keeping "
                                                                 << this->GISplatScale);
    return;
  }
  if (Assign(this->GISplatScale, std::min(100.0, s)))
  {
    this->UpdatePropKeys();
    this->SettingsChanged();
  }
}

//----------------------------------------------------------------------------
void vtkPointGIRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GILightMode: " << this->GILightMode << "\n";
  os << indent << "GILightIntensity: " << this->GILightIntensity << "\n";
  os << indent << "GIExposure: " << this->GIExposure << "\n";
  os << indent << "GIToneMapping: " << this->GIToneMapping << "\n";
  os << indent << "GIPreset: " << vtkPointGIPreset::GetPresetName(this->GIPreset) << "\n";
  os << indent << "GIAlbedoArray: " << this->GIAlbedoArray << "\n";
  os << indent << "GIRadiusArray: " << this->GIRadiusArray << "\n";
  os << indent << "GISplatScale: " << this->GISplatScale << "\n";
  os << indent << "Attached: " << (this->AttachedRenderer ? "yes" : "no") << "\n";
}
