// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSoftwareImageFilter.h"

#include "PhongLighting.h"
#include "Rasterizer.h"
#include "vtkPhongBoundaryExchange.h"
#include "vtkPhongImageCompositing.h"
#include "vtkPhongLightShape.h"
#include "vtkPhongScene.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkPhongSoftwareImageFilter);

struct vtkPhongSoftwareImageFilter::vtkInternals
{
  vtkPhongSoftwareRenderer Software;
  /// The input as drawn (a shallow copy), kept while the input lives unchanged: a render after
  /// a camera, light or material change then reuses its mesh cache. A new input (or one at a
  /// dead one's address) gets a new copy, and the old copy's cache goes at the next render.
  vtkSmartPointer<vtkPolyData> Drawn;
  vtkWeakPointer<vtkPolyData> DrawnFrom;
  vtkMTimeType DrawnMTime = 0;
  vtkPolyData* DrawnCopy(vtkPolyData* input)
  {
    if (!this->Drawn || this->DrawnFrom.GetPointer() != input ||
      this->DrawnMTime != input->GetMTime())
    {
      this->Drawn = vtkSmartPointer<vtkPolyData>::New();
      this->Drawn->ShallowCopy(input);
      this->DrawnFrom = input;
      this->DrawnMTime = input->GetMTime();
    }
    return this->Drawn;
  }
};

vtkPhongSoftwareImageFilter::vtkPhongSoftwareImageFilter()
  : Width(640)
  , Height(480)
  , CameraPosition{ 0, 0, 3 }
  , CameraFocalPoint{ 0, 0, 0 }
  , CameraViewUp{ 0, 1, 0 }
  , CameraViewAngle(30.0)
  , ParallelProjection(0)
  , ParallelScale(1.0)
  , ShadingMode(2)
  , Background{ 0, 0, 0 }
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
}

vtkPhongSoftwareImageFilter::~vtkPhongSoftwareImageFilter() = default;

int vtkPhongSoftwareImageFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

vtkPhongLightingParametersImplementationMacro(vtkPhongSoftwareImageFilter);

vtkMTimeType vtkPhongSoftwareImageFilter::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), vtkPhongScene::LightsMTime(this->GetLights()));
}

int vtkPhongSoftwareImageFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  out->Set(vtkDataObject::SPACING(), spacing, 3);
  out->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

namespace
{
/// What this rank draws. Under MPI (a piece per rank) each rank draws its own piece (ghost
/// cells left out: their owner draws them) and the images are depth-composited onto rank 0 by
/// VTK's compositer (`*controller` kept); without VTK's compositers rank 0 draws the gathered
/// pieces (`*controller` cleared) and the other ranks nothing (nullptr).
vtkSmartPointer<vtkPolyData> PieceToDraw(
  vtkPolyData* input, vtkInformation* request, vtkMultiProcessController** controller)
{
  *controller = vtkPhongBoundaryExchange::PieceController(request);
  if (!*controller)
  {
    return input;
  }
  if (!phong::pass::CanCompositeImages())
  {
    bool first = true;
    vtkSmartPointer<vtkPolyData> whole =
      vtkPhongBoundaryExchange::GatherToFirstRank(input, request, &first);
    *controller = nullptr; // nothing to composite: rank 0 has everything
    return first ? whole : nullptr;
  }
  vtkNew<vtkPolyData> piece;
  if (input)
  {
    piece->ShallowCopy(input);
    piece->RemoveGhostCells();
  }
  return vtkSmartPointer<vtkPolyData>(piece);
}

/// The framebuffer as the output's arrays: PhongColor (the scalars), PhongIntensity, Depth.
void FillOutput(vtkImageData* output, const phong::raster::Framebuffer& fb)
{
  const vtkIdType n = static_cast<vtkIdType>(fb.Width) * fb.Height;
  output->SetExtent(0, fb.Width - 1, 0, fb.Height - 1, 0, 0);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("PhongColor");
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> intensity, depth;
  intensity->SetName("PhongIntensity");
  intensity->SetNumberOfComponents(3);
  intensity->SetNumberOfTuples(n);
  depth->SetName("Depth");
  depth->SetNumberOfTuples(n);
  std::copy(fb.Color.begin(), fb.Color.end(), intensity->GetPointer(0));
  for (vtkIdType i = 0; i < n; ++i) // RGBA8 kept by the rasteriser -> RGB
  {
    std::copy_n(&fb.Bytes[4 * i], 3, color->GetPointer(3 * i));
  }
  std::copy(fb.Depth.begin(), fb.Depth.end(), depth->GetPointer(0));
  output->GetPointData()->SetScalars(color);
  output->GetPointData()->AddArray(intensity);
  output->GetPointData()->AddArray(depth);
}
} // namespace

bool vtkPhongSoftwareImageFilter::ValidateParameters()
{
  std::string error;
  if (!std::isfinite(this->AdaptiveTolerance))
  {
    error = "AdaptiveTolerance must be finite";
  }
  if (!error.empty() || !this->ValidateLightingParameters(error))
  {
    vtkErrorMacro("Invalid parameters: " << error << ".");
    return false;
  }
  return true;
}

void vtkPhongSoftwareImageFilter::SetUpRenderer(
  vtkRenderer* renderer, vtkPolyData* input, vtkMultiProcessController* controller)
{
  // A renderer without a window: the CPU renderer reads its camera, lights and props only.
  renderer->SetBackground(this->Background);
  renderer->SetAmbient(this->AmbientLightColor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(this->CameraPosition);
  camera->SetFocalPoint(this->CameraFocalPoint);
  camera->SetViewUp(this->CameraViewUp);
  camera->SetViewAngle(this->CameraViewAngle);
  camera->SetParallelProjection(this->ParallelProjection);
  camera->SetParallelScale(this->ParallelScale);
  camera->SetClippingRange(0.01 * this->ParallelScale, 1e6); // refined below from the bounds
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = this->GetLights();
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    renderer->AddLight(light);
  }
  if (lights->GetNumberOfItems() == 0)
  {
    vtkNew<vtkLight> head; // no light set: one headlight, like vtkRenderer's automatic light
    head->SetLightTypeToHeadlight();
    renderer->AddLight(head);
  }
  const bool hasGeometry = input && input->GetNumberOfPoints() > 0;
  if (hasGeometry)
  {
    vtkNew<vtkOpenGLPolyDataMapper> mapper; // concrete: no object factory needed
    mapper->SetInputData(this->Internals->DrawnCopy(input));
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetAmbient(this->Ambient);
    p->SetDiffuse(this->Diffuse);
    p->SetSpecular(this->Specular);
    p->SetSpecularPower(this->SpecularPower);
    p->SetAmbientColor(this->AmbientColor);
    p->SetDiffuseColor(this->DiffuseColor);
    p->SetSpecularColor(this->SpecularColor);
    renderer->AddActor(actor);
  }
  // The clipping range from every piece's bounds: the ranks' depths must mean the same.
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  if (hasGeometry)
  {
    input->GetBounds(bounds);
  }
  if (controller)
  {
    phong::pass::GlobalBounds(controller, bounds);
  }
  if (bounds[0] <= bounds[1])
  {
    renderer->ResetCameraClippingRange(bounds);
  }
}

int vtkPhongSoftwareImageFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->ValidateParameters())
  {
    return 0; // (the same parameters on every rank: all of them return here)
  }
  vtkMultiProcessController* controller = nullptr;
  const vtkSmartPointer<vtkPolyData> piece =
    PieceToDraw(input, inputVector[0]->GetInformationObject(0), &controller);
  if (!piece)
  {
    output->Initialize(); // a rank without VTK's compositers: rank 0 draws the gathered pieces
    return 1;
  }
  vtkNew<vtkRenderer> renderer;
  this->SetUpRenderer(renderer, piece, controller);
  this->UpdateProgress(0.1);

  vtkPhongSoftwareRenderer::Settings settings;
  settings.VTKCompatible = this->VTKCompatible != 0;
  settings.ShadingOverride = this->ShadingMode;
  settings.AdaptiveTolerance = this->AdaptiveTolerance;
  settings.BlinnPhong = this->SpecularModel == 1;
  const vtkPhongSoftwareRenderer::Report report =
    this->Internals->Software.Render(renderer, this->Width, this->Height, settings);
  this->LastNumberOfTriangles = static_cast<vtkIdType>(report.Triangles);
  if (controller)
  {
    // (A rank that could not draw its piece composites its background and reports below.)
    phong::pass::CompositeOnFirstRank(controller, this->Internals->Software.GetFramebuffer());
  }
  if (report.SkippedProps)
  {
    vtkErrorMacro("Cannot draw the input: " << report.SkipReason << ".");
    return 0;
  }
  if (report.SkippedFaces)
  {
    vtkWarningMacro(<< report.SkippedFaces << " face(s) touch a non-finite (NaN or Inf) point and "
                    << "were left out; the rest is drawn.");
  }
  if (report.NaNPixels)
  {
    vtkWarningMacro(<< report.NaNPixels << " pixel(s) came out NaN (black in the colour image): "
                    << "the lighting overflows float (coefficient × colour, light intensity or "
                    << "attenuation beyond ~1e12); use smaller values.");
  }
  this->UpdateProgress(0.9);
  if (controller && controller->GetLocalProcessId() != 0)
  {
    output->Initialize(); // the image is rank 0's
    return 1;
  }
  FillOutput(output, this->Internals->Software.GetFramebuffer());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPhongSoftwareImageFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto v3 = [&](const char* name, const double* v)
  { os << indent << name << ": (" << v[0] << ", " << v[1] << ", " << v[2] << ")\n"; };
  os << indent << "Width: " << this->Width << "\n" << indent << "Height: " << this->Height << "\n";
  v3("CameraPosition", this->CameraPosition);
  v3("CameraFocalPoint", this->CameraFocalPoint);
  v3("CameraViewUp", this->CameraViewUp);
  os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
  os << indent << "ParallelProjection: " << (this->ParallelProjection ? "On" : "Off") << "\n";
  os << indent << "ParallelScale: " << this->ParallelScale << "\n";
  static const char* modes[] = { "Flat", "Gouraud", "Phong", "Adaptive" };
  os << indent << "ShadingMode: " << modes[this->ShadingMode] << "\n";
  os << indent << "AdaptiveTolerance: " << this->AdaptiveTolerance << "\n";
  this->PrintLightingParameters(os, indent);
  v3("Background", this->Background);
  os << indent << "LastNumberOfTriangles: " << this->LastNumberOfTriangles << "\n";
}
