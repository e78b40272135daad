/**
 * @class   vtkPointGIStageState
 * @brief   Saves and restores the OpenGL state a PointGI stage changes (RAII).
 *
 * Every stage of vtkPointGIPass declares one at the top of its Render():
 * the framebuffer bindings are pushed, and the viewport, scissor box, scissor
 * and depth tests, blending and blend function, depth mask and function, clear
 * colour and colour mask are saved; scissor test, depth test and blending are
 * then switched off (a stage enables what it needs). Everything is restored
 * when the guard goes out of scope, so VTK's own state tracking
 * (vtkOpenGLState) stays right for the props drawn after the GI stages.
 * Private header (not wrapped).
 */
#ifndef vtkPointGIStageState_h
#define vtkPointGIStageState_h

#include "vtkOpenGLState.h"
#include "vtk_glew.h"

class vtkPointGIStageState
{
public:
  explicit vtkPointGIStageState(vtkOpenGLState* state)
    : State(state)
    , Viewport(state)
    , Scissor(state)
    , ScissorTest(state, GL_SCISSOR_TEST)
    , DepthTest(state, GL_DEPTH_TEST)
    , Blend(state, GL_BLEND)
    , BlendFunc(state)
    , DepthMask(state)
    , DepthFunc(state)
    , ClearColor(state)
    , ColorMask(state)
  {
    state->PushFramebufferBindings();
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
  }
  ~vtkPointGIStageState() { this->State->PopFramebufferBindings(); }

  vtkPointGIStageState(const vtkPointGIStageState&) = delete;
  vtkPointGIStageState& operator=(const vtkPointGIStageState&) = delete;

private:
  vtkOpenGLState* State;
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglScissor Scissor;
  vtkOpenGLState::ScopedglEnableDisable ScissorTest;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglClearColor ClearColor;
  vtkOpenGLState::ScopedglColorMask ColorMask;
};

#endif
