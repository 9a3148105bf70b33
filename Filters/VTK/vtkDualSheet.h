// SPDX-License-Identifier: AGPL-3.0-or-later
// A dual sheet (paper section 3): the zero set of an implicit function, discretized piecewise
// linearly over the domain's tets (section 5.2). Chain one per sheet after Dual Sheet Domain;
// each adds its point array "DualSheet <id>" and its row of sheet metadata. Any
// vtkImplicitFunction can be a sheet; its positive side is the sheet's front.
// Output 0: the domain with the sheet added; 1: the sheet's zero isosurface inside the domain.
#ifndef vtkDualSheet_h
#define vtkDualSheet_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class vtkDoubleArray;
class vtkImplicitFunction;

namespace dsm
{
struct SheetSpec;
}

class DUALSHEETFILTERS_EXPORT vtkDualSheet : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDualSheet* New();
  vtkTypeMacro(vtkDualSheet, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetImplicitFunction(vtkImplicitFunction* function);
  vtkGetObjectMacro(ImplicitFunction, vtkImplicitFunction);

  // -1: the number of sheets already in the input (0, 1, 2, ... along a chain).
  vtkSetMacro(SheetId, int);
  vtkGetMacro(SheetId, int);
  vtkSetStringMacro(SheetName);
  vtkGetStringMacro(SheetName);
  // Layout-edge subdivisions on the front (positive) and back side (paper section 4.2).
  vtkSetClampMacro(FrontSubdivisions, int, 1, VTK_INT_MAX);
  vtkGetMacro(FrontSubdivisions, int);
  vtkSetClampMacro(BackSubdivisions, int, 1, VTK_INT_MAX);
  vtkGetMacro(BackSubdivisions, int);

  // Moving the function re-executes the sheet and all that depends on it.
  vtkMTimeType GetMTime() override;

protected:
  vtkDualSheet();
  ~vtkDualSheet() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Fills one value per domain point; returns false after reporting an error.
  virtual bool EvaluateSheet(vtkUnstructuredGrid* domain, vtkDoubleArray* values);
  // The sheet's type and parameters as in a configuration file; false when the function has no
  // type there (then the configuration cannot be saved).
  virtual bool DescribeSheet(dsm::SheetSpec& spec);

  vtkImplicitFunction* ImplicitFunction = nullptr;
  int SheetId = -1;
  char* SheetName = nullptr;
  int FrontSubdivisions = 1;
  int BackSubdivisions = 1;

private:
  vtkDualSheet(const vtkDualSheet&) = delete;
  void operator=(const vtkDualSheet&) = delete;
};

#endif
