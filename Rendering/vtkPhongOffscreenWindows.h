// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongOffscreenWindows
 * @brief   Lets many offscreen render windows share one X display connection.
 *
 * Every vtkXOpenGLRenderWindow opens its own X connection, and on Xvfb with Mesa a new
 * connection right after a GLX window was destroyed fails now and then ("bad X server
 * connection", and VTK aborts). Tests, benchmarks and batch jobs that create many windows in one
 * process call UseSharedDisplay(window) before the first Render(): the window then uses one
 * process-wide connection, opened once with retries, and never reconnects. Does nothing for
 * non-X windows (EGL, OSMesa, other platforms).
 */
#ifndef vtkPhongOffscreenWindows_h
#define vtkPhongOffscreenWindows_h

#include "phongshadingRenderingModule.h" // for export macro
#include "vtkObject.h"

class vtkRenderWindow;

class PHONGSHADINGRENDERING_EXPORT vtkPhongOffscreenWindows : public vtkObject
{
public:
  static vtkPhongOffscreenWindows* New();
  vtkTypeMacro(vtkPhongOffscreenWindows, vtkObject);

  /// Makes `window` offscreen and, on X, attaches the shared display. False when no X
  /// display could be opened (the window is left as it was).
  static bool UseSharedDisplay(vtkRenderWindow* window);

protected:
  vtkPhongOffscreenWindows() = default;
  ~vtkPhongOffscreenWindows() override = default;

private:
  vtkPhongOffscreenWindows(const vtkPhongOffscreenWindows&) = delete;
  void operator=(const vtkPhongOffscreenWindows&) = delete;
};

#endif
