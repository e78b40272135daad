// Specular transport (paper, figure 13): a glossy floor (ks 0.9, Phong
// shininess 200, diffuse albedo 0.02) under a spot throws the spot's mirror
// image onto a diffuse wall. Spot at L = (0, 1, 0.8) aimed at the origin,
// cutoff 20, beam 15 degrees: its mirror image in the floor is a spot at
// L' = (0, -1, 0.8) aimed along (0, 1, -0.8). Indirect light only. On the wall
// z = -1, the ratio of the mean radiance of the pixels inside the mirrored beam
// (angle to its axis under 12 degrees) to that of the wall pixels outside the
// mirrored cutoff (over 26 degrees) must exceed 50 for the glossy floor
// (measured: 584) and be more than 10x the same ratio for a diffuse floor of
// about the same reflectance (albedo 0.92, ks 0; measured 3.6), whose light
// spreads smoothly. Every valid VPL lies on the floor (the only
// lit surface).
#include "PointGITestUtilities.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> FloorAndWall(bool glossy)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> normals, albedo, ks, shin;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  albedo->SetName("albedo");
  albedo->SetNumberOfComponents(3);
  ks->SetName("specular");
  shin->SetName("shininess");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50000; ++i) // floor y = 0, x in [-1, 1], z in [-1, 1]
  {
    pts->InsertNextPoint(2 * u(rng) - 1, 0.0, 2 * u(rng) - 1);
    normals->InsertNextTuple3(0, 1, 0);
    const double a = glossy ? 0.02 : 0.92;
    albedo->InsertNextTuple3(a, a, a);
    ks->InsertNextValue(glossy ? 0.9f : 0.0f);
    shin->InsertNextValue(glossy ? 200.0f : 1.0f);
  }
  for (int i = 0; i < 40000; ++i) // wall z = -1, x in [-1, 1], y in [0, 2]
  {
    pts->InsertNextPoint(2 * u(rng) - 1, 2 * u(rng), -1.0);
    normals->InsertNextTuple3(0, 0, 1);
    albedo->InsertNextTuple3(0.8, 0.8, 0.8);
    ks->InsertNextValue(0.0f);
    shin->InsertNextValue(1.0f);
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->GetPointData()->SetNormals(normals);
  pd->GetPointData()->AddArray(albedo);
  pd->GetPointData()->AddArray(ks);
  pd->GetPointData()->AddArray(shin);
  return pd;
}

struct WallPeak
{
  double inside = 0, outside = 0;
  int nInside = 0, nOutside = 0;
  int vplsOnFloor = 0, vpls = 0;
};

WallPeak Render(bool glossy)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(FloorAndWall(glossy));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);
  vtkNew<vtkPointGIPass> gi;
  gi->SetLightMode(vtkPointGIPass::LIGHT_EXPLICIT);
  gi->SetLightPosition(0.0, 1.0, 0.8);
  gi->SetLightFocalPoint(0.0, 0.0, 0.0);
  gi->SetLightCutoffAngle(20.0);
  gi->SetLightBeamAngle(15.0);
  gi->SetLightIntensity(10.0);
  gi->SetBounces(1);
  gi->SetNumberOfVPLs(256);
  gi->SetDirectLighting(false);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 1.0, 2.0);
  cam->SetFocalPoint(0.0, 1.0, -1.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(60.0);
  ren->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(120, 120);
  win->AddRenderer(ren);
  win->Render();

  WallPeak r;
  std::vector<float> hdr, pos, vpl;
  int w, h, pw, ph, vw, vh;
  gi->ReadHDRImage(ren, hdr, w, h);
  gi->ReadResource(ren, "camera-position", pos, pw, ph);
  gi->ReadResource(ren, "vpl-position", vpl, vw, vh);
  const double* o = gi->GetPointBuffer()->GetOrigin();
  for (int j = 0; j < vw; ++j)
  {
    if (vpl[4 * j + 3] > 0.0f)
    {
      ++r.vpls;
      r.vplsOnFloor += std::fabs(vpl[4 * j + 1] + o[1]) < 0.05 ? 1 : 0;
    }
  }
  // The mirrored spot: apex L' = (0, -1, 0.8), axis (0, 1, -0.8).
  const double an = std::sqrt(1.0 + 0.64);
  for (int i = 0; i < w * h; ++i)
  {
    if (pos[4 * i + 3] <= 0.0f || std::fabs(pos[4 * i + 2] + o[2] + 1.0) > 0.02)
    {
      continue;
    }
    double d[3] = { pos[4 * i] + o[0], pos[4 * i + 1] + o[1] + 1.0, pos[4 * i + 2] + o[2] - 0.8 };
    double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double angle = std::acos((d[1] - 0.8 * d[2]) / (an * dn)) * 180.0 / M_PI;
    if (angle < 12.0)
    {
      r.inside += hdr[3 * i + 1];
      ++r.nInside;
    }
    else if (angle > 26.0)
    {
      r.outside += hdr[3 * i + 1];
      ++r.nOutside;
    }
  }
  r.inside /= std::max(1, r.nInside);
  r.outside /= std::max(1, r.nOutside);
  gi->ReleaseGraphicsResources(win);
  return r;
}
}

int TestPointGIGlossyHighlight(int, char*[])
{
  WallPeak g = Render(true);
  WallPeak d = Render(false);
  std::printf("glossy floor: wall inside the mirrored beam %.4g (%d px), outside its cutoff %.4g "
              "(%d px), ratio %.2f; VPLs on the floor %d of %d\n",
    g.inside, g.nInside, g.outside, g.nOutside, g.inside / g.outside, g.vplsOnFloor, g.vpls);
  std::printf("diffuse floor: inside %.4g, outside %.4g, ratio %.2f\n", d.inside, d.outside,
    d.inside / d.outside);
  bool ok = g.nInside > 200 && g.nOutside > 200 && g.outside > 0 && d.outside > 0 &&
    g.inside > 50.0 * g.outside &&
    g.inside / g.outside > 10.0 * (d.inside / d.outside) && g.vpls > 200 &&
    g.vplsOnFloor == g.vpls;
  std::printf("%s\n", ok ? "ok" : "FAIL");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
