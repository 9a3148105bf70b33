// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqDualSheetToolBar.h"

#include "pqAddSuggestedSheetReaction.h"

#include <QAction>

pqDualSheetToolBar::pqDualSheetToolBar(QWidget* parent)
  : QToolBar("Dual Sheet Meshing", parent)
{
  this->setObjectName("DualSheetMeshingToolbar");
  QAction* add = this->addAction("Add Suggested Sheet");
  add->setObjectName("actionAddSuggestedSheet");
  add->setToolTip("Add the sheet the picked diagnostic suggests (pick a marker of Dual Sheet Intersect's output 1 "
                  "first; with none picked and the Intersect active, the first that suggests one)");
  new pqAddSuggestedSheetReaction(add);
}
