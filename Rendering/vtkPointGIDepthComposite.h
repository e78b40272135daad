/**
 * @class   vtkPointGIDepthComposite
 * @brief   A depth composite of a few screen textures across MPI ranks, done inside the GI chain.
 *
 * IceT composites the ranks' final images by depth after the frame. The stages
 * that read neighbouring pixels need that composite earlier, on their inputs:
 * the geometry-aware filter and the interleave merge (vtkPointGIFilterPass) and
 * the progressive mean (vtkPointGIAccumulatePass). Composite reads this rank's
 * view depth and textures back, reduces the depth by minimum over the ranks (MPI
 * all-reduce), keeps each texture's texel only where this rank's point is the
 * nearest (0 elsewhere), and sums that over the ranks; where several ranks are at
 * exactly the nearest depth (a point on both) the texel is their mean. Every rank
 * then holds the same composited textures and nearest depth, as one process would
 * have drawn them. Cost per call: 4 + 4 c + 4 bytes a pixel all-reduced for c
 * channels in all (depth, the textures' channels as floats, a count).
 *
 * Without a controller of more than one rank Composite does nothing and returns
 * false. The textures it makes are released in ReleaseGraphicsResources.
 */
#ifndef vtkPointGIDepthComposite_h
#define vtkPointGIDepthComposite_h

#include "PointGIRenderingModule.h" // for export macro
#include "vtkObject.h"

#include <vector> // for the inputs and the reduction buffers

class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class POINTGIRENDERING_EXPORT vtkPointGIDepthComposite : public vtkObject
{
public:
  static vtkPointGIDepthComposite* New();
  vtkTypeMacro(vtkPointGIDepthComposite, vtkObject);

  /// The ranks' controller (not owned; nullptr or one rank: Composite does nothing).
  void SetController(vtkMultiProcessController* c) { this->Controller = c; }
  vtkMultiProcessController* GetController() const { return this->Controller; }
  /// Whether Composite would reduce anything: a controller of more than one rank.
  bool IsActive() const;

  /**
   * Composites `inputs` (textures of width x height, read as RGBA floats) by `depth`
   * (this rank's view depth; 1: no point) across the ranks. Every rank must call it
   * with the same size and number of inputs. `channels` (optional, one per input): bit c
   * set where channel c (r, g, b, a) is needed; the others are not sent and read 0 in the
   * output (default: all four). False (and the outputs untouched) when inactive or when a
   * collective step fails.
   */
  bool Composite(vtkOpenGLRenderWindow* context, vtkTextureObject* depth,
    const std::vector<vtkTextureObject*>& inputs, int width, int height,
    const std::vector<int>& channels = {});
  //@{
  /**
   * Composite in two steps, for a frame that needs the nearest depth before its
   * textures are made: ReduceDepth (the depth's all-reduce; GetDepth, IsNearest), then
   * CompositeTextures with the same size. A null `depth` takes part as all background.
   */
  bool ReduceDepth(vtkOpenGLRenderWindow* context, vtkTextureObject* depth, int width, int height);
  bool CompositeTextures(vtkOpenGLRenderWindow* context, const std::vector<vtkTextureObject*>& inputs,
    const std::vector<int>& channels = {});
  /// Whether the last ReduceDepth succeeded (CompositeTextures may follow).
  bool HasDepth() const { return this->DepthReduced; }
  //@}
  /// Input k composited (RGBA32F), after a Composite that returned true.
  vtkTextureObject* GetOutput(int k) const;
  /// The nearest depth over the ranks (R32F), after a Composite that returned true.
  vtkTextureObject* GetDepth() const { return this->Depth; }
  /// Whether this rank's point is the nearest at pixel i (row-major) in the last Composite.
  bool IsNearest(size_t i) const { return i < this->Nearest.size() && this->Nearest[i] != 0; }
  /// Bytes this rank passed to the all-reduces in the last Composite (0: none).
  double GetLastBytes() const { return this->LastBytes; }
  /// Wall-clock seconds of the last Composite (or ReduceDepth + CompositeTextures): read-back,
  /// all-reduces (waiting for the other ranks included) and upload.
  double GetLastSeconds() const { return this->LastSeconds; }

  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkPointGIDepthComposite() = default;
  ~vtkPointGIDepthComposite() override;

  vtkMultiProcessController* Controller = nullptr;
  std::vector<vtkTextureObject*> Outputs;
  vtkTextureObject* Depth = nullptr;
  std::vector<float> Local, Reduced, LocalDepth, ReducedDepth, Texels;
  std::vector<char> Nearest;
  double LastBytes = 0.0;
  double LastSeconds = 0.0;
  bool DepthReduced = false;
  int Width = 0;
  int Height = 0;

private:
  vtkPointGIDepthComposite(const vtkPointGIDepthComposite&) = delete;
  void operator=(const vtkPointGIDepthComposite&) = delete;
};

#endif
