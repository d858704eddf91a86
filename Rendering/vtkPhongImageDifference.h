// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongImageDifference
 * @brief   Strict per-pixel comparison of two RGB(A) 8-bit images, e.g. our render vs VTK's.
 *
 * Inputs: port 0 and port 1, unsigned char images with 3 or 4 components and equal dimensions
 * (only RGB is compared). Output: a one-component unsigned char image, per pixel the largest
 * channel difference |A − B| (0…255), so it can be written as PNG or thresholded.
 *
 * A pixel is "covered" in an image when its colour differs from Background. After an update:
 * - NumberOfCoveredPixels: covered in both images;
 * - FractionWithinTolerance: share of those whose every channel differs by ≤ Tolerance;
 * - MaximumDifference: over pixels covered in both;
 * - MaximumInteriorDifference: the same, leaving out silhouette pixels (a pixel whose 3×3
 *   neighbourhood has a pixel not covered in both);
 * - NumberOfCoverageMismatches: covered in one image only.
 * VTK's vtkImageDifference threshold is far looser; these are the numbers a shading comparison
 * needs.
 *
 * @warning Mismatched dimensions or scalar types are an error (RequestData returns 0).
 */
#ifndef vtkPhongImageDifference_h
#define vtkPhongImageDifference_h

#include "phongshadingRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class PHONGSHADINGRENDERING_EXPORT vtkPhongImageDifference : public vtkImageAlgorithm
{
public:
  static vtkPhongImageDifference* New();
  vtkTypeMacro(vtkPhongImageDifference, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Largest per-channel difference (0…255) that counts as equal. The default value is 2.
  vtkSetClampMacro(Tolerance, int, 0, 255);
  vtkGetMacro(Tolerance, int);
  ///@}

  ///@{
  /// Background colour (0…255) marking uncovered pixels. The default value is (0, 0, 0).
  vtkSetVector3Macro(Background, int);
  vtkGetVector3Macro(Background, int);
  ///@}

  ///@{
  /// Results of the last update (see the class description).
  vtkGetMacro(NumberOfCoveredPixels, vtkIdType);
  vtkGetMacro(FractionWithinTolerance, double);
  vtkGetMacro(MaximumDifference, int);
  vtkGetMacro(MaximumInteriorDifference, int);
  vtkGetMacro(NumberOfCoverageMismatches, vtkIdType);
  ///@}

protected:
  vtkPhongImageDifference();
  ~vtkPhongImageDifference() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Tolerance;
  int Background[3];
  vtkIdType NumberOfCoveredPixels = 0;
  double FractionWithinTolerance = 0.0;
  int MaximumDifference = 0;
  int MaximumInteriorDifference = 0;
  vtkIdType NumberOfCoverageMismatches = 0;

private:
  vtkPhongImageDifference(const vtkPhongImageDifference&) = delete;
  void operator=(const vtkPhongImageDifference&) = delete;
};

#endif
