// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongIntensityFilter.h"

#include "MeshNormals.h"
#include "PhongLighting.h"
#include "vtkOpenMeshNormals.h"
#include "vtkPhongFaceSet.h"
#include "vtkPhongIntensityKernel.h"
#include "vtkPhongLightSelection.h"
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
  setup.Lights = std::move(lights);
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
  vtkNew<vtkLightCollection> Lights;
  vtkSmartPointer<vtkCamera> Camera;
  vtkNew<vtkCamera> DefaultCamera;
  vtkNew<vtkLight> DefaultHeadlight;
  vtkNew<vtkOpenMeshNormals> Normals;
  std::string NormalsError;         ///< the inner filter's last error, repeated in ours
  vtkPhongLightSelection Selection; ///< this execution's switched-on lights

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
  bool NeedNormals = true; ///< false: the input's structure, no normals (nothing reads them)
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
  , LightCulling(1)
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
// Flat needs face normals and centroids only: no halfedge mesh, no vertex normals.
bool vtkPhongIntensityFilter::BuildFlatGeometry(vtkPolyData* input)
{
  vtkInternals& in = *this->Internals;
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
  return true;
}

//------------------------------------------------------------------------------
// Gouraud: the inner vtkOpenMeshNormals (vertex normals, optional crease splitting).
bool vtkPhongIntensityFilter::BuildGouraudGeometry(vtkPolyData* input, int ghostLevels)
{
  vtkInternals& in = *this->Internals;
  vtkOpenMeshNormals* normals = in.Normals;
  normals->SetVertexNormalWeighting(this->VertexNormalWeighting);
  normals->SetSplitting(this->Splitting != 0);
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
  return true;
}

//------------------------------------------------------------------------------
// Normals and topology: recomputed only when the input or a normals parameter changed.
bool vtkPhongIntensityFilter::UpdateGeometryCache(
  vtkPolyData* input, int ghostLevels, bool needNormals)
{
  vtkInternals& in = *this->Internals;
  const bool split = this->Splitting != 0;
  const bool sameKeys = in.Input.GetPointer() == input && in.InputMTime == input->GetMTime() &&
    in.Mode == this->ShadingMode && in.GhostLevels == ghostLevels &&
    in.NeedNormals == needNormals &&
    (!needNormals || this->ShadingMode == FLAT ||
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
  in.NeedNormals = needNormals;
  if (input->GetNumberOfPoints() == 0 && (this->ShadingMode == FLAT || !needNormals))
  {
    return false; // an empty piece: flat shading (or no normals) exchanges nothing
  }
  if (!needNormals)
  {
    return this->PassStructure(input);
  }
  if (!(this->ShadingMode == FLAT ? this->BuildFlatGeometry(input)
                                  : this->BuildGouraudGeometry(input, ghostLevels)))
  {
    return false;
  }
  ++this->NumberOfNormalComputations;
  return true;
}

//------------------------------------------------------------------------------
// Nothing reads normals: the input's structure and arrays as they are, every element ambient.
bool vtkPhongIntensityFilter::PassStructure(vtkPolyData* input)
{
  vtkInternals& in = *this->Internals;
  const vtkIdType faces = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (faces == 0)
  {
    vtkErrorMacro("Cannot shade: the input has no polygons or triangle strips.");
    return false;
  }
  in.Structure = vtkSmartPointer<vtkPolyData>::New();
  in.Structure->ShallowCopy(input);
  in.Positions = in.ElementNormals = nullptr;
  const bool flat = this->ShadingMode == FLAT;
  in.FirstElement = flat ? input->GetNumberOfVerts() + input->GetNumberOfLines() : 0;
  in.NumberOfElements = flat ? faces : input->GetNumberOfPoints();
  return true;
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
    in.Selection.Collect(in.Lights, in.DefaultHeadlight, in.ActiveCamera());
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
  in.Selection.Collect(in.Lights, in.DefaultHeadlight, in.ActiveCamera());
  const bool needNormals = this->NeedsNormals(input);
  const vtkIdType computations = this->NumberOfNormalComputations;
  if (!this->UpdateGeometryCache(input, ghostLevels, needNormals))
  {
    in.Structure = nullptr;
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
  const vtkIdType first = in.FirstElement, n = in.NumberOfElements;
  auto intensity = NewRGB<vtkDoubleArray>("PhongIntensity", first + n);
  auto color = NewRGB<vtkUnsignedCharArray>("PhongColor", first + n);
  vtkPhongIntensityKernel kernel;
  kernel.Setup = &setup;
  kernel.P = in.Positions;
  kernel.N = in.ElementNormals;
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
  // Finite but huge parameters can overflow double inside the equation (∞, ∞·0, ∞ − ∞): an
  // error, never a silent NaN or Inf (found by Testing/Fuzz/FuzzPolyData and TestBadInput).
  if (const vtkIdType overflowed = kernel.CountNonFinite())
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

void vtkPhongIntensityFilter::RecordStatistics(
  const vtkPhongIntensityKernel& kernel, bool needNormals, bool noneComputed)
{
  const auto on = static_cast<vtkIdType>(this->Internals->Selection.GetSwitchedOn().size());
  const vtkIdType n = kernel.Count;
  this->LastNormalsNeeded = needNormals;
  this->LastNormalsReused = needNormals && noneComputed;
  this->LastNumberOfShadedElements = n;
  this->LastNumberOfSkippedLights = on - static_cast<vtkIdType>(kernel.Setup->Lights.size());
  this->LastNumberOfLightEvaluations = kernel.Evaluations;
  this->LastNumberOfCulledLightEvaluations = n * on - kernel.Evaluations;
  this->LastNumberOfCulledInSlices = kernel.CulledInSlices;
  this->LastNumberOfSkippedSpecularTerms = this->Specular == 0 ? kernel.Evaluations : 0;
  this->LastNumberOfSkippedAttenuations = kernel.DirectionalEvaluations;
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
  os << indent << "LightCulling: " << (this->LightCulling ? "On" : "Off") << "\n";
  os << indent << "NumberOfNormalComputations: " << this->NumberOfNormalComputations << "\n";
}
