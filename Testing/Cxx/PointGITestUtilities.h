// Shared set-up of the C++ tests: a built-in scene's spot light on a
// vtkPointGIPass and its camera on a vtkCamera.
#ifndef PointGITestUtilities_h
#define PointGITestUtilities_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGISceneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

/// Relative RMSE of image a against image b (sum of squared differences over
/// sum of squares of b); 1e30 when the sizes differ or b is empty.
inline double PointGIRelRMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return 1e30;
  }
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    num += (a[i] - b[i]) * (a[i] - b[i]);
    den += b[i] * b[i];
  }
  return std::sqrt(num / std::max(den, 1e-30));
}

inline void PointGIUseSceneLight(vtkPointGISceneSource* scene, vtkPointGIPass* gi)
{
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  gi->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  gi->SetLightPosition(lp);
  gi->SetLightFocalPoint(lf);
  gi->SetLightCutoffAngle(cutoff);
  gi->SetLightBeamAngle(beam);
  gi->SetLightIntensity(intensity);
}

inline void PointGIUseSceneCamera(vtkPointGISceneSource* scene, vtkCamera* cam)
{
  double cp[3], cf[3], up[3], angle;
  scene->GetDefaultCamera(cp, cf, up, angle);
  cam->SetPosition(cp);
  cam->SetFocalPoint(cf);
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);
}

// Flux of a spot per unit intensity [sr]: 2 pi int_0^cutoff falloff(theta)
// sin(theta) dtheta, with the linear-in-angle profile of pgiSpotFalloff
// (angles in radians).
inline double PointGISpotSolidAngle(double beam, double cutoff)
{
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    double t = (i + 0.5) * cutoff / n;
    double f = t <= beam ? 1.0 : (cutoff - t) / (cutoff - beam);
    sum += f * std::sin(t) * cutoff / n;
  }
  return 2.0 * 3.14159265358979323846 * sum;
}

// Statistics of the red radiance over the wall pixels of the sphere furnace
// more than 10 degrees outside the spot's cone (its lit cap and a margin).
struct PointGIFurnaceWall
{
  double Mean = 0.0;
  double Deviation = 0.0; ///< standard deviation over the pixels
  int Pixels = 0;
  int NonFinite = 0;
  bool Valid = false; ///< the HDR image and positions could be read
};
inline PointGIFurnaceWall PointGIMeasureFurnaceWall(
  vtkPointGIPass* gi, vtkRenderer* ren, vtkPointGISceneSource* scene)
{
  PointGIFurnaceWall r;
  std::vector<float> hdr, pos;
  int w, h, pw, ph;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || !gi->ReadResource(ren, "camera-position", pos, pw, ph))
  {
    return r;
  }
  r.Valid = true;
  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  const double* origin = gi->GetPointBuffer()->GetOrigin();
  double axis[3] = { lf[0] - lp[0], lf[1] - lp[1], lf[2] - lp[2] };
  double an = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < w * h; ++i)
  {
    const float* p = &pos[4 * i];
    if (p[3] <= 0.0f)
    {
      continue;
    }
    double d[3] = { p[0] + origin[0] - lp[0], p[1] + origin[1] - lp[1], p[2] + origin[2] - lp[2] };
    double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double c = (d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2]) / (dn * an);
    double theta = std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / 3.14159265358979323846;
    if (theta < cutoff + 10.0)
    {
      continue;
    }
    const double v = hdr[3 * i];
    if (!std::isfinite(v))
    {
      ++r.NonFinite;
      continue;
    }
    sum += v;
    sum2 += v * v;
    ++r.Pixels;
  }
  r.Mean = r.Pixels ? sum / r.Pixels : 0.0;
  r.Deviation = r.Pixels ? std::sqrt(std::max(0.0, sum2 / r.Pixels - r.Mean * r.Mean)) : 0.0;
  return r;
}

// The usual test set-up for a built-in scene: its points as a GI actor, a
// vtkPointGIPass with the scene's spot light, a renderer with the scene's camera
// and an off-screen-sized window (no multisampling). Members are smart pointers.
struct PointGISceneView
{
  vtkSmartPointer<vtkPointGISceneSource> Scene;
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkPointGIPass> GI;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
};
inline PointGISceneView PointGIMakeSceneView(int scene, int points, int width, int height)
{
  PointGISceneView v;
  v.Scene = vtkSmartPointer<vtkPointGISceneSource>::New();
  v.Scene->SetScene(scene);
  v.Scene->SetNumberOfPoints(points);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(v.Scene->GetOutputPort());
  v.Actor = vtkSmartPointer<vtkActor>::New();
  v.Actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(v.Actor);
  v.GI = vtkSmartPointer<vtkPointGIPass>::New();
  v.GI->SetExposure(1.0); // the window images meet baselines at a fixed exposure
  PointGIUseSceneLight(v.Scene, v.GI);
  v.Renderer = vtkSmartPointer<vtkRenderer>::New();
  v.Renderer->AddActor(v.Actor);
  v.Renderer->SetPass(v.GI);
  PointGIUseSceneCamera(v.Scene, v.Renderer->GetActiveCamera());
  v.Window = vtkSmartPointer<vtkRenderWindow>::New();
  v.Window->SetMultiSamples(0);
  v.Window->SetSize(width, height);
  v.Window->AddRenderer(v.Renderer);
  return v;
}

// A trench along z, open at its ends and top: floor y = 0, |x| <= w/2, and walls
// x = +-w/2, 0 <= y <= h, normals inwards; points on a grid of `spacing`, each
// with Normals and a linear float "albedo" rho (the sky and linearity tests).
inline vtkSmartPointer<vtkPolyData> PointGITestTrench(
  double w, double h, double length, double spacing, double rho)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> albedo;
  albedo->SetName("albedo");
  albedo->SetNumberOfComponents(3);
  auto add = [&](double x, double y, double z, double nx, double ny, double nz) {
    pts->InsertNextPoint(x, y, z);
    normals->InsertNextTuple3(nx, ny, nz);
    albedo->InsertNextTuple3(rho, rho, rho);
  };
  const int nz = static_cast<int>(length / spacing);
  const int nx = static_cast<int>(w / spacing);
  const int ny = static_cast<int>(h / spacing);
  for (int k = 0; k < nz; ++k)
  {
    const double z = -0.5 * length + (k + 0.5) * spacing;
    for (int i = 0; i < nx; ++i)
    {
      add(-0.5 * w + (i + 0.5) * spacing, 0.0, z, 0, 1, 0);
    }
    for (int j = 0; j < ny; ++j)
    {
      const double y = (j + 0.5) * spacing;
      add(-0.5 * w, y, z, 1, 0, 0);
      add(0.5 * w, y, z, -1, 0, 0);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->GetPointData()->SetNormals(normals);
  pd->GetPointData()->AddArray(albedo);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  pd->SetVerts(verts);
  return pd;
}


#endif
