// SPDX-License-Identifier: AGPL-3.0-or-later
// The plugin's toolbar, "Dual Sheet Meshing": the design actions that act on the pipeline as a
// whole rather than on one proxy's properties (today Add Suggested Sheet).
#ifndef pqDualSheetToolBar_h
#define pqDualSheetToolBar_h

#include <QToolBar>

class pqDualSheetToolBar : public QToolBar
{
  Q_OBJECT

public:
  explicit pqDualSheetToolBar(QWidget* parent = nullptr);
};

#endif
