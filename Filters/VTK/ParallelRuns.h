// SPDX-License-Identifier: AGPL-3.0-or-later
// Parallel runs (mpiexec pvbatch, a pvserver of several ranks): every filter of the chain works
// on the whole surface, domain or mesh, on the first rank. Each gathers its input's pieces there
// (the readers make all of it there; a surface the user redistributed comes back whole), and on
// the other ranks leaves its outputs empty without an error. Serial runs pass through untouched.
#pragma once

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkSmartPointer.h>

#include <string>

namespace dsm
{
namespace vtk
{
bool IsFirstRank();

// A filter's first step in a parallel run: false on the ranks after the first, whose outputs it
// clears (the filter then returns 1: an empty piece is no error).
bool WorksOnThisRank(vtkAlgorithm* algorithm);

// Every rank's piece of `input` on the first rank: the first rank's own object where the other
// pieces are empty, else the non-empty pieces merged (coincident points joined, the first one's
// field data); nullptr on the other ranks. Serial: `input`. A collective: every rank calls it,
// before anything that may throw. Composite data is not gathered (returned on the first rank).
vtkSmartPointer<vtkDataObject> GatherOnFirstRank(vtkDataObject* input);

// `input` gathered, as T, on the first rank; nullptr on the others (and for no input).
template <class T>
T* WholeOnFirstRank(T* input, vtkSmartPointer<vtkDataObject>& holder)
{
  holder = GatherOnFirstRank(input);
  return T::SafeDownCast(holder);
}

// The first rank's text, on every rank (the validator's verdict). A collective.
std::string BroadcastFromFirstRank(const std::string& text);
}
}
