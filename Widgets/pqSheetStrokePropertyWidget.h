// SPDX-License-Identifier: AGPL-3.0-or-later
// The Cylinder and 2D Sketch tools in ParaView's properties panel (paper section 4.1, Fig. 7): puts
// vtkSheetStrokeWidget in the view, linked to the function's properties. The property group's
// <StrokeTool widget="..."/> hint names the widget proxy, which sets the mode.
#ifndef pqSheetStrokePropertyWidget_h
#define pqSheetStrokePropertyWidget_h

#include "pqInteractivePropertyWidget.h"

class pqSheetStrokePropertyWidget : public pqInteractivePropertyWidget
{
  Q_OBJECT
  typedef pqInteractivePropertyWidget Superclass;

public:
  pqSheetStrokePropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqSheetStrokePropertyWidget() override;

protected Q_SLOTS:
  void placeWidget() override;
};

#endif
