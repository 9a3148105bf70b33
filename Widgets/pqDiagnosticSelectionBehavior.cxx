// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqDiagnosticSelectionBehavior.h"

#include "DiagnosticPicks.h"

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqOutputPort.h>
#include <pqPVApplicationCore.h>
#include <pqPipelineSource.h>
#include <pqSelectionManager.h>
#include <pqServerManagerModel.h>

#include <QStringList>
#include <QtDebug>

pqDiagnosticSelectionBehavior::pqDiagnosticSelectionBehavior(QObject* parent)
  : QObject(parent)
{
}

pqDiagnosticSelectionBehavior::~pqDiagnosticSelectionBehavior() = default;

void pqDiagnosticSelectionBehavior::startup()
{
  if (auto* core = pqPVApplicationCore::instance())
    if (pqSelectionManager* selections = core->selectionManager())
      this->connect(selections, SIGNAL(selectionChanged(pqOutputPort*)), SLOT(selectSheets(pqOutputPort*)));
}

void pqDiagnosticSelectionBehavior::shutdown() {}

void pqDiagnosticSelectionBehavior::selectSheets(pqOutputPort* port)
{
  const std::vector<dsm::gui::PickedDiagnostic> picked = dsm::gui::SelectedDiagnostics(port);
  if (picked.empty())
    return;
  std::vector<int> wanted;
  for (const auto& d : picked)
  {
    wanted.insert(wanted.end(), d.Sheets.begin(), d.Sheets.end());
    qInfo().noquote() << "Diagnostic" << d.Index << ":" << d.Message.c_str();
    if (!d.SuggestedSheet.empty())
      qInfo().noquote() << "  Add Suggested Sheet (the Dual Sheet Meshing toolbar) adds the sheet it suggests"
                        << (d.ReplacesSheet >= 0 ? "(turning sheet " + QString::number(d.ReplacesSheet) + " in its place)" : QString())
                        << "to the chain; or Filters > Dual Sheet Meshing > Add Suggested Sheet, Diagnostic Index" << d.Index;
  }
  pqProxySelection sheets;
  auto* model = pqApplicationCore::instance()->getServerManagerModel();
  for (vtkSMProxy* p : dsm::gui::SheetSources(port->getSource(), wanted))
    if (auto* item = model->findItem<pqPipelineSource*>(p))
      sheets.push_back(item);
  QStringList names;
  for (pqServerManagerModelItem* item : sheets)
    names << static_cast<pqPipelineSource*>(item)->getSMName();
  qInfo().noquote() << "Selected the sheets involved:" << (names.isEmpty() ? QString("none (they come from a configuration file)") : names.join(", "));
  if (!sheets.isEmpty())
    pqActiveObjects::instance().setSelection(sheets, sheets.front());
}
