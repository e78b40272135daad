// Checks of the shared formula header (Shaders/pointgi_formulas.glsl) on the CPU:
// the spot profile is 1 inside the beam, linear in angle to 0 at the cutoff, 0
// beyond it; the Lambertian part integrates to the albedo; the normalized lobe
// reflects no more than its specular albedo; the octahedral normal encoding of
// the packed diffuse VPLs round-trips unit vectors to within 1e-6; the diffuse
// VPL formula with Phi f_Y precomputed equals the general one without a lobe.
#include "vtkPointGIFormulas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

int TestPointGIFormulas(int, char*[])
{
  using namespace pointgi;
  int failures = 0;
  auto check = [&](bool ok, const char* what, double got, double want) {
    if (!ok)
    {
      std::printf("FAIL %s: got %.9g, want %.9g\n", what, got, want);
      ++failures;
    }
  };
  const float beam = 0.3f, cutoff = 0.5f;
  float f0 = pgiSpotFalloff(std::cos(0.1f), beam, cutoff);
  check(std::fabs(f0 - 1.0f) < 1e-6f, "falloff inside the beam", f0, 1.0);
  float fmid = pgiSpotFalloff(std::cos(0.4f), beam, cutoff);
  check(std::fabs(fmid - 0.5f) < 1e-4f, "falloff halfway (linear in angle)", fmid, 0.5);
  float fq = pgiSpotFalloff(std::cos(0.45f), beam, cutoff);
  check(std::fabs(fq - 0.25f) < 1e-4f, "falloff at three quarters", fq, 0.25);
  float fout = pgiSpotFalloff(std::cos(0.51f), beam, cutoff);
  check(fout == 0.0f, "falloff beyond the cutoff", fout, 0.0);

  // Point light at distance 2 above a plane, on the axis: L = rho/pi * I / d^2.
  vec3 Lo = pgiSpotRadiance(vec3(0.0f), vec3(0, 1, 0), vec3(0, 1, 0), vec3(0.5f), 0.0f, 1.0f,
    vec3(0, 2, 0), vec3(0, -1, 0), vec3(4.0f), beam, cutoff);
  double want = 0.5 / M_PI * 4.0 / 4.0;
  check(std::fabs(Lo.x - want) < 1e-6 * want + 1e-9, "on-axis radiance", Lo.x, want);

  // Hemispherical integrals of f cos (uniform grid in theta, phi): the lobe's
  // directional albedo never exceeds ks, for shininess 1 to 1000 and views from
  // normal to grazing incidence.
  const vec3 N(0, 0, 1);
  for (float viewDeg : { 0.0f, 17.0f, 45.0f, 80.0f })
  {
    const float va = viewDeg * static_cast<float>(M_PI) / 180.0f;
    const vec3 V(std::sin(va), 0.0f, std::cos(va));
    for (float n : { 1.0f, 2.0f, 5.0f, 10.0f, 20.0f, 50.0f, 100.0f, 200.0f, 500.0f, 1000.0f })
    {
      double diffuse = 0.0, spec = 0.0;
      const int nt = 1500, np = 400;
      for (int it = 0; it < nt; ++it)
      {
        double th = (it + 0.5) * (M_PI / 2) / nt;
        for (int ip = 0; ip < np; ++ip)
        {
          double ph = (ip + 0.5) * 2 * M_PI / np;
          vec3 Ld(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
          double dw = std::sin(th) * (M_PI / 2 / nt) * (2 * M_PI / np);
          if (n == 1.0f)
          {
            diffuse += pgiBRDF(vec3(0.8f), 0.0f, n, N, Ld, V).x * std::cos(th) * dw;
          }
          spec += pgiSpecularLobe(N, Ld, V, 0.95f, n) * std::cos(th) * dw;
        }
      }
      if (n == 1.0f)
      {
        check(std::fabs(diffuse - 0.8) < 2e-3, "Lambertian albedo", diffuse, 0.8);
      }
      char what[96];
      std::snprintf(what, sizeof(what), "specular albedo <= ks (n = %g, view %g deg)", n, viewDeg);
      check(spec <= 0.95 * 1.002, what, spec, 0.95);
      std::printf("view %g deg, shininess %g: reflected fraction %.4f (ks 0.95)\n", viewDeg, n, spec);
    }
  }
  // Octahedral encoding: every octant, the poles and the seams.
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    const float a = 6.2831853f * static_cast<float>(i) / 2000.0f;
    const float z = -1.0f + 2.0f * static_cast<float>((i * 7919) % 2000) / 1999.0f;
    const float rxy = std::sqrt(std::max(0.0f, 1.0f - z * z));
    for (vec3 n : { vec3(rxy * std::cos(a), rxy * std::sin(a), z), vec3(0.0f, 0.0f, 1.0f),
           vec3(0.0f, 0.0f, -1.0f), vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f),
           normalize(vec3(1.0f, -1.0f, 0.0f)) })
    {
      const vec3 back = pgiOctDecode(pgiOctEncode(n));
      worst = std::max(worst, static_cast<double>(length(back - n)));
    }
  }
  check(worst < 1e-6, "octahedral round trip", worst, 0.0);
  // Diffuse VPL: Phi * albedo_Y / pi precomputed, against the general formula (ks_Y = 0).
  {
    const vec3 X(0.1f, 0.2f, 0.0f), NX(0.0f, 0.0f, 1.0f), V = normalize(vec3(0.2f, 0.1f, 1.0f));
    const vec3 Y(0.4f, -0.3f, 0.9f), NY = normalize(vec3(-0.2f, 0.3f, -1.0f));
    const vec3 albX(0.6f, 0.5f, 0.4f), albY(0.3f, 0.7f, 0.2f), flux(2.0f, 1.5f, 1.0f);
    const vec3 general = pgiVPLRadiance(X, NX, V, albX, 0.0f, 1.0f, Y, NY, albY, 0.0f, 1.0f,
      normalize(vec3(0.0f, 1.0f, 1.0f)), flux, 0.01f);
    const vec3 diffuse = pgiDiffuseVPLRadiance(X, NX, V, albX, 0.0f, 1.0f, Y, NY,
      flux * pgiBRDF(albY, 0.0f, 1.0f, NY, NY, NY), 0.01f);
    const double rel = length(general - diffuse) / std::max(1e-30f, length(general));
    check(length(general) > 0.0f && rel < 1e-6, "diffuse VPL formula", rel, 0.0);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
