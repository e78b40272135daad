#include "vtkPointGILevelOfDetail.h"

#include "vtkPointGIFaults.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

//------------------------------------------------------------------------------
bool vtkPointGILevelOfDetail::Select(const float* positions, const float* levels,
  const uint32_t* ids, vtkIdType count, const vtkPointGIView& view, const Options& o,
  Selection& out)
{
  out.List.clear(); // the vectors keep their capacity
  out.Visible = 0;
  out.MaxLevel = 0;
  out.PixelSpacing = 0.0;
  const float* M = view.WorldToClip; // column-major
  // Pixels per world unit at view depth w: f / w (f = the projection's y scale x H / 2).
  const double p11 = std::sqrt(double(M[1]) * M[1] + double(M[5]) * M[5] + double(M[9]) * M[9]);
  const double f = 0.5 * o.ViewportHeight * p11;
  if (!positions || !levels || count <= 0 || !(o.Spacing > 0.0) || !(f > 0.0) ||
    !(o.PixelSpacing > 0.0))
  {
    return false;
  }
  const uint32_t idMask = (1u << IdBits) - 1u;
  auto index = [ids](vtkIdType k) { return ids ? ids[k] : static_cast<uint32_t>(k); };
  if (static_cast<uint64_t>(ids ? 0 : count) > idMask)
  {
    return false;
  }
  int maxLevel = 0;
  for (vtkIdType k = 0; k < count; ++k)
  {
    const uint32_t i = index(k);
    if (i > idMask)
    {
      return false;
    }
    maxLevel = std::max(maxLevel, static_cast<int>(levels[i]));
  }
  maxLevel = std::min(maxLevel, 31);
  out.MaxLevel = maxLevel;

  // Each candidate's threshold t = level + log2(w / (spacing f)) - 1: with the target T,
  // the point is kept iff t < maxLevel - log2(T) (its level is at most the cut
  // ceil(maxLevel - log2(T) - log2(w / (spacing f)))). Outside the view: +inf.
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float>& t = out.Thresholds;
  t.resize(static_cast<size_t>(count));
  const double margin = 1.1; // splats whose centre is just outside still reach in
  // PGI_FAULT_COPC_LOD_STATIC: a planted fault (vtkPointGIFaults.h): ignore the view.
  const bool blind = vtkPointGIFaultActive("copc-lod-static");
  vtkSMPTools::For(0, count, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      const uint32_t i = index(k);
      const float* p = positions + 4 * static_cast<size_t>(i);
      const double x = M[0] * p[0] + M[4] * p[1] + M[8] * p[2] + M[12];
      const double y = M[1] * p[0] + M[5] * p[1] + M[9] * p[2] + M[13];
      const double w = M[3] * p[0] + M[7] * p[1] + M[11] * p[2] + M[15];
      if (blind)
      {
        t[static_cast<size_t>(k)] = static_cast<float>(levels[i]) + static_cast<float>(k) * 1e-9f;
        continue;
      }
      if (!(w > 0.0) || std::fabs(x) > margin * w || std::fabs(y) > margin * w)
      {
        t[static_cast<size_t>(k)] = inf;
        continue;
      }
      t[static_cast<size_t>(k)] =
        static_cast<float>(levels[i] + std::log2(w / (o.Spacing * f)) - 1.0);
    }
  });
  vtkIdType visible = 0;
  for (float v : t)
  {
    visible += v < inf ? 1 : 0;
  }
  out.Visible = visible;
  // The cut X = maxLevel - log2(T): from the target, lowered to keep at most Budget.
  double X = maxLevel - std::log2(o.PixelSpacing);
  if (o.Budget > 0 && visible > o.Budget)
  {
    std::vector<float>& sorted = out.Sorted;
    sorted.assign(t.begin(), t.end());
    std::nth_element(sorted.begin(), sorted.begin() + o.Budget, sorted.end());
    X = std::min(X, static_cast<double>(sorted[static_cast<size_t>(o.Budget)]));
  }
  out.PixelSpacing = std::exp2(maxLevel - X);
  out.List.reserve(static_cast<size_t>(std::min<vtkIdType>(visible, o.Budget > 0 ? o.Budget : visible)));
  for (vtkIdType k = 0; k < count; ++k)
  {
    const float tk = t[static_cast<size_t>(k)];
    if (!(tk < X))
    {
      continue;
    }
    const uint32_t i = index(k);
    // The cut at this depth: ceil(X - (t - level + 1)); coarser cuts draw larger splats.
    const double g = blind ? 0.0 : static_cast<double>(tk) - levels[i] + 1.0;
    const int cut = std::max(0, std::min(maxLevel, static_cast<int>(std::ceil(X - g))));
    const uint32_t exponent = static_cast<uint32_t>(blind ? 0 : maxLevel - cut);
    out.List.push_back(i | (std::min<uint32_t>(exponent, 31u) << IdBits));
  }
  return true;
}
