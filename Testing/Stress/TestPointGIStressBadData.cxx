// Broken point clouds and bad settings: none may crash, hang, flood the
// output with messages, or put a NaN or Inf into the HDR image.
//
//  case                          expected
//  nan-inf-positions             dropped; one warning with the count, not repeated next frame
//  bad-normals (zero, NaN)       drawn facing the viewer; one warning naming normal estimation
//  no-normals                    the same
//  empty                         nothing drawn, no GI frame, no error
//  one-point                     a splat, finite
//  coincident                    a splat, finite
//  duplicates                    (every point twice) the same direct image as the original
//  non-point-cells               (triangles, lines) their points are used
//  albedo-out-of-range           (-1, 5, NaN, Inf) clamped to [0, 1]: the image of the clamped albedo
//  bad-light                     negative, NaN and Inf intensity rejected with one error each,
//                                previous value kept; NaN/Inf/negative colour, NaN position and
//                                NaN angles: the HDR stays finite
//  bad-material                  NaN/Inf/negative specular and shininess, NaN splat scale: finite
#include "PointGIStressUtilities.h"

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkSphereSource.h"

#include <limits>

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

vtkSmartPointer<vtkPolyData> Cornell(vtkIdType n = 20000)
{
  return PointGIStressScene(vtkPointGISceneSource::CORNELL, n, 1);
}

void UseCornellView(PointGIStressRig& rig)
{
  const double t[3] = { 0, 0, 0 };
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
}

// Renders `data` twice; checks a finite HDR image and at most `maxMessages`
// messages in all. Returns the stats of the second frame.
PointGIStressStats RenderChecked(const char* name, vtkDataObject* data, int& failures,
  PointGIStressCatch& caught, int maxMessages, bool expectFrame = true, int bounces = 1,
  std::vector<float>* image = nullptr, PointGIStressRig* useRig = nullptr)
{
  std::unique_ptr<PointGIStressRig> own;
  if (!useRig)
  {
    own.reset(new PointGIStressRig(96, 72));
    useRig = own.get();
    UseCornellView(*useRig);
  }
  PointGIStressRig& rig = *useRig;
  rig.GI->SetBounces(bounces);
  rig.SetData(data);
  std::vector<float> hdr;
  const bool ran1 = rig.Render(hdr);
  const bool ran2 = rig.Render(hdr);
  PointGIStressStats s = PointGIStressImageStats(hdr);
  std::cout << name << ": GI frame " << (ran2 ? "yes" : "no") << ", points "
            << rig.GI->GetNumberOfGIPoints() << ", dropped "
            << rig.GI->GetPointBuffer()->GetNumberOfDroppedPoints() << ", without normals "
            << rig.GI->GetPointBuffer()->GetNumberOfPointsWithoutNormals() << ", lit pixels "
            << s.Lit << ", max " << s.Max << ", non-finite " << s.NonFinite << "\n";
  caught.Dump(name);
  POINTGI_STRESS_CHECK(ran1 == expectFrame && ran2 == expectFrame,
    name << ": GI frame ran " << ran1 << "/" << ran2 << ", expected " << expectFrame);
  POINTGI_STRESS_CHECK(s.NonFinite == 0, name << ": non-finite values in the HDR image");
  POINTGI_STRESS_CHECK(s.Negative == 0, name << ": negative values in the HDR image");
  POINTGI_STRESS_CHECK(caught.Messages->Errors + caught.Messages->Warnings <= maxMessages,
    name << ": " << caught.Messages->Errors + caught.Messages->Warnings
         << " messages (at most " << maxMessages << ")");
  if (image)
  {
    *image = hdr;
  }
  return s;
}
}

int TestPointGIStressBadData(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;

  // Reference: the intact cloud.
  std::vector<float> reference;
  {
    vtkSmartPointer<vtkPolyData> pd = Cornell();
    RenderChecked("intact", pd, failures, caught, 0, true, 0, &reference);
    caught.Messages->Reset();
  }

  // NaN / Inf positions.
  {
    vtkSmartPointer<vtkPolyData> pd = Cornell();
    vtkIdType bad = 0;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); i += 7)
    {
      double v = (i % 3 == 0) ? kNaN : ((i % 3 == 1) ? kInf : -kInf);
      double p[3];
      pd->GetPoint(i, p);
      p[i % 3] = v;
      pd->GetPoints()->SetPoint(i, p);
      ++bad;
    }
    pd->GetPoints()->Modified();
    RenderChecked("nan-inf-positions", pd, failures, caught, 1);
    POINTGI_STRESS_CHECK(caught.Messages->Warnings == 1 &&
        caught.Messages->Contains(std::to_string(bad).c_str()),
      "nan-inf-positions: expected one warning with the count " << bad);
    caught.Messages->Reset();
    // All points non-finite: nothing to draw, one warning.
    vtkSmartPointer<vtkPolyData> all = Cornell(2000);
    for (vtkIdType i = 0; i < all->GetNumberOfPoints(); ++i)
    {
      all->GetPoints()->SetPoint(i, kNaN, kNaN, kNaN);
    }
    RenderChecked("all-positions-nan", all, failures, caught, 1, false);
    caught.Messages->Reset();
  }

  // Zero-length and NaN normals; no normals at all.
  {
    vtkSmartPointer<vtkPolyData> pd = Cornell();
    vtkDataArray* n = pd->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); i += 5)
    {
      if (i % 2)
      {
        n->SetTuple3(i, 0, 0, 0);
      }
      else
      {
        n->SetTuple3(i, kNaN, 0, 1);
      }
    }
    RenderChecked("bad-normals", pd, failures, caught, 1);
    POINTGI_STRESS_CHECK(caught.Messages->Warnings == 1 && caught.Messages->Contains("normal"),
      "bad-normals: expected one warning about normals");
    caught.Messages->Reset();

    vtkSmartPointer<vtkPolyData> nn = Cornell();
    nn->GetPointData()->SetNormals(nullptr);
    nn->GetPointData()->RemoveArray("Normals");
    RenderChecked("no-normals", nn, failures, caught, 1);
    POINTGI_STRESS_CHECK(caught.Messages->Warnings == 1 && caught.Messages->Contains("Estimate normals"),
      "no-normals: expected one warning pointing to normal estimation");
    caught.Messages->Reset();
  }

  // Empty polydata, one point, all coincident, duplicates.
  {
    vtkNew<vtkPolyData> empty;
    RenderChecked("empty", empty, failures, caught, 1, false);
    caught.Messages->Reset();

    vtkNew<vtkPolyData> one;
    vtkNew<vtkPoints> p1;
    p1->InsertNextPoint(0.0, 1.0, -1.0);
    one->SetPoints(p1);
    RenderChecked("one-point", one, failures, caught, 1);
    caught.Messages->Reset();

    vtkSmartPointer<vtkPolyData> same = Cornell(5000);
    for (vtkIdType i = 0; i < same->GetNumberOfPoints(); ++i)
    {
      same->GetPoints()->SetPoint(i, 0.0, 0.5, -1.0);
    }
    RenderChecked("coincident", same, failures, caught, 0);
    caught.Messages->Reset();

    vtkSmartPointer<vtkPolyData> base = Cornell();
    vtkSmartPointer<vtkPolyData> dup = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> nrm;
    nrm->SetName("Normals");
    nrm->SetNumberOfComponents(3);
    vtkNew<vtkFloatArray> alb;
    alb->SetName("albedo");
    alb->SetNumberOfComponents(3);
    for (int copy = 0; copy < 2; ++copy)
    {
      for (vtkIdType i = 0; i < base->GetNumberOfPoints(); ++i)
      {
        pts->InsertNextPoint(base->GetPoint(i));
        nrm->InsertNextTuple(base->GetPointData()->GetNormals()->GetTuple(i));
        alb->InsertNextTuple(base->GetPointData()->GetArray("albedo")->GetTuple(i));
      }
    }
    dup->SetPoints(pts);
    dup->GetPointData()->SetNormals(nrm);
    dup->GetPointData()->AddArray(alb);
    std::vector<float> img;
    RenderChecked("duplicates", dup, failures, caught, 0, true, 0, &img);
    const double e = PointGIStressRelRMSE(img, reference);
    std::cout << "duplicates: direct relRMSE against the intact cloud " << e << "\n";
    POINTGI_STRESS_CHECK(e <= 0.05, "duplicates: the image changed, relRMSE " << e);
    RenderChecked("duplicates-gi", dup, failures, caught, 0, true, 1);
    caught.Messages->Reset();
  }

  // Non-point cells: a triangulated sphere (with normals) and its edges as lines.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.0, 1.0, -0.5);
    sphere->SetRadius(0.4);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(96);
    sphere->Update();
    PointGIStressStats s =
      RenderChecked("triangles", sphere->GetOutput(), failures, caught, 0, true, 1);
    POINTGI_STRESS_CHECK(s.Lit > 50, "triangles: its points were not drawn");
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(sphere->GetOutput()->GetPoints());
    lines->GetPointData()->ShallowCopy(sphere->GetOutput()->GetPointData());
    vtkNew<vtkCellArray> ca;
    for (vtkIdType i = 0; i + 1 < lines->GetNumberOfPoints(); i += 2)
    {
      vtkIdType ids[2] = { i, i + 1 };
      ca->InsertNextCell(2, ids);
    }
    lines->SetLines(ca);
    s = RenderChecked("lines", lines, failures, caught, 0, true, 1);
    POINTGI_STRESS_CHECK(s.Lit > 50, "lines: its points were not drawn");
    caught.Messages->Reset();
  }

  // Albedo outside [0, 1]: the same image as the clamped albedo.
  {
    vtkSmartPointer<vtkPolyData> bad = Cornell();
    vtkSmartPointer<vtkPolyData> clamped = Cornell();
    vtkDataArray* a = bad->GetPointData()->GetArray("albedo");
    vtkDataArray* c = clamped->GetPointData()->GetArray("albedo");
    const double values[6] = { -1.0, 5.0, kNaN, kInf, -kInf, 1e30 };
    const double clampedValues[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); i += 3)
    {
      const int k = static_cast<int>((i / 3) % 6);
      a->SetComponent(i, k % 3, values[k]);
      c->SetComponent(i, k % 3, clampedValues[k]);
    }
    std::vector<float> ib, ic;
    RenderChecked("albedo-out-of-range", bad, failures, caught, 0, true, 1, &ib);
    RenderChecked("albedo-clamped", clamped, failures, caught, 0, true, 1, &ic);
    const double e = PointGIStressRelRMSE(ib, ic);
    std::cout << "albedo-out-of-range against pre-clamped albedo: relRMSE " << e << "\n";
    POINTGI_STRESS_CHECK(e <= 1e-6, "albedo-out-of-range: not the image of the clamped albedo");
    caught.Messages->Reset();
  }

  // Bad light settings.
  {
    PointGIStressRig rig(96, 72);
    UseCornellView(rig);
    vtkSmartPointer<vtkPolyData> pd = Cornell();
    const double keep = rig.GI->GetLightIntensity();
    const double rejected[3] = { -1.0, kNaN, kInf };
    for (double v : rejected)
    {
      caught.Messages->Reset();
      rig.GI->SetLightIntensity(v);
      POINTGI_STRESS_CHECK(rig.GI->GetLightIntensity() == keep, "intensity " << v << " was accepted");
      POINTGI_STRESS_CHECK(caught.Messages->Errors == 1 && caught.Messages->Contains("LightIntensity"),
        "intensity " << v << ": expected one error naming LightIntensity");
    }
    caught.Messages->Reset();
    RenderChecked("after-rejected-intensity", pd, failures, caught, 0, true, 1, nullptr, &rig);

    struct LightCase
    {
      const char* Name;
      double Color[3];
      double Position[3];
      double Cutoff, Beam;
    };
    const LightCase lc[] = {
      { "light-color-inf", { kInf, 1, 1 }, { 0, 1.95, 0 }, 50, 40 },
      { "light-color-nan", { kNaN, 1, 1 }, { 0, 1.95, 0 }, 50, 40 },
      { "light-color-negative", { -1, 1, 1 }, { 0, 1.95, 0 }, 50, 40 },
      { "light-position-nan", { 1, 1, 1 }, { kNaN, 1.95, 0 }, 50, 40 },
      { "light-position-inf", { 1, 1, 1 }, { 0, kInf, 0 }, 50, 40 },
      { "light-at-focal-point", { 1, 1, 1 }, { 0, 0, 0 }, 50, 40 },
      { "light-cutoff-nan", { 1, 1, 1 }, { 0, 1.95, 0 }, kNaN, 40 },
      { "light-beam-nan", { 1, 1, 1 }, { 0, 1.95, 0 }, 50, kNaN },
    };
    for (const LightCase& c : lc)
    {
      PointGIStressRig r2(96, 72);
      UseCornellView(r2);
      caught.Messages->Reset();
      r2.GI->SetLightColor(const_cast<double*>(c.Color));
      r2.GI->SetLightPosition(const_cast<double*>(c.Position));
      r2.GI->SetLightCutoffAngle(c.Cutoff);
      r2.GI->SetLightBeamAngle(c.Beam);
      PointGIStressStats s = RenderChecked(c.Name, pd, failures, caught, 1, true, 1, nullptr, &r2);
      const bool bad = std::string(c.Name) != "light-at-focal-point" &&
        std::string(c.Name) != "light-color-negative" && std::string(c.Name) != "light-color-nan";
      (void)s;
      if (bad)
      {
        POINTGI_STRESS_CHECK(caught.Messages->Errors == 1, c.Name << ": expected one error");
      }
    }
    caught.Messages->Reset();
  }

  // Bad material and per-prop settings; bad double settings of the pass.
  {
    vtkSmartPointer<vtkPolyData> pd = Cornell();
    struct MatCase
    {
      const char* Name;
      double Specular, Power, Splat;
    };
    const MatCase mc[] = { { "specular-nan", kNaN, 10, 1 }, { "specular-inf", kInf, 10, 1 },
      { "specular-negative", -1, 10, 1 }, { "shininess-nan", 0.5, kNaN, 1 },
      { "shininess-inf", 0.5, kInf, 1 }, { "shininess-zero", 0.5, 0.0, 1 },
      { "shininess-negative", 0.5, -5.0, 1 }, { "splat-scale-nan", 0.0, 1, kNaN },
      { "splat-scale-inf", 0.0, 1, kInf }, { "splat-scale-zero", 0.0, 1, 0.0 } };
    for (const MatCase& c : mc)
    {
      PointGIStressRig r2(96, 72);
      UseCornellView(r2);
      r2.Actor->GetProperty()->SetSpecular(c.Specular);
      r2.Actor->GetProperty()->SetSpecularPower(c.Power);
      r2.Actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), c.Splat);
      caught.Messages->Reset();
      RenderChecked(c.Name, pd, failures, caught, 0, true, 1, nullptr, &r2);
    }
    struct PassCase
    {
      const char* Name;
      void (*Apply)(vtkPointGIPass*);
    };
    const PassCase pc[] = {
      { "geometry-clamp-nan", [](vtkPointGIPass* g) { g->SetGeometryClamp(kNaN); } },
      { "ism-bias-nan", [](vtkPointGIPass* g) { g->SetISMBias(kNaN); } },
      { "shadow-bias-nan", [](vtkPointGIPass* g) { g->SetShadowBias(kNaN); } },
      { "exposure-nan", [](vtkPointGIPass* g) { g->SetExposure(kNaN); } },
      { "exposure-inf", [](vtkPointGIPass* g) { g->SetExposure(kInf); } },
    };
    for (const PassCase& c : pc)
    {
      PointGIStressRig r2(96, 72);
      UseCornellView(r2);
      caught.Messages->Reset();
      c.Apply(r2.GI);
      const bool nan = std::string(c.Name).find("nan") != std::string::npos;
      POINTGI_STRESS_CHECK(caught.Messages->Errors == (nan ? 1 : 0),
        c.Name << ": expected " << (nan ? 1 : 0) << " error(s) from the setter, got "
               << caught.Messages->Errors);
      caught.Messages->Reset();
      PointGIStressStats s = RenderChecked(c.Name, pd, failures, caught, 0, true, 1, nullptr, &r2);
      POINTGI_STRESS_CHECK(s.Lit >= 6000, c.Name << ": the image lost its light (" << s.Lit << " lit pixels)");
    }
    caught.Messages->Reset();
  }

  std::cout << (failures ? "FAILURES: " : "all bad-data cases passed") << (failures ? std::to_string(failures) : "") << "\n";
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
