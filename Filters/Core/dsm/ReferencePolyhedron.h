// SPDX-License-Identifier: AGPL-3.0-or-later
// Reference polyhedra (paper section 6.2): a polyhedron with degree-3 vertices whose faces are
// a dual cell's dual faces, made as equilateral as possible by interleaved averaging of vertex
// positions and normalizing of edge vectors, centered at the origin. Liu et al.'s eleven types
// with face degrees 3-5 (Fig. 14) are tabulated and a dual cell is mapped onto its type by
// graph isomorphism; any other cell (a face of degree 6 or more) is relaxed from its own face
// cycles. A boundary dual cell's polyhedron includes the corners that stand for its boundary
// dual vertices (section 6.3, Fig. 16).
#pragma once

#include "dsm/Types.h"

#include <map>
#include <optional>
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

// Whether the edges from `corner` to its three neighbours `ends` (in this order) are
// right-handed, by the face cycles (a face entering the corner from one end and leaving to the
// next is right-handed), whatever the corners' positions. Throws InputError if `ends` are not
// the corner's neighbours.
bool CornerIsRightHanded(const ReferencePolyhedron& polyhedron, int corner, const std::array<int, 3>& ends);

// `faces` index corners; `initial` gives a starting position per corner (e.g. the dual
// vertices' positions). Throws InputError when a corner is not of degree 3 or an edge is not
// shared by exactly two faces.
ReferencePolyhedron RelaxReferencePolyhedron(const std::vector<std::vector<int>>& faces,
  const std::vector<Vec3>& initial, int iterations = 2000);

// The eleven types, one per signature, each relaxed from a convex polyhedron of its
// combinatorics. Equilateral polyhedra are not rigid (a unit-edge prism can shear), so the start
// matters: the table's shapes gave slightly better meshes than relaxing every cell from its own
// corners (Fig. 21 cases: same minimum, mean scaled Jacobian up to 0.0004 higher).
const std::vector<ReferencePolyhedron>& ReferencePolyhedronTable();

// A dual cell's corners mapped onto a table polyhedron. The search backtracks over the image of
// one directed edge and the orientation; each choice is propagated face by face, which fixes
// the whole map (polyhedral graphs are rigid), or fails.
struct PolyhedronMatch
{
  const ReferencePolyhedron* Reference = nullptr;
  std::vector<int> CornerMap; // dual cell corner -> reference corner
  bool Mirrored = false;      // the cell is the reference's mirror image
};
// `faces` are counter-clockwise seen from outside. Empty when the signature is not tabulated.
std::optional<PolyhedronMatch> MatchReferencePolyhedron(const std::vector<std::vector<int>>& faces);

// The dual cell's reference polyhedron in the cell's corner numbering: the table's type, reflected
// when the cell is its mirror image so that every hex comes out positively oriented, or else
// relaxed from `initial`. Throws InputError as RelaxReferencePolyhedron does.
ReferencePolyhedron ReferencePolyhedronOf(const std::vector<std::vector<int>>& faces, const std::vector<Vec3>& initial);
}
