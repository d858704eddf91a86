// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongLightingParameters
 * @brief   The material and light parameters of the Phong filters, declared once.
 *
 * vtkPhongIntensityFilter and vtkPhongSoftwareImageFilter (and ParaView's proxies of both, with
 * the shared Plugin/MaterialProperties.xml and LightProperties.xml) take the same material and
 * lights. vtkPhongLightingParametersMacro() declares them in a class body, and
 * vtkPhongLightingParametersImplementationMacro(Class) defines its methods in the class's .cxx
 * (which includes vtkLight.h, vtkLightCollection.h, vtkPhongLightShape.h and vtkPhongScene.h).
 * VTK's wrappers (Python, ParaView's client-server) expand the macro from this header, so both
 * classes are wrapped with every method below. What the macro declares:
 *
 * Material (public, vtkSetGet):
 * - Ambient, Diffuse, Specular (ka, kd, ks >= 0) and SpecularPower (the shininess n >= 0). The
 *   default values are 0.1, 0.7, 0.2 and 32.
 * - AmbientColor, DiffuseColor, SpecularColor (Ca, Cd, Cs: RGB >= 0). The default values are
 *   white.
 * - AmbientLightColor: the ambient light Ia (RGB >= 0; not used by the VTK-compatible equation).
 *   The default value is (1, 1, 1).
 * - SpecularModel: PHONG (R·V) or BLINN_PHONG (N·H); SetSpecularModelToPhong() /
 *   SetSpecularModelToBlinnPhong(). The default value is PHONG.
 * - VTKCompatible: VTK 9.2 OpenGL2's equation instead of the textbook one (no Ia, VTK's
 *   headlight-only shortcut, back faces lit with the flipped normal, Phong specular with VTK's
 *   floor). The default value is Off.
 *
 * Lights (vtkLight semantics; no light means one headlight):
 * - GetLights(): the collection; GetLight(i): light i, created (with those before it) on first
 *   use as a default vtkLight, a switched-on scene light at (0,0,1) shining at the origin;
 *   nullptr with an error outside 0 <= i < 16.
 * - By number, for ParaView and scripts (each sets light i, GetLight(i)):
 *   SetLightSwitch(i, on), SetLightType(i, type) (1 headlight, 2 camera light, 3 scene light),
 *   SetLightPositional(i, p), SetLightPosition(i, x, y, z), SetLightFocalPoint(i, x, y, z),
 *   SetLightColor(i, r, g, b) (the diffuse colour), SetLightIntensity(i, v),
 *   SetLightAttenuation(i, a0, a1, a2), SetLightConeAngle(i, degrees), SetLightExponent(i, e);
 * - and the shape (vtkPhongLightShape, each key on its own so they may come in any order):
 *   SetLightShape(i, s) (0 point, 1 sphere, 2 rectangle; a shaped light must be positional),
 *   SetLightRadius(i, r) (the sphere's, > 0; default 0.5),
 *   SetLightAxes(i, ux, uy, uz, vx, vy, vz) (the rectangle's half-edges, not parallel; default
 *   (0.5, 0, 0), (0, 0.5, 0)).
 * Modifying a light re-executes the filter (its GetMTime() includes the lights').
 *
 * Protected, for the class's own code: ValidateLightingParameters(error) (the material and every
 * light, vtkPhongScene::ValidateMaterial / ValidateLights) and PrintLightingParameters(os,
 * indent) for PrintSelf.
 *
 * Not a vtkObject: the class itself only holds the static helpers the macros call.
 *
 * @sa vtkPhongIntensityFilter vtkPhongSoftwareImageFilter vtkPhongLightShape vtkPhongScene
 */
#ifndef vtkPhongLightingParameters_h
#define vtkPhongLightingParameters_h

#include "phongshadingFiltersModule.h" // for export macro
#include "vtkIndent.h"                 // for PrintLightingParameters
#include "vtkSetGet.h"                 // for the vtkSet/Get macros
#include "vtkSmartPointer.h"           // for the light collection

#include <ostream> // for PrintLightingParameters
#include <string>  // for ValidateLightingParameters

class vtkLight;
class vtkLightCollection;

class PHONGSHADINGFILTERS_EXPORT vtkPhongLightingParameters
{
public:
  /// The collection, created on first use (the classes' GetLights()).
  static vtkLightCollection* Lights(vtkSmartPointer<vtkLightCollection>& lights);
  /// One line per parameter, then the lights (their number, and each one's shape if it has one).
  static void Print(std::ostream& os, vtkIndent indent, const double coefficients[4],
    const double* const colors[4], int specularModel, bool vtkCompatible,
    vtkLightCollection* lights);
};

// clang-format off
/// The declarations, in a class body (ends in the public section).
#define vtkPhongLightingParametersMacro()                                                         \
public:                                                                                           \
  enum SpecularModels                                                                             \
  {                                                                                               \
    PHONG = 0,                                                                                    \
    BLINN_PHONG = 1                                                                               \
  };                                                                                              \
  vtkSetMacro(Ambient, double);                                                                   \
  vtkGetMacro(Ambient, double);                                                                   \
  vtkSetMacro(Diffuse, double);                                                                   \
  vtkGetMacro(Diffuse, double);                                                                   \
  vtkSetMacro(Specular, double);                                                                  \
  vtkGetMacro(Specular, double);                                                                  \
  vtkSetMacro(SpecularPower, double);                                                             \
  vtkGetMacro(SpecularPower, double);                                                             \
  vtkSetVector3Macro(AmbientColor, double);                                                       \
  vtkGetVector3Macro(AmbientColor, double);                                                       \
  vtkSetVector3Macro(DiffuseColor, double);                                                       \
  vtkGetVector3Macro(DiffuseColor, double);                                                       \
  vtkSetVector3Macro(SpecularColor, double);                                                      \
  vtkGetVector3Macro(SpecularColor, double);                                                      \
  vtkSetVector3Macro(AmbientLightColor, double);                                                  \
  vtkGetVector3Macro(AmbientLightColor, double);                                                  \
  vtkSetClampMacro(SpecularModel, int, PHONG, BLINN_PHONG);                                       \
  vtkGetMacro(SpecularModel, int);                                                                \
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }                               \
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }                    \
  vtkSetMacro(VTKCompatible, vtkTypeBool);                                                        \
  vtkGetMacro(VTKCompatible, vtkTypeBool);                                                        \
  vtkBooleanMacro(VTKCompatible, vtkTypeBool);                                                    \
  void SetLightSwitch(int i, int on);                                                             \
  void SetLightType(int i, int type);                                                             \
  void SetLightPositional(int i, int positional);                                                 \
  void SetLightPosition(int i, double x, double y, double z);                                     \
  void SetLightFocalPoint(int i, double x, double y, double z);                                   \
  void SetLightColor(int i, double r, double g, double b);                                        \
  void SetLightIntensity(int i, double intensity);                                                \
  void SetLightAttenuation(int i, double a0, double a1, double a2);                               \
  void SetLightConeAngle(int i, double degrees);                                                  \
  void SetLightExponent(int i, double exponent);                                                  \
  void SetLightShape(int i, int shape);                                                           \
  void SetLightRadius(int i, double radius);                                                      \
  void SetLightAxes(int i, double ux, double uy, double uz, double vx, double vy, double vz);     \
  vtkLight* GetLight(int i);                                                                      \
  vtkLightCollection* GetLights();                                                                \
                                                                                                  \
protected:                                                                                        \
  bool ValidateLightingParameters(std::string& error);                                            \
  void PrintLightingParameters(ostream& os, vtkIndent indent);                                    \
  double Ambient = 0.1;                                                                           \
  double Diffuse = 0.7;                                                                           \
  double Specular = 0.2;                                                                          \
  double SpecularPower = 32.0;                                                                    \
  double AmbientColor[3] = { 1, 1, 1 };                                                           \
  double DiffuseColor[3] = { 1, 1, 1 };                                                           \
  double SpecularColor[3] = { 1, 1, 1 };                                                          \
  double AmbientLightColor[3] = { 1, 1, 1 };                                                      \
  int SpecularModel = PHONG;                                                                      \
  vtkTypeBool VTKCompatible = 0;                                                                  \
  vtkSmartPointer<vtkLightCollection> LightCollection;                                            \
                                                                                                  \
public:

/// One indexed light setter: `Body` on light i (when i is in range).
#define vtkPhongLightingParametersSetter(Class, Name, Args, Body)                                 \
  void Class::SetLight##Name Args                                                                 \
  {                                                                                               \
    if (vtkLight* light = this->GetLight(i))                                                      \
    {                                                                                             \
      Body;                                                                                       \
    }                                                                                             \
  }

/// The definitions, in the class's .cxx.
#define vtkPhongLightingParametersImplementationMacro(Class)                                      \
  vtkLightCollection* Class::GetLights()                                                          \
  {                                                                                               \
    return vtkPhongLightingParameters::Lights(this->LightCollection);                             \
  }                                                                                               \
  vtkLight* Class::GetLight(int i) { return vtkPhongScene::LightAt(this->GetLights(), i, this); } \
  vtkPhongLightingParametersSetter(Class, Switch, (int i, int on), light->SetSwitch(on))          \
  vtkPhongLightingParametersSetter(Class, Type, (int i, int type), light->SetLightType(type))     \
  vtkPhongLightingParametersSetter(Class, Positional, (int i, int positional),                    \
    light->SetPositional(positional))                                                             \
  vtkPhongLightingParametersSetter(Class, Position, (int i, double x, double y, double z),        \
    light->SetPosition(x, y, z))                                                                  \
  vtkPhongLightingParametersSetter(Class, FocalPoint, (int i, double x, double y, double z),      \
    light->SetFocalPoint(x, y, z))                                                                \
  vtkPhongLightingParametersSetter(Class, Color, (int i, double r, double g, double b),           \
    light->SetDiffuseColor(r, g, b))                                                              \
  vtkPhongLightingParametersSetter(Class, Intensity, (int i, double intensity),                   \
    light->SetIntensity(intensity))                                                               \
  vtkPhongLightingParametersSetter(Class, Attenuation, (int i, double a0, double a1, double a2),  \
    light->SetAttenuationValues(a0, a1, a2))                                                      \
  vtkPhongLightingParametersSetter(Class, ConeAngle, (int i, double degrees),                     \
    light->SetConeAngle(degrees))                                                                 \
  vtkPhongLightingParametersSetter(Class, Exponent, (int i, double exponent),                     \
    light->SetExponent(exponent))                                                                 \
  vtkPhongLightingParametersSetter(Class, Shape, (int i, int shape),                              \
    vtkPhongLightShape::SetKind(light, shape))                                                    \
  vtkPhongLightingParametersSetter(Class, Radius, (int i, double radius),                         \
    vtkPhongLightShape::SetRadius(light, radius))                                                 \
  void Class::SetLightAxes(                                                                       \
    int i, double ux, double uy, double uz, double vx, double vy, double vz)                      \
  {                                                                                               \
    const double u[3] = { ux, uy, uz };                                                           \
    const double v[3] = { vx, vy, vz };                                                           \
    if (vtkLight* light = this->GetLight(i))                                                      \
    {                                                                                             \
      vtkPhongLightShape::SetAxes(light, u, v);                                                   \
    }                                                                                             \
  }                                                                                               \
  bool Class::ValidateLightingParameters(std::string& error)                                      \
  {                                                                                               \
    const double coefficients[4] = { this->Ambient, this->Diffuse, this->Specular,                \
      this->SpecularPower };                                                                      \
    const double* const colors[4] = { this->AmbientColor, this->DiffuseColor,                     \
      this->SpecularColor, this->AmbientLightColor };                                             \
    return vtkPhongScene::ValidateMaterial(coefficients, colors, error) &&                        \
      vtkPhongScene::ValidateLights(this->GetLights(), error);                                    \
  }                                                                                               \
  void Class::PrintLightingParameters(ostream& os, vtkIndent indent)                              \
  {                                                                                               \
    const double coefficients[4] = { this->Ambient, this->Diffuse, this->Specular,                \
      this->SpecularPower };                                                                      \
    const double* const colors[4] = { this->AmbientColor, this->DiffuseColor,                     \
      this->SpecularColor, this->AmbientLightColor };                                             \
    vtkPhongLightingParameters::Print(os, indent, coefficients, colors, this->SpecularModel,      \
      this->VTKCompatible != 0, this->GetLights());                                               \
  }
// clang-format on

#endif
