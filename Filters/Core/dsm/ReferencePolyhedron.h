// SPDX-License-Identifier: AGPL-3.0-or-later
// Reference polyhedra (paper section 6.2): a polyhedron with degree-3 vertices whose faces are
// a dual cell's dual faces, made as equilateral as possible by interleaved averaging of vertex
// positions and normalizing of edge vectors, centered at the origin. Built from the dual cell's
// own face cycles, so the vertex map is the identity and any face degree works (the paper's 11
// types with degrees 3-5 included); a boundary dual cell's polyhedron includes the corners
// that stand for its boundary dual vertices (section 6.3, Fig. 16).
#pragma once

#include "dsm/Types.h"

#include <map>
#include <set>

namespace dsm
{
struct ReferencePolyhedron
{
  std::vector<Vec3> Corners;
  std::vector<std::vector<int>> Faces; // corner cycles, counter-clockwise seen from outside
  std::vector<Vec3> FaceCentroids;
  // Liu et al.'s signature: the number of faces of degree 3, 4 and 5 (others in Other).
  std::array<int, 3> Signature{ 0, 0, 0 };
  int OtherFaces = 0;
};

// Which corners an edge joins and which faces hold each (undirected) edge.
struct PolyhedronAdjacency
{
  std::vector<std::set<int>> Neighbors;
  std::map<std::pair<int, int>, std::vector<int>> FacesOfEdge; // key (min, max)
  const std::vector<int>& Faces(int a, int b) const { return FacesOfEdge.at({ std::min(a, b), std::max(a, b) }); }
};
PolyhedronAdjacency Adjacency(const ReferencePolyhedron& polyhedron);

// `faces` index corners; `initial` gives a starting position per corner (e.g. the dual
// vertices' positions). Throws InputError when a corner is not of degree 3 or an edge is not
// shared by exactly two faces.
ReferencePolyhedron RelaxReferencePolyhedron(const std::vector<std::vector<int>>& faces,
  const std::vector<Vec3>& initial, int iterations = 2000);
}
