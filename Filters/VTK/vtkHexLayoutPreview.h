// SPDX-License-Identifier: AGPL-3.0-or-later
// Layout preview (paper section 4.2) of a hex mesh from Harmonic Primalize. Output 0: the quads
// on the dual sheets and on the boundary (cell arrays Sheet: the sheet's position in the codes,
// -1 for the boundary; LayoutCellId: the layout cell behind the quad, for coloring); shown with
// edges, they are the final hex edges on the sheets. Output 1:
// the selected sheet's boundary loop twice, offset to its front and its back (cell array Side:
// +1 front, -1 back), to see which side a front/back subdivision count applies to.
#ifndef vtkHexLayoutPreview_h
#define vtkHexLayoutPreview_h

#include "DualSheetFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkHexLayoutPreview : public vtkPolyDataAlgorithm
{
public:
  static vtkHexLayoutPreview* New();
  vtkTypeMacro(vtkHexLayoutPreview, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The sheet whose loop is drawn (its position in the element codes); -1: none.
  vtkSetMacro(SelectedSheet, int);
  vtkGetMacro(SelectedSheet, int);
  // Distance of the loop's copies from the sheet, relative to the bounding-box diagonal.
  vtkSetClampMacro(LoopOffset, double, 0.0, 1.0);
  vtkGetMacro(LoopOffset, double);

protected:
  vtkHexLayoutPreview();
  ~vtkHexLayoutPreview() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SelectedSheet = -1;
  double LoopOffset = 0.01;

private:
  vtkHexLayoutPreview(const vtkHexLayoutPreview&) = delete;
  void operator=(const vtkHexLayoutPreview&) = delete;
};

#endif
