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
  // The Constraints property's values (x y z gx gy gz each), applied with the panel.
  Q_PROPERTY(QList<QVariant> constraints READ constraints WRITE setConstraints NOTIFY constraintsChanged)

public:
  pqFreeformSheetPropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFreeformSheetPropertyWidget() override;

  void apply() override;
  void reset() override;

  QList<QVariant> constraints() const { return this->Constraints; }
  void setConstraints(const QList<QVariant>& values);

Q_SIGNALS:
  void constraintsChanged();

protected Q_SLOTS:
  void placeWidget() override;

private Q_SLOTS:
  void updateSummary();
  void showPreview(bool visible);
  void showBoundary();

private:
  QLabel* Summary;
  QPushButton* Hide;
  QList<QVariant> Constraints;
};

#endif
