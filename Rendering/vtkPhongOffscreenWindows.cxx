// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongOffscreenWindows.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h" // for VTK_USE_X

#ifdef VTK_USE_X
#include "vtkXOpenGLRenderWindow.h"
#include <X11/Xlib.h>
#include <chrono>
#include <thread>
#endif

vtkStandardNewMacro(vtkPhongOffscreenWindows);

#ifdef VTK_USE_X
namespace
{
/// One connection for the process, opened on first use with up to 5 s of retries.
Display* SharedDisplay()
{
  static Display* display = []
  {
    Display* d = nullptr;
    for (int attempt = 0; attempt < 50 && !d; ++attempt)
    {
      d = XOpenDisplay(nullptr);
      if (!d)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    return d;
  }();
  return display;
}
}
#endif

bool vtkPhongOffscreenWindows::UseSharedDisplay(vtkRenderWindow* window)
{
  if (!window)
  {
    return false;
  }
  window->SetOffScreenRendering(1);
#ifdef VTK_USE_X
  if (auto* x = vtkXOpenGLRenderWindow::SafeDownCast(window))
  {
    Display* d = SharedDisplay();
    if (!d)
    {
      return false;
    }
    x->SetDisplayId(d);
  }
#endif
  return true;
}
