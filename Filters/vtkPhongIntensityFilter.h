// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongIntensityFilter
 * @brief   Phong lighting intensities per face (flat) or per vertex (Gouraud) of polygonal data.
 *
 * Evaluates I = ka·Ia·Ca + Σ_lights att·Ip·(kd·Cd·max(N·L,0) + ks·Cs·spec) (see PhongLighting.h)
 * - Flat: once per face, at its centroid (vertex average) with its Newell face normal; the
 *   arrays go on cell data.
 * - Gouraud: at every point with its vertex normal (vtkOpenMeshNormals: weighting and optional
 *   crease splitting); the arrays go on point data.
 * Output arrays: "PhongIntensity" (double RGB, unclamped) and "PhongColor" (unsigned char RGB,
 * clamped and rounded as an 8-bit framebuffer does), plus the "Normals" used (none when no
 * normals are needed: see LightCulling below). Every input array
 * passes through; strips become triangles as in vtkOpenMeshNormals.
 *
 * Lights use vtkLight semantics (Headlight and CameraLight are resolved with the camera); with no
 * light added, one default headlight is used, like vtkRenderer's automatic light. With no camera
 * set, a default vtkCamera is used (position (0,0,1) looking at the origin).
 * VTKCompatible switches to the equation of VTK 9.2's OpenGL2 shader (no Ia, headlight-only
 * shortcut, back faces lit with the flipped normal), for comparisons with VTK renders.
 *
 * Elements without a normal (vertices and lines in Flat mode, points used by no face, zero-area
 * faces) get the ambient term only.
 *
 * Distributed lights: a light given a shape (vtkPhongLightShape on it, or SetLightShape /
 * SetLightRadius / SetLightAxes by number) is a sphere or a rectangle light, evaluated by
 * phong::shapeTerms() (LightShapes.h; docs/distributed-lights.md): the exact integral over the
 * source's visible part, falling off as its solid angle does (its attenuation values and cone
 * are not used: a warning says so once per light when they are set). Per element and shaped
 * light, where the bound phong::shapePointBound() (LightShapeBound.h) at the element, with its
 * normal, keeps the point approximation within LightShapeTolerance in every channel, the shape
 * is evaluated as that point light (phong::shapePointFactors()): far from a small source, or a
 * sphere wholly above the horizon with ks = 0 (exactly a point). The statistics count both
 * paths. VTKCompatible treats shapes as VTK's shader treats point lights (normal flipped
 * towards the eye on back faces, Phong's lobe against the per-point eye vector, no Ia), without
 * VTK's 1e-5 floor on R·V. A scene without a shaped light costs what it did before shapes.
 *
 * Changing only lighting parameters (material, lights, camera, viewer, model) reuses the normals
 * and topology of the previous execution; GetNumberOfNormalComputations() counts the
 * executions that had to compute them.
 *
 * What the material cannot show costs nothing (LightCulling, on by default): before any
 * per-element work, lights that add exactly nothing are left out (switched off, black, or a spot
 * light whose cone misses the input's bounds), and again per slice of elements (a spot cone
 * against the slice's bounds); the intensities are the same bits as with every light evaluated.
 * When no element can show a light (kd = ks = 0, or no light left) no normals are computed at
 * all (no vtkOpenMeshNormals run, no halfedge mesh, no face normals) and the output is the
 * input as it is, every array passed through, with PhongIntensity / PhongColor = the ambient term
 * on every point (Gouraud) or cell (Flat). It then lacks what normals bring: no "Normals" array is
 * added, no crease splitting (the input's points), strips stay strips, and points and
 * connectivity are not checked (nothing reads them). In pieces (MPI) only the material and the
 * lights, not a piece's bounds, decide this, so all ranks decide alike.
 *
 * In parallel (one piece per MPI rank) Gouraud values at piece boundaries equal the serial ones,
 * as vtkOpenMeshNormals' normals do; the normals are rebuilt on all ranks or none (decided by
 * the input and the settings only, an empty or failed piece included), since a rebuild may
 * exchange boundary normals with the other ranks.
 *
 * @warning Errors (RequestData returns 0): NaN/Inf points, no polygons or strips, negative or
 * non-finite coefficients, colours or shininess, invalid lights (see vtkPhongScene::Validate),
 * and finite parameters so large that an intensity overflows double (NaN or Inf).
 *
 * @sa vtkOpenMeshNormals vtkLight vtkCamera vtkProperty
 */
#ifndef vtkPhongIntensityFilter_h
#define vtkPhongIntensityFilter_h

#include "phongshadingFiltersModule.h"  // for export macro
#include "vtkPhongLightingParameters.h" // for the shared material and light parameters
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for GetLastStatistics

class vtkCamera;
class vtkLight;
class vtkLightCollection;
class vtkPhongIntensityKernel;

class PHONGSHADINGFILTERS_EXPORT vtkPhongIntensityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPhongIntensityFilter* New();
  vtkTypeMacro(vtkPhongIntensityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShadingModes
  {
    FLAT = 0,
    GOURAUD = 1
  };

  ///@{
  /// Flat (per face) or Gouraud (per vertex). The default value is FLAT.
  vtkSetClampMacro(ShadingMode, int, FLAT, GOURAUD);
  vtkGetMacro(ShadingMode, int);
  void SetShadingModeToFlat() { this->SetShadingMode(FLAT); }
  void SetShadingModeToGouraud() { this->SetShadingMode(GOURAUD); }
  ///@}

  /// The material (ka, kd, ks, n, Ca, Cd, Cs, Ia), SpecularModel, VTKCompatible and the lights
  /// by number (SetLightSwitch … SetLightExponent, SetLightShape, SetLightRadius, SetLightAxes,
  /// GetLight, GetLights): declared once for both Phong filters, documented with their defaults
  /// in vtkPhongLightingParameters.h.
  vtkPhongLightingParametersMacro();

  ///@{
  /// Lights, with vtkLight semantics. Switched-off lights are ignored. Modifying an added light
  /// re-executes the filter. The default is no light, meaning one headlight.
  void AddLight(vtkLight* light);
  void RemoveLight(vtkLight* light);
  void RemoveAllLights();
  ///@}

  ///@{
  /// Shaped lights (spheres, rectangles): the largest error per channel, in the unclamped
  /// intensity's units, that evaluating one as a point light may add at an element (decided per
  /// element and light by a derived bound); <= 0 evaluates every shape exactly. Must be finite.
  /// The default value is 0.5/255.
  vtkSetMacro(LightShapeTolerance, double);
  vtkGetMacro(LightShapeTolerance, double);
  ///@}

  ///@{
  /// The camera: viewer position and the frame of headlights and camera lights.
  /// The default is none, meaning the filter's own vtkCamera, whose position and focal point
  /// SetViewerPosition / SetViewerFocalPoint set (defaults (0,0,1) and (0,0,0)).
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  void SetViewerPosition(double x, double y, double z);
  void SetViewerFocalPoint(double x, double y, double z);
  ///@}

  ///@{
  /// Local viewer (V from each point to the eye) or viewer at infinity (V constant, along the
  /// camera's view axis). The default value is On.
  vtkSetMacro(LocalViewer, vtkTypeBool);
  vtkGetMacro(LocalViewer, vtkTypeBool);
  vtkBooleanMacro(LocalViewer, vtkTypeBool);
  ///@}

  ///@{
  /// Vertex normals (Gouraud): weighting as vtkOpenMeshNormals. The default value is UNWEIGHTED.
  vtkSetClampMacro(VertexNormalWeighting, int, 0, 2);
  vtkGetMacro(VertexNormalWeighting, int);
  void SetVertexNormalWeightingToUnweighted() { this->SetVertexNormalWeighting(0); }
  void SetVertexNormalWeightingToArea() { this->SetVertexNormalWeighting(1); }
  void SetVertexNormalWeightingToAngle() { this->SetVertexNormalWeighting(2); }
  ///@}

  ///@{
  /// Crease splitting for Gouraud (duplicates points, so the output has more points than the
  /// input). The default values are Off and 30 degrees.
  vtkSetMacro(Splitting, vtkTypeBool);
  vtkGetMacro(Splitting, vtkTypeBool);
  vtkBooleanMacro(Splitting, vtkTypeBool);
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Leave out, before the per-element work, the lights that add nothing (black, spot cone
  /// missing the input or a slice of it) and skip normals when nothing can show a light. Off:
  /// every switched-on light at every element and normals always (the reference the culling
  /// must match bit for bit). The default value is On.
  vtkSetMacro(LightCulling, vtkTypeBool);
  vtkGetMacro(LightCulling, vtkTypeBool);
  vtkBooleanMacro(LightCulling, vtkTypeBool);
  ///@}

  /// Executions that computed normals and topology (the others only relit). Starts at 0.
  vtkGetMacro(NumberOfNormalComputations, vtkIdType);

  ///@{
  /// What the last execution did and left out: elements (faces or points) shaded, light
  /// evaluations (elements × lights evaluated there), culled light evaluations (elements ×
  /// switched-on lights left out: black, out of a spot cone, or no normals needed), those culled
  /// per slice only (spot cone against a slice's bounds), switched-on lights left out for the
  /// whole input, specular terms not computed because ks = 0, attenuations not computed because
  /// the light is directional, whether normals were needed at all and whether the normals and
  /// topology were reused (a lighting-only change); of the light evaluations, those of shaped
  /// lights evaluated as a point light (the bound within LightShapeTolerance) and exactly.
  /// GetLastStatistics() says it in one line.
  vtkGetMacro(LastNumberOfShadedElements, vtkIdType);
  vtkGetMacro(LastNumberOfLightEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfCulledLightEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfCulledInSlices, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedLights, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedSpecularTerms, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedAttenuations, vtkIdType);
  vtkGetMacro(LastNumberOfPointPathEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfExactShapeEvaluations, vtkIdType);
  vtkGetMacro(LastNormalsReused, bool);
  vtkGetMacro(LastNormalsNeeded, bool);
  std::string GetLastStatistics() const;
  ///@}

  /// Includes the lights' and the camera's modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkPhongIntensityFilter();
  ~vtkPhongIntensityFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Asks for one more ghost level when the data come in pieces (Gouraud needs the faces
  /// around a piece's boundary points), as vtkPPolyDataNormals does.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ShadingMode;
  vtkTypeBool LocalViewer;
  int VertexNormalWeighting;
  vtkTypeBool Splitting;
  double FeatureAngle;
  vtkTypeBool LightCulling;
  double LightShapeTolerance = 0.5 / 255.0;
  vtkIdType NumberOfNormalComputations = 0;
  vtkIdType LastNumberOfShadedElements = 0, LastNumberOfLightEvaluations = 0;
  vtkIdType LastNumberOfSkippedSpecularTerms = 0, LastNumberOfSkippedAttenuations = 0;
  vtkIdType LastNumberOfCulledLightEvaluations = 0, LastNumberOfCulledInSlices = 0;
  vtkIdType LastNumberOfSkippedLights = 0;
  vtkIdType LastNumberOfPointPathEvaluations = 0, LastNumberOfExactShapeEvaluations = 0;
  bool LastNormalsReused = false, LastNormalsNeeded = true;

private:
  vtkPhongIntensityFilter(const vtkPhongIntensityFilter&) = delete;
  void operator=(const vtkPhongIntensityFilter&) = delete;

  bool ValidateParameters();
  bool UpdateGeometryCache(vtkPolyData* input, int ghostLevels, bool needNormals);
  bool NeedsNormals(vtkPolyData* input);
  /// Warns once per light about what its shape does not use (vtkPhongScene::ShapeIgnores).
  void WarnShapeIgnores();
  void ShadeNothing(vtkPolyData* input, int ghostLevels);
  void RecordStatistics(const vtkPhongIntensityKernel& kernel, bool needNormals, bool noneComputed);
  /// False, with an error, when the kernel wrote a non-finite value or could not evaluate a shape.
  bool CheckResult(const vtkPhongIntensityKernel& kernel);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
