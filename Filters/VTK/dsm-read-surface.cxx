// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-read-surface: a surface file read by VTK's readers in a program of its own, started by
// dsm::vtk::ReadSurfaceFile: some of those readers abort on a broken file (the PLY reader's
// assertions), which must not end ParaView. What is wrong comes back as the error message.
#include "DualSheetConversion.h"
#include "dsm/Isolated.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

int main()
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow::SetGlobalWarningDisplay(0); // the parent reports the failure
  return dsm::ChildMain(dsm::vtk::ReadSurfaceRequest);
}
