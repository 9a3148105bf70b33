// SPDX-License-Identifier: AGPL-3.0-or-later
// Reads an OFF surface (polygons fan-triangulated). A malformed file is an error naming its line.
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "DualSheetFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
