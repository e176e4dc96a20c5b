#pragma once
// Drives a vtkGenericOpenGLRenderWindow inside an OpenGL context owned by someone else (the
// Qt widget). Kept free of Qt so that VTK's GL loader and Qt's GL headers never meet in one
// translation unit.

class vtkGenericOpenGLRenderWindow;

namespace mvreid::vtkbridge {

// Once, with the host context current: lets VTK load its GL functions from that context.
void initializeFromCurrentContext(vtkGenericOpenGLRenderWindow* window);

// Renders the VTK scene with the host context current and blits the result into the host's
// framebuffer object `targetFramebuffer` (width x height device pixels).
void renderInto(vtkGenericOpenGLRenderWindow* window, unsigned int targetFramebuffer, int width, int height);

// Frees VTK's GL resources while the host context is still current.
void releaseGraphics(vtkGenericOpenGLRenderWindow* window);

}  // namespace mvreid::vtkbridge
