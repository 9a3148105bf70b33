// SPDX-License-Identifier: AGPL-3.0-or-later
// The diagnostics of a Dual Sheet Intersect (its output 1) as the GUI reads them: the ones picked
// in a view or from Python (the port's selection), or all of them, and the sheet sources they
// name. The picked ones are extracted where the data is (the built-in session or a separate
// pvserver) and brought here (SheetToolSupport.h: OutputData).
#ifndef DiagnosticPicks_h
#define DiagnosticPicks_h

#include <vtkType.h>

#include <string>
#include <vector>

class pqOutputPort;
class pqPipelineSource;
class vtkSMProxy;

namespace dsm
{
namespace gui
{
struct PickedDiagnostic
{
  vtkIdType Index = -1;       // point ID in the diagnostics output (Add Suggested Sheet's DiagnosticIndex)
  std::string Type;           // C1 ... D6, a warning's name
  std::string Message;
  std::vector<int> Sheets;    // the sheet IDs it names
  std::string SuggestedSheet; // a configuration "sheets" entry (JSON), or empty
  int ReplacesSheet = -1;     // the sheet ID the suggestion takes the place of; -1: it is added
  bool Warning = false;       // a limit on quality, not a violation
};

// Whether `source` is a Dual Sheet Intersect.
bool IsIntersect(pqPipelineSource* source);

// The diagnostics selected on `port` (a Dual Sheet Intersect's output 1); empty without a selection.
std::vector<PickedDiagnostic> SelectedDiagnostics(pqOutputPort* port);

// All diagnostics of `intersect`.
std::vector<PickedDiagnostic> AllDiagnostics(pqPipelineSource* intersect);

// The Dual Sheet sources upstream of `intersect` whose sheet ID is in `ids` (nearest first).
std::vector<vtkSMProxy*> SheetSources(pqPipelineSource* intersect, const std::vector<int>& ids);
}
}

#endif
