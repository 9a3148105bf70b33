// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheetConfigurationWriter.h"

#include "DualSheetConversion.h"
#include "dsm/AtomicWrite.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <filesystem>

vtkStandardNewMacro(vtkDualSheetConfigurationWriter);

vtkDualSheetConfigurationWriter::~vtkDualSheetConfigurationWriter()
{
  this->SetFileName(nullptr);
}

int vtkDualSheetConfigurationWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkDualSheetConfigurationWriter::WriteData()
{
  try
  {
    if (!this->FileName || !*this->FileName)
      throw dsm::InputError("no file name given");
    auto* domain = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
    auto* settings = domain ? vtkStringArray::SafeDownCast(domain->GetFieldData()->GetAbstractArray("DomainSettings")) : nullptr;
    if (!settings)
      throw dsm::InputError("the input is not a dual-sheet domain: save the output of a Dual Sheet filter or of the configuration reader");
    const std::filesystem::path json = this->FileName;
    const std::filesystem::path directory = std::filesystem::absolute(json).parent_path();
    dsm::SheetConfiguration config = dsm::ParseSheetConfiguration(settings->GetValue(0), directory.string(), "the domain's settings");
    if (domain->GetFieldData()->GetArray("DualSheetThresholds"))
      config.Thresholds = dsm::vtk::ReadThresholds(domain);
    const dsm::vtk::SheetArrays sheets = dsm::vtk::ReadSheets(domain);
    auto* specs = vtkStringArray::SafeDownCast(domain->GetFieldData()->GetAbstractArray("DualSheetSpecs"));
    for (size_t i = 0; i < sheets.Ids.size(); ++i)
    {
      const std::string spec = specs && vtkIdType(i) < specs->GetNumberOfValues() ? specs->GetValue(vtkIdType(i)) : "";
      if (spec.empty())
        throw dsm::InputError("sheet " + std::to_string(i) + " (id " + std::to_string(sheets.Ids[i]) + ", '" + sheets.Names[i] +
          "') has a function the configuration format cannot describe (use plane, sphere, cylinder, freeform, sketch or offset)");
      config.Sheets.push_back(dsm::ParseSheetSpec(spec, i));
    }
    // The boundary goes next to the file: the configuration then opens anywhere.
    std::filesystem::path surface = json;
    surface.replace_extension(".off");
    config.SurfacePath = std::filesystem::absolute(surface).string();
    // Each through a temporary file: a failed save leaves the earlier one as it was.
    const dsm::SurfaceMesh boundary = dsm::WithoutUnusedVertices(dsm::vtk::BoundaryOf(dsm::vtk::ToTetMesh(domain)));
    dsm::WriteAtomically(config.SurfacePath, [&](const std::string& name) {
      dsm::WriteOFF(boundary, name);
      return true;
    });
    dsm::SaveSheetConfiguration(config, json.string());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkDualSheetConfigurationWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
