// SPDX-License-Identifier: AGPL-3.0-or-later
// Reads a sheet-configuration file (JSON, see Data/README.md): prepares the domain of its
// surface as Dual Sheet Domain does and adds every sheet as Dual Sheet would.
// Output 0: the domain with all sheets; 1: feature graph; 2: boundary with the 4-RoSy field.
#ifndef vtkDualSheetConfigurationReader_h
#define vtkDualSheetConfigurationReader_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkDualSheetConfigurationReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDualSheetConfigurationReader* New();
  vtkTypeMacro(vtkDualSheetConfigurationReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  // > 0 overrides the file's target_edge_length.
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  // > 0 overrides the file's tets_across_walls: where the material is thinner than this many tets,
  // smaller tets there (dsm::TetrahedralizeOptions::TetsAcrossWalls).
  vtkSetClampMacro(TetsAcrossWalls, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TetsAcrossWalls, double);
  // The most tets the domain may need (dsm::TetrahedralizeOptions::MaximumTets).
  vtkSetClampMacro(MaximumTets, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumTets, double);
  // > 0: TetGen (its own process) is stopped past this many seconds.
  vtkSetClampMacro(TetGenTimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TetGenTimeLimit, double);

protected:
  vtkDualSheetConfigurationReader();
  ~vtkDualSheetConfigurationReader() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double TargetEdgeLength = 0;
  double TetsAcrossWalls = 0;
  double MaximumTets = 2e7; // dsm::DefaultMaximumTets
  double TetGenTimeLimit = 0;

private:
  vtkDualSheetConfigurationReader(const vtkDualSheetConfigurationReader&) = delete;
  void operator=(const vtkDualSheetConfigurationReader&) = delete;
};

#endif
