// SPDX-License-Identifier: AGPL-3.0-or-later
// Topology extraction (paper section 5) and the required conditions C1-C4, D1-D4 (sections
// 4.1.1, 4.1.2) and our D5. Input 0: a domain with sheets; input 1 (optional): its feature graph.
// Output 0: the dual structure as blocks (DualVertices with cell codes, DualCells with vertex
// codes, IntersectionCurves, SheetPatches with edge codes); output 1: the diagnostics, one
// point per violation or warning with its type, message and IDs. Violations are a step of
// design, not a failure: they come as a warning message and mark output 0 invalid, so Hex Layout
// Extract stops there.
#ifndef vtkDualSheetIntersect_h
#define vtkDualSheetIntersect_h

#include "DualSheetFiltersModule.h"
#include "vtkMultiBlockDataSetAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkDualSheetIntersect : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkDualSheetIntersect* New();
  vtkTypeMacro(vtkDualSheetIntersect, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // C1: smallest angle (degrees) between intersecting sheets; < 0: the configuration's, else 20.
  vtkSetMacro(MinimumAngle, double);
  vtkGetMacro(MinimumAngle, double);
  // C2: distance under which dual vertices of different triplets count as one location;
  // <= 0: the configuration's, else the mean tet edge length.
  vtkSetMacro(C2Distance, double);
  vtkGetMacro(C2Distance, double);
  // Sheet patches (split by Algorithm 1) are for viewing; off saves time during drags.
  vtkSetMacro(ComputeSheetPatches, bool);
  vtkGetMacro(ComputeSheetPatches, bool);
  vtkBooleanMacro(ComputeSheetPatches, bool);

  // After an update: the number of violations found, and of warnings (limits on the mesh's
  // quality that leave the configuration valid).
  vtkGetMacro(NumberOfDiagnostics, int);
  vtkGetMacro(NumberOfWarnings, int);

  void SetFeatureGraphConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkDualSheetIntersect();
  ~vtkDualSheetIntersect() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumAngle = -1;
  double C2Distance = -1;
  bool ComputeSheetPatches = true;
  int NumberOfDiagnostics = 0;
  int NumberOfWarnings = 0;

private:
  vtkDualSheetIntersect(const vtkDualSheetIntersect&) = delete;
  void operator=(const vtkDualSheetIntersect&) = delete;
};

#endif
