// An OpenGL context lacking what PointGI needs, simulated with
// vtkPointGIPass::SetSimulateMissingCapability(true): one clear error (not one
// per frame), the GI props drawn by plain rendering (their own mappers): the
// view is not black, it shows as many points as VTK's own rendering does.
// Switching the setting off brings GI back.
// A cloud larger than the GPU holds (simulated with SetSimulatedGPUPointLimit): one
// warning with the numbers, a stratified subset drawn, an image close to the whole
// cloud's, and the user's data untouched (a struct-of-arrays array too: no GetVoidPointer,
// which would convert it in place).
#include "PointGIStressUtilities.h"

#include "vtkPointData.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <vector>

namespace
{
// Pixels of the window that are not the (black) background.
int CoveredPixels(vtkRenderWindow* win)
{
  int* size = win->GetSize();
  vtkNew<vtkUnsignedCharArray> px;
  win->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, px);
  int covered = 0;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    covered += (px->GetValue(3 * i) + px->GetValue(3 * i + 1) + px->GetValue(3 * i + 2)) > 0 ? 1 : 0;
  }
  return covered;
}
}

int TestPointGIStressMissingCapability(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;
  vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::CORNELL, 20000, 1);
  const double t[3] = { 0, 0, 0 };

  // VTK's own rendering of the same cloud, for comparison.
  int plain = 0;
  {
    PointGIStressRig rig(96, 72);
    rig.SetData(pd);
    PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
    rig.Renderer->SetPass(nullptr);
    rig.Window->Render();
    plain = CoveredPixels(rig.Window);
  }

  PointGIStressRig rig(96, 72);
  rig.SetData(pd);
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
  rig.GI->SetSimulateMissingCapability(true);
  caught.Messages->Reset();
  for (int f = 0; f < 5; ++f)
  {
    rig.Window->Render();
  }
  const int covered = CoveredPixels(rig.Window);
  std::cout << "simulated missing capability: GI frame " << rig.GI->GetLastFrameRanGI()
            << ", covered pixels " << covered << " (plain VTK rendering: " << plain << ")\n";
  caught.Dump("missing capability");
  POINTGI_STRESS_CHECK(!rig.GI->GetLastFrameRanGI(), "GI ran although the capability is missing");
  POINTGI_STRESS_CHECK(caught.Messages->Errors == 1 && caught.Messages->Contains("OpenGL 4.3") &&
      caught.Messages->Contains("plain"),
    "expected one error naming OpenGL 4.3 and the fallback");
  POINTGI_STRESS_CHECK(covered >= plain * 9 / 10 && covered > 0, "the fallback view is (partly) black");

  caught.Messages->Reset();
  rig.GI->SetSimulateMissingCapability(false);
  std::vector<float> hdr;
  POINTGI_STRESS_CHECK(rig.Render(hdr), "GI did not come back");
  POINTGI_STRESS_CHECK(PointGIStressImageStats(hdr).Lit > 0, "GI came back black");
  POINTGI_STRESS_CHECK(caught.Messages->Errors == 0, "errors after the capability came back");

  // More points than the GPU holds: a subset, one warning, the data untouched.
  const vtkIdType before = pd->GetNumberOfPoints();
  const vtkMTimeType mtime = pd->GetMTime();
  caught.Messages->Reset();
  rig.GI->SetSimulatedGPUPointLimit(before / 3);
  std::vector<float> subset;
  for (int f = 0; f < 3; ++f)
  {
    POINTGI_STRESS_CHECK(rig.Render(subset), "no GI frame with the GPU point limit");
  }
  const vtkIdType drawn = rig.GI->GetNumberOfGIPoints();
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < subset.size() && i < hdr.size(); ++i)
  {
    num += (subset[i] - hdr[i]) * (subset[i] - hdr[i]);
    den += hdr[i] * hdr[i];
  }
  const double e = std::sqrt(num / std::max(den, 1e-30));
  std::cout << "GPU point limit " << before / 3 << ": drew " << drawn << " of " << before
            << " points, relative RMSE to the whole cloud's image " << e << ", warnings "
            << caught.Messages->Warnings << "\n";
  caught.Dump("GPU point limit");
  POINTGI_STRESS_CHECK(drawn <= before / 3 && drawn >= before / 4, "the subset is not about a third");
  POINTGI_STRESS_CHECK(caught.Messages->Warnings == 1 && caught.Messages->Contains("exceed what this GPU holds") &&
      caught.Messages->Contains("subset"),
    "expected one warning naming the GPU limit and the subset");
  POINTGI_STRESS_CHECK(PointGIStressImageStats(subset).Lit > 0 && e < 0.25, "the subset's image is far off");
  POINTGI_STRESS_CHECK(pd->GetNumberOfPoints() == before && pd->GetMTime() == mtime, "the user's data were modified");

  // The same cloud with its albedo in a struct-of-arrays layout (as numpy-backed or some
  // readers' arrays are): its subset is the same subset, so the same image.
  {
    vtkNew<vtkPolyData> soa;
    soa->ShallowCopy(pd);
    vtkDataArray* albedo = pd->GetPointData()->GetArray("albedo");
    std::vector<std::vector<float>> planes(3, std::vector<float>(static_cast<size_t>(before)));
    for (vtkIdType i = 0; albedo && i < before; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        planes[c][static_cast<size_t>(i)] = static_cast<float>(albedo->GetComponent(i, c));
      }
    }
    vtkNew<vtkSOADataArrayTemplate<float>> split;
    split->SetName("albedo");
    split->SetNumberOfComponents(3);
    for (int c = 0; c < 3; ++c)
    {
      split->SetArray(c, planes[c].data(), before, true, true); // one buffer a component, kept here
    }
    soa->GetPointData()->RemoveArray("albedo");
    soa->GetPointData()->AddArray(split);
    rig.SetData(soa);
    caught.Messages->Reset();
    std::vector<float> soaImage;
    for (int f = 0; f < 3; ++f)
    {
      POINTGI_STRESS_CHECK(rig.Render(soaImage), "no GI frame with a struct-of-arrays albedo");
    }
    double n2 = 0.0, d2 = 0.0;
    for (size_t i = 0; i < soaImage.size() && i < subset.size(); ++i)
    {
      n2 += (soaImage[i] - subset[i]) * (soaImage[i] - subset[i]);
      d2 += subset[i] * subset[i];
    }
    const double e2 = std::sqrt(n2 / std::max(d2, 1e-30));
    std::cout << "struct-of-arrays albedo, GPU point limit: relative RMSE to the same subset's image " << e2
              << "\n";
    // The user's array is still in its own layout (GetVoidPointer would have converted it
    // to array-of-structs storage in place: GetComponentArrayPointer then returns null).
    const bool ownLayout = split->GetComponentArrayPointer(0) != nullptr;
    caught.Dump("struct-of-arrays albedo");
    POINTGI_STRESS_CHECK(ownLayout, "the user's struct-of-arrays albedo was converted in place");
    POINTGI_STRESS_CHECK(albedo && soaImage.size() == subset.size() && e2 < 1e-6,
      "a struct-of-arrays array's subset differs");
    // GetVoidPointer on it would warn and turn the user's array into array-of-structs storage.
    POINTGI_STRESS_CHECK(caught.Messages->Warnings == 0 && caught.Messages->Errors == 0,
      "the struct-of-arrays array's subset warned (the user's array touched?)");
    rig.SetData(pd);
  }
  rig.GI->SetSimulatedGPUPointLimit(0);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
