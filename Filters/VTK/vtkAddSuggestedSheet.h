// SPDX-License-Identifier: AGPL-3.0-or-later
// Adds the sheet a diagnostic suggests (Diagnostic::SuggestedSheet: for D4 a plane across the
// arc, for D1-D3, C4 and a region meeting the boundary twice a plane between the two things that
// must be apart; for C1 the later sheet turned, which takes that sheet's place) to a domain with
// sheets, as Dual Sheet would: the design's next step from its diagnostics. Input 0: the domain with sheets (the last Dual Sheet's output); input 1: Dual
// Sheet Intersect's diagnostics (output 1). Output 0: the domain with the sheet added; 1: its surface.
#ifndef vtkAddSuggestedSheet_h
#define vtkAddSuggestedSheet_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkAddSuggestedSheet : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkAddSuggestedSheet* New();
  vtkTypeMacro(vtkAddSuggestedSheet, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The diagnostic (point ID of the diagnostics output, as picking one prints it); -1: the first
  // that suggests a sheet.
  vtkSetClampMacro(DiagnosticIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(DiagnosticIndex, int);
  // After a run: the sheet added, as a configuration "sheets" entry.
  const char* GetAddedSheet() const { return this->AddedSheet.c_str(); }

protected:
  vtkAddSuggestedSheet();
  ~vtkAddSuggestedSheet() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int DiagnosticIndex = -1;
  std::string AddedSheet;

private:
  vtkAddSuggestedSheet(const vtkAddSuggestedSheet&) = delete;
  void operator=(const vtkAddSuggestedSheet&) = delete;
};

#endif
