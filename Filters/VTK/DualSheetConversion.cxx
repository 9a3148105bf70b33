// SPDX-License-Identifier: AGPL-3.0-or-later
#include "DualSheetConversion.h"
#include "ParallelRuns.h"

#include "dsm/Isolated.h"

#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"
#include "dsm/Tetrahedralize.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkContourFilter.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace dsm
{
namespace vtk
{
namespace
{
constexpr const char* SheetArrayPrefix = "DualSheet ";
// The field arrays with an entry per sheet, in the sheets' order.
constexpr std::array<const char*, 4> SheetFieldArrays{ "DualSheetIds", "DualSheetNames", "DualSheetSubdivisions",
  "DualSheetSpecs" };

template <class ArrayT>
vtkSmartPointer<ArrayT> NamedArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

Vec3 Point(vtkPoints* points, vtkIdType i)
{
  Vec3 p;
  points->GetPoint(i, p.data());
  return p;
}

vtkPolyData* Block(vtkMultiBlockDataSet* blocks, const char* name)
{
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    if (blocks->HasMetaData(b) && std::string(blocks->GetMetaData(b)->Get(vtkMultiBlockDataSet::NAME())) == name)
      return vtkPolyData::SafeDownCast(blocks->GetBlock(b));
  }
  throw InputError(std::string("the dual structure has no block '") + name +
    "' (connect the output of Dual Sheet Intersect)");
}

void AddBlock(vtkMultiBlockDataSet* blocks, const char* name, vtkDataObject* data)
{
  const unsigned int b = blocks->GetNumberOfBlocks();
  blocks->SetBlock(b, data);
  blocks->GetMetaData(b)->Set(vtkMultiBlockDataSet::NAME(), name);
}

vtkSmartPointer<vtkStringArray> CodeArray(const char* name, const std::vector<ElementCode>& codes)
{
  auto a = NamedArray<vtkStringArray>(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(codes.size()));
  for (size_t i = 0; i < codes.size(); ++i)
    a->SetValue(static_cast<vtkIdType>(i), codes[i]);
  return a;
}

// Points with one vertex cell each, so that they render and pick.
vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<Vec3>& positions)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(ToPoints(positions));
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    verts->InsertNextCell(1, &i);
  pd->SetVerts(verts);
  return pd;
}

std::string JoinIds(const std::vector<int>& ids)
{
  std::string s;
  for (int i : ids)
    s += (s.empty() ? "" : " ") + std::to_string(i);
  return s;
}
}

vtkSmartPointer<vtkPoints> ToPoints(const std::vector<Vec3>& points)
{
  auto p = vtkSmartPointer<vtkPoints>::New();
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  return p;
}

std::vector<Vec3> FromPoints(vtkPoints* points)
{
  std::vector<Vec3> out(points ? points->GetNumberOfPoints() : 0);
  for (size_t i = 0; i < out.size(); ++i)
    points->GetPoint(static_cast<vtkIdType>(i), out[i].data());
  return out;
}


void UseSMPTools()
{
  static const bool installed = [] {
    SetParallelFor([](long long begin, long long end, const std::function<void(long long, long long)>& body) {
      vtkSMPTools::For(begin, end, [&](long long b, long long e) { body(b, e); });
    });
    return true;
  }();
  (void)installed;
}

bool SequentialByDefault()
{
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  return !(chosen && *chosen) && std::string(vtkSMPTools::GetBackend()) == "Sequential";
}

CoresForThisUpdate::CoresForThisUpdate()
{
  if (!SequentialByDefault() || !vtkSMPTools::SetBackend("STDThread"))
    return;
  this->Previous = "Sequential";
  if (const int ranks = RanksOnThisMachine(); ranks > 1)
  {
    this->PreviousThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
    vtkSMPTools::Initialize(std::max(1, int(std::thread::hardware_concurrency()) / ranks));
  }
}

CoresForThisUpdate::~CoresForThisUpdate()
{
  if (this->PreviousThreads > 0)
    vtkSMPTools::Initialize(this->PreviousThreads);
  if (!this->Previous.empty())
    vtkSMPTools::SetBackend(this->Previous.c_str());
}

std::string CoresForThisUpdate::Describe()
{
  return std::string(vtkSMPTools::GetBackend()) + ", " + std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) +
    " threads";
}

SurfaceMesh ReadSurfaceFile(const std::string& path)
{
  CheckReadableFile(path);
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".off")
    return ReadOFF(path);
  const char* override = std::getenv("DSM_READ_SURFACE_PROGRAM");
  const std::vector<char> bytes = RunProgram(override && *override ? override : DSM_READ_SURFACE_PROGRAM,
    std::vector<char>(path.begin(), path.end()), "reading " + path);
  ByteReader r(bytes);
  const auto points = r.Get<double>();
  const auto triangles = r.Get<int>();
  SurfaceMesh mesh;
  for (size_t i = 0; i + 2 < points.size(); i += 3)
    mesh.Points.push_back(Vec3(points[i], points[i + 1], points[i + 2]));
  for (size_t i = 0; i + 2 < triangles.size(); i += 3)
    mesh.Triangles.push_back({ triangles[i], triangles[i + 1], triangles[i + 2] });
  return mesh;
}

std::vector<char> ReadSurfaceRequest(const std::vector<char>& path)
{
  const SurfaceMesh mesh = ReadSurfaceFileHere(std::string(path.begin(), path.end()));
  std::vector<double> points;
  for (const Vec3& p : mesh.Points)
    points.insert(points.end(), { p[0], p[1], p[2] });
  std::vector<int> triangles;
  for (const auto& t : mesh.Triangles)
    triangles.insert(triangles.end(), t.begin(), t.end());
  ByteWriter w;
  w.Put(points);
  w.Put(triangles);
  return w.Take();
}

SurfaceMesh ReadSurfaceFileHere(const std::string& path)
{
  CheckReadableFile(path);
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".off")
    return ReadOFF(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    r->MergingOn();
    reader = r;
  }
  else if (extension == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
    throw InputError(path + ": unsupported surface format '" + extension + "' (use OFF, STL, OBJ, PLY or VTP)");
  // VTK's readers report unreadable files through their error macro and produce empty output.
  reader->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || output->GetNumberOfPolys() == 0)
    throw InputError(path + ": not a readable " + extension.substr(1) + " surface (no triangles read)");
  return ToSurface(output, path);
}

SurfaceMesh ToSurface(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || polyData->GetNumberOfPolys() == 0)
    throw InputError(name + ": the input has no surface polygons");
  // A reader may pass on a polygon that names a point the file does not have (a broken OBJ);
  // vtkTriangleFilter would read past the points.
  {
    const vtkIdType points = polyData->GetNumberOfPoints();
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0, polygon = 0;
    auto polys = polyData->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++polygon)
      for (vtkIdType k = 0; k < n; ++k)
        if (ids[k] < 0 || ids[k] >= points)
          throw InputError(name + ": polygon " + std::to_string(polygon) + " names point " + std::to_string(ids[k]) +
            ", but there are " + std::to_string(points) + " points");
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(polyData);
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  SurfaceMesh mesh;
  mesh.Points = FromPoints(triangles->GetPoints());
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  auto polys = triangles->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    mesh.Triangles.push_back({ int(ids[0]), int(ids[1]), int(ids[2]) });
  return mesh;
}

vtkSmartPointer<vtkPolyData> FromSurface(const SurfaceMesh& surface)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(ToPoints(surface.Points));
  vtkNew<vtkCellArray> polys;
  for (const auto& t : surface.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPolys(polys);
  return pd;
}

vtkSmartPointer<vtkUnstructuredGrid> FromTetMesh(const TetMesh& mesh)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(ToPoints(mesh.Points));
  grid->Allocate(static_cast<vtkIdType>(mesh.Tets.size()));
  for (const auto& t : mesh.Tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  auto surfacePoints = NamedArray<vtkIntArray>("SurfacePointCount");
  surfacePoints->InsertNextValue(mesh.NumberOfSurfacePoints);
  grid->GetFieldData()->AddArray(surfacePoints);
  auto onSurface = NamedArray<vtkUnsignedCharArray>("SurfaceVertex");
  onSurface->SetNumberOfValues(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    onSurface->SetValue(i, i < mesh.NumberOfSurfacePoints ? 1 : 0);
  grid->GetPointData()->AddArray(onSurface);
  return grid;
}

SurfaceMesh BoundaryOf(const TetMesh& mesh)
{
  return { mesh.Points, mesh.BoundaryTriangles };
}

TetMesh ToTetMesh(vtkUnstructuredGrid* grid)
{
  if (!grid || grid->GetNumberOfCells() == 0)
    throw InputError("the domain is empty (connect the output of Dual Sheet Domain)");
  auto surfacePoints = vtkIntArray::SafeDownCast(grid->GetFieldData()->GetArray("SurfacePointCount"));
  if (!surfacePoints)
    throw InputError("the input is not a dual-sheet domain (no 'SurfacePointCount' field; use Dual Sheet Domain)");
  TetMesh mesh;
  mesh.NumberOfSurfacePoints = surfacePoints->GetValue(0);
  mesh.Points = FromPoints(grid->GetPoints());
  mesh.Tets.reserve(grid->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
      throw InputError("domain cell " + std::to_string(c) + " is not a tetrahedron");
    grid->GetCellPoints(c, ids);
    mesh.Tets.push_back({ int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2)), int(ids->GetId(3)) });
  }
  OrientAndFindBoundary(mesh);
  return mesh;
}

void AppendSheet(vtkUnstructuredGrid* domain, const DualSheet& sheet, const std::vector<double>& values,
  const std::string& spec)
{
  vtkFieldData* fd = domain->GetFieldData();
  auto ids = vtkIntArray::SafeDownCast(fd->GetArray("DualSheetIds"));
  if (!ids)
  {
    fd->AddArray(NamedArray<vtkIntArray>("DualSheetIds"));
    fd->AddArray(NamedArray<vtkStringArray>("DualSheetNames"));
    fd->AddArray(NamedArray<vtkIntArray>("DualSheetSubdivisions", 2));
    fd->AddArray(NamedArray<vtkStringArray>("DualSheetSpecs"));
    ids = vtkIntArray::SafeDownCast(fd->GetArray("DualSheetIds"));
  }
  else
  {
    // Copy-on-write: the input's field arrays are shared with upstream.
    for (const char* name : SheetFieldArrays)
    {
      vtkAbstractArray* a = fd->GetAbstractArray(name);
      vtkSmartPointer<vtkAbstractArray> copy = vtkSmartPointer<vtkAbstractArray>::Take(a->NewInstance());
      copy->DeepCopy(a);
      fd->AddArray(copy);
    }
    ids = vtkIntArray::SafeDownCast(fd->GetArray("DualSheetIds"));
    for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
      if (ids->GetValue(i) == sheet.Id)
        throw InputError("sheet ID " + std::to_string(sheet.Id) + " is used twice; give each sheet its own ID");
  }
  ids->InsertNextValue(sheet.Id);
  vtkStringArray::SafeDownCast(fd->GetAbstractArray("DualSheetNames"))->InsertNextValue(sheet.Name);
  vtkStringArray::SafeDownCast(fd->GetAbstractArray("DualSheetSpecs"))->InsertNextValue(spec);
  vtkIntArray::SafeDownCast(fd->GetArray("DualSheetSubdivisions"))
    ->InsertNextTypedTuple(std::array<int, 2>{ sheet.FrontSubdivisions, sheet.BackSubdivisions }.data());
  const std::string name = SheetArrayPrefix + std::to_string(sheet.Id);
  auto array = NamedArray<vtkDoubleArray>(name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  domain->GetPointData()->AddArray(array);
}

void RemoveSheet(vtkUnstructuredGrid* domain, int id)
{
  // Field data of its own (arrays still shared), in which the sheet arrays are replaced by new
  // ones: upstream's stay as they are.
  vtkNew<vtkFieldData> own;
  own->ShallowCopy(domain->GetFieldData());
  auto* ids = vtkIntArray::SafeDownCast(own->GetArray("DualSheetIds"));
  vtkIdType at = -1;
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    if (ids->GetValue(i) == id)
      at = i;
  if (at < 0)
    throw InputError("the domain has no sheet " + std::to_string(id) + " to replace");
  domain->SetFieldData(own);
  for (const char* name : SheetFieldArrays)
  {
    vtkAbstractArray* a = own->GetAbstractArray(name);
    vtkSmartPointer<vtkAbstractArray> copy = vtkSmartPointer<vtkAbstractArray>::Take(a->NewInstance());
    copy->SetName(name);
    copy->SetNumberOfComponents(a->GetNumberOfComponents());
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
      if (t != at)
        copy->InsertNextTuple(t, a);
    own->AddArray(copy);
  }
  domain->GetPointData()->RemoveArray((SheetArrayPrefix + std::to_string(id)).c_str());
}

ConfigurationThresholds ReadThresholds(vtkUnstructuredGrid* domain)
{
  ConfigurationThresholds thresholds;
  if (auto fromFile = vtkDoubleArray::SafeDownCast(domain->GetFieldData()->GetArray("DualSheetThresholds")))
    if (fromFile->GetNumberOfValues() >= 2)
    {
      thresholds.MinimumAngleDegrees = fromFile->GetValue(0);
      thresholds.C2Distance = fromFile->GetValue(1);
      if (fromFile->GetNumberOfValues() >= 4)
      {
        thresholds.ThinRegionTets = fromFile->GetValue(2);
        thresholds.NodeNearSheetTets = fromFile->GetValue(3);
      }
    }
  if (auto names = vtkStringArray::SafeDownCast(domain->GetFieldData()->GetAbstractArray("DualSheetNames")))
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
      thresholds.SheetNames.push_back(names->GetValue(i));
  return thresholds;
}

SheetArrays ReadSheets(vtkUnstructuredGrid* domain)
{
  SheetArrays sheets;
  vtkFieldData* fd = domain->GetFieldData();
  auto ids = vtkIntArray::SafeDownCast(fd->GetArray("DualSheetIds"));
  auto names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("DualSheetNames"));
  auto subdivisions = vtkIntArray::SafeDownCast(fd->GetArray("DualSheetSubdivisions"));
  auto specs = vtkStringArray::SafeDownCast(fd->GetAbstractArray("DualSheetSpecs"));
  if (!ids || !names || !subdivisions)
    return sheets;
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
  {
    const int id = ids->GetValue(i);
    const std::string name = SheetArrayPrefix + std::to_string(id);
    auto values = vtkDoubleArray::SafeDownCast(domain->GetPointData()->GetArray(name.c_str()));
    if (!values || values->GetNumberOfValues() != domain->GetNumberOfPoints())
      throw InputError("sheet " + std::to_string(id) + ": the point array '" + name + "' is missing or incomplete");
    sheets.Ids.push_back(id);
    sheets.Names.push_back(names->GetValue(i));
    sheets.Subdivisions.push_back({ subdivisions->GetTypedComponent(i, 0), subdivisions->GetTypedComponent(i, 1) });
    sheets.Values.emplace_back(values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues());
    sheets.Specs.push_back(specs && i < specs->GetNumberOfValues() ? specs->GetValue(i) : std::string());
  }
  return sheets;
}

vtkSmartPointer<vtkPolyData> SheetSurface(vtkUnstructuredGrid* domain, int id)
{
  const std::string arrayName = "DualSheet " + std::to_string(id);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(domain);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  contour->SetValue(0, 0.0);
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  auto sheetId = NamedArray<vtkIntArray>("SheetId");
  sheetId->InsertNextValue(id);
  surface->GetFieldData()->AddArray(sheetId);
  return surface;
}

SheetEvaluator SheetEvaluatorOf(const SheetArrays& sheets, const TetMesh& domain)
{
  std::vector<SheetSpec> specs;
  for (size_t i = 0; i < sheets.Specs.size(); ++i)
  {
    if (sheets.Specs[i].empty())
      return {};
    specs.push_back(ParseSheetSpec(sheets.Specs[i], i));
  }
  SurfaceMesh boundary{ { domain.Points.begin(), domain.Points.begin() + domain.NumberOfSurfacePoints },
    domain.BoundaryTriangles };
  return EvaluatorOfSpecs(std::move(specs), std::move(boundary));
}

vtkSmartPointer<vtkPolyData> FromFeatureGraph(const FeatureGraph& graph, const std::vector<Vec3>& points)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  auto vertexIds = NamedArray<vtkIdTypeArray>("SurfaceVertexId");
  auto nodeIds = NamedArray<vtkIntArray>("NodeId");
  std::map<int, vtkIdType> local;
  auto pointOf = [&](int v) {
    auto [it, inserted] = local.emplace(v, pts->GetNumberOfPoints());
    if (inserted)
    {
      pts->InsertNextPoint(points[v].data());
      vertexIds->InsertNextValue(v);
      nodeIds->InsertNextValue(graph.NodeOfVertex(v));
    }
    return it->second;
  };
  vtkNew<vtkCellArray> verts, lines;
  auto cellNode = NamedArray<vtkIntArray>("NodeId");
  auto cellArc = NamedArray<vtkIntArray>("ArcId");
  for (size_t n = 0; n < graph.Nodes.size(); ++n)
  {
    const vtkIdType id = pointOf(graph.Nodes[n]);
    verts->InsertNextCell(1, &id);
    cellNode->InsertNextValue(int(n));
    cellArc->InsertNextValue(-1);
  }
  for (size_t a = 0; a < graph.Arcs.size(); ++a)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(graph.Arcs[a].size()));
    for (int v : graph.Arcs[a])
      lines->InsertCellPoint(pointOf(v));
    cellNode->InsertNextValue(-1);
    cellArc->InsertNextValue(int(a));
  }
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(vertexIds);
  pd->GetPointData()->AddArray(nodeIds);
  pd->GetCellData()->AddArray(cellNode);
  pd->GetCellData()->AddArray(cellArc);
  auto counts = NamedArray<vtkIntArray>("FeatureCounts", 2);
  counts->InsertNextTypedTuple(std::array<int, 2>{ int(graph.Nodes.size()), int(graph.Arcs.size()) }.data());
  pd->GetFieldData()->AddArray(counts);
  return pd;
}

FeatureGraph ToFeatureGraph(vtkPolyData* pd)
{
  FeatureGraph graph;
  if (!pd || pd->GetNumberOfCells() == 0)
    return graph;
  auto vertexIds = vtkIdTypeArray::SafeDownCast(pd->GetPointData()->GetArray("SurfaceVertexId"));
  if (!vertexIds)
    throw InputError("the feature graph input has no 'SurfaceVertexId' point array (use Dual Sheet Domain's feature graph output)");
  // Verts come first (in node order), then lines (in arc order).
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  auto verts = pd->GetVerts();
  for (verts->InitTraversal(); verts->GetNextCell(n, ids);)
    graph.Nodes.push_back(int(vertexIds->GetValue(ids[0])));
  if (!std::is_sorted(graph.Nodes.begin(), graph.Nodes.end()))
    throw InputError("the feature graph's nodes are not in vertex order");
  auto lines = pd->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    std::vector<int> arc;
    for (vtkIdType k = 0; k < n; ++k)
      arc.push_back(int(vertexIds->GetValue(ids[k])));
    graph.Arcs.push_back(std::move(arc));
  }
  return graph;
}

vtkSmartPointer<vtkPolyData> FromOrientationField(const OrientationField& field, const SurfaceMesh& surface)
{
  auto pd = FromSurface(surface);
  auto d0 = NamedArray<vtkDoubleArray>("Direction", 3);
  auto d1 = NamedArray<vtkDoubleArray>("CrossDirection", 3);
  auto normals = NamedArray<vtkDoubleArray>("Normals", 3);
  for (size_t v = 0; v < field.Directions.size(); ++v)
  {
    d0->InsertNextTuple(field.Directions[v].data());
    d1->InsertNextTuple(Vec3(field.Normals[v].cross(field.Directions[v])).data());
    normals->InsertNextTuple(field.Normals[v].data());
  }
  pd->GetPointData()->AddArray(d0);
  pd->GetPointData()->AddArray(d1);
  pd->GetPointData()->SetNormals(normals);
  pd->GetPointData()->SetActiveVectors("Direction");
  return pd;
}

// The feature summary (dsm/FeatureGraph.h) as cell arrays of the feature graph's cells (its
// nodes, then its arcs), for the spreadsheet view: the arcs' length, crease angle, end nodes and
// patches, the nodes' arc counts.
void AddFeatureSummary(vtkPolyData* pd, const FeatureSummary& summary)
{
  auto length = NamedArray<vtkDoubleArray>("Length");
  auto crease = NamedArray<vtkDoubleArray>("CreaseAngle", 3); // min, mean, max [degrees]
  auto ends = NamedArray<vtkIntArray>("EndNodes", 2);
  auto patches = NamedArray<vtkIntArray>("Patches", 2);
  auto arcs = NamedArray<vtkIntArray>("ArcCount");
  for (const auto& node : summary.Nodes)
  {
    length->InsertNextValue(0);
    crease->InsertNextTypedTuple(std::array<double, 3>{ 0, 0, 0 }.data());
    ends->InsertNextTypedTuple(std::array<int, 2>{ -1, -1 }.data());
    patches->InsertNextTypedTuple(std::array<int, 2>{ -1, -1 }.data());
    arcs->InsertNextValue(int(node.Arcs.size()));
  }
  for (const auto& arc : summary.Arcs)
  {
    length->InsertNextValue(arc.Length);
    crease->InsertNextTypedTuple(
      std::array<double, 3>{ arc.MinCreaseDegrees, arc.MeanCreaseDegrees, arc.MaxCreaseDegrees }.data());
    ends->InsertNextTypedTuple(arc.Nodes.data());
    patches->InsertNextTypedTuple(arc.Patches.data());
    arcs->InsertNextValue(0);
  }
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(length), static_cast<vtkAbstractArray*>(crease),
         static_cast<vtkAbstractArray*>(ends), static_cast<vtkAbstractArray*>(patches), static_cast<vtkAbstractArray*>(arcs) })
    pd->GetCellData()->AddArray(a);
  auto count = NamedArray<vtkIntArray>("SurfacePatches");
  count->InsertNextValue(summary.Patches);
  pd->GetFieldData()->AddArray(count);
}

void SetDomainOutputs(const Domain& domain, const DomainOptions& options, vtkInformationVector* outputs)
{
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(outputs, 0);
  grid->ShallowCopy(FromTetMesh(domain.Tets));
  SheetConfiguration settings;
  settings.FeatureAngle = options.FeatureAngle;
  settings.TargetEdgeLength = options.TargetEdgeLength;
  settings.TetsAcrossWalls = options.TetsAcrossWalls;
  settings.FeatureEdits = options.FeatureEdits;
  auto text = NamedArray<vtkStringArray>("DomainSettings");
  text->InsertNextValue(WriteSheetConfiguration(settings, ""));
  grid->GetFieldData()->AddArray(text);
  vtkSmartPointer<vtkPolyData> graph = FromFeatureGraph(domain.Features, domain.Surface.Points);
  AddFeatureSummary(graph, SummarizeFeatures(domain.Surface, domain.Features));
  vtkPolyData::GetData(outputs, 1)->ShallowCopy(graph);
  vtkPolyData::GetData(outputs, 2)->ShallowCopy(FromOrientationField(domain.Field, domain.Surface));
}

vtkSmartPointer<vtkMultiBlockDataSet> FromDualStructure(const DualStructure& dual, const std::vector<int>& sheetIds)
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  {
    std::vector<Vec3> positions;
    std::vector<ElementCode> codes;
    auto sheets = NamedArray<vtkIntArray>("SheetIds", 3);
    auto orientation = NamedArray<vtkIntArray>("Orientation");
    auto tets = NamedArray<vtkIdTypeArray>("Tet");
    for (const TriplePoint& t : dual.TriplePoints)
    {
      positions.push_back(t.Position);
      codes.push_back(t.CellCode);
      sheets->InsertNextTypedTuple(std::array<int, 3>{ sheetIds[t.Sheets[0]], sheetIds[t.Sheets[1]], sheetIds[t.Sheets[2]] }.data());
      orientation->InsertNextValue(t.Orientation);
      tets->InsertNextValue(t.Tet);
    }
    auto pd = PointCloud(positions);
    pd->GetPointData()->AddArray(CodeArray("CellCode", codes));
    pd->GetPointData()->AddArray(sheets);
    pd->GetPointData()->AddArray(orientation);
    pd->GetPointData()->AddArray(tets);
    AddBlock(blocks, "DualVertices", pd);
  }
  {
    std::vector<Vec3> positions;
    std::vector<ElementCode> codes;
    auto points = NamedArray<vtkIntArray>("TetPoints");
    auto boundaryPoints = NamedArray<vtkIntArray>("BoundaryPoints");
    auto centroid = NamedArray<vtkDoubleArray>("Centroid", 3);
    auto boundaryCentroid = NamedArray<vtkDoubleArray>("BoundaryCentroid", 3);
    auto bounding = NamedArray<vtkStringArray>("BoundingSheetIds");
    for (const CodeRegion& r : dual.Regions)
    {
      positions.push_back(r.BoundaryPoints > 0 ? r.BoundaryCentroid : r.Centroid);
      codes.push_back(r.VertexCode);
      points->InsertNextValue(r.Points);
      boundaryPoints->InsertNextValue(r.BoundaryPoints);
      centroid->InsertNextTuple(r.Centroid.data());
      boundaryCentroid->InsertNextTuple(r.BoundaryCentroid.data());
      std::vector<int> ids;
      for (int s : r.BoundingSheets)
        ids.push_back(sheetIds[s]);
      bounding->InsertNextValue(JoinIds(ids));
    }
    auto pd = PointCloud(positions);
    pd->GetPointData()->AddArray(CodeArray("VertexCode", codes));
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ points, boundaryPoints, centroid, boundaryCentroid, bounding })
      pd->GetPointData()->AddArray(a);
    AddBlock(blocks, "DualCells", pd);
  }
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    auto pair = NamedArray<vtkIntArray>("SheetIds", 2);
    auto angle = NamedArray<vtkDoubleArray>("AngleDegrees");
    std::vector<ElementCode> codes;
    for (const CurveSegment& c : dual.Curves)
    {
      const vtkIdType ids[2] = { pts->InsertNextPoint(c.Ends[0].data()), pts->InsertNextPoint(c.Ends[1].data()) };
      lines->InsertNextCell(2, ids);
      pair->InsertNextTypedTuple(std::array<int, 2>{ sheetIds[c.Sheets[0]], sheetIds[c.Sheets[1]] }.data());
      angle->InsertNextValue(c.AngleDegrees);
      codes.push_back(c.FaceCode);
    }
    pd->SetPoints(pts);
    pd->SetLines(lines);
    pd->GetCellData()->AddArray(pair);
    pd->GetCellData()->AddArray(angle);
    pd->GetCellData()->AddArray(CodeArray("FaceCode", codes));
    AddBlock(blocks, "IntersectionCurves", pd);
  }
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> polys;
    auto sheet = NamedArray<vtkIntArray>("SheetId");
    auto dualFace = NamedArray<vtkIntArray>("DualFaceId"); // one number per edge code, for coloring
    std::map<ElementCode, int> faceIds;
    std::vector<ElementCode> codes;
    for (const SheetPatch& p : dual.Patches)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(p.Corners.size()));
      for (const Vec3& c : p.Corners)
        polys->InsertCellPoint(pts->InsertNextPoint(c.data()));
      sheet->InsertNextValue(sheetIds[p.Sheet]);
      dualFace->InsertNextValue(faceIds.emplace(p.EdgeCode, int(faceIds.size())).first->second);
      codes.push_back(p.EdgeCode);
    }
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    pd->GetCellData()->AddArray(sheet);
    pd->GetCellData()->AddArray(dualFace);
    pd->GetCellData()->AddArray(CodeArray("EdgeCode", codes));
    AddBlock(blocks, "SheetPatches", pd);
  }
  auto ids = NamedArray<vtkIntArray>("DualSheetIds");
  for (int id : sheetIds)
    ids->InsertNextValue(id);
  blocks->GetFieldData()->AddArray(ids);
  return blocks;
}

DualStructure ToDualStructure(vtkMultiBlockDataSet* blocks)
{
  if (!blocks)
    throw InputError("the input is not a dual structure (connect the output of Dual Sheet Intersect)");
  auto ids = vtkIntArray::SafeDownCast(blocks->GetFieldData()->GetArray("DualSheetIds"));
  if (!ids)
    throw InputError("the dual structure has no 'DualSheetIds' field");
  std::map<int, int> indexOfId;
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
    indexOfId[ids->GetValue(i)] = int(i);
  DualStructure dual;
  dual.NumberOfSheets = int(ids->GetNumberOfValues());
  vtkPolyData* vertices = Block(blocks, "DualVertices");
  auto codes = vtkStringArray::SafeDownCast(vertices->GetPointData()->GetAbstractArray("CellCode"));
  auto sheets = vtkIntArray::SafeDownCast(vertices->GetPointData()->GetArray("SheetIds"));
  auto orientation = vtkIntArray::SafeDownCast(vertices->GetPointData()->GetArray("Orientation"));
  auto tets = vtkIdTypeArray::SafeDownCast(vertices->GetPointData()->GetArray("Tet"));
  if (!codes || !sheets || !orientation || !tets)
    throw InputError("the DualVertices block lacks CellCode, SheetIds, Orientation or Tet");
  for (vtkIdType i = 0; i < vertices->GetNumberOfPoints(); ++i)
  {
    TriplePoint t;
    for (int k = 0; k < 3; ++k)
      t.Sheets[k] = indexOfId.at(sheets->GetTypedComponent(i, k));
    t.Position = Point(vertices->GetPoints(), i);
    t.CellCode = codes->GetValue(i);
    t.Orientation = orientation->GetValue(i);
    t.Tet = int(tets->GetValue(i));
    dual.TriplePoints.push_back(std::move(t));
  }
  vtkPolyData* cells = Block(blocks, "DualCells");
  auto vcodes = vtkStringArray::SafeDownCast(cells->GetPointData()->GetAbstractArray("VertexCode"));
  auto points = vtkIntArray::SafeDownCast(cells->GetPointData()->GetArray("TetPoints"));
  auto boundaryPoints = vtkIntArray::SafeDownCast(cells->GetPointData()->GetArray("BoundaryPoints"));
  auto centroid = vtkDoubleArray::SafeDownCast(cells->GetPointData()->GetArray("Centroid"));
  auto boundaryCentroid = vtkDoubleArray::SafeDownCast(cells->GetPointData()->GetArray("BoundaryCentroid"));
  if (!vcodes || !points || !boundaryPoints || !centroid || !boundaryCentroid)
    throw InputError("the DualCells block lacks VertexCode, TetPoints, BoundaryPoints, Centroid or BoundaryCentroid");
  for (vtkIdType i = 0; i < cells->GetNumberOfPoints(); ++i)
  {
    CodeRegion r;
    r.VertexCode = vcodes->GetValue(i);
    r.Points = points->GetValue(i);
    r.BoundaryPoints = boundaryPoints->GetValue(i);
    centroid->GetTuple(i, r.Centroid.data());
    boundaryCentroid->GetTuple(i, r.BoundaryCentroid.data());
    dual.Regions.push_back(std::move(r));
  }
  return dual;
}

vtkSmartPointer<vtkPolyData> FromDiagnostics(const std::vector<Diagnostic>& diagnostics)
{
  std::vector<Vec3> positions;
  auto type = NamedArray<vtkStringArray>("Type");
  auto message = NamedArray<vtkStringArray>("Message");
  auto sheets = NamedArray<vtkStringArray>("SheetIds");
  auto arcs = NamedArray<vtkStringArray>("ArcIds");
  auto nodes = NamedArray<vtkStringArray>("NodeIds");
  auto typeId = NamedArray<vtkIntArray>("TypeId");
  auto warning = NamedArray<vtkIntArray>("Warning"); // 1: a limit on quality, not a violation
  auto cause = NamedArray<vtkIntArray>("CauseSheetId"); // Diagnostic::Cause
  auto suggestion = NamedArray<vtkStringArray>("SuggestedSheet"); // configuration JSON, or empty
  auto replaces = NamedArray<vtkIntArray>("ReplacesSheet"); // the sheet ID it takes the place of, or -1
  for (const Diagnostic& d : diagnostics)
  {
    replaces->InsertNextValue(d.ReplacesSheet);
    cause->InsertNextValue(d.Cause);
    suggestion->InsertNextValue(d.SuggestedSheet);
    positions.push_back(d.Location);
    type->InsertNextValue(ToString(d.Type));
    typeId->InsertNextValue(int(d.Type));
    warning->InsertNextValue(d.Warning ? 1 : 0);
    message->InsertNextValue(d.Message);
    sheets->InsertNextValue(JoinIds(d.Sheets));
    arcs->InsertNextValue(JoinIds(d.Arcs));
    nodes->InsertNextValue(JoinIds(d.Nodes));
  }
  auto pd = PointCloud(positions);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ type, typeId, warning, cause, suggestion, replaces, message, sheets, arcs, nodes })
    pd->GetPointData()->AddArray(a);
  return pd;
}

vtkSmartPointer<vtkDoubleArray> ScaledJacobianArray(vtkUnstructuredGrid* grid)
{
  auto quality = NamedArray<vtkDoubleArray>("ScaledJacobian");
  quality->SetNumberOfValues(grid->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    std::array<Vec3, 8> corners;
    grid->GetCellPoints(c, ids);
    const bool hex = grid->GetCellType(c) == VTK_HEXAHEDRON;
    for (int k = 0; hex && k < 8; ++k)
      grid->GetPoint(ids->GetId(k), corners[k].data());
    quality->SetValue(c, hex ? HexScaledJacobian(corners) : -1.0);
  }
  return quality;
}

namespace
{
template <class Codes>
vtkSmartPointer<vtkSignedCharArray> CodesAsNumbers(const char* name, const Codes& codes, const std::vector<int>& sheetIds)
{
  auto array = vtkSmartPointer<vtkSignedCharArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(int(std::max<size_t>(sheetIds.size(), 1)));
  for (size_t s = 0; s < sheetIds.size(); ++s)
    array->SetComponentName(vtkIdType(s), ("sheet " + std::to_string(sheetIds[s])).c_str());
  array->SetNumberOfTuples(vtkIdType(codes.size()));
  for (size_t i = 0; i < codes.size(); ++i)
    for (size_t s = 0; s < sheetIds.size(); ++s)
      array->SetTypedComponent(vtkIdType(i), int(s), codes[i].at(s) == '+' ? 1 : codes[i].at(s) == '-' ? -1 : 0);
  return array;
}
}

vtkSmartPointer<vtkSignedCharArray> ElementCodeArray(
  const char* name, const std::vector<ElementCode>& codes, const std::vector<int>& sheetIds)
{
  return CodesAsNumbers(name, codes, sheetIds);
}

vtkSmartPointer<vtkSignedCharArray> ElementCodeArray(
  const char* name, const ElementCodeColumn& codes, const std::vector<int>& sheetIds)
{
  return CodesAsNumbers(name, codes, sheetIds);
}

std::vector<ElementCode> ElementCodes(vtkDataArray* array)
{
  std::vector<ElementCode> codes;
  if (!array)
    return codes;
  const int sheets = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    ElementCode code(size_t(sheets), '0');
    for (int s = 0; s < sheets; ++s)
    {
      const double v = array->GetComponent(i, s);
      if (v != 1 && v != -1 && v != 0)
        throw InputError(std::string("element code array '") + (array->GetName() ? array->GetName() : "") +
          "' has " + std::to_string(v) + " at tuple " + std::to_string(i) + ", component " + std::to_string(s) +
          " (only -1, 0 and +1 are signs)");
      code[size_t(s)] = v > 0 ? '+' : v < 0 ? '-' : '0';
    }
    codes.push_back(std::move(code));
  }
  return codes;
}

vtkSmartPointer<vtkUnstructuredGrid> FromHexMesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(ToPoints(points));
  grid->Allocate(static_cast<vtkIdType>(hexes.size()));
  for (const auto& hex : hexes)
  {
    const vtkIdType ids[8] = { hex[0], hex[1], hex[2], hex[3], hex[4], hex[5], hex[6], hex[7] };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  grid->GetCellData()->AddArray(ScaledJacobianArray(grid));
  return grid;
}

void AddBoundaryGroupNames(vtkFieldData* fieldData, const std::map<std::string, std::vector<int>>& groups)
{
  if (groups.empty())
    return;
  auto text = NamedArray<vtkStringArray>("BoundaryGroups");
  for (const auto& [name, patches] : groups)
  {
    std::string row = name;
    for (int p : patches)
      row += " " + std::to_string(p);
    text->InsertNextValue(row);
  }
  fieldData->AddArray(text);
}

std::map<std::string, std::vector<int>> ReadBoundaryGroupNames(vtkFieldData* fieldData)
{
  std::map<std::string, std::vector<int>> groups;
  auto text = fieldData ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("BoundaryGroups")) : nullptr;
  for (vtkIdType i = 0; text && i < text->GetNumberOfValues(); ++i)
  {
    std::istringstream row(text->GetValue(i));
    std::string name;
    row >> name;
    std::vector<int>& patches = groups[name];
    for (int p; row >> p;)
      patches.push_back(p);
    if (name.empty() || !row.eof())
      throw InputError("field array BoundaryGroups, row " + std::to_string(i) + ": not a name and patch IDs ('" +
        text->GetValue(i) + "')");
  }
  return groups;
}

void AddBoundaryPatches(vtkUnstructuredGrid* hexMesh, const BoundaryGroups& boundary)
{
  auto patch = NamedArray<vtkIntArray>("BoundaryPatch", 6);
  patch->SetNumberOfTuples(hexMesh->GetNumberOfCells());
  patch->FillValue(-1);
  for (const auto& face : boundary.Faces)
    patch->SetTypedComponent(face.Hex, face.Face, face.Patch);
  hexMesh->GetCellData()->AddArray(patch);
  auto count = NamedArray<vtkIntArray>("BoundaryPatchCount");
  count->InsertNextValue(boundary.Patches);
  hexMesh->GetFieldData()->AddArray(count);
}

BoundaryGroups ToBoundaryGroups(vtkUnstructuredGrid* hexMesh)
{
  auto patch = vtkIntArray::SafeDownCast(hexMesh->GetCellData()->GetArray("BoundaryPatch"));
  auto count = vtkIntArray::SafeDownCast(hexMesh->GetFieldData()->GetArray("BoundaryPatchCount"));
  if (!patch || patch->GetNumberOfComponents() != 6 || !count || count->GetNumberOfValues() != 1)
    throw InputError("the hex mesh has no boundary patches (cell array BoundaryPatch and field array "
                     "BoundaryPatchCount, which Harmonic Primalize adds)");
  BoundaryGroups boundary;
  boundary.Patches = count->GetValue(0);
  for (vtkIdType h = 0; h < patch->GetNumberOfTuples(); ++h)
    for (int f = 0; f < 6; ++f)
      if (const int p = patch->GetTypedComponent(h, f); p >= 0)
      {
        if (p >= boundary.Patches)
          throw InputError("hex " + std::to_string(h) + ": boundary patch " + std::to_string(p) + " of only " +
            std::to_string(boundary.Patches));
        boundary.Faces.push_back({ int(h), f, p });
      }
  std::stable_sort(boundary.Faces.begin(), boundary.Faces.end(), [](const auto& a, const auto& b) { return a.Patch < b.Patch; });
  boundary.Groups = ReadBoundaryGroupNames(hexMesh->GetFieldData());
  CheckBoundaryGroups(boundary.Groups, boundary.Patches);
  return boundary;
}

vtkSmartPointer<vtkUnstructuredGrid> FromHexLayout(const HexLayout& layout)
{
  auto grid = FromHexMesh(layout.Points, layout.Hexes);
  auto cellId = NamedArray<vtkIntArray>("LayoutCellId");
  for (size_t h = 0; h < layout.Hexes.size(); ++h)
    cellId->InsertNextValue(int(h));
  auto boundary = NamedArray<vtkUnsignedCharArray>("OnBoundary");
  for (char b : layout.OnBoundary)
    boundary->InsertNextValue(b);
  grid->GetPointData()->AddArray(CodeArray("VertexCode", layout.VertexCodes));
  grid->GetPointData()->AddArray(boundary);
  grid->GetCellData()->AddArray(CodeArray("CellCode", layout.CellCodes));
  grid->GetCellData()->AddArray(cellId);
  return grid;
}

vtkSmartPointer<vtkPolyData> FromLayoutEdges(const HexLayout& layout, const std::vector<LayoutEdge>& edges)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(ToPoints(layout.Points));
  vtkNew<vtkCellArray> lines;
  auto valence = NamedArray<vtkIntArray>("Valence");
  auto singular = NamedArray<vtkUnsignedCharArray>("Singular");
  auto boundary = NamedArray<vtkUnsignedCharArray>("OnBoundary");
  std::vector<ElementCode> codes;
  for (const LayoutEdge& e : edges)
  {
    const vtkIdType ids[2] = { e.Points[0], e.Points[1] };
    lines->InsertNextCell(2, ids);
    valence->InsertNextValue(e.Valence);
    singular->InsertNextValue(e.Singular());
    boundary->InsertNextValue(e.OnBoundary);
    codes.push_back(e.EdgeCode);
  }
  pd->SetLines(lines);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ valence, singular, boundary })
    pd->GetCellData()->AddArray(a);
  pd->GetCellData()->AddArray(CodeArray("EdgeCode", codes));
  return pd;
}

std::vector<std::array<int, 8>> HexCells(vtkUnstructuredGrid* grid, int* otherCells)
{
  std::vector<std::array<int, 8>> hexes;
  int others = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_HEXAHEDRON)
    {
      ++others;
      continue;
    }
    grid->GetCellPoints(c, ids);
    std::array<int, 8> hex;
    for (int k = 0; k < 8; ++k)
      hex[k] = int(ids->GetId(k));
    hexes.push_back(hex);
  }
  if (otherCells)
    *otherCells = others;
  return hexes;
}

std::string ErrorMessage(const std::exception& e)
{
  if (dynamic_cast<const InputError*>(&e))
    return e.what();
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: try a coarser tet edge length or fewer subdivisions";
  return std::string("internal error (a defect of the plugin; please report it with its input): ") + e.what();
}

ProgressCallback ProgressOf(vtkAlgorithm* algorithm, double from, double to)
{
  return [algorithm, from, to](double p) {
    algorithm->UpdateProgress(from + (to - from) * p);
    if (algorithm->GetAbortExecute())
      throw Aborted();
  };
}

int Stopped(vtkAlgorithm* algorithm)
{
  ClearOutputs(algorithm);
  algorithm->SetAbortExecute(0);
  return 1;
}

void ClearOutputs(vtkAlgorithm* algorithm)
{
  for (int port = 0; port < algorithm->GetNumberOfOutputPorts(); ++port)
    if (vtkDataObject* output = algorithm->GetOutputDataObject(port))
      output->Initialize();
}

HexMeshReport ValidateGrid(vtkUnstructuredGrid* grid, double scaledJacobianFloor, double qualityThreshold)
{
  int nonHex = 0;
  const std::vector<std::array<int, 8>> hexes = HexCells(grid, &nonHex);
  HexMeshReport report = ValidateHexMesh(FromPoints(grid->GetPoints()), hexes, scaledJacobianFloor, qualityThreshold);
  report.NonHexCells = nonHex;
  report.Cells += nonHex;
  return report;
}
}
}
