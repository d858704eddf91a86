// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongSoftwareImageFilter
 * @brief   Renders polygonal data with the software rasteriser into a vtkImageData.
 *
 * The filter form of vtkSoftwarePhongPass, for pipelines without a render window (ParaView's
 * "Phong Software Image", pvbatch, scripts): the input is drawn with a camera, a material and
 * lights given as parameters, flat, true Gouraud or per-pixel Phong, and the output image holds
 * - "PhongColor": unsigned char RGB, clamped and rounded as an 8-bit framebuffer (the active
 *   scalars, so the image shows as is with Map Scalars off);
 * - "PhongIntensity": float RGB, unclamped (HDR);
 * - "Depth": window depth in [0, 1], 1 where nothing was drawn.
 * No OpenGL context is used. Material and lights are vtkPhongIntensityFilter's
 * (vtkPhongLightingParameters.h; vtkLight semantics, no light set means one headlight; sphere
 * and rectangle lights by vtkPhongLightShape or SetLightShape / SetLightRadius / SetLightAxes). The
 * input's own point normals are used when it has them (else face normals); scalar colouring is not
 * used: the material colours apply.
 *
 * Under MPI (ParaView's parallel pipeline, one piece per rank) each rank draws its own piece,
 * without its ghost cells, with a clipping range from the bounds of all pieces, and the ranks'
 * images (colour, HDR colour, depth) are depth-composited onto rank 0 by VTK's
 * vtkTreeCompositer over the global controller; rank 0's output is the image, the others' are
 * empty. Nothing is gathered (a VTK built without RenderingParallel gathers the pieces on rank
 * 0 instead).
 *
 * @warning Width and Height must be in [1, 16384]. Faces that touch a NaN or Inf point are left
 * out with a warning (the rest is drawn, as the pass does); an input that cannot be drawn at all
 * (a cell id past the points) is an error; an empty input gives the background.
 *
 * @sa vtkSoftwarePhongPass vtkPhongSoftwareRenderer vtkPhongIntensityFilter
 */
#ifndef vtkPhongSoftwareImageFilter_h
#define vtkPhongSoftwareImageFilter_h

#include "phongshadingRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkPhongLightingParameters.h" // for the shared material and light parameters

#include <memory> // for std::unique_ptr

class vtkLight;
class vtkMultiProcessController;
class vtkPolyData;
class vtkRenderer;
class vtkLightCollection;

class PHONGSHADINGRENDERING_EXPORT vtkPhongSoftwareImageFilter : public vtkImageAlgorithm
{
public:
  static vtkPhongSoftwareImageFilter* New();
  vtkTypeMacro(vtkPhongSoftwareImageFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Image size in pixels. The default values are 640 and 480.
  vtkSetClampMacro(Width, int, 1, 16384);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 16384);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /// The camera. The defaults are position (0,0,3), focal point (0,0,0), view up (0,1,0),
  /// view angle 30 degrees, perspective (ParallelProjection off, ParallelScale 1).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(CameraViewAngle, double, 1.0, 179.0);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(ParallelProjection, vtkTypeBool);
  vtkGetMacro(ParallelProjection, vtkTypeBool);
  vtkBooleanMacro(ParallelProjection, vtkTypeBool);
  vtkSetMacro(ParallelScale, double);
  vtkGetMacro(ParallelScale, double);
  ///@}

  ///@{
  /// Flat (0), Gouraud (1), per-pixel Phong (2) or adaptive (3): Gouraud's interpolated colours
  /// on the faces where a derived bound keeps |Gouraud − Phong| ≤ AdaptiveTolerance, Phong
  /// elsewhere (docs/adaptive-shading.md). The default value is 2.
  vtkSetClampMacro(ShadingMode, int, 0, 3);
  vtkGetMacro(ShadingMode, int);
  ///@}

  ///@{
  /// Adaptive shading's tolerance per channel, in the unclamped intensity's units; ≤ 0 gives
  /// Phong's image bit for bit. Must be finite. The default value is 0.5/255.
  vtkSetMacro(AdaptiveTolerance, double);
  vtkGetMacro(AdaptiveTolerance, double);
  ///@}

  /// The material (ka, kd, ks, n, Ca, Cd, Cs, Ia), SpecularModel (textbook equation),
  /// VTKCompatible and the lights by number (SetLightSwitch … SetLightExponent, SetLightShape,
  /// SetLightRadius, SetLightAxes, GetLight, GetLights), as in vtkPhongIntensityFilter: declared
  /// once for both, documented with their defaults in vtkPhongLightingParameters.h. Shaped lights
  /// are drawn by the pass, which takes a shape as a point light where its bound is within
  /// AdaptiveTolerance.
  vtkPhongLightingParametersMacro();

  ///@{
  /// Background colour of the image. The default value is (0,0,0).
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  /// Triangles this process drew in the last update (its piece, under MPI).
  vtkGetMacro(LastNumberOfTriangles, vtkIdType);

  /// Includes the lights' modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkPhongSoftwareImageFilter();
  ~vtkPhongSoftwareImageFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Width, Height;
  vtkIdType LastNumberOfTriangles = 0;
  double CameraPosition[3], CameraFocalPoint[3], CameraViewUp[3];
  double CameraViewAngle;
  vtkTypeBool ParallelProjection;
  double ParallelScale;
  int ShadingMode;
  double AdaptiveTolerance = 0.5 / 255.0;
  double Background[3];

private:
  bool ValidateParameters();
  /// The camera, lights and the input's actor; the clipping range from all pieces' bounds.
  void SetUpRenderer(vtkRenderer* renderer, vtkPolyData* input, vtkMultiProcessController* c);

  vtkPhongSoftwareImageFilter(const vtkPhongSoftwareImageFilter&) = delete;
  void operator=(const vtkPhongSoftwareImageFilter&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
