// The interactive level of detail of a COPC cloud (vtkPointGILevelOfDetail) on laspy's own
// simple.copc.laz (1065 points in 4 octree levels: 24, 66, 197, 778), read by the PointGI
// LAS/LAZ reader. A camera low over one end of the tile, looking along it, sees near
// points large and far points small, and part of the tile is outside its view. With a
// budget of 300 points the selection must
//   - keep at most the budget, only points in the view (with the splat margin);
//   - follow the view: the near half of the points in view keeps a larger share, and finer
//     levels, than the far half, and far points get the larger radius exponents;
//   - keep every point in view at radius exponent 0 when the target spacing is tiny and
//     the budget unlimited (full detail when the view asks for it).
// Usage: pointgi-lidar-check-lod simple.copc.laz
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointGILASReader.h"
#include "vtkPointGILevelOfDetail.h"
#include "vtkPointGIPointBuffer.h"
#include "vtkPointGIView.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

static int failures = 0;
static void Check(bool ok, const char* what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  failures += ok ? 0 : 1;
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("FAILED: usage: pointgi-lidar-check-lod simple.copc.laz\n");
    return 1;
  }
  vtkNew<vtkPointGILASReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  vtkDataArray* level = pd->GetPointData()->GetArray("COPCLevel");
  const vtkIdType n = pd->GetNumberOfPoints();
  if (n != 1065 || !level)
  {
    std::printf("FAILED: %s: 1065 points with COPCLevel expected, got %lld (%s)\n", argv[1],
      static_cast<long long>(n), level ? "with levels" : "no COPCLevel");
    return 1;
  }
  double b[6];
  pd->GetBounds(b);
  const double origin[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  std::vector<float> pos(4 * static_cast<size_t>(n)), lv(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      pos[4 * i + c] = static_cast<float>(p[c] - origin[c]);
    }
    lv[i] = static_cast<float>(level->GetComponent(i, 0));
  }
  const double spacing = vtkPointGIPointBuffer::EstimateMeanSpacing(pd);
  // Low over the tile's -x end, looking along +x and slightly down: depth grows along x.
  const double ex = b[1] - b[0], ey = b[3] - b[2];
  vtkNew<vtkCamera> cam;
  cam->SetPosition(b[0] - 0.05 * ex, 0.5 * (b[2] + b[3]), b[5] + 0.08 * ex);
  cam->SetFocalPoint(b[1], 0.5 * (b[2] + b[3]) + 0.25 * ey, b[4]);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(40.0);
  cam->SetClippingRange(0.01 * ex, 10.0 * ex);
  const int width = 320, height = 240;
  vtkPointGIView view;
  view.SetFromCamera(cam, static_cast<double>(width) / height, origin);

  vtkPointGILevelOfDetail::Options o;
  o.Budget = 300;
  o.ViewportHeight = height;
  o.Spacing = spacing;
  vtkPointGILevelOfDetail::Selection sel;
  const bool ran = vtkPointGILevelOfDetail::Select(pos.data(), lv.data(), nullptr, n, view, o, sel);
  std::printf("spacing %g, max level %d, in view %lld of %lld, kept %zu, target %.2f px\n", spacing,
    sel.MaxLevel, static_cast<long long>(sel.Visible), static_cast<long long>(n), sel.List.size(),
    sel.PixelSpacing);
  Check(ran && sel.MaxLevel == 3, "the selection runs; the deepest level is 3");
  Check(!sel.List.empty() && sel.List.size() <= 300, "at most the budget of 300 points, and some");
  Check(sel.Visible > 0 && sel.Visible < n, "part of the tile is outside the view");

  // Each point's view depth and whether it is in the view (as the selection tests it).
  const float* M = view.WorldToClip;
  std::vector<double> depth(static_cast<size_t>(n));
  std::vector<char> inView(static_cast<size_t>(n)), kept(static_cast<size_t>(n), 0);
  std::vector<int> exponent(static_cast<size_t>(n), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float* p = &pos[4 * i];
    const double x = M[0] * p[0] + M[4] * p[1] + M[8] * p[2] + M[12];
    const double y = M[1] * p[0] + M[5] * p[1] + M[9] * p[2] + M[13];
    const double w = M[3] * p[0] + M[7] * p[1] + M[11] * p[2] + M[15];
    depth[i] = w;
    inView[i] = w > 0.0 && std::fabs(x) <= 1.1 * w && std::fabs(y) <= 1.1 * w;
  }
  bool allInView = true;
  for (uint32_t e : sel.List)
  {
    const uint32_t i = e & ((1u << vtkPointGILevelOfDetail::IdBits) - 1u);
    kept[i] = 1;
    exponent[i] = static_cast<int>(e >> vtkPointGILevelOfDetail::IdBits);
    allInView = allInView && inView[i];
  }
  Check(allInView, "every kept point is in the view");
  std::vector<double> d;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (inView[i])
    {
      d.push_back(depth[i]);
    }
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  const double median = d[d.size() / 2];
  double keptShare[2] = { 0, 0 }, inCount[2] = { 0, 0 }, levelSum[2] = { 0, 0 }, expSum[2] = { 0, 0 },
         keptCount[2] = { 0, 0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!inView[i])
    {
      continue;
    }
    const int far = depth[i] > median ? 1 : 0;
    inCount[far] += 1;
    if (kept[i])
    {
      keptCount[far] += 1;
      levelSum[far] += lv[i];
      expSum[far] += exponent[i];
    }
  }
  for (int h = 0; h < 2; ++h)
  {
    keptShare[h] = keptCount[h] / std::max(1.0, inCount[h]);
    levelSum[h] /= std::max(1.0, keptCount[h]);
    expSum[h] /= std::max(1.0, keptCount[h]);
  }
  std::printf("near / far half of the view: kept %.0f%% / %.0f%%, mean level %.2f / %.2f, mean "
              "radius exponent %.2f / %.2f\n",
    100 * keptShare[0], 100 * keptShare[1], levelSum[0], levelSum[1], expSum[0], expSum[1]);
  Check(keptShare[0] > keptShare[1] + 0.15, "the near half keeps a larger share of its points");
  Check(levelSum[0] > levelSum[1] + 0.3, "the near half is drawn from finer levels");
  Check(expSum[1] > expSum[0], "far points get the larger splats");

  // Full detail when asked: every point in view, at its own radius.
  o.Budget = 0;
  o.PixelSpacing = 1e-6;
  vtkPointGILevelOfDetail::Selection all;
  vtkPointGILevelOfDetail::Select(pos.data(), lv.data(), nullptr, n, view, o, all);
  const bool zero = std::all_of(all.List.begin(), all.List.end(),
    [](uint32_t e) { return (e >> vtkPointGILevelOfDetail::IdBits) == 0u; });
  Check(static_cast<vtkIdType>(all.List.size()) == all.Visible && zero,
    "a tiny target and no budget keep every point in view at its own radius");
  // Bad input: no spacing, no viewport: no list.
  o.Spacing = 0.0;
  Check(!vtkPointGILevelOfDetail::Select(pos.data(), lv.data(), nullptr, n, view, o, all) &&
      all.List.empty(),
    "no spacing: no selection (the frame falls back to the stratified subset)");
  std::printf(failures ? "FAILED: %d check(s)\n" : "all level-of-detail checks passed\n", failures);
  return failures ? 1 : 0;
}
