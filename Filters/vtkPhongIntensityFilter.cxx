// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongIntensityFilter.h"

#include "PhongLighting.h"
#include "vtkPhongFaceSet.h"
#include "vtkPhongIntensityGeometry.h"
#include "vtkPhongIntensityKernel.h"
#include "vtkPhongLightSelection.h"
#include "vtkPhongLightShape.h"
#include "vtkPhongScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPhongIntensityFilter);

namespace
{
using Vec3 = phong::Vec3<double>;

inline Vec3 Load(const double* a, vtkIdType i)
{
  return { a[3 * i], a[3 * i + 1], a[3 * i + 2] };
}

/// A named RGB array of `tuples` tuples.
template <typename Array>
vtkSmartPointer<Array> NewRGB(const char* name, vtkIdType tuples)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(tuples);
  return a;
}

/// The material, the lights and the eye of an execution, once.
vtkPhongShadingSetup MakeSetup(
  vtkPhongIntensityFilter* f, vtkCamera* camera, vtkPhongLightSelection::Lights lights)
{
  vtkPhongShadingSetup setup;
  setup.Material.Ambient = f->GetAmbient();
  setup.Material.Diffuse = f->GetDiffuse();
  setup.Material.Specular = f->GetSpecular();
  setup.Material.SpecularPower = f->GetSpecularPower();
  setup.Material.AmbientColor = Load(f->GetAmbientColor(), 0);
  setup.Material.DiffuseColor = Load(f->GetDiffuseColor(), 0);
  setup.Material.SpecularColor = Load(f->GetSpecularColor(), 0);
  for (phong::Light<double>& light : lights) // the point lights apart from the shaped ones
  {
    (light.Shape.Kind == phong::LightShapeKind::Point ? setup.Lights : setup.ShapedLights)
      .push_back(std::move(light));
  }
  setup.LightShapeTolerance = f->GetLightShapeTolerance();
  setup.ShapeOptions.Specular = setup.Material.Specular != 0.0;
  setup.Scene.AmbientLight = Load(f->GetAmbientLightColor(), 0);
  setup.Scene.Eye = vtkPhongScene::ConvertCamera(camera, f->GetLocalViewer() != 0);
  setup.Scene.Model = f->GetSpecularModel() == vtkPhongIntensityFilter::PHONG
    ? phong::SpecularModel::Phong
    : phong::SpecularModel::BlinnPhong;
  setup.VTKCompatible = f->GetVTKCompatible() != 0;
  setup.ParallelProjection = camera->GetParallelProjection() != 0;
  setup.Ambient = setup.VTKCompatible
    ? setup.Material.Ambient * setup.Material.AmbientColor
    : setup.Material.Ambient * setup.Scene.AmbientLight * setup.Material.AmbientColor;
  return setup; // Scene.Lights is set where the lights stay put (vtkPhongIntensityKernel)
}

}

//------------------------------------------------------------------------------
struct vtkPhongIntensityFilter::vtkInternals
{
  explicit vtkInternals(vtkAlgorithm* owner)
    : Geometry(owner)
  {
  }
  vtkSmartPointer<vtkCamera> Camera;
  vtkNew<vtkCamera> DefaultCamera;
  vtkNew<vtkLight> DefaultHeadlight;
  vtkPhongLightSelection Selection;   ///< this execution's switched-on lights
  vtkPhongIntensityGeometry Geometry; ///< what a relight reuses
  int Piece = 0, Pieces = 1;          ///< this execution's request
  /// The lights warned about (vtkPhongScene::ShapeIgnores) and the warning's text: once each.
  std::vector<std::pair<vtkWeakPointer<vtkLight>, std::string>> Warned;

  vtkCamera* ActiveCamera()
  {
    return this->Camera ? this->Camera.Get() : this->DefaultCamera.Get();
  }
};

//------------------------------------------------------------------------------
vtkPhongIntensityFilter::vtkPhongIntensityFilter()
  : ShadingMode(FLAT)
  , LocalViewer(1)
  , VertexNormalWeighting(0)
  , Splitting(0)
  , FeatureAngle(30.0)
  , LightCulling(1)
  , Internals(new vtkInternals(this))
{
  this->Internals->DefaultHeadlight->SetLightTypeToHeadlight();
}

vtkPhongIntensityFilter::~vtkPhongIntensityFilter() = default;

void vtkPhongIntensityFilter::AddLight(vtkLight* light)
{
  if (light && !this->GetLights()->IsItemPresent(light))
  {
    this->GetLights()->AddItem(light);
    this->Modified();
  }
}

void vtkPhongIntensityFilter::RemoveLight(vtkLight* light)
{
  this->GetLights()->RemoveItem(light);
  this->Modified();
}

void vtkPhongIntensityFilter::RemoveAllLights()
{
  this->GetLights()->RemoveAllItems();
  this->Modified();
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

vtkPhongLightingParametersImplementationMacro(vtkPhongIntensityFilter);

vtkMTimeType vtkPhongIntensityFilter::GetMTime()
{
  vtkMTimeType t =
    std::max(this->Superclass::GetMTime(), vtkPhongScene::LightsMTime(this->GetLights()));
  t = std::max(t, this->Internals->ActiveCamera()->GetMTime());
  return t;
}

//------------------------------------------------------------------------------
bool vtkPhongIntensityFilter::ValidateParameters()
{
  std::string error;
  if (!std::isfinite(this->LightShapeTolerance))
  {
    error = "LightShapeTolerance must be finite";
  }
  if (!error.empty() || !this->ValidateLightingParameters(error))
  {
    vtkErrorMacro("Invalid parameters: " << error << ".");
    return false;
  }
  return true;
}

// Once per light and text: what a shaped light does not use but has set.
void vtkPhongIntensityFilter::WarnShapeIgnores()
{
  using Warning = std::pair<vtkWeakPointer<vtkLight>, std::string>;
  auto& warned = this->Internals->Warned;
  warned.erase(
    std::remove_if(warned.begin(), warned.end(), [](const Warning& w) { return !w.first; }),
    warned.end());
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = this->GetLights();
  lights->InitTraversal(it);
  int index = 0;
  while (vtkLight* light = lights->GetNextLight(it))
  {
    const std::string text = light->GetSwitch() ? vtkPhongScene::ShapeIgnores(light) : "";
    auto at = std::find_if(
      warned.begin(), warned.end(), [light](const Warning& w) { return w.first == light; });
    if (!text.empty() && (at == warned.end() || at->second != text))
    {
      vtkWarningMacro("Light " << index << ": " << text << ".");
      if (at == warned.end())
      {
        warned.emplace_back(light, text);
      }
      else
      {
        at->second = text;
      }
    }
    ++index;
  }
}

//------------------------------------------------------------------------------
// Normals and topology: recomputed only when the input or a normals parameter changed.
bool vtkPhongIntensityFilter::UpdateGeometryCache(
  vtkPolyData* input, int ghostLevels, bool needNormals)
{
  vtkInternals& in = *this->Internals;
  vtkPhongIntensityGeometry::Keys keys;
  keys.Mode = this->ShadingMode;
  keys.Weighting = this->VertexNormalWeighting;
  keys.Split = this->Splitting != 0;
  keys.Angle = this->FeatureAngle;
  keys.GhostLevels = ghostLevels;
  keys.NeedNormals = needNormals;
  std::string error;
  bool computed = false;
  const bool ready = in.Geometry.Update(input, keys, in.Piece, in.Pieces, error, computed);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
  }
  this->NumberOfNormalComputations += computed;
  return ready;
}

// Whether any element can show a light: kd or ks > 0 and a light that can reach the input. In
// pieces every rank must decide alike (a rebuild may exchange normals): then not by bounds.
bool vtkPhongIntensityFilter::NeedsNormals(vtkPolyData* input)
{
  if (!this->LightCulling)
  {
    return true;
  }
  if (this->Diffuse == 0.0 && this->Specular == 0.0)
  {
    return false;
  }
  const bool pieces = this->Internals->Pieces > 1;
  return !this->Internals->Selection.Reaching(pieces ? nullptr : input->GetBounds()).empty();
}

// An empty input: nothing to shade. In pieces the other ranks may be exchanging boundary normals
// now: take part, with nothing.
void vtkPhongIntensityFilter::ShadeNothing(vtkPolyData* input, int ghostLevels)
{
  vtkDebugMacro("Empty input: nothing to shade.");
  vtkInternals& in = *this->Internals;
  if (input && in.Pieces > 1 && this->ValidateParameters())
  {
    in.Selection.Collect(this->GetLights(), in.DefaultHeadlight, in.ActiveCamera());
    this->UpdateGeometryCache(input, ghostLevels, this->NeedsNormals(input));
  }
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
  vtkInternals& in = *this->Internals;
  in.Piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  in.Pieces =
    std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  if (!input || input->GetNumberOfPoints() == 0)
  {
    this->ShadeNothing(input, ghostLevels);
    return 1;
  }
  if (!this->ValidateParameters())
  {
    return 0;
  }
  this->UpdateProgress(0.0);
  this->WarnShapeIgnores();
  in.Selection.Collect(this->GetLights(), in.DefaultHeadlight, in.ActiveCamera());
  const bool needNormals = this->NeedsNormals(input);
  const vtkIdType computations = this->NumberOfNormalComputations;
  if (!this->UpdateGeometryCache(input, ghostLevels, needNormals))
  {
    in.Geometry.Clear();
    return vtkPhongFaceSet::CheckAbort(this) ? 1 : 0;
  }
  this->UpdateProgress(0.7);

  // The scene, once, with the lights that can reach the input (none when no normals are needed).
  vtkPhongShadingSetup setup = MakeSetup(this, in.ActiveCamera(),
    !this->LightCulling ? in.Selection.GetSwitchedOn()
                        : (needNormals ? in.Selection.Reaching(input->GetBounds())
                                       : vtkPhongLightSelection::Lights()));
  // Decided on the switched-on lights: leaving a light out never turns the shortcut on.
  setup.Scene.VTKHeadlightOnly = setup.VTKCompatible && in.Selection.GetHeadlightOnly();
  const vtkPhongIntensityGeometry& geometry = in.Geometry;
  const vtkIdType first = geometry.FirstElement, n = geometry.NumberOfElements;
  auto intensity = NewRGB<vtkDoubleArray>("PhongIntensity", first + n);
  auto color = NewRGB<vtkUnsignedCharArray>("PhongColor", first + n);
  vtkPhongIntensityKernel kernel;
  kernel.Setup = &setup;
  kernel.P = geometry.Positions;
  kernel.N = geometry.ElementNormals;
  kernel.First = first;
  kernel.Count = n;
  kernel.I = intensity->GetPointer(0);
  kernel.C = color->GetPointer(0);
  kernel.CullSlices = this->LightCulling != 0;
  if (!kernel.Run(this))
  {
    return 1; // aborted: no half-written intensities; the geometry cache stays valid
  }
  this->RecordStatistics(kernel, needNormals, this->NumberOfNormalComputations == computations);
  if (!this->CheckResult(kernel))
  {
    return 0;
  }
  output->ShallowCopy(geometry.Structure);
  vtkDataSetAttributes* attributes = this->ShadingMode == FLAT
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  attributes->AddArray(intensity);
  attributes->AddArray(color);
  vtkPhongFaceSet::RemoveGhostCellsIfUnrequested(outputVector, output);
  this->UpdateProgress(1.0);
  return 1;
}

// Finite but huge parameters can overflow double inside the equation (∞, ∞·0, ∞ − ∞): an error,
// never a silent NaN or Inf (found by Testing/Fuzz/FuzzPolyData and TestBadInput); likewise a
// shape whose differences to the points are not finite.
bool vtkPhongIntensityFilter::CheckResult(const vtkPhongIntensityKernel& kernel)
{
  if (const vtkIdType overflowed = kernel.CountNonFinite())
  {
    vtkErrorMacro("The lighting overflows double ("
      << overflowed
      << " intensity value(s) NaN or "
         "Inf from products of huge coefficients, colours, light intensities or "
         "attenuations); use smaller values.");
    return false;
  }
  if (kernel.FailedShapeEvaluations)
  {
    vtkErrorMacro("A shaped light could not be evaluated at "
      << kernel.FailedShapeEvaluations
      << " element(s): its geometry or the points are too large for double (non-finite "
         "differences); use smaller coordinates.");
    return false;
  }
  return true;
}

void vtkPhongIntensityFilter::RecordStatistics(
  const vtkPhongIntensityKernel& kernel, bool needNormals, bool noneComputed)
{
  const auto on = static_cast<vtkIdType>(this->Internals->Selection.GetSwitchedOn().size());
  const vtkIdType n = kernel.Count;
  this->LastNormalsNeeded = needNormals;
  this->LastNormalsReused = needNormals && noneComputed;
  this->LastNumberOfShadedElements = n;
  this->LastNumberOfSkippedLights =
    on - static_cast<vtkIdType>(kernel.Setup->Lights.size() + kernel.Setup->ShapedLights.size());
  this->LastNumberOfLightEvaluations = kernel.Evaluations;
  this->LastNumberOfCulledLightEvaluations = n * on - kernel.Evaluations;
  this->LastNumberOfCulledInSlices = kernel.CulledInSlices;
  this->LastNumberOfSkippedSpecularTerms = this->Specular == 0 ? kernel.Evaluations : 0;
  this->LastNumberOfSkippedAttenuations = kernel.DirectionalEvaluations;
  this->LastNumberOfPointPathEvaluations = kernel.PointPathEvaluations;
  this->LastNumberOfExactShapeEvaluations = kernel.ExactShapeEvaluations;
}

std::string vtkPhongIntensityFilter::GetLastStatistics() const
{
  std::ostringstream s;
  s << "shaded " << this->LastNumberOfShadedElements
    << (this->ShadingMode == FLAT ? " faces" : " points") << ", "
    << this->LastNumberOfLightEvaluations << " light evaluations, culled "
    << this->LastNumberOfCulledLightEvaluations << " (" << this->LastNumberOfCulledInSlices
    << " per slice by spot cones; " << this->LastNumberOfSkippedLights
    << " lights left out for the whole input: black or cone missing it"
    << (this->LastNormalsNeeded ? "" : ", or nothing to show them") << "); skipped "
    << this->LastNumberOfSkippedSpecularTerms << " specular terms (ks = 0), "
    << this->LastNumberOfSkippedAttenuations << " attenuations (directional lights)"
    << "; shaped lights: " << this->LastNumberOfPointPathEvaluations
    << " evaluations as a point light (within LightShapeTolerance), "
    << this->LastNumberOfExactShapeEvaluations << " exact"
    << (this->ShadingMode == FLAT ? ", all vertex normals (flat)" : "") << "; normals "
    << (!this->LastNormalsNeeded
           ? "not needed (ambient only: no Normals array, input structure)"
           : (this->LastNormalsReused ? "reused (lighting-only change)" : "computed"));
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
  static const char* weightings[] = { "Unweighted", "Area", "Angle" };
  os << indent << "ShadingMode: " << (this->ShadingMode == FLAT ? "Flat" : "Gouraud") << "\n";
  this->PrintLightingParameters(os, indent);
  os << indent << "LightShapeTolerance: " << this->LightShapeTolerance << "\n";
  os << indent << "Camera: " << this->Internals->Camera.Get() << "\n";
  os << indent << "LocalViewer: " << (this->LocalViewer ? "On" : "Off") << "\n";
  os << indent << "VertexNormalWeighting: " << weightings[this->VertexNormalWeighting] << "\n";
  os << indent << "Splitting: " << (this->Splitting ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "LightCulling: " << (this->LightCulling ? "On" : "Off") << "\n";
  os << indent << "NumberOfNormalComputations: " << this->NumberOfNormalComputations << "\n";
  os << indent << "LastStatistics: " << this->GetLastStatistics() << "\n";
}
