// Settings at their extremes: each works (a GI frame with finite HDR values
// and some light) or gives a clear error, never a crash or a silent black view.
//   VPLs 1 and 1024; ISM tile 8 and 512 (with 1024 VPLs: the atlas would be
//   16384 wide and the tile shrinks to fit 8192); interleave 8 (also with 1
//   VPL, where most sub-images get none); pull-push 0 and 8; shadow map 64 and
//   2048; 8 bounces (clamped to what vtkPointGIPass supports: 1 before issue 4
//   lands, 8 after); splat scale 1e-3 and 100; images of 1 x 1 and 4096 x 4096
//   (or the context's limit if smaller), the large one off-screen.
#include "PointGIStressUtilities.h"

#include <chrono>
#include <functional>

namespace
{
struct Setting
{
  const char* Name;
  std::function<void(PointGIStressRig&)> Apply;
  int Width = 96, Height = 72;
  bool Offscreen = false;
  vtkIdType Points = 20000;
};
}

int TestPointGIStressExtremeSettings(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;

  GLint maxTex = 0, maxView[2] = { 0, 0 };
  {
    PointGIStressRig probe(8, 8);
    vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::PLANE, 100, 1);
    probe.SetData(pd);
    probe.Window->Render();
    probe.Window->MakeCurrent();
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxView);
  }
  const int big = std::min({ 4096, static_cast<int>(maxTex), static_cast<int>(maxView[0]),
    static_cast<int>(maxView[1]) });
  std::cout << "GL_MAX_TEXTURE_SIZE " << maxTex << ", GL_MAX_VIEWPORT_DIMS " << maxView[0] << " x "
            << maxView[1] << "; large image " << big << " x " << big << "\n";

  std::vector<Setting> settings = {
    { "vpls-1", [](PointGIStressRig& r) { r.GI->SetNumberOfVPLs(1); } },
    { "vpls-1024", [](PointGIStressRig& r) { r.GI->SetNumberOfVPLs(1024); } },
    { "ism-8", [](PointGIStressRig& r) { r.GI->SetISMResolution(8); } },
    { "ism-512-vpls-1024",
      [](PointGIStressRig& r) {
        r.GI->SetISMResolution(512);
        r.GI->SetNumberOfVPLs(1024);
      } },
    { "interleave-8", [](PointGIStressRig& r) { r.GI->SetInterleave(8); } },
    { "interleave-8-vpls-1",
      [](PointGIStressRig& r) {
        r.GI->SetInterleave(8);
        r.GI->SetNumberOfVPLs(1);
      } },
    { "pull-push-0", [](PointGIStressRig& r) { r.GI->SetPullPushIterations(0); } },
    { "pull-push-8", [](PointGIStressRig& r) { r.GI->SetPullPushIterations(8); } },
    { "shadow-map-64", [](PointGIStressRig& r) { r.GI->SetShadowMapResolution(64); } },
    // 8192 (the maximum) needs a 2.5 GB light G-buffer on llvmpipe; 2048 is the largest run here.
    { "shadow-map-2048", [](PointGIStressRig& r) { r.GI->SetShadowMapResolution(2048); } },
    // 8 bounces: vtkPointGIPass::SetBounces clamps to its supported range (1
    // before issue 4 lands, 8 after); either way the frame must work.
    { "bounces-8", [](PointGIStressRig& r) { r.GI->SetBounces(8); } },
    { "splat-scale-0.001",
      [](PointGIStressRig& r) { r.Actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), 1e-3); } },
    { "splat-scale-100",
      [](PointGIStressRig& r) { r.Actor->GetPropertyKeys()->Set(vtkPointGIPass::SPLAT_SCALE(), 100.0); },
      64, 48, false, 1000 },
    { "image-1x1", [](PointGIStressRig&) {}, 1, 1 },
    { "image-large-direct", [](PointGIStressRig& r) { r.GI->SetBounces(0); }, big, big, true },
    { "image-large-gi",
      [](PointGIStressRig& r) {
        r.GI->SetNumberOfVPLs(4);
        r.GI->SetInterleave(1);
      },
      big, big, true },
  };
  for (const Setting& st : settings)
  {
    caught.Messages->Reset();
    auto t0 = std::chrono::steady_clock::now();
    PointGIStressRig rig(st.Width, st.Height, st.Offscreen);
    vtkSmartPointer<vtkPolyData> pd =
      PointGIStressScene(vtkPointGISceneSource::CORNELL, st.Points, 1);
    rig.SetData(pd);
    const double t[3] = { 0, 0, 0 };
    PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t);
    rig.GI->SetBounces(1);
    st.Apply(rig);
    std::vector<float> hdr;
    const bool ran = rig.Render(hdr);
    PointGIStressStats s = PointGIStressImageStats(hdr);
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::cout << st.Name << ": " << st.Width << "x" << st.Height << ", bounces "
              << rig.GI->GetBounces() << ", GI frame " << (ran ? "yes" : "no") << ", lit pixels "
              << s.Lit << ", max " << s.Max << ", non-finite " << s.NonFinite << ", " << ms
              << " ms\n";
    caught.Dump(st.Name);
    const bool clearError = caught.Messages->Errors > 0 && !ran;
    POINTGI_STRESS_CHECK((ran && s.NonFinite == 0 && s.Lit > 0 && caught.Messages->Errors == 0) ||
        clearError,
      st.Name << ": neither a working frame nor a clear error");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
