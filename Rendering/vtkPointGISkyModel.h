/**
 * @file   vtkPointGISkyModel.h
 * @brief  The sky dome: its luminance distributions and the directions the sky stage samples.
 *
 * The sky is set by its diffuse horizontal irradiance DHI [W/m^2]: the
 * irradiance it gives an open horizontal surface. Its radiance in a direction
 * is DHI times a relative distribution, normalised so that the sampled
 * directions give exactly DHI on that surface. The distributions
 * (ISO 15469 / CIE S 011 general sky, relative to the zenith):
 *   L(Z, chi) / L_z ~ f(chi) phi(Z),
 *   phi(Z) = 1 + a exp(b / cos Z)   (phi = 1 at the horizon),
 *   f(chi) = 1 + c (exp(d chi) - exp(d pi/2)) + e cos^2 chi,
 * Z the zenith angle of the sky element and chi its angle to the sun:
 * - UNIFORM: L constant (L = DHI / pi);
 * - CIE_OVERCAST: standard type 1, a = 4, b = -0.7, c = 0, d = -1, e = 0
 *   (the zenith three times as bright as the horizon, no sun dependence);
 * - CIE_CLEAR: standard type 12, a = -1, b = -0.32, c = 10, d = -3, e = 0.45
 *   (bright around the sun and at the horizon).
 *
 * The sky stage (vtkPointGISkyPass) takes K directions over the upper
 * hemisphere, uniform in solid angle and stratified: cos(theta_k) =
 * 1 - (k + 1/2) / K, azimuth k times the golden angle. Direction k carries the
 * weight w_k = s L_rel(d_k) 2 pi / K, with s such that sum_k w_k cos(theta_k)
 * = DHI, and a point with normal n receives
 *   E_sky = sum_k w_k V_k max(0, n . d_k)
 * (V_k its visibility along d_k); so an open horizontal surface gets DHI
 * exactly, for every K.
 *
 * Progressive still frame s > 0 (vtkPointGIPass::ProgressiveFrames) takes
 * another stratified set: cos(theta_k) = 1 - (k + u_s) / K with u_s the
 * fractional part of 1/2 + s / golden ratio, and every azimuth turned by
 * 2 pi times the fractional part of s / 1.32471795724 (the plastic number), so
 * the frames' mean samples the sky with K times the frames' directions.
 */
#ifndef vtkPointGISkyModel_h
#define vtkPointGISkyModel_h

#include "PointGIRenderingModule.h" // for export macro

#include <vector>

class POINTGIRENDERING_EXPORT vtkPointGISkyModel
{
public:
  enum Models
  {
    UNIFORM = 0,
    CIE_OVERCAST = 1,
    CIE_CLEAR = 2
  };

  /// The relative luminance (arbitrary scale) at zenith angle zenithRad, chiRad from the sun.
  static double RelativeLuminance(int model, double zenithRad, double chiRad);

  struct Sample
  {
    double Direction[3]; ///< unit, towards the sky (world)
    double Weight;       ///< W/m^2 per unit cosine: E = sum Weight V max(0, n . Direction)
    double Cosine;       ///< cos(theta), the direction's cosine to up: sum Weight Cosine = DHI
  };

  /**
   * The K stratified directions about `up` (unit) with their weights for a sky
   * of irradiance `dhi` (see the file's description); `towardSun` (unit) for
   * the clear sky's sun term; `sample` the progressive frame (0: the set above).
   */
  static std::vector<Sample> MakeSamples(
    int model, const double up[3], const double towardSun[3], int count, double dhi, int sample = 0);
};

#endif
