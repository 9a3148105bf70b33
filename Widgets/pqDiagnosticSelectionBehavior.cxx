// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqDiagnosticSelectionBehavior.h"

#include "SheetToolSupport.h"
#include "vtkDualSheet.h"

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqOutputPort.h>
#include <pqPVApplicationCore.h>
#include <pqPipelineSource.h>
#include <pqSelectionManager.h>
#include <pqServerManagerModel.h>
#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkDataSet.h>
#include <vtkExtractSelection.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMSourceProxy.h>
#include <vtkSelection.h>

#include <QStringList>
#include <QtDebug>

#include <set>
#include <sstream>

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
  pqPipelineSource* intersect = port ? port->getSource() : nullptr;
  if (!intersect || port->getPortNumber() != 1 ||
    QString(intersect->getProxy()->GetXMLName()) != "DualSheetIntersect" || !port->getSelectionInput())
    return;
  // The selected diagnostics, extracted from the data in this (built-in) session.
  auto* selector = vtkAlgorithm::SafeDownCast(port->getSelectionInput()->GetClientSideObject());
  auto* algorithm = vtkAlgorithm::SafeDownCast(intersect->getProxy()->GetClientSideObject());
  if (!selector || !algorithm)
    return;
  selector->Update();
  vtkNew<vtkExtractSelection> extract;
  extract->SetInputData(0, algorithm->GetOutputDataObject(1));
  extract->SetInputData(1, selector->GetOutputDataObject(0));
  extract->Update();
  auto* picked = vtkDataSet::SafeDownCast(extract->GetOutputDataObject(0));
  vtkAbstractArray* sheetIds = picked ? picked->GetPointData()->GetAbstractArray("SheetIds") : nullptr;
  vtkAbstractArray* messages = picked ? picked->GetPointData()->GetAbstractArray("Message") : nullptr;
  vtkAbstractArray* suggestions = picked ? picked->GetPointData()->GetAbstractArray("SuggestedSheet") : nullptr;
  vtkAbstractArray* original = picked ? picked->GetPointData()->GetAbstractArray("vtkOriginalPointIds") : nullptr;
  if (!sheetIds)
    return;
  std::set<int> wanted;
  for (vtkIdType i = 0; i < sheetIds->GetNumberOfValues(); ++i)
  {
    std::istringstream ids(sheetIds->GetVariantValue(i).ToString());
    for (int id; ids >> id;)
      wanted.insert(id);
    const QString index = original ? QString::number(original->GetVariantValue(i).ToLongLong()) : QString("?");
    if (messages)
      qInfo().noquote() << "Diagnostic" << index << ":" << messages->GetVariantValue(i).ToString().c_str();
    if (suggestions && !suggestions->GetVariantValue(i).ToString().empty())
      qInfo().noquote() << "  Filters > Dual Sheet Meshing > Add Suggested Sheet, Diagnostic Index" << index
                        << ", adds the sheet it suggests (for C1: turns the later sheet in its place)";
  }

  // The sheet sources upstream whose sheet (second output's SheetId) is named.
  pqProxySelection sheets;
  auto* model = pqApplicationCore::instance()->getServerManagerModel();
  for (vtkSMProxy* p = dsm::gui::Upstream(intersect->getProxy()); p; p = dsm::gui::Upstream(p))
  {
    auto* sheet = vtkDualSheet::SafeDownCast(p->GetClientSideObject());
    auto* surface = sheet ? sheet->GetOutputDataObject(1) : nullptr;
    auto* id = surface ? vtkIntArray::SafeDownCast(surface->GetFieldData()->GetArray("SheetId")) : nullptr;
    if (id && id->GetNumberOfValues() > 0 && wanted.count(id->GetValue(0)))
      if (auto* item = model->findItem<pqPipelineSource*>(p))
        sheets.push_back(item);
  }
  QStringList names;
  for (pqServerManagerModelItem* item : sheets)
    names << static_cast<pqPipelineSource*>(item)->getSMName();
  qInfo().noquote() << "Selected the sheets involved:" << (names.isEmpty() ? QString("none (they come from a configuration file)") : names.join(", "));
  if (!sheets.isEmpty())
    pqActiveObjects::instance().setSelection(sheets, sheets.front());
}
