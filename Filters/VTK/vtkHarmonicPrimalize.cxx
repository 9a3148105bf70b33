// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHarmonicPrimalize.h"

#include "DualSheetConversion.h"
#include "dsm/HarmonicPrimalization.h"
#include "dsm/HexSmoothing.h"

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
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkHarmonicPrimalize);

// The maps depend on the tets and the sheets' values only; subdivisions do not enter them.
struct vtkHarmonicPrimalize::Cache
{
  std::vector<double> RawPoints;
  std::vector<long long> RawCells;
  dsm::SheetValues Values;
  dsm::SurfaceMesh Boundary;
  dsm::FeatureGraph Features;
  dsm::RefinedMesh Refined;
  std::vector<dsm::DualFaceMap> Faces;
  std::vector<dsm::DualCellMap> Cells;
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

const char* vtkHarmonicPrimalize::GetTimings() const
{
  return this->Maps->Timings.c_str();
}

int vtkHarmonicPrimalize::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  std::ostringstream timings;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    timings << stage << " " << std::chrono::duration<double>(now - clock).count() << " s\n";
    clock = now;
  };
  try
  {
    vtkUnstructuredGrid* domain = vtkUnstructuredGrid::GetData(inputVector[0]);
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
    const dsm::FeatureGraph features = dsm::vtk::ToFeatureGraph(vtkPolyData::GetData(inputVector[1]));
    Cache& cache = *this->Maps;
    this->ReusedMaps = cache.Valid && cache.RawPoints == rawPoints && cache.RawCells == rawCells &&
      cache.Values == sheets.Values && cache.Features.Nodes == features.Nodes && cache.Features.Arcs == features.Arcs;
    lap("input");
    if (!this->ReusedMaps)
    {
      cache.Valid = false;
      const dsm::TetMesh mesh = dsm::vtk::ToTetMesh(domain);
      // Only a valid configuration is primalized (paper section 4.1.1).
      const dsm::DualStructure dual = dsm::ExtractDualStructure(mesh, sheets.Values, { false, false });
      const auto diagnostics = dsm::CheckConfiguration(mesh, sheets.Values, sheets.Ids, dual, features, {});
      if (!diagnostics.empty())
        throw dsm::InputError("the sheet configuration is invalid:\n" + dsm::Describe(diagnostics));
      lap("topology check");
      cache.Refined = dsm::RefineConforming(mesh, sheets.Values, {}, [this](double p) { this->UpdateProgress(0.4 * p); });
      lap("refinement (7.1)");
      timings << "refined mesh " << cache.Refined.Tets.Points.size() << " points, " << cache.Refined.Tets.Tets.size() << " tets\n";
      cache.Faces = dsm::ParameterizeDualFaces(cache.Refined, features, [this](double p) { this->UpdateProgress(0.4 + 0.1 * p); });
      lap("2D parameterization (6.1)");
      cache.Cells = dsm::ParameterizeDualCells(cache.Refined, cache.Faces, [this](double p) { this->UpdateProgress(0.5 + 0.4 * p); });
      lap("3D parameterization (6.2, 6.3)");
      cache.RawPoints = std::move(rawPoints);
      cache.RawCells = std::move(rawCells);
      cache.Boundary = dsm::vtk::BoundaryOf(mesh);
      cache.Values = sheets.Values;
      cache.Features = features;
      cache.Valid = true;
    }
    std::vector<std::array<int, 2>> subdivisions = sheets.Subdivisions;
    if (this->TargetEdgeLength > 0)
      subdivisions = dsm::SubdivisionsForEdgeLength(cache.Refined, cache.Cells, int(sheets.Ids.size()), this->TargetEdgeLength);
    if (this->SubdivisionOverride > 0)
      for (auto& s : subdivisions)
        s = { this->SubdivisionOverride, this->SubdivisionOverride };
    dsm::HexMesh hexes = dsm::GenerateHexLattice(cache.Refined, cache.Cells, subdivisions,
      [this](double p) { this->UpdateProgress(0.9 + 0.1 * p); });
    lap("lattice (6.3, 7.2)");
    const dsm::SurfaceMesh& boundary = cache.Boundary;
    if (this->SmoothingIterations > 0)
    {
      const auto smoothing = dsm::SmoothHexMesh(hexes.Points, hexes.Hexes, boundary, features, this->SmoothingIterations);
      lap("smoothing (4.3)");
      timings << "min scaled Jacobian " << smoothing.MinScaledJacobianBefore << " -> " << smoothing.MinScaledJacobianAfter << "\n";
    }
    cache.Timings = timings.str(); // also when the mesh turns out invalid
    dsm::HexMeshReport report = dsm::ValidateHexMesh(hexes.Points, hexes.Hexes, this->MinimumScaledJacobian);
    if (!report.Valid())
      throw dsm::InputError("the hex mesh is not valid, so it is not output:\n" + report.Describe() + "\n" +
        dsm::DescribeInvertedHexes(hexes, cache.Cells));
    dsm::CheckAgainstSurface(report, hexes.Points, hexes.Hexes, boundary, features);
    if (!report.FeaturesKept())
    {
      if (!this->AllowMissingFeatures)
        throw dsm::InputError("the hex mesh misses features of the input, so it is not output (Allow Missing Features "
                              "lets it through):\n" + report.Describe());
      report.FeaturesRequired = false;
      vtkWarningMacro("The mesh misses features of the input (let through):\n" << report.Describe());
    }

    output->ShallowCopy(dsm::vtk::FromHexMesh(hexes.Points, hexes.Hexes));
    vtkNew<vtkStringArray> layoutCell;
    layoutCell->SetName("LayoutCell");
    vtkNew<vtkIntArray> layoutCellId;
    layoutCellId->SetName("LayoutCellId");
    vtkNew<vtkStringArray> dualCell;
    dualCell->SetName("DualCell");
    std::map<dsm::ElementCode, int> ids;
    for (size_t h = 0; h < hexes.Hexes.size(); ++h)
    {
      layoutCell->InsertNextValue(hexes.HexLayoutCell[h]);
      dualCell->InsertNextValue(hexes.HexDualCell[h]);
      layoutCellId->InsertNextValue(ids.emplace(hexes.HexLayoutCell[h], int(ids.size())).first->second);
    }
    output->GetCellData()->AddArray(layoutCell);
    output->GetCellData()->AddArray(dualCell);
    output->GetCellData()->AddArray(layoutCellId);
    vtkNew<vtkStringArray> origin;
    origin->SetName("LayoutElement");
    for (const auto& code : hexes.PointLayoutElement)
      origin->InsertNextValue(code);
    output->GetPointData()->AddArray(origin);
    vtkNew<vtkStringArray> text;
    text->SetName("Report");
    text->InsertNextValue(report.Describe());
    output->GetFieldData()->AddArray(text);
    vtkNew<vtkIntArray> reused;
    reused->SetName("ReusedMaps");
    reused->InsertNextValue(this->ReusedMaps ? 1 : 0);
    output->GetFieldData()->AddArray(reused);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}
