// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMPhongColorRepresentationProxy
 * @brief The client side of the "Phong Colors" representation: the display says what it shows.
 *
 * vtkPhongColorRepresentation draws the PhongColor array directly, whatever the display's
 * colouring says; left alone, ParaView's colour toolbar would read "Solid Color" for it. This
 * proxy (the PhongColorRepresentation subproxy of a surface display) watches its display's
 * Representation property: when it becomes "Phong Colors" and the input has PhongColor (unsigned
 * char RGB(A), on cells or on points: cells first, as the representation looks), the display
 * colours by that array (ColorArrayName, the array's lookup table, as choosing it in the toolbar
 * does) with Map Scalars off: direct colours, which is what is drawn. The user's colouring
 * is not touched while the representation stays "Phong Colors".
 */
#ifndef vtkSMPhongColorRepresentationProxy_h
#define vtkSMPhongColorRepresentationProxy_h

#include "phongshadingParaViewRepresentationModule.h" // for export macro
#include "vtkSMRepresentationProxy.h"

#include <string> // for LastRepresentation

class PHONGSHADINGPARAVIEWREPRESENTATION_EXPORT vtkSMPhongColorRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMPhongColorRepresentationProxy* New();
  vtkTypeMacro(vtkSMPhongColorRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The Representation text that selects this representation (its RepresentationType).
  static constexpr const char* RepresentationName = "Phong Colors";

  /// Colours the display `display` by its input's PhongColor array, directly (Map Scalars off).
  /// False when the input has no such array (then nothing changes).
  static bool ShowPhongColor(vtkSMProxy* display);

protected:
  vtkSMPhongColorRepresentationProxy();
  ~vtkSMPhongColorRepresentationProxy() override;

  void CreateVTKObjects() override;

private:
  vtkSMPhongColorRepresentationProxy(const vtkSMPhongColorRepresentationProxy&) = delete;
  void operator=(const vtkSMPhongColorRepresentationProxy&) = delete;

  void OnDisplayPropertyModified(vtkObject* caller, unsigned long event, void* name);

  vtkSMProxy* Display = nullptr; // the parent proxy observed (not owned: it owns this one)
  unsigned long ObserverId = 0;
  std::string LastRepresentation;
};

#endif
