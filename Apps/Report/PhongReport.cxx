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

namespace
{
/// "levels 8,16,32,64,128, 800x500, 3 repetitions".
std::string AreaSummary()
{
  const Options a = AreaDefaults();
  std::ostringstream os;
  os << "levels ";
  for (std::size_t i = 0; i < a.Segments.size(); ++i)
  {
    os << (i ? "," : "") << a.Segments[i];
  }
  os << ", " << a.Width << "x" << a.Height << ", " << a.Repetitions << " repetitions";
  return os.str();
}
}

std::string Usage()
{
  std::ostringstream os;
  os
    << "usage: phongshade [mesh] [--scene default|area] [--segments 8,16,...]\n"
       "                  [--methods m1,m2,...] [--size WxH] [--textbook] [--repetitions N]\n"
       "                  [-o folder]\n"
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
       "  --scene S       the built-in scene's lights: default (a directional key light and a\n"
       "                  positional fill light) or area (one 1.0 x 0.6 rectangle light close to\n"
       "                  the sphere and the torus; the truth integrates it in long double, and\n"
       "                  every method runs twice: NAME with the rectangle, NAME_point with its\n"
       "                  point approximation; VTK's own rows see a point light either way;\n"
       "                  its defaults: "
    << AreaSummary() << ")\n"
    << "  --segments L    tessellation levels (default 8,16,32,64,128,256): the sphere has 2L x L\n"
       "                  quads, the torus 2L around the ring and L around the tube\n"
       "  --methods M     any of:";
  for (const MethodSpec& m : AllMethods())
  {
    os << " " << m.Name;
  }
  os << "\n                  and with --scene area each as NAME_point too\n"
        "                  (default: all; with --textbook all but the vtk_ ones);\n"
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

/// Which options the command line set (the others take the scene's defaults).
struct Given
{
  bool Segments = false, Size = false, Repetitions = false;
};

/// The defaults that depend on the others, and the checks across options.
bool Finish(Options& o, const Given& given, std::string& error)
{
  if (!o.Mesh.empty() && !given.Segments)
  {
    o.Segments = { 5, 10, 25, 50, 100 };
  }
  if (o.Scene == SceneKind::Area)
  {
    const Options area = AreaDefaults();
    o.Segments = given.Segments ? o.Segments : area.Segments;
    o.Width = given.Size ? o.Width : area.Width;
    o.Height = given.Size ? o.Height : area.Height;
    o.Repetitions = given.Repetitions ? o.Repetitions : area.Repetitions;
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
  if (o.Scene == SceneKind::Area && !o.Mesh.empty())
  {
    error = "--scene area lights the built-in sphere and torus (its truth is analytic): it "
            "takes no mesh file";
    return false;
  }
  for (const std::string& m : o.Methods)
  {
    if (FindMethod(m)->Point && o.Scene != SceneKind::Area)
    {
      error = "'" + m + "' is the area light's point approximation: only with --scene area";
      return false;
    }
    if (o.Textbook && FindMethod(m)->NeedsVTKEquation())
    {
      error = "--textbook leaves out VTK's rows (VTK computes its own equation); drop '" + m + "'";
      return false;
    }
  }
  return true;
}
}

Options AreaDefaults()
{
  Options o;
  o.Segments = { 8, 16, 32, 64 };
  o.Width = 800;
  o.Height = 500;
  o.Repetitions = 5;
  return o;
}

bool ParseArguments(int argc, char* argv[], Options& o, std::string& error, bool& help)
{
  help = false;
  Given given;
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
          a == "--repetitions" || a == "--scene") &&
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
      given.Segments = true;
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
      given.Size = true;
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
      given.Repetitions = true;
    }
    else if (a == "--textbook")
    {
      o.Textbook = true;
    }
    else if (a == "--scene")
    {
      const std::string scene = argv[++i];
      if (scene != "default" && scene != "area")
      {
        error = "--scene wants default or area, got '" + scene + "'";
        return false;
      }
      o.Scene = scene == "area" ? SceneKind::Area : SceneKind::Default;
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
  return Finish(o, given, error);
}

} // namespace report
} // namespace phong
