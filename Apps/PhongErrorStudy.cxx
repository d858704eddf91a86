#include "PhongErrorStudy.h"

#include "PhongLighting.h"
#include "vtkPhongIntensityFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <chrono>
#include <cmath>
#include <iomanip>

namespace
{
using V = phong::Vec3<double>;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

V Get(vtkDataArray* a, vtkIdType i)
{
  double t[3];
  a->GetTuple(i, t);
  return { t[0], t[1], t[2] };
}

/// Barycentric centres of the 16 sub-triangles of a 4x subdivision: equal-area samples.
std::vector<V> SamplePattern()
{
  const int n = 4;
  std::vector<V> w;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; i + j < n; ++j)
    {
      const double a = (i + 1.0 / 3) / n, b = (j + 1.0 / 3) / n;
      w.push_back({ a, b, 1 - a - b });
      if (i + j < n - 1)
      {
        const double c = (i + 2.0 / 3) / n, d = (j + 2.0 / 3) / n;
        w.push_back({ c, d, 1 - c - d });
      }
    }
  }
  return w;
}

struct Setup
{
  phong::Material<double> M;
  phong::Light<double> L;
  phong::Scene<double> S;
  Setup()
  {
    M.Ambient = 0.1;
    M.Diffuse = 0.7;
    M.Specular = 0.2;
    M.SpecularPower = 32;
    L.Direction = -glm::normalize(V(1, 1, 1));
    S.Lights = &L;
    S.NumberOfLights = 1;
    S.Eye.Position = V(0, 0, 5);
  }
};

double MaxAbs(const V& a, const V& b)
{
  const V d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}
}

std::vector<ErrorStudyRow> RunErrorStudy(const std::vector<int>& phiResolutions)
{
  const Setup setup;
  const std::vector<V> pattern = SamplePattern();
  std::vector<ErrorStudyRow> rows;
  for (int phi : phiResolutions)
  {
    vtkNew<vtkSphereSource> source;
    source->SetRadius(1.0);
    source->SetThetaResolution(2 * phi);
    source->SetPhiResolution(phi);
    source->Update();
    vtkPolyData* sphere = source->GetOutput();

    vtkNew<vtkCamera> camera;
    camera->SetPosition(0, 0, 5);
    vtkNew<vtkLight> light;
    light->SetPosition(1, 1, 1);
    light->SetFocalPoint(0, 0, 0);
    vtkNew<vtkPhongIntensityFilter> filter[2];
    double relight[2];
    for (int mode = 0; mode < 2; ++mode)
    {
      vtkPhongIntensityFilter* f = filter[mode];
      f->SetInputData(sphere);
      f->SetShadingMode(mode);
      f->SetVertexNormalWeightingToAngle();
      f->SetCamera(camera);
      f->AddLight(light);
      f->SetAmbient(setup.M.Ambient);
      f->SetDiffuse(setup.M.Diffuse);
      f->SetSpecular(setup.M.Specular);
      f->SetSpecularPower(setup.M.SpecularPower);
      f->Update(); // cold: normals and topology
      f->SetAmbient(setup.M.Ambient + 0.05);
      f->Update();
      f->SetAmbient(setup.M.Ambient);
      const auto t0 = Clock::now();
      f->Update(); // relight only
      relight[mode] = Ms(t0, Clock::now());
    }
    vtkPolyData* flat = filter[0]->GetOutput();
    vtkPolyData* gouraud = filter[1]->GetOutput();
    vtkDataArray* If = flat->GetCellData()->GetArray("PhongIntensity");
    vtkDataArray* Ig = gouraud->GetPointData()->GetArray("PhongIntensity");
    vtkDataArray* Ng = gouraud->GetPointData()->GetNormals();
    vtkDataArray* P = sphere->GetPoints()->GetData();

    // Errors over every triangle's samples, area-weighted; the Phong evaluations are timed.
    double sum[3] = { 0, 0, 0 }, worst[3] = { 0, 0, 0 }, area = 0, phongMs = 0;
    vtkIdType npts;
    const vtkIdType* ids;
    const vtkIdType nCells = sphere->GetNumberOfPolys();
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      sphere->GetPolys()->GetCellAtId(c, npts, ids);
      const V p[3] = { Get(P, ids[0]), Get(P, ids[1]), Get(P, ids[2]) };
      const double a = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
      const V flatI = Get(If, c);
      std::vector<V> phongI(pattern.size());
      const auto t0 = Clock::now();
      for (size_t s = 0; s < pattern.size(); ++s)
      {
        const V& w = pattern[s];
        const V x = w.x * p[0] + w.y * p[1] + w.z * p[2];
        const V n = glm::normalize(w.x * Get(Ng, ids[0]) + w.y * Get(Ng, ids[1]) + w.z * Get(Ng, ids[2]));
        phongI[s] = phong::shade(setup.M, setup.S, x, n);
      }
      phongMs += Ms(t0, Clock::now());
      for (size_t s = 0; s < pattern.size(); ++s)
      {
        const V& w = pattern[s];
        const V q = glm::normalize(w.x * p[0] + w.y * p[1] + w.z * p[2]);
        const V truth = phong::shade(setup.M, setup.S, q, q);
        const V gouraudI = w.x * Get(Ig, ids[0]) + w.y * Get(Ig, ids[1]) + w.z * Get(Ig, ids[2]);
        const double e[3] = { MaxAbs(flatI, truth), MaxAbs(gouraudI, truth), MaxAbs(phongI[s], truth) };
        for (int m = 0; m < 3; ++m)
        {
          sum[m] += a / pattern.size() * e[m] * e[m];
          worst[m] = std::max(worst[m], e[m]);
        }
      }
      area += a;
    }
    const char* names[3] = { "Flat", "Gouraud", "Phong" };
    const long evaluations[3] = { static_cast<long>(nCells), static_cast<long>(sphere->GetNumberOfPoints()),
      static_cast<long>(nCells * pattern.size()) };
    const double times[3] = { relight[0], relight[1], phongMs };
    for (int m = 0; m < 3; ++m)
    {
      rows.push_back({ static_cast<int>(nCells), names[m], evaluations[m], times[m],
        std::sqrt(sum[m] / area), worst[m] });
    }
  }
  return rows;
}

void PrintErrorTable(const std::vector<ErrorStudyRow>& rows, std::ostream& out, std::ostream* csv)
{
  out << "Error against cost on a unit sphere (1 directional light, ka .1 kd .7 ks .2 n 32;\n"
         " truth = analytic sphere at 16 samples/triangle; Phong cost = its per-sample evaluations)\n";
  out << std::setw(10) << "triangles" << std::setw(9) << "mode" << std::setw(12) << "evaluations"
      << std::setw(12) << "relight ms" << std::setw(12) << "RMS error" << std::setw(12) << "max error"
      << "\n";
  if (csv)
  {
    *csv << "triangles,mode,evaluations,relight_ms,rms_error,max_error\n";
  }
  for (const ErrorStudyRow& r : rows)
  {
    out << std::setw(10) << r.Triangles << std::setw(9) << r.Mode << std::setw(12) << r.Evaluations
        << std::setw(12) << std::fixed << std::setprecision(2) << r.RelightMs << std::setw(12)
        << std::scientific << std::setprecision(2) << r.RmsError << std::setw(12) << r.MaxError
        << std::defaultfloat << "\n";
    if (csv)
    {
      *csv << r.Triangles << "," << r.Mode << "," << r.Evaluations << "," << r.RelightMs << ","
           << r.RmsError << "," << r.MaxError << "\n";
    }
  }
}
