// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqAddSuggestedSheetReaction.h"

#include "DiagnosticPicks.h"
#include "dsm/SheetConfiguration.h"

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqObjectBuilder.h>
#include <pqOutputPort.h>
#include <pqPVApplicationCore.h>
#include <pqPipelineSource.h>
#include <pqSelectionManager.h>
#include <pqServerManagerModel.h>
#include <pqUndoStack.h>
#include <pqView.h>
#include <vtkNew.h>
#include <vtkSMParaViewPipelineControllerWithRendering.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMViewProxy.h>

#include <QAction>
#include <QtDebug>

#include <algorithm>

namespace
{
using dsm::gui::PickedDiagnostic;

// The plane of a diagnostic's SuggestedSheet (every suggestion is a plane, ConfigurationCheck.h),
// read as the configuration reader reads a sheet.
bool ParsePlane(const PickedDiagnostic& d, dsm::SheetSpec& plane)
{
  try
  {
    plane = dsm::ParseSheetSpec(d.SuggestedSheet, 0);
  }
  catch (const std::exception&)
  {
    return false;
  }
  return plane.Type == "plane";
}

void SetPlane(vtkSMProxy* function, const dsm::SheetSpec& plane)
{
  vtkSMPropertyHelper(function, "Origin").Set(plane.Origin.data(), 3);
  vtkSMPropertyHelper(function, "Normal").Set(plane.Normal.data(), 3);
  function->UpdateVTKObjects();
}

QString Vector(const dsm::Vec3& v)
{
  return QString("(%1, %2, %3)").arg(v[0], 0, 'g', 4).arg(v[1], 0, 'g', 4).arg(v[2], 0, 'g', 4);
}

// The source and port feeding `intersect` (the sheet before it, or a configuration reader).
std::pair<pqPipelineSource*, int> InputOf(pqPipelineSource* intersect)
{
  vtkSMPropertyHelper input(intersect->getProxy(), "Input");
  auto* model = pqApplicationCore::instance()->getServerManagerModel();
  return { model->findItem<pqPipelineSource*>(input.GetAsProxy()), int(input.GetOutputPort()) };
}

// A new Dual Sheet with `plane` between `intersect` and its input; its surface shown in the
// active view, as Apply would.
pqPipelineSource* InsertPlane(pqPipelineSource* intersect, const dsm::SheetSpec& plane)
{
  const auto [before, port] = InputOf(intersect);
  if (!before)
    return nullptr;
  pqPipelineSource* sheet = pqApplicationCore::instance()->getObjectBuilder()->createFilter("filters", "DualSheet", before, port);
  vtkSMProxy* proxy = sheet ? sheet->getProxy() : nullptr;
  vtkSMProxy* function = proxy ? vtkSMPropertyHelper(proxy, "SheetFunction").GetAsProxy() : nullptr;
  if (!function || QString(function->GetXMLName()) != "Plane")
    return nullptr; // Plane is the Dual Sheet's default function (Plugin/DualSheetMeshing.xml)
  SetPlane(function, plane);
  vtkSMPropertyHelper(proxy, "SheetName").Set(plane.Name.c_str());
  vtkSMPropertyHelper(proxy, "SheetId").Set(plane.Id);
  proxy->UpdateVTKObjects();
  sheet->setModifiedState(pqProxy::UNMODIFIED);
  vtkSMPropertyHelper(intersect->getProxy(), "Input").Set(proxy, 0);
  intersect->getProxy()->UpdateVTKObjects();
  if (pqView* view = pqActiveObjects::instance().activeView())
  {
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    controller->Show(vtkSMSourceProxy::SafeDownCast(proxy), 1, view->getViewProxy());
  }
  return sheet;
}

// A sheet from a configuration file has no source to turn: the Add Suggested Sheet filter adds it.
pqPipelineSource* AddSuggestedSheetFilter(pqPipelineSource* intersect, const PickedDiagnostic& d)
{
  const auto [before, port] = InputOf(intersect);
  if (!before)
    return nullptr;
  QMap<QString, QList<pqOutputPort*>> inputs;
  inputs["Input"].push_back(before->getOutputPort(port));
  inputs["Diagnostics"].push_back(intersect->getOutputPort(1));
  pqPipelineSource* filter = pqApplicationCore::instance()->getObjectBuilder()->createFilter("filters", "AddSuggestedSheet", inputs, intersect->getServer());
  if (filter)
  {
    vtkSMPropertyHelper(filter->getProxy(), "DiagnosticIndex").Set(int(d.Index));
    filter->getProxy()->UpdateVTKObjects();
  }
  return filter;
}

int Violations(pqPipelineSource* intersect)
{
  const auto all = dsm::gui::AllDiagnostics(intersect);
  return int(std::count_if(all.begin(), all.end(), [](const PickedDiagnostic& d) { return !d.Warning; }));
}
}

pqAddSuggestedSheetReaction::pqAddSuggestedSheetReaction(QAction* action)
  : pqReaction(action)
{
  this->connect(&pqActiveObjects::instance(), SIGNAL(sourceChanged(pqPipelineSource*)), SLOT(updateEnableState()));
  if (auto* core = pqPVApplicationCore::instance())
    if (pqSelectionManager* selections = core->selectionManager())
      this->connect(selections, SIGNAL(selectionChanged(pqOutputPort*)), SLOT(remember(pqOutputPort*)));
  this->updateEnableState();
}

void pqAddSuggestedSheetReaction::remember(pqOutputPort* port)
{
  if (port && port->getPortNumber() == 1 && dsm::gui::IsIntersect(port->getSource()))
    this->Picked = port;
  this->updateEnableState();
}

pqPipelineSource* pqAddSuggestedSheetReaction::intersect() const
{
  if (this->Picked && this->Picked->getSelectionInput())
    return this->Picked->getSource();
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  return dsm::gui::IsIntersect(active) ? active : nullptr;
}

void pqAddSuggestedSheetReaction::updateEnableState()
{
  this->parentAction()->setEnabled(this->intersect() != nullptr);
}

void pqAddSuggestedSheetReaction::onTriggered()
{
  pqPipelineSource* intersect = this->intersect();
  if (!intersect)
    return;
  std::vector<PickedDiagnostic> candidates = dsm::gui::SelectedDiagnostics(intersect->getOutputPort(1));
  const bool picked = !candidates.empty();
  if (!picked)
    candidates = dsm::gui::AllDiagnostics(intersect);
  const auto chosen =
    std::find_if(candidates.begin(), candidates.end(), [](const PickedDiagnostic& d) { return !d.SuggestedSheet.empty(); });
  dsm::SheetSpec plane;
  if (chosen == candidates.end() || !ParsePlane(*chosen, plane))
  {
    qWarning().noquote() << "Add Suggested Sheet:" << (picked ? "none of the picked diagnostics" : "no diagnostic of " + intersect->getSMName())
                         << "suggests a sheet (C2, C1 between two curved sheets and the warnings have none)";
    return;
  }
  const int before = Violations(intersect);
  BEGIN_UNDO_SET("Add Suggested Sheet");
  QString done;
  if (chosen->ReplacesSheet >= 0)
  {
    const auto sources = dsm::gui::SheetSources(intersect, { chosen->ReplacesSheet });
    vtkSMProxy* function = sources.empty() ? nullptr : vtkSMPropertyHelper(sources.front(), "SheetFunction").GetAsProxy();
    if (function && QString(function->GetXMLName()) == "Plane")
    {
      SetPlane(function, plane);
      done = QString("turned sheet %1 to origin %2, normal %3").arg(chosen->ReplacesSheet).arg(Vector(plane.Origin)).arg(Vector(plane.Normal));
    }
  }
  else if (pqPipelineSource* sheet = InsertPlane(intersect, plane))
    done = QString("inserted %1 (sheet %2 '%3', a plane through %4, normal %5) before %6")
             .arg(sheet->getSMName()).arg(plane.Id).arg(plane.Name.c_str()).arg(Vector(plane.Origin)).arg(Vector(plane.Normal))
             .arg(intersect->getSMName());
  pqPipelineSource* filter = done.isEmpty() ? AddSuggestedSheetFilter(intersect, *chosen) : nullptr;
  END_UNDO_SET();
  if (filter)
  {
    qInfo().noquote() << "Add Suggested Sheet: diagnostic" << chosen->Index << "(" << chosen->Type.c_str()
                      << ") names a sheet with no Dual Sheet source to change; created" << filter->getSMName()
                      << "with Diagnostic Index" << chosen->Index << ": Apply it, then a Dual Sheet Intersect on it";
    return;
  }
  intersect->updatePipeline();
  pqApplicationCore::instance()->render();
  qInfo().noquote() << "Add Suggested Sheet: diagnostic" << chosen->Index << "(" << chosen->Type.c_str() << "):" << done
                    << "; violations" << before << "->" << Violations(intersect);
}
