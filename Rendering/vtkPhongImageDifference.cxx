// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongImageDifference.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

vtkStandardNewMacro(vtkPhongImageDifference);

vtkPhongImageDifference::vtkPhongImageDifference()
  : Tolerance(2)
  , Background{ 0, 0, 0 }
{
  this->SetNumberOfInputPorts(2);
}

int vtkPhongImageDifference::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* a = vtkImageData::GetData(inputVector[0]);
  vtkImageData* b = vtkImageData::GetData(inputVector[1]);
  vtkImageData* out = vtkImageData::GetData(outputVector);
  this->NumberOfCoveredPixels = this->NumberOfCoverageMismatches = 0;
  this->FractionWithinTolerance = 0.0;
  this->MaximumDifference = this->MaximumInteriorDifference = 0;
  if (!a || !b)
  {
    vtkErrorMacro("Two input images are needed (ports 0 and 1).");
    return 0;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  auto* sa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* sb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!std::equal(da, da + 3, db) || !sa || !sb || sa->GetNumberOfComponents() < 3 ||
    sb->GetNumberOfComponents() < 3 || da[2] != 1)
  {
    vtkErrorMacro("Both inputs must be 2D unsigned char RGB or RGBA images of equal size (got "
      << da[0] << "x" << da[1] << "x" << da[2] << " and " << db[0] << "x" << db[1] << "x" << db[2]
      << ").");
    return 0;
  }
  const int w = da[0], h = da[1], ca = sa->GetNumberOfComponents(),
            cb = sb->GetNumberOfComponents();
  const unsigned char* pa = sa->GetPointer(0);
  const unsigned char* pb = sb->GetPointer(0);
  const vtkIdType n = static_cast<vtkIdType>(w) * h;

  out->SetExtent(a->GetExtent());
  out->SetSpacing(a->GetSpacing());
  out->SetOrigin(a->GetOrigin());
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* diff = static_cast<unsigned char*>(out->GetScalarPointer());
  out->GetPointData()->GetScalars()->SetName("Difference");

  auto covered = [&](const unsigned char* p)
  {
    return p[0] != this->Background[0] || p[1] != this->Background[1] ||
      p[2] != this->Background[2];
  };
  std::vector<unsigned char> both(static_cast<size_t>(n));
  vtkIdType within = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const unsigned char* x = pa + ca * i;
    const unsigned char* y = pb + cb * i;
    int d = 0;
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(int(x[c]) - int(y[c])));
    }
    diff[i] = static_cast<unsigned char>(d);
    const bool cx = covered(x), cy = covered(y);
    both[i] = cx && cy;
    if (cx != cy)
    {
      ++this->NumberOfCoverageMismatches;
    }
    if (both[i])
    {
      ++this->NumberOfCoveredPixels;
      within += d <= this->Tolerance;
      this->MaximumDifference = std::max(this->MaximumDifference, d);
    }
  }
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * w + x;
      bool interior = both[i] != 0;
      for (int dy = -1; dy <= 1 && interior; ++dy)
      {
        for (int dx = -1; dx <= 1 && interior; ++dx)
        {
          const int xx = x + dx, yy = y + dy;
          interior =
            xx >= 0 && yy >= 0 && xx < w && yy < h && both[static_cast<vtkIdType>(yy) * w + xx];
        }
      }
      if (interior)
      {
        this->MaximumInteriorDifference = std::max(this->MaximumInteriorDifference, int(diff[i]));
      }
    }
  }
  this->FractionWithinTolerance =
    this->NumberOfCoveredPixels ? double(within) / double(this->NumberOfCoveredPixels) : 1.0;
  return 1;
}

void vtkPhongImageDifference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Background: (" << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << ")\n";
  os << indent << "NumberOfCoveredPixels: " << this->NumberOfCoveredPixels << "\n";
  os << indent << "FractionWithinTolerance: " << this->FractionWithinTolerance << "\n";
  os << indent << "MaximumDifference: " << this->MaximumDifference << "\n";
  os << indent << "MaximumInteriorDifference: " << this->MaximumInteriorDifference << "\n";
  os << indent << "NumberOfCoverageMismatches: " << this->NumberOfCoverageMismatches << "\n";
}
