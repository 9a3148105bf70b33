// SPDX-License-Identifier: AGPL-3.0-or-later
// Conversions between VTK data objects and the plain structures of Filters/Core, and the data
// conventions the filters share:
//  - a domain is a vtkUnstructuredGrid of tets; field data "SurfacePointCount" says how many of
//    its first points are the input surface's vertices (feature-graph vertex IDs index them);
//  - each dual sheet adds a point array "DualSheet <id>" (its discretized function) and a row
//    of the field arrays "DualSheetIds", "DualSheetNames", "DualSheetSubdivisions" (front, back).
#pragma once

#include "dsm/ConfigurationCheck.h"
#include "dsm/Domain.h"
#include "dsm/HexLayout.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/MeshExport.h"
#include "dsm/OrientationField.h"

#include <vtkAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkDataArray;
class vtkDataSet;
class vtkDoubleArray;
class vtkInformationVector;
class vtkMultiBlockDataSet;
class vtkPoints;
class vtkFieldData;
class vtkPolyData;
class vtkSignedCharArray;
class vtkUnstructuredGrid;

namespace dsm
{
namespace vtk
{
// Makes dsm::ParallelFor run on vtkSMPTools (ParaView's SMP backend).
void UseSMPTools();

// VTK runs on its sequential backend (where Debian's ParaView, pvpython and pvbatch start) and
// the user chose none (VTK_SMP_BACKEND_IN_USE unset): the command-line tools then switch to the
// STDThread pool for good, the filters for each update (CoresForThisUpdate).
bool SequentialByDefault();

// For the life of one update (a filter's RequestData): VTK's STDThread pool where the SMP
// backend is the sequential one that Debian's ParaView, pvpython and pvbatch start on and the
// user chose none (VTK_SMP_BACKEND_IN_USE unset), so the filters use the cores as the
// command-line tools do, the ranks of an MPI run on one machine sharing its cores
// (RanksOnThisMachine); the backend is set back after. A backend the user chose (the variable,
// or vtkSMPTools::SetBackend to another) is left as it is. The mesh is the same point for point
// (the loops split their work by its size, not by the threads).
class CoresForThisUpdate
{
public:
  CoresForThisUpdate();
  ~CoresForThisUpdate();
  CoresForThisUpdate(const CoresForThisUpdate&) = delete;
  CoresForThisUpdate& operator=(const CoresForThisUpdate&) = delete;
  // "STDThread, 2 threads": what the update runs on.
  static std::string Describe();

private:
  std::string Previous; // empty: nothing was switched
  int PreviousThreads = 0; // > 0: the pool's threads were set for this update
};

// OFF through Filters/Core; STL, OBJ, PLY and VTP through VTK's readers.
// OFF here; STL, OBJ, PLY and VTP by VTK's readers in their own program (dsm-read-surface,
// dsm/Isolated.h), since some of them abort on a broken file (the PLY reader's assertions).
SurfaceMesh ReadSurfaceFile(const std::string& path);
// What dsm-read-surface runs: any of the formats, in this process.
SurfaceMesh ReadSurfaceFileHere(const std::string& path);
// dsm-read-surface's request (the path) and result (points, triangles).
std::vector<char> ReadSurfaceRequest(const std::vector<char>& path);
// Triangulates polygons; throws InputError for an empty or non-surface input.
SurfaceMesh ToSurface(vtkPolyData* polyData, const std::string& name);
vtkSmartPointer<vtkPolyData> FromSurface(const SurfaceMesh& surface);

vtkSmartPointer<vtkUnstructuredGrid> FromTetMesh(const TetMesh& mesh);
// Throws InputError when the grid is not a domain (no tets, other cells, missing field data).
TetMesh ToTetMesh(vtkUnstructuredGrid* grid);
SurfaceMesh BoundaryOf(const TetMesh& mesh);

struct SheetArrays
{
  std::vector<int> Ids;
  std::vector<std::string> Names;
  std::vector<std::array<int, 2>> Subdivisions;
  SheetValues Values;
  std::vector<std::string> Specs; // configuration JSON; empty where the sheet has none
};
// The domain's sheets evaluated at given points, from their specs and the domain's boundary; empty
// when a sheet has no spec (an implicit function the file format has no type for).
SheetEvaluator SheetEvaluatorOf(const SheetArrays& sheets, const TetMesh& domain);
// Adds one sheet to a domain (throws InputError if the ID is already used).
// `spec` is the sheet as configuration JSON (WriteSheetSpec), empty when it cannot be written
// (an implicit function the file format has no type for).
void AppendSheet(vtkUnstructuredGrid* domain, const DualSheet& sheet, const std::vector<double>& values,
  const std::string& spec);
SheetArrays ReadSheets(vtkUnstructuredGrid* domain);
// Takes sheet `id` out of a domain (its values and its entries in the field arrays; the domain
// gets field data of its own, so that upstream's stay); throws InputError if there is no such sheet.
void RemoveSheet(vtkUnstructuredGrid* domain, int id);
// The zero set of sheet `id` in the domain (a contour of its point array), with field array SheetId.
vtkSmartPointer<vtkPolyData> SheetSurface(vtkUnstructuredGrid* domain, int id);
// The configuration's check thresholds (min_angle, c2_distance) that travel with the domain;
// the defaults when the domain has none.
ConfigurationThresholds ReadThresholds(vtkUnstructuredGrid* domain);

vtkSmartPointer<vtkPolyData> FromFeatureGraph(const FeatureGraph& graph, const std::vector<Vec3>& points);
FeatureGraph ToFeatureGraph(vtkPolyData* polyData);
vtkSmartPointer<vtkPolyData> FromOrientationField(const OrientationField& field, const SurfaceMesh& surface);

// Ports 0, 1, 2 of a domain source: tets, feature graph, orientation field.
// Also records the domain's settings (field array "DomainSettings": a configuration without
// sheets) so that the configuration can be written back.
void SetDomainOutputs(const Domain& domain, const DomainOptions& options, vtkInformationVector* outputs);

// The dual structure as blocks: DualVertices, DualCells, IntersectionCurves, SheetPatches.
vtkSmartPointer<vtkMultiBlockDataSet> FromDualStructure(const DualStructure& dual, const std::vector<int>& sheetIds);
DualStructure ToDualStructure(vtkMultiBlockDataSet* blocks);
vtkSmartPointer<vtkPolyData> FromDiagnostics(const std::vector<Diagnostic>& diagnostics);

vtkSmartPointer<vtkUnstructuredGrid> FromHexLayout(const HexLayout& layout);
vtkSmartPointer<vtkPolyData> FromLayoutEdges(const HexLayout& layout, const std::vector<LayoutEdge>& edges);

// The VTK_HEXAHEDRON cells of a grid; `otherCells` counts the rest.
std::vector<std::array<int, 8>> HexCells(vtkUnstructuredGrid* grid, int* otherCells = nullptr);
std::vector<Vec3> FromPoints(vtkPoints* points);
vtkSmartPointer<vtkPoints> ToPoints(const std::vector<Vec3>& points);
// Verdict's scaled Jacobian of every cell, -1 for a cell that is not a hex (cell array ScaledJacobian).
vtkSmartPointer<vtkDoubleArray> ScaledJacobianArray(vtkUnstructuredGrid* grid);
// Element codes (section 5.2) as numbers, so that readers without string arrays (meshio, solver
// converters) take the mesh: one component per sheet, named "sheet ID", +1 on its front, -1 on its
// back, 0 on it.
vtkSmartPointer<vtkSignedCharArray> ElementCodeArray(
  const char* name, const std::vector<ElementCode>& codes, const std::vector<int>& sheetIds);
vtkSmartPointer<vtkSignedCharArray> ElementCodeArray(
  const char* name, const ElementCodeColumn& codes, const std::vector<int>& sheetIds);
// Throws InputError for values other than -1, 0, +1.
std::vector<ElementCode> ElementCodes(vtkDataArray* array);
// VTK_HEXAHEDRON cells with their ScaledJacobian.
vtkSmartPointer<vtkUnstructuredGrid> FromHexMesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes);
// Boundary patches and groups (dsm/MeshExport.h) on a hex mesh: cell array "BoundaryPatch", per hex
// 6 components (HexFaces order), the surface patch of each boundary face, -1 inside; field array
// "BoundaryPatchCount"; the configuration's groups as field array "BoundaryGroups", one string per
// group, its name then its patch IDs ("wall 0 1 2"), which the domain carries from the reader.
void AddBoundaryGroupNames(vtkFieldData* fieldData, const std::map<std::string, std::vector<int>>& groups);
std::map<std::string, std::vector<int>> ReadBoundaryGroupNames(vtkFieldData* fieldData);
void AddBoundaryPatches(vtkUnstructuredGrid* hexMesh, const BoundaryGroups& boundary);
// Throws InputError when the grid has no BoundaryPatch array (not a mesh from Harmonic Primalize).
BoundaryGroups ToBoundaryGroups(vtkUnstructuredGrid* hexMesh);
// Hex cells of a grid (VTK_HEXAHEDRON); other cell types are counted in the report.
// What a filter's RequestData says for any exception that reaches it: an InputError as it is,
// running out of memory as such, anything else as an internal error (a defect of ours).
std::string ErrorMessage(const std::exception& e);
// A Core progress callback for `algorithm`, mapped onto [from, to] of its progress: it reports
// the progress and, where the algorithm's abort is set (ParaView's abort, a progress observer),
// throws dsm::Aborted, which the filter meets with Stopped.
ProgressCallback ProgressOf(vtkAlgorithm* algorithm, double from = 0, double to = 1);

// A run stopped on request: empty outputs, no error, and the abort cleared so that the next
// update runs (ParaView 5.11's executive does not clear it). Returns RequestData's 1.
int Stopped(vtkAlgorithm* algorithm);

// Every output of `algorithm` emptied: a failed filter shows nothing rather than stale data.
void ClearOutputs(vtkAlgorithm* algorithm);

HexMeshReport ValidateGrid(vtkUnstructuredGrid* grid, double scaledJacobianFloor = DefaultScaledJacobianFloor,
  double qualityThreshold = DefaultQualityThreshold);
}
}
