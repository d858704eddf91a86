// phongshade: the main job. Reads a mesh (or builds the default scene: a sphere and a torus lit
// by two lights), shades it flat and Gouraud with vtkPhongIntensityFilter, writes the .vtp results
// and PNG images (VTK rendering with lighting off, showing PhongColor), renders the same scene
// with VTK's own lighting and compares, and prints the error-against-cost table.
#include "PhongErrorStudy.h"
#include "vtkPhongImageDifference.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkSoftwarePhongPass.h"
#include "vtkPhongIntensityFilter.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
namespace fs = std::filesystem;

int Usage()
{
  std::cerr << "usage: phongshade [mesh.{vtp,vtk,ply,stl,obj}] [-o output-folder] [--no-study]\n"
               "  With no mesh, shades the built-in scene (a sphere and a torus, two lights).\n";
  return 2;
}

/// A closed torus (ring radius R, tube radius r) of nu x nv quads split into outward triangles.
/// Built here: VTK 9.2's vtkParametricFunctionSource torus has duplicated seam points and
/// non-manifold edges.
vtkSmartPointer<vtkPolyData> Torus(double R, double r, int nu, int nv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double twoPi = 2.0 * vtkMath::Pi();
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = twoPi * i / nu, v = twoPi * j / nv;
      points->InsertNextPoint((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v));
    }
  }
  vtkNew<vtkCellArray> tris;
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      tris->InsertNextCell(3, t0);
      tris->InsertNextCell(3, t1);
    }
  }
  vtkNew<vtkPolyData> torus;
  torus->SetPoints(points);
  torus->SetPolys(tris);
  return torus;
}

vtkSmartPointer<vtkPolyData> DefaultScene()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(-1.3, 0, 0);
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkTransform> place;
  place->Translate(1.3, 0, 0);
  place->RotateX(60);
  vtkNew<vtkTransformPolyDataFilter> torus;
  torus->SetTransform(place);
  torus->SetInputData(Torus(0.8, 0.35, 64, 24));
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(sphere->GetOutputPort());
  both->AddInputConnection(torus->GetOutputPort());
  both->Update();
  vtkSmartPointer<vtkPolyData> out = both->GetOutput();
  out->GetPointData()->Initialize(); // the sphere source's normals would only be passed through
  return out;
}

template <typename Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext)
  {
    c = static_cast<char>(std::tolower(c));
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vtp")
  {
    reader = MakeReader<vtkXMLPolyDataReader>(path);
  }
  else if (ext == ".vtk")
  {
    reader = MakeReader<vtkPolyDataReader>(path);
  }
  else if (ext == ".ply")
  {
    reader = MakeReader<vtkPLYReader>(path);
  }
  else if (ext == ".stl")
  {
    reader = MakeReader<vtkSTLReader>(path);
  }
  else if (ext == ".obj")
  {
    reader = MakeReader<vtkOBJReader>(path);
  }
  else
  {
    std::cerr << "phongshade: unsupported file type '" << ext << "'\n";
    return nullptr;
  }
  if (!fs::exists(path))
  {
    std::cerr << "phongshade: no such file: " << path << "\n";
    return nullptr;
  }
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!out || out->GetNumberOfCells() == 0)
  {
    std::cerr << "phongshade: could not read any cells from " << path << "\n";
    return nullptr;
  }
  return out;
}

/// The scene's lights: a warm key light (directional) and a cool positional fill light.
void AddLights(vtkPhongIntensityFilter* f, vtkRenderer* r)
{
  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(-2, -3, 4);
  key->SetFocalPoint(0, 0, 0);
  key->SetDiffuseColor(1.0, 0.92, 0.8);
  key->SetIntensity(0.9);
  fill->SetLightTypeToSceneLight();
  fill->PositionalOn();
  fill->SetConeAngle(90); // a point light, not a spot
  fill->SetPosition(3, -2, 1);
  fill->SetFocalPoint(0, 0, 0);
  fill->SetDiffuseColor(0.6, 0.7, 1.0);
  fill->SetIntensity(0.7);
  fill->SetAttenuationValues(1.0, 0.1, 0.05);
  for (vtkLight* l : { key.Get(), fill.Get() })
  {
    if (f)
    {
      f->AddLight(l);
    }
    if (r)
    {
      r->AddLight(l);
    }
  }
}

void SetCamera(vtkCamera* camera, vtkPolyData* mesh)
{
  // Frame the bounding sphere with a 30 degree view, from the front, slightly above.
  double b[6], c[3], diagonal2 = 0;
  mesh->GetBounds(b);
  for (int i = 0; i < 3; ++i)
  {
    c[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    diagonal2 += (b[2 * i + 1] - b[2 * i]) * (b[2 * i + 1] - b[2 * i]);
  }
  const double radius = 0.5 * std::sqrt(diagonal2);
  const double distance = 1.05 * radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
  const double dir[3] = { 0, -2 / std::sqrt(5.0), 1 / std::sqrt(5.0) };
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + distance * dir[0], c[1] + distance * dir[1], c[2] + distance * dir[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(0.1 * radius, distance + 2 * radius);
}

/// Renders `mesh` into a PNG: showing PhongColor unlit (`array` != nullptr) or with VTK's lights.
vtkSmartPointer<vtkImageData> RenderPng(vtkPolyData* mesh, vtkCamera* camera, const char* array, bool cellData,
  const fs::path& png, vtkPhongIntensityFilter* lighting, vtkSoftwarePhongPass* pass = nullptr,
  int interpolation = VTK_PHONG)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  if (array)
  {
    mapper->SetScalarMode(cellData ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
                                   : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
    mapper->SelectColorArray(array);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    actor->GetProperty()->LightingOff();
  }
  else
  {
    mapper->ScalarVisibilityOff();
    vtkProperty* p = actor->GetProperty();
    p->SetInterpolation(interpolation);
    p->SetAmbient(lighting->GetAmbient());
    p->SetDiffuse(lighting->GetDiffuse());
    p->SetSpecular(lighting->GetSpecular());
    p->SetSpecularPower(lighting->GetSpecularPower());
    p->SetColor(1, 1, 1);
    renderer->AutomaticLightCreationOff();
    AddLights(nullptr, renderer);
  }
  renderer->AddActor(actor);
  renderer->SetActiveCamera(camera);
  if (pass)
  {
    renderer->SetPass(pass); // the same scene, drawn by our rasteriser
  }
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  vtkPhongOffscreenWindows::UseSharedDisplay(window);
  window->SetMultiSamples(0);
  window->SetSize(800, 500);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return grab->GetOutput();
}

void WriteVtp(vtkPolyData* data, const fs::path& file)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(file.string().c_str());
  w->SetInputData(data);
  w->Write();
}
/// VTK's own lighting of the scene beside our VTK-compatible Gouraud, and their difference.
/// VTK's OpenGL2 "Gouraud" interpolates normals per fragment, ours interpolates colours: the
/// difference inside triangles is the Gouraud error itself, shown in difference.png.
/// Writes the per-pixel difference of two images and prints the strict metric.
void ReportDifference(vtkImageData* ours, vtkImageData* vtk, const fs::path& png, const char* what)
{
  vtkNew<vtkPhongImageDifference> diff;
  diff->SetInputData(0, ours);
  diff->SetInputData(1, vtk);
  diff->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png.string().c_str());
  writer->SetInputConnection(diff->GetOutputPort());
  writer->Write();
  std::cout << "  " << what << ": " << diff->GetNumberOfCoveredPixels() << " covered pixels, "
            << 100.0 * diff->GetFractionWithinTolerance() << "% within 2/255, max interior difference "
            << diff->GetMaximumInteriorDifference() << "/255, coverage mismatches "
            << diff->GetNumberOfCoverageMismatches() << " (" << png.filename().string() << ")\n";
}

/// VTK's own lighting of the scene beside ours: the software pass (per-pixel Phong, VTK's
/// equation) should match it; the filter's per-vertex Gouraud shows the Gouraud error. The
/// pass also draws the textbook flat, Gouraud and Phong images side by side.
void CompareWithVTK(vtkPolyData* gouraud, vtkPhongIntensityFilter* filter, vtkCamera* camera,
  const fs::path& outDir)
{
  vtkSmartPointer<vtkImageData> vtkImage =
    RenderPng(gouraud, camera, nullptr, false, outDir / "vtk_opengl.png", filter);
  vtkNew<vtkSoftwarePhongPass> pass;
  vtkSmartPointer<vtkImageData> passImage =
    RenderPng(gouraud, camera, nullptr, false, outDir / "software_phong.png", filter, pass);
  ReportDifference(passImage, vtkImage, outDir / "difference_software_vs_vtk.png",
    "software pass (Phong, VTK-compatible) vs VTK OpenGL2");
  std::cout << "    software pass CPU time " << pass->GetLastCPUTime() << " ms for "
            << pass->GetLastNumberOfTriangles() << " triangles\n";
  const char* textbook[3] = { "software_textbook_flat.png", "software_textbook_gouraud.png",
    "software_textbook_phong.png" };
  for (int mode = 0; mode < 3; ++mode)
  {
    vtkNew<vtkSoftwarePhongPass> p;
    p->VTKCompatibleOff();
    RenderPng(gouraud, camera, nullptr, false, outDir / textbook[mode], filter, p, mode);
  }

  filter->SetShadingModeToGouraud();
  filter->VTKCompatibleOn();
  filter->Update();
  vtkNew<vtkPolyData> compatible;
  compatible->ShallowCopy(filter->GetOutput());
  vtkSmartPointer<vtkImageData> ourImage = RenderPng(
    compatible, camera, "PhongColor", false, outDir / "gouraud_vtkcompatible.png", nullptr);
  ReportDifference(ourImage, vtkImage, outDir / "difference.png",
    "filter's per-vertex Gouraud (VTK-compatible) vs VTK OpenGL2 per-pixel");
}

/// VTK's X11 window cannot open without a display; say so instead of failing inside VTK.
bool CanRender()
{
  vtkNew<vtkRenderWindow> probe;
  return std::string(probe->GetClassName()) != "vtkXOpenGLRenderWindow" || std::getenv("DISPLAY");
}
}

int main(int argc, char* argv[])
{
  std::string input;
  fs::path outDir = "phongshade-output";
  bool study = true;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-o") && i + 1 < argc)
    {
      outDir = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--no-study"))
    {
      study = false;
    }
    else if (argv[i][0] == '-' || !input.empty())
    {
      return Usage();
    }
    else
    {
      input = argv[i];
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = input.empty() ? DefaultScene() : ReadMesh(input);
  if (!mesh)
  {
    return 1;
  }
  fs::create_directories(outDir);
  std::cout << "phongshade: " << (input.empty() ? std::string("default scene (sphere + torus, 2 lights)") : input)
            << ", " << mesh->GetNumberOfPoints() << " points, " << mesh->GetNumberOfCells() << " cells\n";

  vtkNew<vtkCamera> camera;
  SetCamera(camera, mesh);
  vtkNew<vtkPhongIntensityFilter> filter;
  filter->SetInputData(mesh);
  filter->SetCamera(camera);
  filter->SetVertexNormalWeightingToAngle();
  filter->SetSpecular(0.35);
  filter->SetSpecularPower(24);
  AddLights(filter, nullptr);

  const bool render = CanRender();
  vtkSmartPointer<vtkPolyData> results[2];
  const char* names[2] = { "flat", "gouraud" };
  for (int mode = 0; mode < 2; ++mode)
  {
    filter->SetShadingMode(mode);
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = filter->GetExecutive()->Update() != 0;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!ok || !filter->GetOutput()->GetNumberOfPoints())
    {
      std::cerr << "phongshade: shading failed\n";
      return 1;
    }
    results[mode] = vtkSmartPointer<vtkPolyData>::New();
    results[mode]->ShallowCopy(filter->GetOutput());
    WriteVtp(results[mode], outDir / (std::string(names[mode]) + ".vtp"));
    if (render)
    {
      RenderPng(results[mode], camera, "PhongColor", mode == 0,
        outDir / (std::string(names[mode]) + ".png"), nullptr);
    }
    std::cout << "  " << names[mode] << ": " << ms << " ms\n";
  }

  if (render)
  {
    CompareWithVTK(results[1], filter, camera, outDir);
  }
  else
  {
    std::cout << "  no X display (DISPLAY is unset): images skipped; run under xvfb-run -a\n";
  }

  if (study)
  {
    const std::vector<ErrorStudyRow> rows = RunErrorStudy({ 8, 16, 32, 64, 128 });
    std::ofstream csv(outDir / "error_vs_cost.csv");
    PrintErrorTable(rows, std::cout, &csv);
  }
  std::cout << "phongshade: results in " << fs::absolute(outDir).string() << "\n";
  return 0;
}
