// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkOFFReader.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/SurfaceIO.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkOFFReader);

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkOFFReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName given.");
    return 0;
  }
  if (!dsm::vtk::IsFirstRank()) // a parallel run: the surface is read on the first rank
    return 1;
  try
  {
    vtkPolyData::GetData(outputVector)->ShallowCopy(dsm::vtk::FromSurface(dsm::ReadOFF(this->FileName)));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
