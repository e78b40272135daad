/**
 * @class   vtkPointGIStagePass
 * @brief   Base of the PointGI stages: a render pass working on shared frame resources.
 *
 * Each stage of vtkPointGIPass is a small vtkOpenGLRenderPass subclass that
 * reads and writes only named resources of vtkPointGIFrameResources (set by the
 * root pass before the stage runs). A stage's Render() assumes the root has
 * filled the resources' frame state for this frame.
 *
 * Declare() says what the stage reads and writes, by resource name, and what
 * its output depends on (settings-table groups, derived frame values, the
 * progressive sample): vtkPointGIFrameGraph keys every resource by it and
 * keeps a stage's output while those are unchanged.
 */
#ifndef vtkPointGIStagePass_h
#define vtkPointGIStagePass_h

#include "vtkOpenGLRenderPass.h"
#include "PointGIRenderingModule.h" // for export macro
#include "vtkPointGIFrameGraph.h"    // for the Builder

class vtkPointGIFrameResources;

class POINTGIRENDERING_EXPORT vtkPointGIStagePass : public vtkOpenGLRenderPass
{
public:
  vtkTypeMacro(vtkPointGIStagePass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The frame resources (not reference counted: the root pass owns both).
  void SetResources(vtkPointGIFrameResources* r) { this->Resources = r; }
  vtkPointGIFrameResources* GetResources() const { return this->Resources; }

  /// The stage's name in timings and counters ("camera-gbuffer", ...).
  virtual const char* GetStageName() const = 0;

  /// The stage's reads, writes and keys for this frame (the resources' frame state is set).
  virtual void Declare(vtkPointGIFrameGraph::Builder& b) = 0;

protected:
  vtkPointGIStagePass() = default;
  ~vtkPointGIStagePass() override = default;

  vtkPointGIFrameResources* Resources = nullptr;

private:
  vtkPointGIStagePass(const vtkPointGIStagePass&) = delete;
  void operator=(const vtkPointGIStagePass&) = delete;
};

#endif
