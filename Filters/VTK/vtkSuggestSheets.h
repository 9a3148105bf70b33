// SPDX-License-Identifier: AGPL-3.0-or-later
// A starting design on a Dual Sheet Domain (dsm::SuggestSheets, as dsm-suggest runs it): the
// sheets proposed from the surface and its feature graph alone, each added as Dual Sheet would.
// Input 0: the domain (Dual Sheet Domain's output 0; sheets it already has are left out of the
// design and of the output); input 1: its feature graph (output 1). Output 0: the domain with the
// suggested sheets; 1: their surfaces. The user goes on from there (Dual Sheet Intersect, a sheet's
// panel, Add Suggested Sheet), or saves the design.
#ifndef vtkSuggestSheets_h
#define vtkSuggestSheets_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class DUALSHEETFILTERS_EXPORT vtkSuggestSheets : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSuggestSheets* New();
  vtkTypeMacro(vtkSuggestSheets, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // dsm::SuggestionOptions: checks to run, suggestions checked per round (the best taken), pairs
  // of suggestions where each alone leaves more violations, sheets at most, the smallest gap
  // between feature levels (in mean tet edges) that gets a sheet of its own.
  vtkSetClampMacro(MaximumRounds, int, 1, 10000);
  vtkGetMacro(MaximumRounds, int);
  vtkSetClampMacro(CandidatesPerRound, int, 1, 100);
  vtkGetMacro(CandidatesPerRound, int);
  vtkSetMacro(TwoSteps, bool);
  vtkGetMacro(TwoSteps, bool);
  vtkBooleanMacro(TwoSteps, bool);
  vtkSetClampMacro(MaximumSheets, int, 3, 1000);
  vtkGetMacro(MaximumSheets, int);
  vtkSetClampMacro(SmallestGapTets, double, 0.0, 1000.0);
  vtkGetMacro(SmallestGapTets, double);

  // After a run: whether the design passes C1-C4 and D1-D6, its sheets as the configuration's
  // "sheets" array (JSON), and its steps, one per line.
  int GetValid() const { return this->Valid; }
  const char* GetSuggestedSheets() const { return this->SuggestedSheets.c_str(); }
  const char* GetSteps() const { return this->Steps.c_str(); }

protected:
  vtkSuggestSheets();
  ~vtkSuggestSheets() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MaximumRounds = 150;
  int CandidatesPerRound = 3;
  bool TwoSteps = true;
  int MaximumSheets = 40;
  double SmallestGapTets = 2;
  int Valid = 0;
  std::string SuggestedSheets, Steps;

private:
  vtkSuggestSheets(const vtkSuggestSheets&) = delete;
  void operator=(const vtkSuggestSheets&) = delete;
};

#endif
