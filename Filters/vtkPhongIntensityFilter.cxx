// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongIntensityFilter.h"

#include "MeshNormals.h"
#include "PhongLighting.h"
#include "vtkOpenMeshNormals.h"
#include "vtkPhongFaceSet.h"
#include "vtkPhongScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPhongIntensityFilter);

namespace
{
using Vec3 = phong::Vec3<double>;

inline Vec3 Load(const double* a, vtkIdType i)
{
  return { a[3 * i], a[3 * i + 1], a[3 * i + 2] };
}

/// Everything the per-element kernel reads: built once per execution.
struct ShadingSetup
{
  phong::Material<double> Material;
  std::vector<phong::Light<double>> Lights;
  phong::Scene<double> Scene;
  bool VTKCompatible = false;
  bool ParallelProjection = false;
  Vec3 Ambient{ 0 }; ///< what an element without a normal gets

  /// I at point p with normal n (zero: ambient only); VTK mode lights back faces flipped.
  Vec3 Evaluate(const Vec3& p, Vec3 n) const
  {
    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0)
    {
      return this->Ambient;
    }
    if (this->VTKCompatible)
    {
      const Vec3 toEye =
        this->ParallelProjection ? this->Scene.Eye.Direction : this->Scene.Eye.Position - p;
      if (glm::dot(n, toEye) < 0.0)
      {
        n = -n; // gl_FrontFacing == false
      }
    }
    return phong::evaluate(this->VTKCompatible, this->Material, this->Scene, p, n);
  }
};
}

//------------------------------------------------------------------------------
struct vtkPhongIntensityFilter::vtkInternals
{
  vtkNew<vtkLightCollection> Lights;
  vtkSmartPointer<vtkCamera> Camera;
  vtkNew<vtkCamera> DefaultCamera;
  vtkNew<vtkLight> DefaultHeadlight;
  vtkNew<vtkOpenMeshNormals> Normals;
  std::string NormalsError; ///< the inner filter's last error, repeated in ours

  // Geometry cache: what a relight reuses.
  vtkSmartPointer<vtkPolyData> Structure; ///< output minus the intensity arrays
  std::vector<double> PositionCopy;       ///< centroids (flat) or non-double points (Gouraud)
  std::vector<double> NormalCopy;         ///< face normals (flat)
  const double* Positions = nullptr;
  const double* ElementNormals = nullptr;
  vtkIdType FirstElement = 0;     ///< output tuples before the shaded ones (verts, lines)
  vtkIdType NumberOfElements = 0; ///< shaded tuples (faces or points)
  /// Weak: the cache dies with its input at the next execution, and a new input allocated at
  /// a destroyed one's address is never taken for it.
  vtkWeakPointer<vtkPolyData> Input;
  vtkMTimeType InputMTime = 0;
  int Mode = -1, Weighting = -1, GhostLevels = -1;
  int Piece = 0, Pieces = 1; ///< this execution's request, passed on to the inner filter
  bool Split = false;
  double Angle = -1.0;

  vtkCamera* ActiveCamera()
  {
    return this->Camera ? this->Camera.Get() : this->DefaultCamera.Get();
  }
};

//------------------------------------------------------------------------------
vtkPhongIntensityFilter::vtkPhongIntensityFilter()
  : ShadingMode(FLAT)
  , Ambient(0.1)
  , Diffuse(0.7)
  , Specular(0.2)
  , SpecularPower(32.0)
  , AmbientColor{ 1, 1, 1 }
  , DiffuseColor{ 1, 1, 1 }
  , SpecularColor{ 1, 1, 1 }
  , AmbientLightColor{ 1, 1, 1 }
  , LocalViewer(1)
  , SpecularModel(PHONG)
  , VTKCompatible(0)
  , VertexNormalWeighting(0)
  , Splitting(0)
  , FeatureAngle(30.0)
  , Internals(new vtkInternals)
{
  this->Internals->DefaultHeadlight->SetLightTypeToHeadlight();
  // The inner normals filter reports into the first 70% of this filter's progress.
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* inner = static_cast<vtkAlgorithm*>(caller);
      auto* outer = static_cast<vtkPhongIntensityFilter*>(self);
      outer->UpdateProgress(0.7 * inner->GetProgress());
#ifndef PHONGSHADING_HAS_CONTAINER_ALGORITHM
      // Without vtkAlgorithm::SetContainerAlgorithm (VTK < 9.3) the inner filter sees only its own
      // flag: pass down an abort raised on us, typically by an observer of the progress just sent.
      if (outer->GetAbortExecute())
      {
        inner->SetAbortExecute(1);
      }
#endif
    });
  this->Internals->Normals->AddObserver(vtkCommand::ProgressEvent, forward);
#ifdef PHONGSHADING_HAS_CONTAINER_ALGORITHM
  this->Internals->Normals->SetContainerAlgorithm(this); // its CheckAbort also asks ours
#endif
  // Its errors become ours, so observers of this filter (and ParaView) see the reason.
  vtkNew<vtkCallbackCommand> keep;
  keep->SetClientData(this->Internals.get());
  keep->SetCallback(
    [](vtkObject*, unsigned long, void* internals, void* text)
    {
      std::string message = text ? static_cast<const char*>(text) : "";
      const auto at = message.rfind("): ");
      static_cast<vtkInternals*>(internals)->NormalsError =
        at == std::string::npos ? message : message.substr(at + 3);
    });
  this->Internals->Normals->AddObserver(vtkCommand::ErrorEvent, keep);
}

vtkPhongIntensityFilter::~vtkPhongIntensityFilter() = default;

void vtkPhongIntensityFilter::AddLight(vtkLight* light)
{
  if (light && !this->Internals->Lights->IsItemPresent(light))
  {
    this->Internals->Lights->AddItem(light);
    this->Modified();
  }
}

void vtkPhongIntensityFilter::RemoveLight(vtkLight* light)
{
  this->Internals->Lights->RemoveItem(light);
  this->Modified();
}

void vtkPhongIntensityFilter::RemoveAllLights()
{
  this->Internals->Lights->RemoveAllItems();
  this->Modified();
}

vtkLightCollection* vtkPhongIntensityFilter::GetLights()
{
  return this->Internals->Lights;
}

void vtkPhongIntensityFilter::SetCamera(vtkCamera* camera)
{
  if (this->Internals->Camera != camera)
  {
    this->Internals->Camera = camera;
    this->Modified();
  }
}

vtkCamera* vtkPhongIntensityFilter::GetCamera()
{
  return this->Internals->Camera;
}

void vtkPhongIntensityFilter::SetViewerPosition(double x, double y, double z)
{
  this->Internals->DefaultCamera->SetPosition(x, y, z);
}

void vtkPhongIntensityFilter::SetViewerFocalPoint(double x, double y, double z)
{
  this->Internals->DefaultCamera->SetFocalPoint(x, y, z);
}

vtkLight* vtkPhongIntensityFilter::GetLight(int i)
{
  return vtkPhongScene::LightAt(this->Internals->Lights, i, this);
}

vtkPhongLightSettersMacro(vtkPhongIntensityFilter)

  vtkMTimeType vtkPhongIntensityFilter::GetMTime()
{
  vtkMTimeType t =
    std::max(this->Superclass::GetMTime(), vtkPhongScene::LightsMTime(this->Internals->Lights));
  t = std::max(t, this->Internals->ActiveCamera()->GetMTime());
  return t;
}

//------------------------------------------------------------------------------
bool vtkPhongIntensityFilter::ValidateParameters()
{
  const double coefficients[4] = { this->Ambient, this->Diffuse, this->Specular,
    this->SpecularPower };
  const double* const colors[4] = { this->AmbientColor, this->DiffuseColor, this->SpecularColor,
    this->AmbientLightColor };
  std::string error;
  if (!vtkPhongScene::ValidateMaterial(coefficients, colors, error) ||
    !vtkPhongScene::ValidateLights(this->Internals->Lights, error))
  {
    vtkErrorMacro("Invalid parameters: " << error << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Normals and topology: recomputed only when the input or a normals parameter changed.
bool vtkPhongIntensityFilter::UpdateGeometryCache(vtkPolyData* input, int ghostLevels)
{
  vtkInternals& in = *this->Internals;
  const bool split = this->Splitting != 0;
  const bool sameKeys = in.Input.GetPointer() == input && in.InputMTime == input->GetMTime() &&
    in.Mode == this->ShadingMode && in.GhostLevels == ghostLevels &&
    (this->ShadingMode == FLAT ||
      (in.Weighting == this->VertexNormalWeighting && in.Split == split &&
        (!split || in.Angle == this->FeatureAngle)));
  // In pieces (MPI) a rank rebuilds only when the input or a setting changed, never because of
  // its own last outcome (a failure, an empty piece): so all ranks decide alike and take part in
  // the same boundary exchanges of the inner filter (vtkPhongBoundaryExchange).
  if (sameKeys && (in.Structure || in.Pieces > 1))
  {
    if (!in.Structure && input->GetNumberOfPoints() > 0)
    {
      vtkErrorMacro("Cannot shade: the last execution on this input failed.");
    }
    return in.Structure != nullptr;
  }
  in.Structure = nullptr;
  in.PositionCopy.clear();
  in.NormalCopy.clear();
  in.Input = input;
  in.InputMTime = input->GetMTime();
  in.Mode = this->ShadingMode;
  in.Weighting = this->VertexNormalWeighting;
  in.Split = split;
  in.Angle = this->FeatureAngle;
  in.GhostLevels = ghostLevels;
  if (input->GetNumberOfPoints() == 0 && this->ShadingMode == FLAT)
  {
    return false; // an empty piece: flat shading exchanges nothing
  }
  if (this->ShadingMode == FLAT)
  {
    // Flat needs face normals and centroids only: no halfedge mesh, no vertex normals.
    vtkPhongFaceSet faces;
    std::string error;
    if (!faces.Extract(input, error))
    {
      vtkErrorMacro("Cannot shade: " << error << ".");
      return false;
    }
    phong::FaceGeometry geometry;
    phong::computeFaceGeometry(faces.View(), true, geometry);
    in.Structure = vtkSmartPointer<vtkPolyData>::New();
    faces.CopyStructureAndData(input, in.Structure);
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(faces.GetFirstFaceCell() + faces.GetNumberOfFaces());
    std::fill_n(normals->GetPointer(0), 3 * faces.GetFirstFaceCell(), 0.0);
    std::copy(geometry.Normals.begin(), geometry.Normals.end(),
      normals->GetPointer(3 * faces.GetFirstFaceCell()));
    in.Structure->GetCellData()->SetNormals(normals);
    in.PositionCopy = std::move(geometry.Centroids);
    in.Positions = in.PositionCopy.data();
    in.ElementNormals = normals->GetPointer(3 * faces.GetFirstFaceCell());
    in.FirstElement = faces.GetFirstFaceCell();
    in.NumberOfElements = faces.GetNumberOfFaces();
  }
  else
  {
    vtkOpenMeshNormals* normals = in.Normals;
    normals->SetVertexNormalWeighting(this->VertexNormalWeighting);
    normals->SetSplitting(split);
    normals->SetFeatureAngle(this->FeatureAngle);
    normals->SetComputePointNormals(true);
    normals->SetComputeCellNormals(false);
    normals->SetInputData(input);
    in.NormalsError.clear();
    // Keep the ghost levels our consumer asked for; the extra one is dropped at the end. The
    // piece request tells it whether to exchange boundary normals with the other ranks (MPI).
    normals->UpdatePiece(in.Piece, in.Pieces, ghostLevels);
    normals->SetInputData(nullptr);
    if (vtkPhongFaceSet::CheckAbort(this))
    {
      in.Input = nullptr; // not a result: the next execution rebuilds
      return false;       // aborted, not failed: RequestData leaves the output empty
    }
    if (input->GetNumberOfPoints() == 0)
    {
      return false; // an empty piece: it ran only to take part in the other ranks' exchange
    }
    vtkPolyData* out = normals->GetOutput();
    auto* pointNormals = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetNormals());
    if (!pointNormals || normals->GetErrorCode() || out->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("Cannot shade: " << (in.NormalsError.empty() ? std::string("no vertex normals")
                                                                 : in.NormalsError));
      return false;
    }
    in.Structure = vtkSmartPointer<vtkPolyData>::New();
    in.Structure->ShallowCopy(out);
    vtkDataArray* points = in.Structure->GetPoints()->GetData();
    if (auto* d = vtkDoubleArray::FastDownCast(points))
    {
      in.Positions = d->GetPointer(0);
    }
    else
    {
      const auto range = vtk::DataArrayValueRange<3>(points);
      in.PositionCopy.assign(range.begin(), range.end());
      in.Positions = in.PositionCopy.data();
    }
    in.ElementNormals = pointNormals->GetPointer(0);
    in.FirstElement = 0;
    in.NumberOfElements = in.Structure->GetNumberOfPoints();
  }
  ++this->NumberOfNormalComputations;
  return true;
}

//------------------------------------------------------------------------------
int vtkPhongIntensityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghostLevels =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  this->Internals->Piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  this->Internals->Pieces =
    std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkDebugMacro("Empty input: nothing to shade.");
    // In pieces the other ranks may be exchanging boundary normals now: take part, with nothing.
    if (input && this->Internals->Pieces > 1 && this->ValidateParameters())
    {
      this->UpdateGeometryCache(input, ghostLevels);
    }
    return 1;
  }
  if (!this->ValidateParameters())
  {
    return 0;
  }
  this->UpdateProgress(0.0);
  const vtkIdType computations = this->NumberOfNormalComputations;
  if (!this->UpdateGeometryCache(input, ghostLevels))
  {
    this->Internals->Structure = nullptr;
    return vtkPhongFaceSet::CheckAbort(this) ? 1 : 0;
  }
  this->UpdateProgress(0.7);
  vtkInternals& in = *this->Internals;

  // The scene, once.
  vtkCamera* camera = in.ActiveCamera();
  ShadingSetup setup;
  setup.Material.Ambient = this->Ambient;
  setup.Material.Diffuse = this->Diffuse;
  setup.Material.Specular = this->Specular;
  setup.Material.SpecularPower = this->SpecularPower;
  setup.Material.AmbientColor = Load(this->AmbientColor, 0);
  setup.Material.DiffuseColor = Load(this->DiffuseColor, 0);
  setup.Material.SpecularColor = Load(this->SpecularColor, 0);
  std::vector<vtkLight*> on;
  vtkCollectionSimpleIterator it;
  in.Lights->InitTraversal(it);
  while (vtkLight* light = in.Lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      on.push_back(light);
    }
  }
  if (in.Lights->GetNumberOfItems() == 0)
  {
    on.push_back(in.DefaultHeadlight);
  }
  for (vtkLight* light : on)
  {
    setup.Lights.push_back(vtkPhongScene::ConvertLight(light, camera));
  }
  setup.Scene.Lights = setup.Lights.data();
  setup.Scene.NumberOfLights = setup.Lights.size();
  setup.Scene.AmbientLight = Load(this->AmbientLightColor, 0);
  setup.Scene.Eye = vtkPhongScene::ConvertCamera(camera, this->LocalViewer != 0);
  setup.Scene.Model =
    this->SpecularModel == PHONG ? phong::SpecularModel::Phong : phong::SpecularModel::BlinnPhong;
  setup.VTKCompatible = this->VTKCompatible != 0;
  setup.Scene.VTKHeadlightOnly =
    setup.VTKCompatible && vtkPhongScene::IsHeadlightOnly(on.data(), static_cast<int>(on.size()));
  setup.ParallelProjection = camera->GetParallelProjection() != 0;
  setup.Ambient = setup.VTKCompatible
    ? setup.Material.Ambient * setup.Material.AmbientColor
    : setup.Material.Ambient * setup.Scene.AmbientLight * setup.Material.AmbientColor;

  // Output arrays; the shaded elements follow FirstElement unshaded ones (verts, lines).
  const vtkIdType first = in.FirstElement, n = in.NumberOfElements;
  const auto lights = static_cast<vtkIdType>(setup.Lights.size());
  const auto directional = static_cast<vtkIdType>(std::count_if(setup.Lights.begin(),
    setup.Lights.end(), [](const phong::Light<double>& l) { return !l.Positional; }));
  this->LastNormalsReused = this->NumberOfNormalComputations == computations;
  this->LastNumberOfShadedElements = n;
  this->LastNumberOfLightEvaluations = n * lights;
  this->LastNumberOfSkippedSpecularTerms = setup.Material.Specular == 0 ? n * lights : 0;
  this->LastNumberOfSkippedAttenuations = n * directional;
  vtkNew<vtkDoubleArray> intensity;
  intensity->SetName("PhongIntensity");
  intensity->SetNumberOfComponents(3);
  intensity->SetNumberOfTuples(first + n);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("PhongColor");
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(first + n);
  double* I = intensity->GetPointer(0);
  unsigned char* C = color->GetPointer(0);
  auto write = [&](vtkIdType t, const Vec3& v)
  {
    for (int c = 0; c < 3; ++c)
    {
      I[3 * t + c] = v[c];
      C[3 * t + c] = phong::toByte(v[c]);
    }
  };
  for (vtkIdType t = 0; t < first; ++t)
  {
    write(t, setup.Ambient);
  }

  // The kernel, in ten slices so progress and abort are honoured on long runs.
  const double* P = in.Positions;
  const double* N = in.ElementNormals;
  const vtkIdType slices = n > 100000 ? 10 : 1;
  bool aborted = false;
  for (vtkIdType s = 0; s < slices && !(aborted = vtkPhongFaceSet::CheckAbort(this)); ++s)
  {
    const vtkIdType b = n * s / slices, e = n * (s + 1) / slices;
    tbb::parallel_for(tbb::blocked_range<vtkIdType>(b, e, 1024),
      [&](const tbb::blocked_range<vtkIdType>& r)
      {
        for (vtkIdType i = r.begin(); i != r.end(); ++i)
        {
          write(first + i, setup.Evaluate(Load(P, i), Load(N, i)));
        }
      });
    this->UpdateProgress(0.7 + 0.3 * double(s + 1) / double(slices));
  }
  if (aborted)
  {
    return 1; // no half-written intensities; the geometry cache stays valid
  }
  // Finite but huge parameters can overflow double inside the equation (∞, ∞·0, ∞ − ∞): an
  // error, never a silent NaN or Inf (found by Testing/Fuzz/FuzzPolyData and TestBadInput).
  const vtkIdType overflowed =
    std::count_if(I, I + 3 * (first + n), [](double v) { return !std::isfinite(v); });
  if (overflowed)
  {
    vtkErrorMacro("The lighting overflows double ("
      << overflowed
      << " intensity value(s) NaN or "
         "Inf from products of huge coefficients, colours, light intensities or "
         "attenuations); use smaller values.");
    return 0;
  }

  output->ShallowCopy(in.Structure);
  vtkDataSetAttributes* attributes = this->ShadingMode == FLAT
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  attributes->AddArray(intensity);
  attributes->AddArray(color);
  vtkPhongFaceSet::RemoveGhostCellsIfUnrequested(outputVector, output);
  this->UpdateProgress(1.0);
  return 1;
}

std::string vtkPhongIntensityFilter::GetLastStatistics() const
{
  std::ostringstream s;
  s << "shaded " << this->LastNumberOfShadedElements
    << (this->ShadingMode == FLAT ? " faces" : " points") << ", "
    << this->LastNumberOfLightEvaluations << " light evaluations; skipped "
    << this->LastNumberOfSkippedSpecularTerms << " specular terms (ks = 0), "
    << this->LastNumberOfSkippedAttenuations << " attenuations (directional lights)"
    << (this->ShadingMode == FLAT ? ", all vertex normals (flat)" : "") << "; normals "
    << (this->LastNormalsReused ? "reused (lighting-only change)" : "computed");
  return s.str();
}

int vtkPhongIntensityFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPhongFaceSet::RequestGhostLevel(inputVector, outputVector, this->ShadingMode == GOURAUD);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPhongIntensityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto rgb = [&](const char* name, const double* c)
  { os << indent << name << ": (" << c[0] << ", " << c[1] << ", " << c[2] << ")\n"; };
  static const char* weightings[] = { "Unweighted", "Area", "Angle" };
  os << indent << "ShadingMode: " << (this->ShadingMode == FLAT ? "Flat" : "Gouraud") << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "SpecularPower: " << this->SpecularPower << "\n";
  rgb("AmbientColor", this->AmbientColor);
  rgb("DiffuseColor", this->DiffuseColor);
  rgb("SpecularColor", this->SpecularColor);
  rgb("AmbientLightColor", this->AmbientLightColor);
  os << indent << "Lights: " << this->Internals->Lights->GetNumberOfItems() << "\n";
  os << indent << "Camera: " << this->Internals->Camera.Get() << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "SpecularModel: " << (this->SpecularModel == PHONG ? "Phong" : "BlinnPhong")
     << "\n";
  os << indent << "VTKCompatible: " << (this->VTKCompatible ? "On" : "Off") << "\n";
  os << indent << "VertexNormalWeighting: " << weightings[this->VertexNormalWeighting] << "\n";
  os << indent << "Splitting: " << (this->Splitting ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfNormalComputations: " << this->NumberOfNormalComputations << "\n";
}
