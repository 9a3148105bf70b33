// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph editing in ParaView's properties panel (paper section 4.1.2): puts
// vtkFeatureGraphEditWidget in the view over a Dual Sheet Domain and keeps its edits and the
// domain's AddedArcEdges, AddedNodes, RemovedNodes and IsolatedNodes the same.
#ifndef pqFeatureGraphEditPropertyWidget_h
#define pqFeatureGraphEditPropertyWidget_h

#include "pqInteractivePropertyWidget.h"

#include <array>

namespace dsm
{
namespace gui
{
class LinkedValue;
}
}

class pqFeatureGraphEditPropertyWidget : public pqInteractivePropertyWidget
{
  Q_OBJECT
  typedef pqInteractivePropertyWidget Superclass;

public:
  pqFeatureGraphEditPropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqFeatureGraphEditPropertyWidget() override;

protected Q_SLOTS:
  void placeWidget() override;

private Q_SLOTS:
  void editsFromProperties();
  void editsToProperties();

private:
  std::array<dsm::gui::LinkedValue*, 5> Edits{}; // per vtkFeatureGraphEditRepresentation::EditType
};

#endif
