// SPDX-License-Identifier: BSD-3-Clause
#include "ReportReference.h"

#include "ReportMethods.h"
#include "ReportScene.h"

#include "vtkCamera.h"
#include "vtkNew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace phong
{
namespace report
{
namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The truth's image in display units, with what the metrics need.
void Fill(Reference& ref, const truth::TruthImage& t, const Options& o)
{
  ref.Picture.Width = o.Width;
  ref.Picture.Height = o.Height;
  ref.Picture.Rgb.resize(t.Color.size());
  for (std::size_t i = 0; i < t.Color.size(); ++i)
  {
    ref.Picture.Rgb[i] = static_cast<float>(std::clamp(t.Color[i], 0.0, 1.0));
  }
  ref.Picture.Covered = t.Covered;
  ref.Info.Contour = t.Contour;
  ref.Info.Specular = t.Specular;
  ref.Rgb8 = ToBytes(ref.Picture);
}

std::string Sci(double v, int digits = 2)
{
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

/// A measured difference: "0 (the same bits)" when there is none.
std::string Difference(double v)
{
  return v == 0 ? "0 (the same bits)" : Sci(v);
}
}

std::vector<unsigned char> ToBytes(const Image& im)
{
  std::vector<unsigned char> out(im.Rgb.size());
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    out[i] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(im.Rgb[i], 0.0f, 1.0f)));
  }
  return out;
}

Reference AnalyticReference(const ReportScene& scene, const Options& o)
{
  const auto t0 = Clock::now();
  vtkNew<vtkCamera> camera;
  scene.SetupCamera(camera);
  std::vector<phong::Light<double>> lights;
  const truth::Camera rays = scene.TruthCamera(camera, o.Width, o.Height);
  const phong::Scene<double> equation = scene.EquationScene(camera, lights);
  Reference ref;
  if (scene.Kind() == SceneKind::Area)
  {
    // The ambient (and the geometry) from renderTruth() with no lights, the rectangle's
    // integrals from the long-double quadrature, its error estimated on a sample of pixels.
    ref.Area = true;
    const truth::TruthImage t =
      truth::renderAreaTruth(scene.Exact(), rays, scene.EquationMaterial(), equation,
        scene.AreaLight(camera), !o.Textbook, truth::AreaTruthOptions(), &ref.AreaError);
    Fill(ref, t, o);
  }
  else
  {
    Fill(ref,
      truth::renderTruth(scene.Exact(), rays, scene.EquationMaterial(), equation, !o.Textbook), o);
  }
  ref.Ms = 1e3 * Seconds(t0);
  return ref;
}

Reference MeshReference(MethodRunner& runner, vtkPolyData* full, const Options& o)
{
  const auto t0 = Clock::now();
  MethodRunner::PassImage all = runner.RenderPhong(full, false);
  MethodRunner::PassImage spec = runner.RenderPhong(full, true);
  Reference ref;
  ref.Picture = all.Picture;
  const std::size_t n = static_cast<std::size_t>(o.Width) * o.Height;
  ref.Info.Specular.resize(n);
  ref.Info.Contour.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    ref.Info.Specular[i] =
      (spec.Picture.Rgb[3 * i] + spec.Picture.Rgb[3 * i + 1] + spec.Picture.Rgb[3 * i + 2]) / 3.0;
  }
  for (int j = 0; j + 1 < o.Height; ++j)
  {
    for (int i = 0; i + 1 < o.Width; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * o.Width + i;
      for (std::size_t q : { p + 1, p + static_cast<std::size_t>(o.Width) })
      {
        if (all.Depth[p] < 1 && all.Depth[q] < 1 && std::abs(all.Depth[p] - all.Depth[q]) > 1e-3f)
        {
          ref.Info.Contour[p] = ref.Info.Contour[q] = 1;
        }
      }
    }
  }
  ref.Rgb8 = ToBytes(ref.Picture);
  ref.Ms = 1e3 * Seconds(t0);
  return ref;
}

std::string DescribeTruth(const Reference& ref, const Options& o)
{
  if (!o.Mesh.empty())
  {
    return "no analytic surface exists for a mesh file: the reference is the software pass's "
           "per-pixel Phong of the full mesh (so `pass_phong` at 100 % is the reference itself), "
           "and occlusion contours are where its depth jumps.";
  }
  const std::string geometry =
    "the exact sphere and torus ray-cast at every pixel centre through the same camera (first "
    "hit, exact normal; the torus quartic's smallest positive root, isolated by its derivative's "
    "roots and polished)";
  if (!ref.Area)
  {
    return geometry + ", lit by the same equation in double.";
  }
  const truth::AreaTruthError& e = ref.AreaError;
  std::ostringstream os;
  os << geometry
     << "; the ambient term from the same equation in double, and the rectangle light's diffuse "
        "and specular integrals (Le ∫ max(N·ω, 0) dω and Le ∫ [N·ω > 0] max(ω·R_V, 0)^n dω) by "
        "adaptive quadrature in long double over the rectangle itself (Apps/Report/"
        "ReportAreaTruth: its parameter square split where the horizon and the lobe's zero "
        "cross it, nested global adaptive Gauss–Kronrod (7, 15)), not by the methods' closed "
        "forms (Lambert's polygon formula, Arvo's moments in Filters/Core/LightShapes.h). "
        "Tolerance "
     << Sci(static_cast<double>(e.Tolerance)) << " of D + S per pixel (summed |K15 − G7|), "
     << Sci(e.MeanEvaluations, 3) << " integrand evaluations per covered pixel"
     << (e.ReferencePixels ? ", " + std::to_string(e.ReferencePixels) +
              " pixels within 2% of an edge from the light's plane by ref::rectangle"
                           : std::string())
     << ". **Its error**, measured on " << e.Samples
     << " covered pixels (evenly spaced through the image, and the 8 brightest in the "
        "highlight): at most "
     << Sci(e.MaxToReference)
     << " (display units, max over R, G, B) from the independent long-double reference of "
        "the shape integrals (Testing/Cxx/LightShapesReference.h, ref::rectangle, Gauss–Legendre "
        "to 1e-14), and at most "
     << Difference(e.MaxToTighter) << " from itself at a 1000× tighter tolerance (the sample took "
     << Sci(e.SampleMs / 1e3, 3) << " s).";
  return os.str();
}

std::string TruthLine(const Reference& ref)
{
  std::ostringstream os;
  os << "truth: " << std::fixed << std::setprecision(2) << ref.Ms / 1e3 << " s";
  if (ref.Area)
  {
    os << std::defaultfloat << " (rectangle light by long-double quadrature; error on "
       << ref.AreaError.Samples << " sampled pixels: " << Sci(ref.AreaError.MaxToReference)
       << " from ref::rectangle, " << Sci(ref.AreaError.MaxToTighter)
       << " from a 1000x tighter tolerance)";
  }
  return os.str();
}

} // namespace report
} // namespace phong
