// SPDX-License-Identifier: AGPL-3.0-or-later
// The Freeform tool in ParaView's properties panel (paper section 4.1, Fig. 6): puts
// vtkFreeformSheetWidget in the view, linked to a Freeform function's Constraints, and gives it
// the boundary with its 4-RoSy field from the sheet's domain.
#ifndef pqFreeformSheetPropertyWidget_h
#define pqFreeformSheetPropertyWidget_h

#include "pqInteractivePropertyWidget.h"

class QLabel;
class QPushButton;

class pqFreeformSheetPropertyWidget : public pqInteractivePropertyWidget
{
  Q_OBJECT
  typedef pqInteractivePropertyWidget Superclass;

public:
  pqFreeformSheetPropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFreeformSheetPropertyWidget() override;

  void apply() override;
  void reset() override;

protected Q_SLOTS:
  void placeWidget() override;

private Q_SLOTS:
  void updateSummary();
  void showPreview(bool visible);
  void showBoundary();

private:
  QLabel* Summary;
  QPushButton* Hide;
};

#endif
