// SPDX-License-Identifier: BSD-3-Clause
#include "PhongReport.h"

#include "ReportMethods.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace phong
{
namespace report
{
const char* CsvHeader()
{
  return "method,segments,triangles,width,height,preprocess_ms,render_ms,total_ms,rmse,max_abs,"
         "p99_abs,interior_rmse,highlight_peak_ratio,highlight_shift_px,edge_jump,edge_kink,"
         "coverage_mismatch,max_abs_to_phong";
}

std::string Usage()
{
  std::ostringstream os;
  os
    << "usage: phongshade [mesh] [--segments 8,16,...] [--methods m1,m2,...] [--size WxH]\n"
       "                  [--textbook] [--repetitions N] [-o folder]\n"
       "\n"
       "Renders the scene with every method over a sweep of tessellation levels, compares each\n"
       "image pixel by pixel with the exact surfaces ray-cast through the same camera, and writes\n"
       "report.md, report.csv, error_vs_time.png, images/ and heatmaps/ to the folder (default "
       "out/).\n"
       "\n"
       "  mesh            a .vtp .vtk .ply .stl .obj file instead of the built-in sphere and "
       "torus:\n"
       "                  there is no analytic truth, so the reference is the software pass's\n"
       "                  per-pixel Phong of the full mesh, and the levels are decimations\n"
       "                  (--segments then gives the % of triangles kept; default 5,10,25,50,100)\n"
       "  --segments L    tessellation levels (default 8,16,32,64,128,256): the sphere has 2L x L\n"
       "                  quads, the torus 2L around the ring and L around the tube\n"
       "  --methods M     any of:";
  for (const MethodSpec& m : AllMethods())
  {
    os << " " << m.Name;
  }
  os << "\n                  (default: all; with --textbook all but the vtk_ ones);\n"
        "                  pass_adaptive's tolerance is 0.5/255, pass_adaptive_4's 4/255\n"
        "  --size WxH      window size (default 800x500)\n"
        "  --textbook      the textbook equation (ambient light, no VTK floors) for our methods "
        "and\n"
        "                  the truth; VTK's rows are left out (VTK computes its own equation)\n"
        "  --repetitions N timed frames per row after one warm-up (default 5, at least 1)\n"
        "  -o folder       output folder (default out)\n";
  return os.str();
}

namespace
{
bool ParseList(const std::string& text, std::vector<int>& out)
{
  out.clear();
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end || v < 1 || v > 4096)
    {
      return false;
    }
    out.push_back(static_cast<int>(v));
  }
  return !out.empty();
}
}

bool ParseArguments(int argc, char* argv[], Options& o, std::string& error, bool& help)
{
  help = false;
  bool segmentsGiven = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "-h" || a == "--help")
    {
      help = true;
      return true;
    }
    if ((a == "-o" || a == "--segments" || a == "--methods" || a == "--size" ||
          a == "--repetitions") &&
      !hasValue)
    {
      error = a + " needs a value";
      return false;
    }
    if (a == "-o")
    {
      o.Output = argv[++i];
    }
    else if (a == "--segments")
    {
      segmentsGiven = true;
      if (!ParseList(argv[++i], o.Segments))
      {
        error = "--segments wants a comma-separated list of whole numbers in [1, 4096], got '" +
          std::string(argv[i]) + "'";
        return false;
      }
    }
    else if (a == "--methods")
    {
      std::stringstream ss(argv[++i]);
      o.Methods.clear();
      for (std::string m; std::getline(ss, m, ',');)
      {
        if (!FindMethod(m))
        {
          error = "unknown method '" + m + "' (see --help for the names)";
          return false;
        }
        o.Methods.push_back(m);
      }
    }
    else if (a == "--size")
    {
      int w = 0, h = 0;
      char x = 0, rest = 0;
      if (std::sscanf(argv[++i], "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
        w < 16 || h < 16 || w > 8192 || h > 8192)
      {
        error = "--size wants WxH with 16 <= W, H <= 8192, got '" + std::string(argv[i]) + "'";
        return false;
      }
      o.Width = w;
      o.Height = h;
    }
    else if (a == "--repetitions")
    {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end || n < 1 || n > 1000)
      {
        error = "--repetitions wants a whole number in [1, 1000]";
        return false;
      }
      o.Repetitions = static_cast<int>(n);
    }
    else if (a == "--textbook")
    {
      o.Textbook = true;
    }
    else if (!a.empty() && a[0] == '-')
    {
      error = "unknown option '" + a + "'";
      return false;
    }
    else if (o.Mesh.empty())
    {
      o.Mesh = a;
    }
    else
    {
      error = "more than one mesh given ('" + o.Mesh + "', '" + a + "')";
      return false;
    }
  }
  if (!o.Mesh.empty() && !segmentsGiven)
  {
    o.Segments = { 5, 10, 25, 50, 100 };
  }
  if (!o.Mesh.empty())
  {
    for (int p : o.Segments)
    {
      if (p > 100)
      {
        error = "with a mesh, --segments are percentages of its triangles (1..100)";
        return false;
      }
    }
  }
  if (o.Textbook)
  {
    for (const std::string& m : o.Methods)
    {
      if (FindMethod(m)->NeedsVTKEquation())
      {
        error =
          "--textbook leaves out VTK's rows (VTK computes its own equation); drop '" + m + "'";
        return false;
      }
    }
  }
  return true;
}

} // namespace report
} // namespace phong
