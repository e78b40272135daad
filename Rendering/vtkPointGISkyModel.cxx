#include "vtkPointGISkyModel.h"

#include "vtkMath.h"
#include "vtkPointGIFaults.h"

#include <algorithm>
#include <cmath>

double vtkPointGISkyModel::RelativeLuminance(int model, double zenithRad, double chiRad)
{
  if (model == UNIFORM)
  {
    return 1.0;
  }
  double a = 4.0, b = -0.7, c = 0.0, d = -1.0, e = 0.0; // CIE type 1: standard overcast
  if (model == CIE_CLEAR)
  {
    a = -1.0; // CIE type 12: standard clear sky, low turbidity
    b = -0.32;
    c = 10.0;
    d = -3.0;
    e = 0.45;
  }
  const double cz = std::cos(zenithRad);
  const double phi = cz > 1e-6 ? 1.0 + a * std::exp(b / cz) : 1.0;
  const double cx = std::cos(chiRad);
  const double f = 1.0 + c * (std::exp(d * chiRad) - std::exp(d * vtkMath::Pi() / 2.0)) + e * cx * cx;
  return std::max(0.0, f * phi);
}

std::vector<vtkPointGISkyModel::Sample> vtkPointGISkyModel::MakeSamples(
  int model, const double upIn[3], const double towardSun[3], int count, double dhi, int sample)
{
  double up[3] = { upIn[0], upIn[1], upIn[2] };
  if (!(vtkMath::Normalize(up) > 0.0))
  {
    up[0] = up[1] = 0.0;
    up[2] = 1.0;
  }
  double e1[3], e2[3];
  vtkMath::Perpendiculars(up, e1, e2, 0.0);
  count = std::max(1, count);
  const double golden = vtkMath::Pi() * (3.0 - std::sqrt(5.0)); // radians
  std::vector<Sample> samples(static_cast<size_t>(count));
  // Progressive frame s: another place in each stratum and a turn of every azimuth.
  const double shift = sample <= 0 ? 0.5 : std::fmod(0.5 + sample * 0.6180339887498949, 1.0);
  const double turn =
    sample <= 0 ? 0.0 : 2.0 * vtkMath::Pi() * std::fmod(sample * 0.7548776662466927, 1.0);
  double horizontal = 0.0;
  for (int k = 0; k < count; ++k)
  {
    const double ct = 1.0 - (k + shift) / count;
    const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    const double ph = golden * k + turn;
    Sample& s = samples[static_cast<size_t>(k)];
    for (int i = 0; i < 3; ++i)
    {
      s.Direction[i] = st * std::cos(ph) * e1[i] + st * std::sin(ph) * e2[i] + ct * up[i];
    }
    const double chi = std::acos(std::max(-1.0, std::min(1.0, vtkMath::Dot(s.Direction, towardSun))));
    s.Weight = RelativeLuminance(model, std::acos(ct), chi) * 2.0 * vtkMath::Pi() / count;
    s.Cosine = ct;
    horizontal += s.Weight * ct;
  }
  double scale = horizontal > 0.0 ? dhi / horizontal : 0.0;
  if (vtkPointGIFaultActive("sky-scale")) // a planted fault (vtkPointGIFaults.h)
  {
    scale *= vtkMath::Pi();
  }
  for (Sample& s : samples)
  {
    s.Weight *= scale;
  }
  return samples;
}
