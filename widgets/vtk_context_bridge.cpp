#include "vtk_context_bridge.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace mvreid::vtkbridge {

void initializeFromCurrentContext(vtkGenericOpenGLRenderWindow* window) {
  window->SetOwnContext(false);
  // The host blits VTK's display framebuffer itself (renderInto), VTK must not swap or blit.
  window->SetFrameBlitModeToNoBlit();
  window->SetReadyForRendering(true);
  window->InitializeFromCurrentContext();
  window->SetReadyForRendering(false);
}

void renderInto(vtkGenericOpenGLRenderWindow* window, unsigned int targetFramebuffer, int width, int height) {
  vtkOpenGLState* state = window->GetState();
  // The host changed GL state behind VTK's cache since the last frame.
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  window->SetReadyForRendering(true);
  window->Render();
  window->SetReadyForRendering(false);
  state->Pop();

  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, targetFramebuffer);
  window->BlitDisplayFramebuffer(0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
}

void releaseGraphics(vtkGenericOpenGLRenderWindow* window) {
  window->SetReadyForRendering(true);
  window->ReleaseGraphicsResources(window);
  window->Finalize();
  window->SetReadyForRendering(false);
}

}  // namespace mvreid::vtkbridge
