#include "vtkPointGINormalEstimation.h"
#include "vtkCallbackCommand.h"

#include "vtkPointGIAttributeAlbedo.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPCANormalEstimation.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <cmath>
#include <string>
#include <vector>

#ifdef POINTGI_HAVE_PCL
#include <omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#endif

vtkStandardNewMacro(vtkPointGINormalEstimation);

namespace
{
constexpr double kPi = 3.14159265358979323846;

/// Local spacing h = r sqrt(pi / m) from the squared distance to the farthest
/// of m neighbours (self excluded).
inline float SpacingFromNeighbors(double maxSquaredDistance, int m)
{
  if (m <= 0 || !(maxSquaredDistance > 0))
  {
    return 0.0f;
  }
  return static_cast<float>(std::sqrt(maxSquaredDistance) * std::sqrt(kPi / m));
}

#ifdef POINTGI_HAVE_PCL
/// pcl::NormalEstimationOMP whose neighbourhood pass also records the local
/// spacing (same neighbour search) and reports progress from the calling thread.
class NormalAndSpacingEstimation
  : public pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal>
{
public:
  std::vector<float>* Spacing = nullptr;
  bool Normals = true;
  vtkAlgorithm* Progress = nullptr;

protected:
  void computeFeature(PointCloudOut& output) override
  {
    const int n = static_cast<int>(indices_->size());
    std::atomic<int> done{ 0 };
    bool dense = true;
    const int nthreads = threads_ > 0 ? static_cast<int>(threads_) : omp_get_max_threads();
#pragma omp parallel num_threads(nthreads) reduction(&& : dense)
    {
      pcl::Indices nnIndices(k_);
      std::vector<float> nnDists(k_);
#pragma omp for schedule(dynamic, 1024)
      for (int idx = 0; idx < n; ++idx)
      {
        pcl::Normal& out = output[idx];
        const int found =
          this->searchForNeighbors((*indices_)[idx], search_parameter_, nnIndices, nnDists);
        float maxD = 0.0f;
        for (int j = 0; j < found; ++j)
        {
          maxD = std::max(maxD, nnDists[j]);
        }
        if (this->Spacing)
        {
          // the query point is among its own neighbours
          (*this->Spacing)[idx] = SpacingFromNeighbors(maxD, found - 1);
        }
        if (this->Normals)
        {
          Eigen::Vector4f plane;
          if (found < 3 || !pcl::computePointNormal(*surface_, nnIndices, plane, out.curvature))
          {
            out.normal_x = out.normal_y = out.normal_z = out.curvature =
              std::numeric_limits<float>::quiet_NaN();
            dense = false;
          }
          else
          {
            out.normal_x = plane[0];
            out.normal_y = plane[1];
            out.normal_z = plane[2];
          }
        }
        const int d = ++done;
        if (this->Progress && omp_get_thread_num() == 0 && (d & 8191) == 0)
        {
          this->Progress->UpdateProgress(0.05 + 0.85 * d / static_cast<double>(n));
        }
      }
    }
    output.is_dense = dense;
  }
};
#endif
}

vtkPointGINormalEstimation::vtkPointGINormalEstimation()
{
  this->SetRGBArrayName("RGB");
  this->SetIntensityArrayName("Intensity");
  this->SetClassificationArrayName("Classification");
#ifndef POINTGI_HAVE_PCL
  this->Backend = VTK;
#endif
}

vtkPointGINormalEstimation::~vtkPointGINormalEstimation()
{
  this->SetRGBArrayName(nullptr);
  this->SetIntensityArrayName(nullptr);
  this->SetClassificationArrayName(nullptr);
}

int vtkPointGINormalEstimation::HasPCL()
{
#ifdef POINTGI_HAVE_PCL
  return 1;
#else
  return 0;
#endif
}

void vtkPointGINormalEstimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n"
     << indent << "SearchRadius: " << this->SearchRadius << "\n"
     << indent << "Backend: " << (this->Backend == PCL ? "PCL" : "VTK") << "\n"
     << indent << "Orientation: " << this->Orientation << "\n"
     << indent << "UpDirection: " << this->UpDirection[0] << " " << this->UpDirection[1] << " " << this->UpDirection[2] << "\n"
     << indent << "WallOrientation: " << this->WallOrientation << "\n"
     << indent << "AlbedoFrom: " << this->AlbedoFrom << "\n";
}

int vtkPointGINormalEstimation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkPointGINormalEstimation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input)
  {
    return 0;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (auto* pd = vtkPolyData::SafeDownCast(input))
  {
    output->ShallowCopy(pd);
  }
  else
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
  }
  if (output->GetNumberOfCells() == 0 && n > 0)
  {
    vtkNew<vtkCellArray> verts;
    verts->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    output->SetVerts(verts);
  }
  if (n == 0)
  {
    return 1;
  }

  // centre in double precision (georeferenced coordinates)
  double bounds[6];
  input->GetBounds(bounds);
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkPoints* pts = input->GetPoints();

  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  std::vector<float> spacing(this->ComputeRadius ? n : 0, 0.0f);
  const int k = this->NumberOfNeighbors;

  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->UpdateProgress(0.05);
  bool normalsDone = false;
  bool spacingDone = false;
#ifdef POINTGI_HAVE_PCL
  if (this->Backend == PCL)
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      (*cloud)[i] = pcl::PointXYZ(static_cast<float>(p[0] - c[0]),
        static_cast<float>(p[1] - c[1]), static_cast<float>(p[2] - c[2]));
    }
    NormalAndSpacingEstimation ne;
    ne.setInputCloud(cloud);
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    ne.setSearchMethod(tree);
    if (this->SearchRadius > 0)
    {
      ne.setRadiusSearch(this->SearchRadius);
    }
    else
    {
      ne.setKSearch(k + 1); // + the query point itself
    }
    ne.setNumberOfThreads(static_cast<unsigned int>(this->NumberOfThreads));
    ne.Spacing = this->ComputeRadius ? &spacing : nullptr;
    ne.Normals = this->ComputeNormals;
    ne.Progress = this;
    pcl::PointCloud<pcl::Normal> result;
    ne.compute(result);
    if (this->ComputeNormals)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        const pcl::Normal& nn = result[i];
        const bool ok = std::isfinite(nn.normal_x);
        normals->SetTypedComponent(i, 0, ok ? nn.normal_x : 0.0f);
        normals->SetTypedComponent(i, 1, ok ? nn.normal_y : 0.0f);
        normals->SetTypedComponent(i, 2, ok ? nn.normal_z : 0.0f);
      }
      normalsDone = true;
    }
    spacingDone = this->ComputeRadius;
  }
#endif
  if (this->ComputeNormals && !normalsDone)
  {
    vtkNew<vtkPolyData> centred;
    vtkNew<vtkPoints> cp;
    cp->SetDataTypeToDouble();
    cp->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      cp->SetPoint(i, p[0] - c[0], p[1] - c[1], p[2] - c[2]);
    }
    centred->SetPoints(cp);
    vtkNew<vtkPCANormalEstimation> pca;
    pca->SetInputData(centred);
    pca->SetSampleSize(k + 1);
    pca->SetNormalOrientationToPoint();
    pca->SetOrientationPoint(0, 0, 1e9); // sign fixed below anyway
    pca->Update();
    vtkDataArray* pn = pca->GetOutput()->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        normals->SetTypedComponent(i, j, pn ? static_cast<float>(pn->GetComponent(i, j)) : 0.0f);
      }
    }
  }
  if (this->ComputeRadius && !spacingDone)
  {
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(input);
    locator->BuildLocator();
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      vtkNew<vtkIdList> ids;
      for (vtkIdType i = begin; i < end; ++i)
      {
        double p[3], q[3];
        input->GetPoint(i, p);
        locator->FindClosestNPoints(k + 1, p, ids);
        double maxD = 0;
        for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
        {
          input->GetPoint(ids->GetId(j), q);
          maxD = std::max(maxD, vtkMath::Distance2BetweenPoints(p, q));
        }
        spacing[i] = SpacingFromNeighbors(maxD, static_cast<int>(ids->GetNumberOfIds()) - 1);
      }
    });
  }
  timer->StopTimer();
  this->LastNormalSeconds = timer->GetElapsedTime();
  this->UpdateProgress(0.9);

  if (this->ComputeNormals)
  {
    double up[3] = { this->UpDirection[0], this->UpDirection[1], this->UpDirection[2] };
    if (!(vtkMath::Normalize(up) > 0.0))
    {
      up[0] = up[1] = 0.0;
      up[2] = 1.0;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      float v[3];
      normals->GetTypedTuple(i, v);
      bool flip = false;
      if (this->Orientation == UP)
      {
        const double d = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
        if (this->WallOrientation == WALLS_BY_UP || std::fabs(d) >= 0.25)
        {
          flip = d < 0;
        }
        else
        {
          double p[3];
          pts->GetPoint(i, p);
          double q[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
          const double h = q[0] * up[0] + q[1] * up[1] + q[2] * up[2];
          const double s = (q[0] - h * up[0]) * v[0] + (q[1] - h * up[1]) * v[1] + (q[2] - h * up[2]) * v[2];
          flip = this->WallOrientation == WALLS_OUTWARD ? s < 0 : s > 0;
        }
      }
      else if (this->Orientation == VIEWPOINT)
      {
        double p[3];
        pts->GetPoint(i, p);
        flip = (this->ViewPoint[0] - p[0]) * v[0] + (this->ViewPoint[1] - p[1]) * v[1] +
            (this->ViewPoint[2] - p[2]) * v[2] < 0;
      }
      if (flip)
      {
        v[0] = -v[0];
        v[1] = -v[1];
        v[2] = -v[2];
        normals->SetTypedTuple(i, v);
      }
    }
    output->GetPointData()->SetNormals(normals);
  }
  if (this->ComputeRadius)
  {
    // points with no usable neighbourhood get the median spacing
    std::vector<float> sorted;
    sorted.reserve(n);
    for (float s : spacing)
    {
      if (s > 0)
        sorted.push_back(s);
    }
    float median = 0;
    if (!sorted.empty())
    {
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      median = sorted[sorted.size() / 2];
    }
    vtkNew<vtkFloatArray> radius;
    radius->SetName("radius");
    radius->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const float s = spacing[i] > 0 ? spacing[i] : median;
      radius->SetValue(i, static_cast<float>(this->RadiusScale * s));
    }
    output->GetPointData()->AddArray(radius);
  }
  if (this->AlbedoFrom != vtkPointGIAttributeAlbedo::NONE)
  {
    vtkPointData* ipd = input->GetPointData();
    std::string err;
    vtkSmartPointer<vtkFloatArray> albedo;
    switch (this->AlbedoFrom)
    {
      case vtkPointGIAttributeAlbedo::RGB:
        albedo = vtkPointGIAttributeAlbedo::FromRGB(
          this->RGBArrayName ? ipd->GetArray(this->RGBArrayName) : nullptr, &err);
        break;
      case vtkPointGIAttributeAlbedo::INTENSITY:
        albedo = vtkPointGIAttributeAlbedo::FromIntensity(
          this->IntensityArrayName ? ipd->GetArray(this->IntensityArrayName) : nullptr, 0.8, &err);
        break;
      default:
        albedo = vtkPointGIAttributeAlbedo::FromClassification(
          this->ClassificationArrayName ? ipd->GetArray(this->ClassificationArrayName) : nullptr,
          &err);
        break;
    }
    if (!albedo)
    {
      // not fatal: the representation falls back to its solid colour
      vtkWarningMacro(<< "no albedo written: " << err);
    }
    else
    {
      output->GetPointData()->AddArray(albedo);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkPointGINormalEstimation::EstimateMissing(
  vtkPolyData* cloud, const double up[3], bool enclosed, vtkAlgorithm* progressTarget)
{
  if (!cloud || cloud->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  // Only the finite points take part (a NaN or Inf coordinate would break the
  // neighbour search); the others get a zero normal and radius (PointGI drops them).
  const vtkIdType total = cloud->GetNumberOfPoints();
  std::vector<vtkIdType> finite;
  finite.reserve(total);
  for (vtkIdType i = 0; i < total; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      finite.push_back(i);
    }
  }
  if (finite.size() < 3)
  {
    return nullptr;
  }
  // All points at one place: no surface to fit (and a degenerate neighbour search).
  double lo[3], hi[3];
  cloud->GetPoint(finite[0], lo);
  std::copy_n(lo, 3, hi);
  for (vtkIdType i : finite)
  {
    double p[3];
    cloud->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  if (!(hi[0] > lo[0] || hi[1] > lo[1] || hi[2] > lo[2]))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> input = cloud;
  if (static_cast<vtkIdType>(finite.size()) < total)
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(finite.size()));
    for (size_t j = 0; j < finite.size(); ++j)
    {
      pts->SetPoint(static_cast<vtkIdType>(j), cloud->GetPoint(finite[j]));
    }
    input = vtkSmartPointer<vtkPolyData>::New();
    input->SetPoints(pts);
    if (vtkDataArray* r = cloud->GetPointData()->GetArray("radius"))
    {
      input->GetPointData()->AddArray(r); // (only its presence matters below)
    }
  }
  vtkNew<vtkPointGINormalEstimation> est;
  est->SetInputData(input);
  est->SetBackend(HasPCL() ? PCL : VTK);
  est->SetOrientation(UP);
  est->SetUpDirection(up[0], up[1], up[2]);
  est->SetWallOrientation(enclosed ? WALLS_INWARD : WALLS_OUTWARD);
  est->SetComputeRadius(!cloud->GetPointData()->GetArray("radius"));
  vtkNew<vtkCallbackCommand> forward;
  if (progressTarget)
  {
    forward->SetClientData(progressTarget);
    forward->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
      static_cast<vtkAlgorithm*>(client)->UpdateProgress(static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
    est->AddObserver(vtkCommand::ProgressEvent, forward);
  }
  est->Update();
  vtkPolyData* out = est->GetOutput();
  vtkDataArray* n = out ? out->GetPointData()->GetNormals() : nullptr;
  if (!out || out->GetNumberOfPoints() != input->GetNumberOfPoints() || !n)
  {
    return nullptr;
  }
  if (input == cloud)
  {
    vtkSmartPointer<vtkPolyData> result = out;
    return result;
  }
  // Back onto every point of the cloud.
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(cloud->GetPoints());
  result->GetPointData()->ShallowCopy(cloud->GetPointData());
  for (const char* name : { "Normals", "radius" })
  {
    vtkDataArray* src = out->GetPointData()->GetArray(name);
    if (!src || (std::string(name) == "radius" && cloud->GetPointData()->GetArray("radius")))
    {
      continue;
    }
    vtkNew<vtkFloatArray> full;
    full->SetName(name);
    full->SetNumberOfComponents(src->GetNumberOfComponents());
    full->SetNumberOfTuples(total);
    full->Fill(0.0);
    for (size_t j = 0; j < finite.size(); ++j)
    {
      full->SetTuple(finite[j], src->GetTuple(static_cast<vtkIdType>(j)));
    }
    if (std::string(name) == "Normals")
    {
      result->GetPointData()->SetNormals(full);
    }
    else
    {
      result->GetPointData()->AddArray(full);
    }
  }
  return result;
}
