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

#include "phongshadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for GetLastStatistics

class vtkCamera;
class vtkLight;
class vtkLightCollection;
class vtkOpenMeshNormals;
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
  enum SpecularModels
  {
    PHONG = 0,
    BLINN_PHONG = 1
  };

  ///@{
  /// Flat (per face) or Gouraud (per vertex). The default value is FLAT.
  vtkSetClampMacro(ShadingMode, int, FLAT, GOURAUD);
  vtkGetMacro(ShadingMode, int);
  void SetShadingModeToFlat() { this->SetShadingMode(FLAT); }
  void SetShadingModeToGouraud() { this->SetShadingMode(GOURAUD); }
  ///@}

  ///@{
  /// ka, kd, ks (≥ 0) and the shininess n (≥ 0). The default values are 0.1, 0.7, 0.2 and 32.
  vtkSetMacro(Ambient, double);
  vtkGetMacro(Ambient, double);
  vtkSetMacro(Diffuse, double);
  vtkGetMacro(Diffuse, double);
  vtkSetMacro(Specular, double);
  vtkGetMacro(Specular, double);
  vtkSetMacro(SpecularPower, double);
  vtkGetMacro(SpecularPower, double);
  ///@}

  ///@{
  /// Surface colours Ca, Cd, Cs (RGB, ≥ 0). The default values are white.
  vtkSetVector3Macro(AmbientColor, double);
  vtkGetVector3Macro(AmbientColor, double);
  vtkSetVector3Macro(DiffuseColor, double);
  vtkGetVector3Macro(DiffuseColor, double);
  vtkSetVector3Macro(SpecularColor, double);
  vtkGetVector3Macro(SpecularColor, double);
  ///@}

  ///@{
  /// The ambient light Ia (RGB, ≥ 0; ignored in VTKCompatible mode). The default value is (1,1,1).
  vtkSetVector3Macro(AmbientLightColor, double);
  vtkGetVector3Macro(AmbientLightColor, double);
  ///@}

  ///@{
  /// Lights, with vtkLight semantics. Switched-off lights are ignored. Modifying an added light
  /// re-executes the filter. The default is no light, meaning one headlight.
  void AddLight(vtkLight* light);
  void RemoveLight(vtkLight* light);
  void RemoveAllLights();
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /// Lights by index, for ParaView and scripts that set numbers rather than vtkLight objects:
  /// light i of GetLights() (created on first use as a default vtkLight, a switched-on scene
  /// light at (0,0,1) shining at the origin; 0 <= i < 16). Type follows vtkLight:
  /// 1 headlight, 2 camera light, 3 scene light. Colour sets the light's diffuse colour.
  void SetLightSwitch(int i, int on);
  void SetLightType(int i, int type);
  void SetLightPositional(int i, int positional);
  void SetLightPosition(int i, double x, double y, double z);
  void SetLightFocalPoint(int i, double x, double y, double z);
  void SetLightColor(int i, double r, double g, double b);
  void SetLightIntensity(int i, double intensity);
  void SetLightAttenuation(int i, double a0, double a1, double a2);
  void SetLightConeAngle(int i, double degrees);
  void SetLightExponent(int i, double exponent);
  /// Light i, created (with those before it) if needed; nullptr for an index out of range.
  vtkLight* GetLight(int i);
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
  /// Phong (R·V) or Blinn-Phong (N·H) specular. The default value is PHONG.
  vtkSetClampMacro(SpecularModel, int, PHONG, BLINN_PHONG);
  vtkGetMacro(SpecularModel, int);
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }
  ///@}

  ///@{
  /// Evaluate VTK 9.2 OpenGL2's equation instead of the textbook one. The default value is Off.
  vtkSetMacro(VTKCompatible, vtkTypeBool);
  vtkGetMacro(VTKCompatible, vtkTypeBool);
  vtkBooleanMacro(VTKCompatible, vtkTypeBool);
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
  /// topology were reused (a lighting-only change). GetLastStatistics() says it in one line.
  vtkGetMacro(LastNumberOfShadedElements, vtkIdType);
  vtkGetMacro(LastNumberOfLightEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfCulledLightEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfCulledInSlices, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedLights, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedSpecularTerms, vtkIdType);
  vtkGetMacro(LastNumberOfSkippedAttenuations, vtkIdType);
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
  double Ambient, Diffuse, Specular, SpecularPower;
  double AmbientColor[3], DiffuseColor[3], SpecularColor[3], AmbientLightColor[3];
  vtkTypeBool LocalViewer;
  int SpecularModel;
  vtkTypeBool VTKCompatible;
  int VertexNormalWeighting;
  vtkTypeBool Splitting;
  double FeatureAngle;
  vtkTypeBool LightCulling;
  vtkIdType NumberOfNormalComputations = 0;
  vtkIdType LastNumberOfShadedElements = 0, LastNumberOfLightEvaluations = 0;
  vtkIdType LastNumberOfSkippedSpecularTerms = 0, LastNumberOfSkippedAttenuations = 0;
  vtkIdType LastNumberOfCulledLightEvaluations = 0, LastNumberOfCulledInSlices = 0;
  vtkIdType LastNumberOfSkippedLights = 0;
  bool LastNormalsReused = false, LastNormalsNeeded = true;

private:
  vtkPhongIntensityFilter(const vtkPhongIntensityFilter&) = delete;
  void operator=(const vtkPhongIntensityFilter&) = delete;

  bool ValidateParameters();
  bool UpdateGeometryCache(vtkPolyData* input, int ghostLevels, bool needNormals);
  bool BuildFlatGeometry(vtkPolyData* input);
  bool BuildGouraudGeometry(vtkPolyData* input, int ghostLevels);
  bool PassStructure(vtkPolyData* input);
  bool NeedsNormals(vtkPolyData* input);
  void ShadeNothing(vtkPolyData* input, int ghostLevels);
  void RecordStatistics(const vtkPhongIntensityKernel& kernel, bool needNormals, bool noneComputed);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
