// Analytic check of direct lighting: a flat point plane (y = 0, albedo rho)
// under a spot light. For each pixel whose surface point P lies on the floor,
// the HDR radiance must equal
//     L = rho / pi * I * falloff(theta) * cos(theta_surface) / d^2
// within 1% inside the beam and in the falloff band, be 0 beyond the cutoff,
// and be 0 in the umbra of the occluder square between the light and the floor.
// The expected value is computed on the CPU with the same formula header the
// shaders use (Shaders/pointgi_formulas.glsl through vtkPointGIFormulas.h),
// and P from the pixel-centre ray of the same camera matrices.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "PointGITestUtilities.h"
#include "vtkPointGIFormulas.h"
#include "vtkPointGIPass.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGISceneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <vector>

int TestPointGIAnalyticPlane(int, char*[])
{
  const int W = 240, H = 240;
  vtkNew<vtkPointGISceneSource> scene;
  scene->SetScene(vtkPointGISceneSource::PLANE);
  scene->SetNumberOfPoints(90000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkPointGIPass::MarkGIProp(actor);

  double lp[3], lf[3], cutoff, beam, intensity;
  scene->GetDefaultLight(lp, lf, cutoff, beam, intensity);
  vtkNew<vtkPointGIPass> gi;
  PointGIUseSceneLight(scene, gi);
  gi->SetBounces(0); // direct light only

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetPass(gi);
  double cp[3], cf[3], up[3], angle;
  scene->GetDefaultCamera(cp, cf, up, angle);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(cp);
  cam->SetFocalPoint(cf);
  cam->SetViewUp(up);
  cam->SetViewAngle(angle);
  // From the +x side, so that the occluder's umbra on the floor is in view.
  cam->SetPosition(2.5, 6.0, 0.0);
  cam->SetFocalPoint(0.4, 0.0, 0.0);
  cp[0] = 2.5;
  cp[1] = 6.0;
  cp[2] = 0.0;
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(W, H);
  win->AddRenderer(ren);
  win->Render();

  std::vector<float> hdr;
  int w = 0, h = 0;
  if (!gi->ReadHDRImage(ren, hdr, w, h) || w != W || h != H)
  {
    std::cerr << "no HDR image\n";
    return EXIT_FAILURE;
  }

  // Pixel-centre rays from the inverse of the same world -> clip matrix.
  vtkNew<vtkMatrix4x4> inv;
  inv->DeepCopy(cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  inv->Invert();
  auto unproject = [&](double x, double y, double z, double out[3]) {
    double in[4] = { x, y, z, 1.0 }, o[4];
    inv->MultiplyPoint(in, o);
    for (int i = 0; i < 3; ++i)
    {
      out[i] = o[i] / o[3];
    }
  };
  const double radius = gi->GetPointBuffer()->GetMaximumRadius();
  const double rho = vtkPointGISceneSource::PlaneAlbedo;
  const double yo = vtkPointGISceneSource::PlaneOccluderHeight;
  // occluder square x in [0.4, 0.8], z in [-0.2, 0.2]
  auto inSquare = [](double x, double z, double margin) {
    return x >= 0.4 - margin && x <= 0.8 + margin && z >= -0.2 - margin && z <= 0.2 + margin;
  };
  const glm::vec3 L(lp[0], lp[1], lp[2]);
  glm::vec3 axis = glm::normalize(glm::vec3(lf[0] - lp[0], lf[1] - lp[1], lf[2] - lp[2]));
  const float beamR = static_cast<float>(beam * M_PI / 180.0);
  const float cutR = static_cast<float>(cutoff * M_PI / 180.0);
  const double Lmax = rho / M_PI * intensity / (lp[1] * lp[1]);

  int nBeam = 0, nBand = 0, nOut = 0, nUmbra = 0, bad = 0;
  double worstRel = 0.0;
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double a[3], b[3];
      double nx = (i + 0.5) / W * 2.0 - 1.0, ny = (j + 0.5) / H * 2.0 - 1.0;
      unproject(nx, ny, -1.0, a);
      unproject(nx, ny, 1.0, b);
      double dir[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      // Skip pixels that see the occluder (or near its edge).
      double to = (yo - a[1]) / dir[1];
      if (inSquare(a[0] + to * dir[0], a[2] + to * dir[2], 2.0 * radius))
      {
        continue;
      }
      double t = (0.0 - a[1]) / dir[1];
      glm::vec3 P(a[0] + t * dir[0], 0.0, a[2] + t * dir[2]);
      if (std::fabs(P.x) > 2.0 - 2.0 * radius || std::fabs(P.z) > 2.0 - 2.0 * radius)
      {
        continue;
      }
      // Where the segment P -> light crosses the occluder's plane.
      double s = (yo - P.y) / (L.y - P.y);
      double cx = P.x + s * (L.x - P.x), cz = P.z + s * (L.z - P.z);
      const double pen = 4.0 * radius + 0.05; // splat size + shadow-map filtering
      bool umbra = inSquare(cx, cz, -pen);
      bool penumbra = !umbra && inSquare(cx, cz, pen);
      if (penumbra)
      {
        continue;
      }
      glm::vec3 V = glm::normalize(glm::vec3(cp[0], cp[1], cp[2]) - P);
      glm::vec3 E = pointgi::pgiSpotRadiance(P, glm::vec3(0, 1, 0), V, glm::vec3(rho), 0.0f,
        1.0f, L, axis, glm::vec3(intensity), beamR, cutR);
      const float* g = &hdr[3 * (static_cast<size_t>(j) * W + i)];
      float theta = std::acos(glm::dot(glm::normalize(P - L), axis));
      const float edge = 0.01f; // radians: pixels this close to the beam or cutoff edge are skipped
      if (std::fabs(theta - cutR) < edge || std::fabs(theta - beamR) < edge)
      {
        continue;
      }
      double expected = umbra ? 0.0 : E.x;
      double got = g[0];
      if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
      {
        ++bad;
        continue;
      }
      if (theta > cutR || umbra)
      {
        umbra ? ++nUmbra : ++nOut;
        if (got != 0.0)
        {
          if (bad < 5)
          {
            std::printf("pixel %d,%d expected 0 (%s), got %g\n", i, j, umbra ? "umbra" : "outside", got);
          }
          ++bad;
        }
        continue;
      }
      theta < beamR ? ++nBeam : ++nBand;
      double rel = std::fabs(got - expected) / expected;
      worstRel = std::max(worstRel, rel);
      if (rel > 0.01)
      {
        if (bad < 5)
        {
          std::printf("pixel %d,%d (%s) expected %g got %g (%.2f%%)\n", i, j,
            theta < beamR ? "beam" : "falloff", expected, got, 100 * rel);
        }
        ++bad;
      }
    }
  }
  std::printf("checked: %d in beam, %d in falloff band, %d beyond cutoff, %d in umbra; "
              "worst relative error %.4f%%; Lmax %g; %d failures\n",
    nBeam, nBand, nOut, nUmbra, 100 * worstRel, Lmax, bad);
  gi->ReleaseGraphicsResources(win);
  const bool enough = nBeam > 1000 && nBand > 1000 && nOut > 1000 && nUmbra > 50;
  if (!enough)
  {
    std::cerr << "too few pixels of some class were checked\n";
  }
  return (bad == 0 && enough) ? EXIT_SUCCESS : EXIT_FAILURE;
}
