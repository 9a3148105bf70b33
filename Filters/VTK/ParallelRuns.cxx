// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ParallelRuns.h"

#include "DualSheetConversion.h"

#include <vtkAppendFilter.h>
#include <vtkAppendPolyData.h>
#include <vtkBoundingBox.h>
#include <vtkCleanPolyData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObjectTypes.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace dsm
{
namespace vtk
{
namespace
{
vtkMultiProcessController* Parallel()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

bool IsEmpty(vtkDataObject* data)
{
  auto* set = vtkDataSet::SafeDownCast(data);
  return !set || set->GetNumberOfPoints() == 0;
}

// Points of two pieces closer than this fraction of the whole's diagonal are one (a seam computed
// on both sides differs in the last bits: a sphere source's pieces by 1e-17).
constexpr double SeamTolerance = 1e-10;

vtkSmartPointer<vtkDataObject> Merge(const std::vector<vtkDataObject*>& pieces)
{
  vtkBoundingBox box;
  for (vtkDataObject* p : pieces)
  {
    double bounds[6];
    vtkDataSet::SafeDownCast(p)->GetBounds(bounds);
    box.AddBounds(bounds);
  }
  const double tolerance = SeamTolerance * box.GetDiagonalLength();
  vtkSmartPointer<vtkDataObject> merged;
  if (vtkPolyData::SafeDownCast(pieces[0]))
  {
    vtkNew<vtkAppendPolyData> append;
    for (vtkDataObject* p : pieces)
      append->AddInputData(vtkPolyData::SafeDownCast(p));
    vtkNew<vtkCleanPolyData> clean; // the pieces' shared points, once
    clean->SetInputConnection(append->GetOutputPort());
    clean->ToleranceIsAbsoluteOn();
    clean->SetAbsoluteTolerance(tolerance);
    clean->ConvertLinesToPointsOff();
    clean->ConvertPolysToLinesOff();
    clean->ConvertStripsToPolysOff();
    clean->Update();
    merged = clean->GetOutputDataObject(0);
  }
  else
  {
    vtkNew<vtkAppendFilter> append;
    append->MergePointsOn();
    append->SetTolerance(tolerance);
    for (vtkDataObject* p : pieces)
      append->AddInputData(p);
    append->Update();
    merged = append->GetOutputDataObject(0);
  }
  merged->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
  return merged;
}
}

int RanksOnThisMachine()
{
  for (const char* name : { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS" })
    if (const char* value = std::getenv(name); value && std::atoi(value) > 0)
      return std::atoi(value);
  vtkMultiProcessController* controller = Parallel();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

bool IsFirstRank()
{
  vtkMultiProcessController* controller = Parallel();
  return !controller || controller->GetLocalProcessId() == 0;
}

vtkSmartPointer<vtkDataObject> GatherOnFirstRank(vtkDataObject* input)
{
  vtkMultiProcessController* controller = Parallel();
  if (!input || !controller)
    return input;
  if (vtkCompositeDataSet::SafeDownCast(input))
    return IsFirstRank() ? input : nullptr;
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->Gather(input, pieces, 0);
  if (!IsFirstRank())
    return nullptr;
  std::vector<vtkDataObject*> full;
  if (!IsEmpty(input))
    full.push_back(input);
  for (size_t rank = 1; rank < pieces.size(); ++rank)
    if (!IsEmpty(pieces[rank]))
      full.push_back(pieces[rank]);
  if (full.size() <= 1)
    return full.empty() ? input : full[0];
  return Merge(full);
}

bool WorksOnThisRank(vtkAlgorithm* algorithm)
{
  if (IsFirstRank())
    return true;
  ClearOutputs(algorithm);
  return false;
}

std::string BroadcastFromFirstRank(const std::string& text)
{
  vtkMultiProcessController* controller = Parallel();
  if (!controller)
    return text;
  vtkIdType length = static_cast<vtkIdType>(text.size());
  controller->Broadcast(&length, 1, 0);
  std::string received = IsFirstRank() ? text : std::string(size_t(length), '\0');
  if (length > 0)
    controller->Broadcast(received.data(), length, 0);
  return received;
}

vtkSmartPointer<vtkDataObject> BroadcastFromFirstRank(vtkDataObject* input, int dataType)
{
  vtkMultiProcessController* controller = Parallel();
  if (!controller)
    return input;
  int present = IsFirstRank() && input ? 1 : 0;
  controller->Broadcast(&present, 1, 0);
  if (!present)
    return nullptr;
  vtkSmartPointer<vtkDataObject> object = IsFirstRank() ? vtkSmartPointer<vtkDataObject>(input)
                                                        : vtkSmartPointer<vtkDataObject>::Take(vtkDataObjectTypes::NewDataObject(dataType));
  controller->Broadcast(object, 0);
  return object;
}

MapsOverRanks::MapsOverRanks()
{
  if (vtkMultiProcessController* controller = Parallel())
    this->Ranks = controller->GetNumberOfProcesses();
}

MapsOverRanks::~MapsOverRanks()
{
  if (this->Armed)
    this->Exchange(Kind::Stopped, std::string()); // failed before the end of the maps
}

bool MapsOverRanks::Agree(bool value) const
{
  int v = value ? 1 : 0;
  if (vtkMultiProcessController* controller = Parallel())
    controller->Broadcast(&v, 1, 0);
  return v != 0;
}

dsm::MapSharing MapsOverRanks::Sharing()
{
  if (!this->Active())
    return {};
  vtkMultiProcessController* controller = Parallel();
  const int rank = controller->GetLocalProcessId(), ranks = this->Ranks;
  return { [this] { return this->Armed; },
    [rank, ranks](const std::vector<size_t>& sizes) {
      // The largest first, each to the rank with the least so far (ties: the lower rank, the
      // lower index): the same split on every rank.
      std::vector<size_t> order(sizes.size());
      std::iota(order.begin(), order.end(), size_t(0));
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return sizes[a] > sizes[b]; });
      std::vector<size_t> load(size_t(ranks), 0);
      std::vector<char> mine(sizes.size(), 0);
      for (size_t i : order)
      {
        const size_t least = size_t(std::min_element(load.begin(), load.end()) - load.begin());
        load[least] += sizes[i];
        mine[i] = least == size_t(rank) ? 1 : 0;
      }
      return mine;
    },
    [this](const std::string& share) { return this->Exchange(Kind::Faces, share); },
    [this](const std::string& share) { return this->Exchange(Kind::Cells, share); } };
}

std::vector<std::string> MapsOverRanks::Exchange(Kind kind, const std::string& share)
{
  vtkMultiProcessController* controller = Parallel();
  if (!this->Armed || !controller)
    return {};
  const size_t ranks = size_t(this->Ranks);
  const vtkIdType header[2] = { static_cast<vtkIdType>(kind), static_cast<vtkIdType>(share.size()) };
  std::vector<vtkIdType> headers(2 * ranks, 0);
  controller->AllGather(header, headers.data(), 2);
  std::vector<vtkIdType> lengths(ranks, 0), offsets(ranks, 0);
  bool agreed = true;
  vtkIdType total = 0;
  for (size_t r = 0; r < ranks; ++r)
  {
    agreed = agreed && headers[2 * r] == header[0];
    lengths[r] = headers[2 * r + 1];
    offsets[r] = total;
    total += lengths[r];
  }
  const int self = controller->GetLocalProcessId();
  if (kind == Kind::Stopped || !agreed || kind == Kind::Cells)
    this->Armed = false; // the last exchange
  if (kind == Kind::Stopped)
    return {};
  if (!agreed)
  {
    if (!IsFirstRank())
      throw dsm::Aborted(); // the first rank goes on alone
    return std::vector<std::string>(ranks - 1); // nothing received: it maps those itself
  }
  std::string all(kind == Kind::Faces || IsFirstRank() ? size_t(total) : 0, '\0');
  if (kind == Kind::Faces)
    controller->AllGatherV(share.data(), &all[0], header[1], lengths.data(), offsets.data());
  else
    controller->GatherV(share.data(), IsFirstRank() ? &all[0] : nullptr, header[1], lengths.data(), offsets.data(), 0);
  if (kind == Kind::Cells && !IsFirstRank())
    return {}; // the first rank goes on
  std::vector<std::string> others;
  for (size_t r = 0; r < ranks; ++r)
    if (int(r) != self)
      others.push_back(all.substr(size_t(offsets[r]), size_t(lengths[r])));
  return others;
}
}
}
