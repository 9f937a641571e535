#pragma once
// What has to happen before QApplication exists for VTK to render inside a QOpenGLWidget
// (docs/qt6-vtk.md, points 1 and 9).

namespace studio {

// Sets the default surface format (OpenGL 3.2 core, depth 24, no multisampling, no stencil) and
// chooses the xcb platform on Wayland when the user has not chosen one.
void configureOpenGLBeforeApplication();

}  // namespace studio
