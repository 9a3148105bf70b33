// SPDX-License-Identifier: AGPL-3.0-or-later
// What the command-line tools share: running a pipeline stage with progress lines and timing.
#pragma once

#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

namespace dsmcli
{
// Progress lines for long stages: "  vtkDualSheetRefine 40%".
inline void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  const double p = *static_cast<double*>(callData);
  int& last = *static_cast<int*>(clientData);
  const int percent = static_cast<int>(p * 100);
  if (percent >= last + 20 || (percent == 100 && last < 100))
  {
    std::printf("  %s %d%%\n", caller->GetClassName(), percent);
    std::fflush(stdout);
    last = percent;
  }
}

// Runs one stage; false if it failed (its error has been printed).
inline bool Stage(const char* name, vtkAlgorithm* algorithm)
{
  int last = -100;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(OnProgress);
  progress->SetClientData(&last);
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  const auto start = std::chrono::steady_clock::now();
  std::printf("%s...\n", name);
  const bool ok = algorithm->GetExecutive()->Update() != 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %.3f s%s\n", name, seconds, ok ? "" : " (failed)");
  algorithm->RemoveObserver(tag);
  return ok;
}

// Reads the configuration into `reader` and runs `intersect` on it: 0 when the configuration
// is valid, 1 for bad input, 2 for an invalid configuration (after printing why).
inline int ReadAndCheck(const std::string& config, double tetEdgeLength, vtkDualSheetConfigurationReader* reader,
  vtkDualSheetIntersect* intersect)
{
  reader->SetFileName(config.c_str());
  reader->SetTargetEdgeLength(tetEdgeLength);
  if (!Stage("domain and sheets", reader))
    return 1;
  auto domain = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  std::printf("  %lld points, %lld tets\n", static_cast<long long>(domain->GetNumberOfPoints()),
    static_cast<long long>(domain->GetNumberOfCells()));
  intersect->SetInputConnection(0, reader->GetOutputPort(0));
  intersect->SetInputConnection(1, reader->GetOutputPort(1));
  if (!Stage("topology extraction", intersect))
    return 1;
  if (intersect->GetNumberOfDiagnostics() > 0)
  {
    std::printf("INVALID sheet configuration: %d violation(s); see the messages above.\n",
      intersect->GetNumberOfDiagnostics());
    return 2;
  }
  return 0;
}

// Parses "CONFIG -o OUTPUT [--option value ...]" with the options in `values` (each fills its
// string). Returns -1 to go on, else the exit code: 0 after --help, 1 for a bad command line.
inline int ParseArguments(int argc, char* argv[], std::string& config, std::string& output,
  const std::map<std::string, std::string*>& values, void (*usage)())
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto option = values.find(a);
    if ((a == "-o" || a == "--output") && i + 1 < argc)
      output = argv[++i];
    else if (option != values.end() && i + 1 < argc)
      *option->second = argv[++i];
    else if (a == "-h" || a == "--help")
    {
      usage();
      return 0;
    }
    else if (config.empty() && !a.empty() && a[0] != '-')
      config = a;
    else
    {
      usage();
      return 1;
    }
  }
  if (config.empty() || output.empty())
  {
    usage();
    return 1;
  }
  return -1;
}

// A number given on the command line; false (after saying so) when it is not one.
template <class T>
bool ParseNumber(const std::string& text, const char* option, T& value)
{
  if (text.empty())
    return true;
  try
  {
    size_t used = 0;
    value = static_cast<T>(std::stod(text, &used));
    if (used == text.size())
      return true;
  }
  catch (const std::exception&)
  {
  }
  std::fprintf(stderr, "%s: '%s' is not a number\n", option, text.c_str());
  return false;
}
}
