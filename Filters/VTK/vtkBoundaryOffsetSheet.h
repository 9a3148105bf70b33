// SPDX-License-Identifier: AGPL-3.0-or-later
// A dual sheet parallel to the boundary at a given distance inside it, from the signed
// distance to the domain's boundary: the paper's "sheets parallel to the boundary" (section 9);
// it makes boundary layers possible. Front: toward the boundary.
#ifndef vtkBoundaryOffsetSheet_h
#define vtkBoundaryOffsetSheet_h

#include "DualSheetFiltersModule.h"
#include "vtkDualSheet.h"

class DUALSHEETFILTERS_EXPORT vtkBoundaryOffsetSheet : public vtkDualSheet
{
public:
  static vtkBoundaryOffsetSheet* New();
  vtkTypeMacro(vtkBoundaryOffsetSheet, vtkDualSheet);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(Distance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Distance, double);

protected:
  vtkBoundaryOffsetSheet() = default;
  ~vtkBoundaryOffsetSheet() override = default;
  bool EvaluateSheet(vtkUnstructuredGrid* domain, vtkDoubleArray* values) override;
  bool DescribeSheet(dsm::SheetSpec& spec) override;

  double Distance = 0.1;

private:
  vtkBoundaryOffsetSheet(const vtkBoundaryOffsetSheet&) = delete;
  void operator=(const vtkBoundaryOffsetSheet&) = delete;
};

#endif
