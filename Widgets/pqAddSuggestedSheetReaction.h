// SPDX-License-Identifier: AGPL-3.0-or-later
// Add Suggested Sheet as a GUI action (issue: design help, item 4): on the diagnostic picked on a
// Dual Sheet Intersect's markers (or, with none picked and the Intersect active, the first that
// suggests a sheet), the plane it suggests becomes an ordinary Dual Sheet, inserted between the
// Intersect and the sheet before it, so that the Intersect and everything after it update and the
// new plane can be dragged with its widget. A C1 suggestion (a plane turned to meet the other sheet
// at 90 degrees) turns that plane's source instead. Sheets that come from a configuration file
// have no source to turn: there the action creates the Add Suggested Sheet filter
// (vtkAddSuggestedSheet) with the diagnostic's index. One undo step.
#ifndef pqAddSuggestedSheetReaction_h
#define pqAddSuggestedSheetReaction_h

#include <pqReaction.h>

#include <QPointer>

class pqOutputPort;
class pqPipelineSource;

class pqAddSuggestedSheetReaction : public pqReaction
{
  Q_OBJECT

public:
  explicit pqAddSuggestedSheetReaction(QAction* action);

protected:
  void onTriggered() override;
  void updateEnableState() override;

private Q_SLOTS:
  void remember(pqOutputPort* port);

private:
  // The Intersect whose diagnostics the action uses: the last one picked on, else the active source.
  pqPipelineSource* intersect() const;
  QPointer<pqOutputPort> Picked;
};

#endif
