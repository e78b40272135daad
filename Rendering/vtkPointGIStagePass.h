/**
 * @class   vtkPointGIStagePass
 * @brief   Base of the PointGI stages: a render pass working on shared frame resources.
 *
 * Each stage of vtkPointGIPass is a small vtkOpenGLRenderPass subclass that
 * reads and writes only named resources of vtkPointGIFrameResources (set by the
 * root pass before the stage runs). A stage's Render() assumes the root has
 * filled the resources' frame state for this frame.
 */
#ifndef vtkPointGIStagePass_h
#define vtkPointGIStagePass_h

#include "vtkOpenGLRenderPass.h"
#include "PointGIRenderingModule.h" // for export macro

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

protected:
  vtkPointGIStagePass() = default;
  ~vtkPointGIStagePass() override = default;

  vtkPointGIFrameResources* Resources = nullptr;

private:
  vtkPointGIStagePass(const vtkPointGIStagePass&) = delete;
  void operator=(const vtkPointGIStagePass&) = delete;
};

#endif
