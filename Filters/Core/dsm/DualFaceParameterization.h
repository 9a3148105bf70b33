// SPDX-License-Identifier: AGPL-3.0-or-later
// 2D harmonic parameterization of dual faces (paper section 6.1, Fig. 12-13): each dual face
// of the refined mesh is mapped onto the regular N-gon centered at the origin, its dual edges
// onto the sides by arc length, with cotangent weights. A dual face touching the boundary maps
// onto the N-gon (N = valence + 2) missing the two regular subregions on the boundary side.
// Boundary dual faces (on the surface) are parameterized the same way.
#pragma once

#include "dsm/ConformingRefinement.h"
#include "dsm/FeatureGraph.h"
#include "dsm/MapUntangling.h"

namespace dsm
{
struct DualFaceMap
{
  int Sheet = -1;                 // -1: a boundary dual face (on the surface)
  ElementCode Code;               // edge code, or the vertex code of a boundary dual face
  std::vector<std::array<int, 3>> Triangles; // refined point IDs, oriented along the sheet's front
  std::vector<int> Points;        // refined point IDs of the face
  std::vector<Vec2> UV;           // per entry of Points
  int Sides = 0;                  // N of the regular polygon
  bool TouchesBoundary = false;   // a dual face with a boundary dual edge
  std::vector<int> DualEdgeSheets; // the sheet along each run of the boundary loop (-1: the boundary)
  // Per polygon corner P_k: the refined point it stands for. A dual face touching the boundary
  // has P_0 and P_1 cut off (paper Fig. 13); they stand for the boundary dual vertices at the
  // ends of its boundary dual edge, which map to mid(P_N-1 P_0) and mid(P_1 P_2).
  std::vector<int> CornerPoints;
  int FlippedTriangles = 0;       // UV triangles with the wrong orientation (after untangling)
  bool MeanValueWeights = false;  // cotangent weights folded the map; mean-value weights used
  // Primal edge valence: the number of regular subregions.
  int Valence() const { return TouchesBoundary ? Sides - 2 : Sides; }
};

// Throws InputError for a dual face that is not a disk or touches the boundary more than once.
// With a feature graph (surface vertex IDs, which index the refined mesh too), the boundary
// conditions preserve it (paper section 6.4, Fig. 18): an arc's crossing of a boundary dual
// edge maps to the edge's middle, a feature node to the center of its boundary dual face, and
// arcs inside a boundary dual face to segments between the center and the sides' midpoints.
std::vector<DualFaceMap> ParameterizeDualFaces(const RefinedMesh& refined, const FeatureGraph& features = {},
  const ProgressCallback& progress = {}, const UntanglingOptions& untangling = FaceMapUntangling());

// ParameterizeDualFaces in its steps, for processes that share the faces (Primalization.h,
// MapSharing): group the refined facets into dual faces, map some of them, combine.
struct DualFaceAttempts
{
  std::vector<DualFaceMap> Faces;            // every piece of every dual face, as grouped
  std::vector<char> Kept;                    // per piece: mapped (false: nothing to map, or not yet)
  std::vector<std::string> Errors;           // per piece: why it could not be mapped
  std::vector<std::vector<Vec3>> Unresolved; // per piece: a ResolutionError's places
};
DualFaceAttempts GroupDualFaces(const RefinedMesh& refined);
// Maps the pieces `mine` marks (empty: all).
void MapEachDualFace(DualFaceAttempts& attempts, const RefinedMesh& refined, const FeatureGraph& features,
  const std::vector<char>& mine = {}, const ProgressCallback& progress = {},
  const UntanglingOptions& untangling = FaceMapUntangling());
// The kept maps, or the first piece's error (a ResolutionError with every piece's places).
std::vector<DualFaceMap> CombineDualFaces(DualFaceAttempts&& attempts);

// The pieces `which` marks (their maps or errors) as bytes, with a fingerprint of the refined mesh.
std::string WriteFaceMaps(const DualFaceAttempts& attempts, const std::vector<char>& which, const RefinedMesh& refined);
// Fills `attempts` from bytes of WriteFaceMaps; returns the pieces filled. Throws InputError for
// bytes written on another refined mesh or cut short (nothing is filled then).
std::vector<int> ReadFaceMaps(DualFaceAttempts& attempts, const std::string& bytes, const RefinedMesh& refined);

// Each feature arc as the refined mesh's points along it, in order.
std::vector<std::vector<int>> RefinedFeatureArcs(const RefinedMesh& refined, const FeatureGraph& features);
}
