// SPDX-License-Identifier: AGPL-3.0-or-later
#include "HexMeshFormats.h"

#include "DualSheetConversion.h"
#include "dsm/AtomicWrite.h"
#include "dsm/HexMeshTopology.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtk_cgns.h>
#include <vtk_exodusII.h>
#include VTK_CGNS(cgnslib.h)

#include <cstdio>
#include <set>

namespace dsm
{
namespace vtk
{
namespace
{
class ExodusFile
{
public:
  ExodusFile(const std::string& path)
  {
    int wordSize = 8, ioSize = 8;
    this->Id = ex_create(path.c_str(), EX_CLOBBER, &wordSize, &ioSize);
    if (this->Id < 0)
      throw InputError("cannot create the Exodus file " + path);
    this->Check(ex_set_max_name_length(this->Id, 64), "ex_set_max_name_length");
  }
  ~ExodusFile()
  {
    if (this->Id >= 0)
      ex_close(this->Id);
  }
  void Check(int code, const char* call) const
  {
    if (code < 0)
      throw InputError(std::string("writing Exodus II: ") + call + " failed (code " + std::to_string(code) + ")");
  }
  void Close()
  {
    const int code = ex_close(this->Id);
    this->Id = -1;
    this->Check(code, "ex_close");
  }
  int Id = -1;
};

// The grid's numeric arrays of one kind as scalar variables ("name" or "name_<component>").
struct Variables
{
  std::vector<std::string> Names;
  std::vector<std::vector<double>> Values;
};

Variables ScalarVariables(vtkDataSetAttributes* attributes, vtkIdType tuples)
{
  Variables v;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = attributes->GetArray(a);
    if (!array || !array->GetName() || array->GetNumberOfTuples() != tuples || std::string(array->GetName()) == "BoundaryPatch")
      continue;
    const int components = array->GetNumberOfComponents();
    for (int c = 0; c < components; ++c)
    {
      v.Names.push_back(components == 1 ? array->GetName() : array->GetName() + std::string("_") + std::to_string(c));
      std::vector<double>& values = v.Values.emplace_back(size_t(tuples));
      for (vtkIdType t = 0; t < tuples; ++t)
        values[size_t(t)] = array->GetComponent(t, c);
    }
  }
  return v;
}

void PutVariables(const ExodusFile& file, ex_entity_type type, const Variables& variables, int64_t entries)
{
  if (variables.Names.empty())
    return;
  std::vector<char*> names;
  for (const std::string& name : variables.Names)
    names.push_back(const_cast<char*>(name.c_str()));
  file.Check(ex_put_variable_param(file.Id, type, int(names.size())), "ex_put_variable_param");
  file.Check(ex_put_variable_names(file.Id, type, int(names.size()), names.data()), "ex_put_variable_names");
  for (size_t i = 0; i < variables.Values.size(); ++i)
    file.Check(ex_put_var(file.Id, 1, type, int(i) + 1, 1, entries, variables.Values[i].data()), "ex_put_var");
}

void WriteExodusFile(const std::string& name, vtkUnstructuredGrid* hexMesh, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 8>>& hexes, const BoundaryGroups& boundary)
{
  const auto sets = NamedSets(boundary);
  ExodusFile file(name);
  ex_init_params init{};
  std::snprintf(init.title, sizeof(init.title), "All-hex mesh from dual sheet meshing");
  init.num_dim = 3;
  init.num_nodes = int64_t(points.size());
  init.num_elem = int64_t(hexes.size());
  init.num_elem_blk = 1;
  init.num_node_sets = int64_t(sets.size());
  init.num_side_sets = int64_t(sets.size());
  file.Check(ex_put_init_ext(file.Id, &init), "ex_put_init_ext");
  std::vector<double> xyz[3];
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d)
      xyz[d].push_back(p[d]);
  file.Check(ex_put_coord(file.Id, xyz[0].data(), xyz[1].data(), xyz[2].data()), "ex_put_coord");
  file.Check(ex_put_block(file.Id, EX_ELEM_BLOCK, 1, "HEX8", int64_t(hexes.size()), 8, 0, 0, 0), "ex_put_block");
  std::vector<int> connectivity; // VTK's hex order is Exodus's HEX8 order
  for (const auto& hex : hexes)
    for (int v : hex)
      connectivity.push_back(v + 1);
  file.Check(ex_put_conn(file.Id, EX_ELEM_BLOCK, 1, connectivity.data(), nullptr, nullptr), "ex_put_conn");
  file.Check(ex_put_name(file.Id, EX_ELEM_BLOCK, 1, "volume"), "ex_put_name");
  for (size_t s = 0; s < sets.size(); ++s)
  {
    const std::set<int> members(sets[s].second.begin(), sets[s].second.end());
    std::vector<int> elements, sides;
    for (const auto& f : boundary.Faces)
      if (members.count(f.Patch))
      {
        elements.push_back(f.Hex + 1);
        sides.push_back(ExodusHexSide[f.Face]);
      }
    const ex_entity_id id = ex_entity_id(s + 1);
    file.Check(ex_put_set_param(file.Id, EX_SIDE_SET, id, int64_t(elements.size()), 0), "ex_put_set_param");
    file.Check(ex_put_set(file.Id, EX_SIDE_SET, id, elements.data(), sides.data()), "ex_put_set");
    file.Check(ex_put_name(file.Id, EX_SIDE_SET, id, sets[s].first.c_str()), "ex_put_name");
    std::vector<int> nodes = NodesOnPatches(boundary, sets[s].second, hexes);
    for (int& n : nodes)
      ++n;
    file.Check(ex_put_set_param(file.Id, EX_NODE_SET, id, int64_t(nodes.size()), 0), "ex_put_set_param");
    file.Check(ex_put_set(file.Id, EX_NODE_SET, id, nodes.data(), nullptr), "ex_put_set");
    file.Check(ex_put_name(file.Id, EX_NODE_SET, id, sets[s].first.c_str()), "ex_put_name");
  }
  const double time = 0;
  file.Check(ex_put_time(file.Id, 1, &time), "ex_put_time");
  PutVariables(file, EX_NODAL, ScalarVariables(hexMesh->GetPointData(), hexMesh->GetNumberOfPoints()), init.num_nodes);
  PutVariables(file, EX_ELEM_BLOCK, ScalarVariables(hexMesh->GetCellData(), hexMesh->GetNumberOfCells()), init.num_elem);
  file.Close();
}

void CgnsCheck(int code, const char* call)
{
  if (code != CG_OK)
    throw InputError(std::string("writing CGNS: ") + call + " failed (" + cg_get_error() + ")");
}

void WriteCgnsFile(const std::string& name, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary)
{
  int fn = -1;
  CgnsCheck(cg_open(name.c_str(), CG_MODE_WRITE, &fn), "cg_open");
  struct Closer
  {
    int& File;
    ~Closer()
    {
      if (File >= 0)
        cg_close(File);
    }
  } closer{ fn };
  int base = 0, zone = 0, index = 0;
  CgnsCheck(cg_base_write(fn, "Base", 3, 3, &base), "cg_base_write");
  cgsize_t size[3] = { cgsize_t(points.size()), cgsize_t(hexes.size()), 0 };
  CgnsCheck(cg_zone_write(fn, base, "Volume", size, CGNS_ENUMV(Unstructured), &zone), "cg_zone_write");
  const char* coordinates[3] = { "CoordinateX", "CoordinateY", "CoordinateZ" };
  for (int d = 0; d < 3; ++d)
  {
    std::vector<double> x;
    for (const Vec3& p : points)
      x.push_back(p[d]);
    CgnsCheck(cg_coord_write(fn, base, zone, CGNS_ENUMV(RealDouble), coordinates[d], x.data(), &index), "cg_coord_write");
  }
  std::vector<cgsize_t> connectivity;
  for (const auto& hex : hexes)
    for (int v : hex)
      connectivity.push_back(v + 1); // VTK's hex order is CGNS's HEXA_8 order
  CgnsCheck(cg_section_write(fn, base, zone, "Hexes", CGNS_ENUMV(HEXA_8), 1, cgsize_t(hexes.size()), 0,
              connectivity.data(), &index), "cg_section_write");
  // The boundary faces, patch by patch (Faces are sorted by patch), numbered after the hexes.
  std::vector<cgsize_t> faceElement(boundary.Faces.size());
  cgsize_t next = cgsize_t(hexes.size()) + 1;
  for (size_t first = 0; first < boundary.Faces.size();)
  {
    size_t last = first;
    std::vector<cgsize_t> quads;
    for (; last < boundary.Faces.size() && boundary.Faces[last].Patch == boundary.Faces[first].Patch; ++last)
    {
      const auto& f = boundary.Faces[last];
      for (int k = 0; k < 4; ++k)
        quads.push_back(hexes[size_t(f.Hex)][size_t(HexFaces[f.Face][k])] + 1);
      faceElement[last] = next++;
    }
    const std::string section = "patch_" + std::to_string(boundary.Faces[first].Patch) + "_faces";
    CgnsCheck(cg_section_write(fn, base, zone, section.c_str(), CGNS_ENUMV(QUAD_4), faceElement[first],
                faceElement[last - 1], 0, quads.data(), &index), "cg_section_write");
    first = last;
  }
  for (const auto& [setName, patches] : NamedSets(boundary))
  {
    const std::set<int> members(patches.begin(), patches.end());
    std::vector<cgsize_t> elements;
    for (size_t i = 0; i < boundary.Faces.size(); ++i)
      if (members.count(boundary.Faces[i].Patch))
        elements.push_back(faceElement[i]);
    if (elements.empty())
      continue; // a patch no hex face is closest to: CGNS has no empty point list
    int family = 0, bc = 0;
    CgnsCheck(cg_family_write(fn, base, setName.c_str(), &family), "cg_family_write");
    CgnsCheck(cg_boco_write(fn, base, zone, setName.c_str(), CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointList),
                cgsize_t(elements.size()), elements.data(), &bc), "cg_boco_write");
    CgnsCheck(cg_boco_gridlocation_write(fn, base, zone, bc, CGNS_ENUMV(FaceCenter)), "cg_boco_gridlocation_write");
    CgnsCheck(cg_goto(fn, base, "Zone_t", zone, "ZoneBC_t", 1, "BC_t", bc, "end"), "cg_goto");
    CgnsCheck(cg_famname_write(setName.c_str()), "cg_famname_write");
  }
  const int file = fn;
  fn = -1;
  CgnsCheck(cg_close(file), "cg_close");
}
}

void WriteExodus(const std::string& path, vtkUnstructuredGrid* hexMesh, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 8>>& hexes, const BoundaryGroups& boundary)
{
  WriteAtomically(path, [&](const std::string& name) {
    WriteExodusFile(name, hexMesh, points, hexes, boundary);
    return true;
  });
}

void WriteCgns(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary)
{
  WriteAtomically(path, [&](const std::string& name) {
    WriteCgnsFile(name, points, hexes, boundary);
    return true;
  });
}
}
}
