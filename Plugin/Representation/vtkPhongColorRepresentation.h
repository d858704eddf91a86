// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkPhongColorRepresentation
 * @brief ParaView's "Phong Colors" representation: PhongColor shown exactly as computed.
 *
 * A surface representation (vtkGeometryRepresentationWithFaces) that, when its input carries the
 * unsigned-char RGB array `PhongColor` (vtkPhongIntensityFilter's output: on cells for flat
 * shading, on points for Gouraud), colours by it directly — no lookup table (direct scalars),
 * VTK's lighting off, ambient 0 / diffuse 1 / specular 0 — so every pixel is the filter's colour
 * (Gouraud: interpolated between the points' colours). Cell or point data is picked from where
 * the array is, so switching the filter between Flat and Gouraud needs no display change.
 * Without `PhongColor` it behaves as ParaView's Surface representation.
 */
#ifndef vtkPhongColorRepresentation_h
#define vtkPhongColorRepresentation_h

#include "phongshadingParaViewRepresentationModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"

class PHONGSHADINGPARAVIEWREPRESENTATION_EXPORT vtkPhongColorRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPhongColorRepresentation* New();
  vtkTypeMacro(vtkPhongColorRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the colour array shown; default "PhongColor".
  vtkSetStringMacro(PhongColorArrayName);
  vtkGetStringMacro(PhongColorArrayName);

  /// Where the array was found at the last render: vtkDataObject::FIELD_ASSOCIATION_CELLS or
  /// _POINTS, or -1 when the input has no such array (then: ParaView's Surface behaviour).
  vtkGetMacro(LastAssociation, int);

  /// Remembered so that data without the array is shown as the display's Map Scalars says.
  void SetMapScalars(int val) override;

protected:
  vtkPhongColorRepresentation();
  ~vtkPhongColorRepresentation() override;

  void UpdateColoringParameters() override;

  char* PhongColorArrayName = nullptr;
  int LastAssociation = -1;
  int MapScalars = 1;

private:
  vtkPhongColorRepresentation(const vtkPhongColorRepresentation&) = delete;
  void operator=(const vtkPhongColorRepresentation&) = delete;
};

#endif
