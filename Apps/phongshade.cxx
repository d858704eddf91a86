// SPDX-License-Identifier: BSD-3-Clause
// phongshade: the main job. Renders the built-in scene (a sphere and a torus, two lights) or a
// mesh with every shading method over a sweep of tessellation levels, compares each image with
// the analytic ray-cast truth pixel by pixel, and writes the error-against-run-time report.
#include "PhongReport.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
/// VTK's X11 window cannot open without a display; say so instead of failing inside VTK.
bool CanRender()
{
  vtkNew<vtkRenderWindow> probe;
  return std::string(probe->GetClassName()) != "vtkXOpenGLRenderWindow" || std::getenv("DISPLAY");
}
}

int main(int argc, char* argv[])
{
  phong::report::Options options;
  std::string error;
  bool help = false;
  if (!phong::report::ParseArguments(argc, argv, options, error, help))
  {
    std::cerr << "phongshade: " << error << "\n" << phong::report::Usage();
    return 2;
  }
  if (help)
  {
    std::cout << phong::report::Usage();
    return 0;
  }
  if (!CanRender())
  {
    std::cerr << "phongshade: no X display (DISPLAY is unset); run under xvfb-run -a\n";
    return 2;
  }
  return phong::report::RunReport(options);
}
