// SPDX-License-Identifier: AGPL-3.0-or-later
// Parallel runs (mpiexec pvbatch, a pvserver of several ranks): every filter of the chain works
// on the whole surface, domain or mesh, on the first rank. Each gathers its input's pieces there
// (the readers make all of it there; a surface the user redistributed comes back whole), and on
// the other ranks leaves its outputs empty without an error. Serial runs pass through untouched.
// Harmonic Primalize also spreads the 2D and 3D maps over the ranks (MapsOverRanks, below).
#pragma once

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkSmartPointer.h>

#include "dsm/Primalization.h"

#include <string>
#include <vector>

namespace dsm
{
namespace vtk
{
bool IsFirstRank();

// The ranks of this run on this machine, which share its cores: the MPI launcher's count of
// local ranks (Open MPI's OMPI_COMM_WORLD_LOCAL_SIZE, MPICH's MPI_LOCALNRANKS), else every
// rank of the run (mpiexec on one workstation); 1 in a serial run.
int RanksOnThisMachine();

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

// The first rank's `input` (its whole input, WholeOnFirstRank) on every rank, as T; nullptr on
// every rank where the first has none. A collective. Serial: `input`.
vtkSmartPointer<vtkDataObject> BroadcastFromFirstRank(vtkDataObject* input, int dataType);
template <class T>
T* WholeOnEveryRank(T* input, vtkSmartPointer<vtkDataObject>& holder)
{
  holder = BroadcastFromFirstRank(input, vtkSmartPointer<T>::New()->GetDataObjectType());
  return T::SafeDownCast(holder);
}

// The dual faces' 2D maps and the dual cells' 3D maps spread over the ranks of a parallel run
// (dsm::MapSharing): faces and cells split by their size (the largest first, each to the least
// loaded rank); each attempt's face maps go to every rank, the cell maps to the first rank, which
// goes on to the lattice. Every rank runs the same check and refinement on the same whole input.
// Inactive in a serial run. Arm() before the maps are computed: from there every exchange starts
// with every rank's header (what it sends, or that it has stopped), so the ranks agree on what
// comes next. A rank that fails sends "stopped" (at the latest when this object goes); then the
// sharing ends on every rank: the first maps what it has not received itself, the others stop
// (dsm::Aborted, which their filter takes quietly). Ranks that ask for different exchanges (they
// refined differently) end it the same way.
class MapsOverRanks
{
public:
  MapsOverRanks();
  ~MapsOverRanks();
  MapsOverRanks(const MapsOverRanks&) = delete;
  MapsOverRanks& operator=(const MapsOverRanks&) = delete;
  bool Active() const { return this->Ranks > 1; }
  // The first rank's `value` on every rank (a decision all must share). A collective.
  bool Agree(bool value) const;
  void Arm() { this->Armed = this->Active(); }
  // Empty where inactive.
  dsm::MapSharing Sharing();

private:
  enum class Kind : int
  {
    Stopped = 0,
    Faces = 1,
    Cells = 2
  };
  std::vector<std::string> Exchange(Kind kind, const std::string& share);
  int Ranks = 1;
  bool Armed = false;
};
}
}
