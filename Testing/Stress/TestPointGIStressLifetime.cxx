// Lifetime: 1000 frames with camera moves and 100 GI on/off toggles (50 by
// unmarking the prop, 50 by taking the pass off the renderer), then a resize
// every frame for 100 frames, then ReleaseGraphicsResources and a render
// again. Host memory (resident set, /proc/self/statm) and the number of live
// OpenGL objects (textures, buffers, framebuffers, renderbuffers, vertex
// arrays, programs, shaders, queries, probed with glIs*) must not grow, and the
// frame after the release must equal the frame before it.
#include "PointGIStressUtilities.h"

#include <chrono>

int TestPointGIStressLifetime(int, char*[])
{
  int failures = 0;
  PointGIStressCatch caught;
  PointGIStressRig rig(64, 64);
  vtkSmartPointer<vtkPolyData> pd = PointGIStressScene(vtkPointGISceneSource::CORNELL, 4000, 1);
  rig.SetData(pd);
  const double t0[3] = { 0, 0, 0 };
  PointGIStressPlaceSceneView(vtkPointGISceneSource::CORNELL, rig, 1.0, t0);
  rig.GI->SetBounces(1);
  rig.GI->SetNumberOfVPLs(32);
  rig.GI->SetISMResolution(16);
  rig.GI->SetShadowMapResolution(128);
  vtkCamera* cam = rig.Renderer->GetActiveCamera();
  const auto start = std::chrono::steady_clock::now();

  std::vector<float> before;
  PointGIStressGLObjects gl0, gl1, gl2, gl3, gl4, gl5;
  double rss0 = 0, rss1 = 0, rss2 = 0, rss3 = 0;
  int toggles = 0;
  for (int f = 0; f < 1000; ++f)
  {
    // Camera: a slow sway around the room's axis.
    cam->Azimuth((f / 50) % 2 ? -0.4 : 0.4);
    cam->Elevation((f / 70) % 2 ? -0.2 : 0.2);
    cam->OrthogonalizeViewUp();
    if (f % 10 == 5)
    {
      const bool on = (toggles % 2) == 1; // odd toggles switch GI back on
      if (toggles < 50)
      {
        vtkPointGIPass::MarkGIProp(rig.Actor, on);
      }
      else
      {
        rig.Renderer->SetPass(on ? rig.GI.Get() : nullptr);
      }
      ++toggles;
    }
    rig.Window->Render();
    if (f == 199)
    {
      gl0 = PointGIStressCountGLObjects(rig.Window);
      rss0 = PointGIStressRSS();
    }
    if (f == 599)
    {
      rss1 = PointGIStressRSS();
    }
  }
  gl1 = PointGIStressCountGLObjects(rig.Window);
  rss2 = PointGIStressRSS();
  std::cout << "1000 frames, " << toggles << " toggles: RSS " << rss0 / 1048576.0 << " MB (frame 200), "
            << rss1 / 1048576.0 << " MB (600), " << rss2 / 1048576.0 << " MB (1000)\n";
  gl0.Print(std::cout, "frame 200");
  gl1.Print(std::cout, "frame 1000");
  POINTGI_STRESS_CHECK(toggles == 100, "expected 100 toggles");
  POINTGI_STRESS_CHECK(rig.GI->GetLastFrameRanGI(), "GI is not on after an even number of toggles");
  POINTGI_STRESS_CHECK(gl1.Total() <= gl0.Total(), "GL objects grew over 800 frames");
  POINTGI_STRESS_CHECK(rss2 - rss0 <= 8.0 * 1048576.0, "host memory grew over 800 frames");

  // A resize every frame.
  for (int f = 0; f < 100; ++f)
  {
    rig.Window->SetSize(48 + (f * 7) % 41, 40 + (f * 13) % 37);
    rig.Window->Render();
    if (f == 49)
    {
      gl2 = PointGIStressCountGLObjects(rig.Window);
      rss3 = PointGIStressRSS();
    }
  }
  gl3 = PointGIStressCountGLObjects(rig.Window);
  const double rss4 = PointGIStressRSS();
  std::cout << "resizes: RSS " << rss3 / 1048576.0 << " MB (after 50), " << rss4 / 1048576.0
            << " MB (after 100)\n";
  gl2.Print(std::cout, "after 50 resizes");
  gl3.Print(std::cout, "after 100 resizes");
  POINTGI_STRESS_CHECK(gl3.Total() <= gl1.Total(), "GL objects grew with resizes");
  POINTGI_STRESS_CHECK(rss4 - rss3 <= 8.0 * 1048576.0, "host memory grew with resizes");

  // Release and render again.
  rig.Window->SetSize(64, 64);
  std::vector<float> after;
  // The per-point indirect cache holds light from the views of the frames
  // above; turning it off and on refills it from this view (as the release
  // does), so the two frames compare like with like.
  rig.GI->SetCacheIndirectLight(false);
  rig.Window->Render();
  rig.GI->SetCacheIndirectLight(true);
  POINTGI_STRESS_CHECK(rig.Render(before), "no GI frame before the release");
  rig.GI->ReleaseGraphicsResources(rig.Window);
  gl4 = PointGIStressCountGLObjects(rig.Window);
  POINTGI_STRESS_CHECK(rig.Render(after), "no GI frame after the release");
  gl5 = PointGIStressCountGLObjects(rig.Window);
  gl4.Print(std::cout, "released");
  gl5.Print(std::cout, "rendered again");
  const double e = PointGIStressRelRMSE(after, before);
  std::cout << "after the release: relRMSE to the frame before " << e << "\n";
  POINTGI_STRESS_CHECK(gl4.Total() < gl3.Total(), "ReleaseGraphicsResources freed nothing");
  POINTGI_STRESS_CHECK(gl5.Total() <= gl3.Total(), "GL objects grew after release + render");
  POINTGI_STRESS_CHECK(e <= 1e-6, "the frame after the release differs");
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "lifetime: " << seconds << " s\n";
  caught.Dump("lifetime");
  POINTGI_STRESS_CHECK(caught.Messages->Errors == 0, "errors were reported");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
