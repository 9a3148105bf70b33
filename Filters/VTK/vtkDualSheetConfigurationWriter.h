// SPDX-License-Identifier: AGPL-3.0-or-later
// Saves the sheet configuration of a domain with sheets (the output of a Dual Sheet filter or of
// the configuration reader) as a configuration file (Data/README.md), with the domain's boundary
// next to it as <name>.off so that the file stands on its own. Fails, naming the sheet, when a
// sheet's function has no type in the file format.
#ifndef vtkDualSheetConfigurationWriter_h
#define vtkDualSheetConfigurationWriter_h

#include "DualSheetFiltersModule.h"
#include "vtkWriter.h"

class DUALSHEETFILTERS_EXPORT vtkDualSheetConfigurationWriter : public vtkWriter
{
public:
  static vtkDualSheetConfigurationWriter* New();
  vtkTypeMacro(vtkDualSheetConfigurationWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkDualSheetConfigurationWriter() = default;
  ~vtkDualSheetConfigurationWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;

private:
  vtkDualSheetConfigurationWriter(const vtkDualSheetConfigurationWriter&) = delete;
  void operator=(const vtkDualSheetConfigurationWriter&) = delete;
};

#endif
