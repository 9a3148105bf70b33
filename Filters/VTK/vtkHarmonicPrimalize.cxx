// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHarmonicPrimalize.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/Primalization.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <map>

vtkStandardNewMacro(vtkHarmonicPrimalize);

// The maps depend on the tets, the sheets' values and the features; subdivisions do not enter
// them. The raw input arrays are kept to tell, cheaply, whether the input changed.
struct vtkHarmonicPrimalize::Cache
{
  std::vector<double> RawPoints;
  std::vector<long long> RawCells;
  dsm::SheetValues Values;
  dsm::PrimalizationMaps Maps;
  dsm::AdjustedLattice Adjusted; // the last run's, kept while WarmStart is on
  bool FeaturesKnown = true; // a feature graph was connected (the checks depend on it)
  int LocalRefinementRounds = 0; // with which the maps were made
  bool Valid = false;
  std::string Timings;
};

vtkHarmonicPrimalize::vtkHarmonicPrimalize()
  : MinimumScaledJacobian(dsm::DefaultScaledJacobianFloor)
  , Maps(std::make_unique<Cache>())
{
  this->SetNumberOfInputPorts(2);
  dsm::vtk::UseSMPTools();
}

int vtkHarmonicPrimalize::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  if (port == 1)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkHarmonicPrimalize::~vtkHarmonicPrimalize() = default;

void vtkHarmonicPrimalize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubdivisionOverride: " << this->SubdivisionOverride << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "ShapeOptimizationRounds: " << this->ShapeOptimizationRounds << "\n";
  os << indent << "NestedStartHexes: " << this->NestedStartHexes << "\n";
  os << indent << "WarmStart: " << this->WarmStart << "\n";
  os << indent << "MinimumScaledJacobian: " << this->MinimumScaledJacobian << "\n";
  os << indent << "AllowMissingFeatures: " << this->AllowMissingFeatures << "\n";
  os << indent << "LocalRefinementRounds: " << this->LocalRefinementRounds << "\n";
  os << indent << "RemeshFoldedCells: " << this->RemeshFoldedCells << "\n";
  os << indent << "MaximumHexes: " << this->MaximumHexes << "\n";
  os << indent << "QualityThreshold: " << this->QualityThreshold << "\n";
  os << indent << "ReusedMaps: " << this->ReusedMaps << "\n";
  os << indent << "Report: " << this->Report << "\n";
}

const char* vtkHarmonicPrimalize::GetTimings() const
{
  return this->Maps->Timings.c_str();
}

vtkUnstructuredGrid* vtkHarmonicPrimalize::GetRefusedMesh()
{
  return this->RefusedMesh;
}

namespace
{
// The hex mesh with its layout cell and dual cell per hex and each point's layout element, as
// numeric element codes (no string arrays: meshio and the solver converters refuse them).
vtkSmartPointer<vtkUnstructuredGrid> MeshGrid(const dsm::PrimalizationResult& result, const std::vector<int>& sheetIds)
{
  const dsm::HexMesh& hexes = result.Mesh;
  vtkSmartPointer<vtkUnstructuredGrid> grid = dsm::vtk::FromHexMesh(hexes.Points, hexes.Hexes);
  vtkNew<vtkIntArray> layoutCellId;
  layoutCellId->SetName("LayoutCellId");
  std::map<dsm::ElementCode, int> ids;
  for (size_t h = 0; h < hexes.HexLayoutCell.size(); ++h)
    layoutCellId->InsertNextValue(ids.emplace(hexes.HexLayoutCell[h], int(ids.size())).first->second);
  grid->GetCellData()->AddArray(dsm::vtk::ElementCodeArray("LayoutCell", hexes.HexLayoutCell, sheetIds));
  grid->GetCellData()->AddArray(dsm::vtk::ElementCodeArray("DualCell", hexes.HexDualCell, sheetIds));
  grid->GetCellData()->AddArray(layoutCellId);
  grid->GetPointData()->AddArray(dsm::vtk::ElementCodeArray("LayoutElement", hexes.PointLayoutElement, sheetIds));
  if (result.Accepted())
    dsm::vtk::AddBoundaryPatches(grid, result.Boundary);
  return grid;
}
}

int vtkHarmonicPrimalize::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  this->RefusedMesh = nullptr;
  this->Report.clear();
  vtkSmartPointer<vtkDataObject> wholeDomain, wholeFeatures;
  vtkUnstructuredGrid* domain = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), wholeDomain);
  vtkPolyData* featureInput = dsm::vtk::WholeOnFirstRank(vtkPolyData::GetData(inputVector[1]), wholeFeatures);
  // In a parallel run every rank maps its share of the dual faces and cells (ParallelRuns.h): each needs
  // the whole input; the first rank makes the mesh and reports, the others' outputs stay empty.
  dsm::vtk::MapsOverRanks ranks;
  if (ranks.Active())
  {
    domain = dsm::vtk::WholeOnEveryRank(domain, wholeDomain);
    featureInput = dsm::vtk::WholeOnEveryRank(featureInput, wholeFeatures);
  }
  else if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  const bool first = dsm::vtk::IsFirstRank();
  try
  {
    if (!domain || domain->GetNumberOfPoints() == 0)
      throw dsm::InputError("the domain is empty (connect a domain with sheets)");
    // The maps depend on the input's points, cells and sheet values: compare those raw arrays,
    // which is cheap, before converting anything.
    vtkDataArray* inputPoints = domain->GetPoints()->GetData();
    vtkDataArray* connectivity = domain->GetCells()->GetConnectivityArray();
    std::vector<double> rawPoints(inputPoints->GetNumberOfValues());
    for (vtkIdType i = 0; i < inputPoints->GetNumberOfValues(); ++i)
      rawPoints[i] = inputPoints->GetComponent(i / 3, i % 3);
    std::vector<long long> rawCells(connectivity->GetNumberOfValues());
    for (vtkIdType i = 0; i < connectivity->GetNumberOfValues(); ++i)
      rawCells[i] = static_cast<long long>(connectivity->GetComponent(i, 0));
    const dsm::vtk::SheetArrays sheets = dsm::vtk::ReadSheets(domain);
    const dsm::FeatureGraph features = dsm::vtk::ToFeatureGraph(featureInput);
    Cache& cache = *this->Maps;
    this->ReusedMaps = cache.Valid && cache.RawPoints == rawPoints && cache.RawCells == rawCells &&
      cache.Values == sheets.Values && cache.Maps.Features.Nodes == features.Nodes &&
      cache.Maps.Features.Arcs == features.Arcs && cache.FeaturesKnown == (featureInput != nullptr) &&
      (cache.Maps.DomainPointsAdded == 0 || cache.LocalRefinementRounds == this->LocalRefinementRounds) &&
      cache.Maps.FoldedCellsRemeshed == this->RemeshFoldedCells;
    // The first rank's cache decides. Before it, only what fails alike on every rank (the same
    // input); an abort may be seen by one rank only, so it is looked at after.
    this->ReusedMaps = ranks.Agree(this->ReusedMaps);
    if (!this->ReusedMaps)
      ranks.Arm(); // from here every rank takes part in the exchange, even one that stops
    dsm::vtk::ProgressOf(this)(0); // an abort set before the run starts
    if (!this->ReusedMaps)
    {
      cache.Valid = false;
      cache.Adjusted = {};
      dsm::ConfigurationThresholds thresholds = dsm::vtk::ReadThresholds(domain);
      thresholds.FeaturesKnown = featureInput != nullptr;
      const dsm::TetMesh tets = dsm::vtk::ToTetMesh(domain);
      dsm::LocalRefinementOptions local;
      local.Rounds = this->LocalRefinementRounds;
      if (local.Rounds > 0)
        local.Evaluate = dsm::vtk::SheetEvaluatorOf(sheets, tets);
      cache.Maps = dsm::ComputePrimalizationMaps(tets, sheets.Values, sheets.Ids, features, thresholds,
        dsm::vtk::ProgressOf(this, 0, dsm::MapsShareOfProgress), local, ranks.Sharing(),
        dsm::CellMapUntangling(this->RemeshFoldedCells));
      cache.RawPoints = std::move(rawPoints);
      cache.RawCells = std::move(rawCells);
      cache.Values = sheets.Values;
      cache.FeaturesKnown = thresholds.FeaturesKnown;
      cache.LocalRefinementRounds = this->LocalRefinementRounds;
      cache.Valid = true;
    }
    if (!first)
    {
      dsm::vtk::ClearOutputs(this); // its share is with the first rank
      return 1;
    }
    dsm::PrimalizationOptions options;
    options.TargetEdgeLength = this->TargetEdgeLength;
    options.SubdivisionOverride = this->SubdivisionOverride;
    options.Adjustment.SmoothingIterations = this->SmoothingIterations;
    options.Adjustment.ShapeOptimizationRounds = this->ShapeOptimizationRounds;
    options.Adjustment.NestedStartHexes = this->NestedStartHexes;
    options.Adjustment.ScaledJacobianFloor = this->MinimumScaledJacobian;
    options.AllowMissingFeatures = this->AllowMissingFeatures;
    options.MaximumHexes = this->MaximumHexes;
    options.QualityThreshold = this->QualityThreshold;
    dsm::AdjustedLattice adjusted;
    const dsm::PrimalizationResult result = dsm::PrimalizeWithMaps(cache.Maps, sheets.Subdivisions, options,
      dsm::vtk::ProgressOf(this, this->ReusedMaps ? 0 : dsm::MapsShareOfProgress, 1),
      this->WarmStart && this->ReusedMaps ? &cache.Adjusted : nullptr, this->WarmStart ? &adjusted : nullptr);
    cache.Adjusted = std::move(adjusted);
    cache.Timings = "threads: " + dsm::vtk::CoresForThisUpdate::Describe() + "\n" +
      (this->ReusedMaps ? std::string("maps reused\n") : cache.Maps.Timings) + result.Timings;
    this->Report = result.Report.Describe();
    if (!result.Accepted())
    {
      this->RefusedMesh = MeshGrid(result, sheets.Ids);
      this->RefusedMesh->GetCellData()->AddArray(dsm::vtk::ScaledJacobianArray(this->RefusedMesh));
      throw dsm::InputError(result.Refusal);
    }
    if (!result.Warning.empty())
      vtkWarningMacro(<< result.Warning);
    output->ShallowCopy(MeshGrid(result, sheets.Ids));
    // The configuration's boundary groups go with the mesh to the solver formats (vtkHexMeshWriter).
    if (vtkAbstractArray* groups = domain->GetFieldData()->GetAbstractArray("BoundaryGroups"))
      output->GetFieldData()->AddArray(groups);
    vtkNew<vtkIntArray> reused;
    reused->SetName("ReusedMaps");
    reused->InsertNextValue(this->ReusedMaps ? 1 : 0);
    output->GetFieldData()->AddArray(reused);
    vtkNew<vtkIntArray> inverted; // the lattice's maps, not the mesh: the final adjustment untangled it
    inverted->SetName("InvertedMapTets");
    inverted->InsertNextValue(result.InvertedMapTets);
    output->GetFieldData()->AddArray(inverted);
  }
  catch (const dsm::Aborted&)
  {
    return first ? dsm::vtk::Stopped(this) : (dsm::vtk::ClearOutputs(this), 1);
  }
  catch (const std::exception& e)
  {
    dsm::vtk::ClearOutputs(this);
    if (!first)
      return 1; // the first rank reports what is wrong
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    return 0;
  }
  return 1;
}
