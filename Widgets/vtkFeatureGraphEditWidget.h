// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph editing's mouse (paper section 4.1.2): Shift+click on the boundary toggles the edit
// of the current mode at the nearest surface edge or vertex. Other clicks go on to the camera.
#ifndef vtkFeatureGraphEditWidget_h
#define vtkFeatureGraphEditWidget_h

#include "DualSheetWidgetsModule.h"
#include "vtkSheetToolWidget.h"

class vtkFeatureGraphEditRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkFeatureGraphEditWidget : public vtkSheetToolWidget
{
public:
  static vtkFeatureGraphEditWidget* New();
  vtkTypeMacro(vtkFeatureGraphEditWidget, vtkSheetToolWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkFeatureGraphEditRepresentation* representation);
  void CreateDefaultRepresentation() override;

protected:
  vtkFeatureGraphEditWidget();
  ~vtkFeatureGraphEditWidget() override;

  Press OnPress(Modifier modifier, const double display[2]) override;
  bool OnDrag(const double[2], const int[2]) override { return false; }

private:
  vtkFeatureGraphEditWidget(const vtkFeatureGraphEditWidget&) = delete;
  void operator=(const vtkFeatureGraphEditWidget&) = delete;
};

#endif
