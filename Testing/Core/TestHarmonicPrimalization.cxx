// SPDX-License-Identifier: AGPL-3.0-or-later
// From a valid configuration to a validated all-hex mesh (paper sections 6 and 7).
#include "TestSupport.h"

#include "dsm/HarmonicPrimalization.h"

using namespace dsmtest;

namespace
{
struct Primalized
{
  dsm::RefinedMesh Refined;
  std::vector<dsm::DualFaceMap> Faces;
  std::vector<dsm::DualCellMap> Cells;
  dsm::HexMesh Mesh;
  dsm::HexMeshReport Report;
};

Primalized Primalize(const ChainRun& r, const std::vector<std::array<int, 2>>& subdivisions)
{
  Primalized p;
  p.Refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  p.Faces = dsm::ParameterizeDualFaces(p.Refined);
  p.Cells = dsm::ParameterizeDualCells(p.Refined, p.Faces);
  p.Mesh = dsm::GenerateHexLattice(p.Refined, p.Cells, subdivisions);
  p.Report = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  int inverted = 0;
  for (const auto& c : p.Cells)
    inverted += c.InvertedTets;
  std::cout << "hex mesh " << p.Report.Describe() << "\n" << p.Cells.size() << " dual cells, " << inverted
            << " tets inverted by the 3D maps" << std::endl;
  return p;
}
}

TEST(HarmonicPrimalization, CubeThreePlanesWithSubdivisions)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const Primalized p = Primalize(r, { { 2, 3 }, { 1, 2 }, { 2, 2 } });
  EXPECT_EQ(p.Mesh.Hexes.size(), size_t((2 + 3) * (1 + 2) * (2 + 2)));
  EXPECT_TRUE(p.Report.Valid()) << p.Report.Describe();
  EXPECT_EQ(p.Report.Points, (5 + 1) * (3 + 1) * (4 + 1));
}
