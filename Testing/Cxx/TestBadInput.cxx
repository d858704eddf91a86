// SPDX-License-Identifier: BSD-3-Clause
// Bad input at every public C++ entry point: each input of a list of bad meshes goes through the
// normals filter, the intensity filter (flat and Gouraud), the software image filter and the
// pass. Each cell of the matrix must end in an error with a message or in a defined result:
// no NaN or Inf in any output array or image, the input's points and arrays bit for bit what
// they were, and the input's arrays passed through when the filter succeeds. The matrix is
// written to $PHONGSHADING_BAD_INPUT_TABLE (docs/bad-input.md is that file, committed).
#include "FilterTestUtil.h"
#include "vtkPhongSoftwareImageFilter.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "vtkPhongOffscreenWindows.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

using namespace filtertest;

namespace
{
/// A named bad mesh; each carries a point array "Temperature" and a cell array "Region".
struct BadInput
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
};

void AddArrays(vtkPolyData* pd)
{
  vtkNew<vtkDoubleArray> t;
  t->SetName("Temperature");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    t->InsertNextValue(0.5 * i);
  }
  pd->GetPointData()->AddArray(t);
  vtkNew<vtkIntArray> r;
  r->SetName("Region");
  for (vtkIdType i = 0; i < pd->GetNumberOfCells(); ++i)
  {
    r->InsertNextValue(static_cast<int>(i % 3));
  }
  pd->GetCellData()->AddArray(r);
}

vtkSmartPointer<vtkPolyData> FromTriangles(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 3>>& tris)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> c;
  for (const auto& t : tris)
  {
    c->InsertNextCell(3, t.data());
  }
  pd->SetPoints(p);
  pd->SetPolys(c);
  return pd;
}

std::vector<BadInput> BadInputs()
{
  std::vector<BadInput> in;
  auto add = [&](const std::string& name, vtkSmartPointer<vtkPolyData> pd)
  {
    AddArrays(pd);
    in.push_back({ name, pd });
  };
  add("empty polydata", vtkSmartPointer<vtkPolyData>::New());
  auto pointsOnly = vtkSmartPointer<vtkPolyData>::New();
  pointsOnly->SetPoints(Sphere(8, 4)->GetPoints());
  add("points, no cells", pointsOnly);
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  auto withNaN = Sphere(8, 4);
  withNaN->GetPoints()->SetPoint(3, nan, 0, 0);
  add("a NaN point", withNaN);
  auto withInf = Sphere(8, 4);
  withInf->GetPoints()->SetPoint(5, 0, inf, 0);
  add("an Inf point", withInf);
  add("zero-area faces only",
    FromTriangles(
      { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 }, { 1, 1, 1 } }, { { 0, 1, 2 }, { 0, 1, 3 } }));
  add("non-manifold fin (3 faces on an edge)",
    FromTriangles({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0 }, { 0.5, 0, 1 } },
      { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } }));
  auto linesAndVerts = vtkSmartPointer<vtkPolyData>::New();
  linesAndVerts->SetPoints(Sphere(8, 4)->GetPoints());
  vtkNew<vtkCellArray> lines, verts;
  const vtkIdType line[3] = { 0, 1, 2 }, vert[1] = { 3 };
  lines->InsertNextCell(3, line);
  verts->InsertNextCell(1, vert);
  linesAndVerts->SetLines(lines);
  linesAndVerts->SetVerts(verts);
  add("lines and vertices only", linesAndVerts);
  add("a cell id past the points",
    FromTriangles({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 1, 9 } }));
  add("coordinates of 1e300 (cross products overflow)",
    FromTriangles({ { 0, 0, 0 }, { 1e300, 0, 0 }, { 0, 1e300, 0 } }, { { 0, 1, 2 } }));
  auto twoPointPoly = FromTriangles({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } });
  const vtkIdType pair[2] = { 0, 1 };
  twoPointPoly->GetPolys()->InsertNextCell(2, pair);
  add("a polygon of 2 points", twoPointPoly);
  // Cell normals the pass lights with (no point normals): NaN, Inf and zero ones; and an array
  // one tuple short of the cells (not used).
  auto badCellNormals = Sphere(8, 4);
  badCellNormals->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkFloatArray> cn;
  cn->SetName("CellNormals");
  cn->SetNumberOfComponents(3);
  cn->SetNumberOfTuples(badCellNormals->GetNumberOfCells());
  for (vtkIdType i = 0; i < cn->GetNumberOfTuples(); ++i)
  {
    cn->SetTuple3(i, 0, 0, 1);
  }
  cn->SetTuple3(1, nan, 0, 1);
  cn->SetTuple3(2, inf, 0, 0);
  cn->SetTuple3(3, 0, 0, 0);
  badCellNormals->GetCellData()->SetNormals(cn);
  add("NaN, Inf and zero cell normals", badCellNormals);
  auto shortCellNormals = Sphere(8, 4);
  vtkNew<vtkFloatArray> few;
  few->SetName("CellNormals");
  few->SetNumberOfComponents(3);
  few->SetNumberOfTuples(shortCellNormals->GetNumberOfCells() - 1);
  few->Fill(1.0);
  shortCellNormals->GetCellData()->SetNormals(few);
  add("cell normals, one tuple short", shortCellNormals);
  return in;
}

/// Every value of every array of the data (points too), NaN-aware, for the untouched check.
std::vector<std::uint64_t> Snapshot(vtkPolyData* pd)
{
  std::vector<std::uint64_t> bits;
  auto take = [&](vtkDataArray* a)
  {
    for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
    {
      const double v = a->GetVariantValue(i).ToDouble();
      std::uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      bits.push_back(b);
    }
    bits.push_back(0xA11A11A11ull); // separates the arrays
  };
  take(pd->GetPoints() ? pd->GetPoints()->GetData() : nullptr);
  for (vtkDataSetAttributes* d :
    std::initializer_list<vtkDataSetAttributes*>{ pd->GetPointData(), pd->GetCellData() })
  {
    for (int k = 0; k < d->GetNumberOfArrays(); ++k)
    {
      take(d->GetArray(k));
    }
  }
  bits.push_back(static_cast<std::uint64_t>(pd->GetNumberOfCells()));
  return bits;
}

/// The number of non-finite values in the floating-point arrays of a dataset's attributes;
/// with `input`, beyond those its same-named arrays already hold (passed through, not made).
vtkIdType NonFinite(vtkDataSet* ds, vtkDataSet* input = nullptr)
{
  auto count = [](vtkDataArray* a)
  {
    vtkIdType n = 0;
    if (a && (a->GetDataType() == VTK_FLOAT || a->GetDataType() == VTK_DOUBLE))
    {
      for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      {
        n += !std::isfinite(a->GetVariantValue(i).ToDouble());
      }
    }
    return n;
  };
  vtkIdType total = 0;
  for (int cells = 0; cells < 2; ++cells)
  {
    vtkDataSetAttributes* d =
      cells ? static_cast<vtkDataSetAttributes*>(ds->GetCellData()) : ds->GetPointData();
    vtkDataSetAttributes* in = !input ? nullptr
      : cells                         ? static_cast<vtkDataSetAttributes*>(input->GetCellData())
                                      : input->GetPointData();
    for (int k = 0; k < d->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* a = d->GetArray(k);
      const char* name = a ? a->GetName() : nullptr;
      const vtkIdType before = in && name ? count(in->GetArray(name)) : 0;
      total += std::max<vtkIdType>(0, count(a) - before);
    }
  }
  return total;
}

/// One cell of the matrix: what happened, in the table's words.
struct Outcome
{
  int Errors = 0, Warnings = 0;
  std::string Message;
  vtkIdType OutputPoints = 0, OutputCells = 0, NonFiniteValues = 0;
  vtkIdType Pixels = -1, Drawn = 0; ///< an image's pixels, and those with depth < 1
  bool InputUntouched = true, ArraysPassed = true;
};

std::vector<std::array<std::string, 3>>& Table()
{
  static std::vector<std::array<std::string, 3>> rows;
  return rows;
}

/// A VTK message without its "ERROR: In file, line N\nclass (address): " head.
std::string Text(const std::string& message)
{
  const std::size_t head = message.find("): ");
  std::string s = head == std::string::npos ? message : message.substr(head + 3);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
  {
    s.pop_back();
  }
  return s;
}

std::string Describe(const Outcome& o)
{
  std::string s;
  if (o.Errors)
  {
    s = "error: " + Text(o.Message);
  }
  else
  {
    s = o.Pixels >= 0
      ? "image, " + std::to_string(o.Drawn) + " of " + std::to_string(o.Pixels) + " px drawn"
      : std::to_string(o.OutputPoints) + " points, " + std::to_string(o.OutputCells) + " cells";
    if (o.Warnings)
    {
      s += "; warning: " + Text(o.Message);
    }
  }
  for (char& c : s)
  {
    c = c == '|' || c == '\n' ? ' ' : c;
  }
  return s;
}

void Expect(const std::string& entry, const BadInput& in, const Outcome& o)
{
  Table().push_back({ entry, in.Name, Describe(o) });
  SCOPED_TRACE(entry + " on " + in.Name + ": " + Describe(o));
  EXPECT_TRUE(o.InputUntouched);
  EXPECT_EQ(o.NonFiniteValues, 0) << "non-finite values made (not passed through)";
  if (o.Errors)
  {
    EXPECT_GT(o.Message.size(), 10u) << "an error says what is wrong";
  }
  else
  {
    EXPECT_TRUE(o.ArraysPassed) << "the input's arrays are in the output";
  }
}

/// Runs a filter on the input and fills the outcome (the filter's output: polydata or image).
template <typename Filter>
Outcome RunFilter(Filter* f, vtkPolyData* input, bool passesArrays)
{
  Outcome o;
  const std::vector<std::uint64_t> before = Snapshot(input);
  Messages m(f);
  f->SetInputData(input);
  f->Update();
  o.Errors = m.errors, o.Warnings = m.warnings, o.Message = m.last;
  vtkDataSet* out = vtkDataSet::SafeDownCast(f->GetOutputDataObject(0));
  o.OutputPoints = out ? out->GetNumberOfPoints() : 0;
  o.OutputCells = out ? out->GetNumberOfCells() : 0;
  o.NonFiniteValues = out ? NonFinite(out, input) : 0;
  o.InputUntouched = Snapshot(input) == before;
  if (vtkDataArray* depth = out ? out->GetPointData()->GetArray("Depth") : nullptr)
  {
    o.Pixels = depth->GetNumberOfTuples();
    for (vtkIdType i = 0; i < o.Pixels; ++i)
    {
      o.Drawn += depth->GetTuple1(i) < 1;
    }
  }
  if (passesArrays && out && o.OutputPoints > 0)
  {
    o.ArraysPassed = out->GetPointData()->GetArray("Temperature") &&
      (o.OutputCells == 0 || out->GetCellData()->GetArray("Region"));
  }
  return o;
}
} // namespace

TEST(BadInput, FiltersGiveAnErrorOrADefinedResult)
{
  for (const BadInput& in : BadInputs())
  {
    {
      vtkNew<vtkOpenMeshNormals> f;
      Expect("vtkOpenMeshNormals", in, RunFilter(f.Get(), in.Mesh, true));
    }
    for (int mode : { 0, 1 })
    {
      vtkNew<vtkPhongIntensityFilter> f;
      f->SetShadingMode(mode);
      Expect(mode == 0 ? "vtkPhongIntensityFilter, flat" : "vtkPhongIntensityFilter, Gouraud", in,
        RunFilter(f.Get(), in.Mesh, true));
    }
    {
      vtkNew<vtkPhongSoftwareImageFilter> f;
      f->SetWidth(64);
      f->SetHeight(48);
      f->SetShadingMode(2);
      Expect("vtkPhongSoftwareImageFilter, Phong", in, RunFilter(f.Get(), in.Mesh, false));
    }
  }
}

TEST(BadInput, InvalidParametersAreErrorsNamingTheParameter)
{
  const vtkSmartPointer<vtkPolyData> sphere = Sphere(8, 4);
  AddArrays(sphere);
  const BadInput in{ "a valid sphere", sphere };
  // An invalid parameter is an error naming it; huge valid ones give a finite answer or an error.
  struct Case
  {
    std::string Name;
    bool Invalid;
    std::function<void(vtkPhongIntensityFilter*)> Set;
  };
  const std::vector<Case> cases{
    { "SpecularPower -1", true, [](vtkPhongIntensityFilter* f) { f->SetSpecularPower(-1); } },
    { "Diffuse NaN", true,
      [](vtkPhongIntensityFilter* f) { f->SetDiffuse(std::numeric_limits<double>::quiet_NaN()); } },
    { "Ambient 1e300, Specular 1e300", false,
      [](vtkPhongIntensityFilter* f)
      {
        f->SetAmbient(1e300);
        f->SetSpecular(1e300);
      } },
    { "Diffuse and Specular 1e308, light intensity 1e10 (overflows)", false,
      [](vtkPhongIntensityFilter* f)
      {
        f->SetDiffuse(1e308);
        f->SetSpecular(1e308);
        vtkNew<vtkLight> light;
        light->SetIntensity(1e10);
        f->AddLight(light);
      } },
    { "attenuation (0, 0, 0)", true,
      [](vtkPhongIntensityFilter* f)
      {
        vtkNew<vtkLight> light;
        light->PositionalOn();
        light->SetAttenuationValues(0, 0, 0);
        f->AddLight(light);
      } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkPhongIntensityFilter> f;
    c.Set(f);
    Outcome o = RunFilter(f.Get(), sphere, true);
    Expect("vtkPhongIntensityFilter, " + c.Name, in, o);
    if (c.Invalid)
    {
      EXPECT_EQ(o.Errors, 1) << c.Name;
    }
  }
  vtkNew<vtkPhongSoftwareImageFilter> image;
  image->SetSpecularPower(-2);
  Outcome o = RunFilter(image.Get(), sphere, false);
  Expect("vtkPhongSoftwareImageFilter, SpecularPower -2", in, o);
  EXPECT_EQ(o.Errors, 1);
}

TEST(BadInput, ThePassDrawsWhatItCanAndWarnsOnce)
{
  if (!std::getenv("DISPLAY"))
  {
    GTEST_SKIP() << "needs an X server: run under xvfb-run -a (run.sh test does)";
  }
  for (const BadInput& in : BadInputs())
  {
    const std::vector<std::uint64_t> before = Snapshot(in.Mesh);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(in.Mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    vtkNew<vtkSoftwarePhongPass> pass;
    renderer->SetPass(pass);
    vtkNew<vtkRenderWindow> window;
    vtkPhongOffscreenWindows::UseSharedDisplay(window);
    window->SetSize(64, 48);
    window->AddRenderer(renderer);
    Messages m(pass);
    Messages mm(mapper); // VTK's own mapper messages, so neither reaches the console
    window->Render();
    window->Render(); // a second frame of the same scene warns no more
    Outcome o;
    o.Warnings = m.warnings, o.Errors = m.errors, o.Message = m.last;
    o.InputUntouched = Snapshot(in.Mesh) == before;
    vtkImageData* hdr = pass->GetHDRImage();
    ASSERT_NE(hdr, nullptr);
    o.OutputPoints = hdr->GetNumberOfPoints();
    o.NonFiniteValues = NonFinite(hdr);
    vtkDataArray* depth = pass->GetDepthImage()->GetPointData()->GetScalars();
    o.Pixels = depth->GetNumberOfTuples();
    for (vtkIdType i = 0; i < o.Pixels; ++i)
    {
      o.Drawn += depth->GetTuple1(i) < 1;
    }
    Expect("vtkSoftwarePhongPass", in, o);
    EXPECT_EQ(o.Errors, 0) << "the pass draws what it can; it does not fail a frame";
    EXPECT_LE(o.Warnings, 1) << "at most one warning, not one per frame";
  }
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  const char* path = std::getenv("PHONGSHADING_BAD_INPUT_TABLE");
  if (std::FILE* f = std::fopen(path ? path : "bad-input.md", "w"))
  {
    std::fprintf(f,
      "# Bad input at every C++ entry point\n\n"
      "Generated by `TestBadInput` (Testing/Cxx/TestBadInput.cxx), which fails when a cell\n"
      "below is neither an error with a message nor a defined result: no NaN or Inf made in\n"
      "any output array or image (an input array's own pass through as they are), the\n"
      "input's points and arrays bit for bit what they were, and\n"
      "the input's point and cell arrays passed through by a filter that succeeds. The pass\n"
      "never fails a frame: it draws what it can and warns once. The Python, ParaView and CLI\n"
      "entry points wrap these (Testing/Python, Testing/ParaView/test_plugin.py, app.report).\n\n"
      "| entry point | input | outcome |\n|---|---|---|\n");
    for (const auto& row : Table())
    {
      std::fprintf(f, "| %s | %s | %s |\n", row[0].c_str(), row[1].c_str(), row[2].c_str());
    }
    std::fclose(f);
  }
  return result;
}
