// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph editing in the view (paper section 4.1.2): a click on the boundary picks the
// surface edge or vertex nearest to it and, by the edit mode, makes the edge part of an arc, the
// vertex a node that splits its arc, a degree-2 node removed, an isolated node, or the arc through
// the edge removed. Clicking an edit again takes it back. The edits are drawn over the model; the domain applies and checks them.
#ifndef vtkFeatureGraphEditRepresentation_h
#define vtkFeatureGraphEditRepresentation_h

#include "DualSheetWidgetsModule.h"
#include "vtkSheetToolRepresentation.h"

#include <memory>
#include <vector>

class vtkPolyData;

class DUALSHEETWIDGETS_EXPORT vtkFeatureGraphEditRepresentation : public vtkSheetToolRepresentation
{
public:
  static vtkFeatureGraphEditRepresentation* New();
  vtkTypeMacro(vtkFeatureGraphEditRepresentation, vtkSheetToolRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The Dual Sheet Domain's edit lists, by surface vertex ID.
  enum EditType
  {
    ArcEdge = 0, // pairs
    Node,
    RemovedNode,
    IsolatedNode,
    RemovedArcEdge, // pairs: an edge of the arc to drop
    NumberOfEditTypes
  };
  vtkSetClampMacro(EditMode, int, 0, NumberOfEditTypes - 1);
  vtkGetMacro(EditMode, int);

  // The input surface, with vertices in the order the edits number them (the domain's third output).
  void SetSurface(vtkPolyData* surface);

  void SetEdits(int type, const std::vector<int>& ids);
  const std::vector<int>& GetEdits(int type) const;

  // Shift+click: the edit of the current mode at the surface point under the cursor, or its
  // removal when it is there already. Returns whether the edits changed.
  bool ToggleEdit(const double display[2]);

  void BuildRepresentation() override;
  int ComputeInteractionState(int x, int y, int modify = 0) override;
  double* GetBounds() override;

protected:
  vtkFeatureGraphEditRepresentation();
  ~vtkFeatureGraphEditRepresentation() override;

  int EditMode = ArcEdge;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkFeatureGraphEditRepresentation(const vtkFeatureGraphEditRepresentation&) = delete;
  void operator=(const vtkFeatureGraphEditRepresentation&) = delete;
};

#endif
