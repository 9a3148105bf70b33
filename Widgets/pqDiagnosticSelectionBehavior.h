// SPDX-License-Identifier: AGPL-3.0-or-later
// Picking a diagnostic selects the sheets involved (issue: live diagnostics, paper section 4.1.1):
// when points of a Dual Sheet Intersect's diagnostics output are selected, in the view or from
// Python, the sheet sources named by their SheetIds become the pipeline browser's selection and
// the diagnostics' messages go to the output.
#ifndef pqDiagnosticSelectionBehavior_h
#define pqDiagnosticSelectionBehavior_h

#include <QObject>

class pqOutputPort;

class pqDiagnosticSelectionBehavior : public QObject
{
  Q_OBJECT

public:
  explicit pqDiagnosticSelectionBehavior(QObject* parent = nullptr);
  ~pqDiagnosticSelectionBehavior() override;

  // The plugin's auto-start interface calls these.
  void startup();
  void shutdown();

private Q_SLOTS:
  void selectSheets(pqOutputPort* port);
};

#endif
