// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph editing's mouse (paper section 4.1.2): Shift+click on the boundary toggles the edit
// of the current mode at the nearest surface edge or vertex. Other clicks go on to the camera.
#ifndef vtkFeatureGraphEditWidget_h
#define vtkFeatureGraphEditWidget_h

#include "DualSheetWidgetsModule.h"
#include "vtkAbstractWidget.h"

class vtkFeatureGraphEditRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkFeatureGraphEditWidget : public vtkAbstractWidget
{
public:
  static vtkFeatureGraphEditWidget* New();
  vtkTypeMacro(vtkFeatureGraphEditWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkFeatureGraphEditRepresentation* representation);
  void CreateDefaultRepresentation() override;

protected:
  vtkFeatureGraphEditWidget();
  ~vtkFeatureGraphEditWidget() override;

private:
  static void ToggleAction(vtkAbstractWidget* widget);
  vtkFeatureGraphEditWidget(const vtkFeatureGraphEditWidget&) = delete;
  void operator=(const vtkFeatureGraphEditWidget&) = delete;
};

#endif
