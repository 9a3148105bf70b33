// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph of the boundary surface (paper section 4.1.2): sharp edges by dihedral angle,
// feature nodes (vertices with one or three or more sharp edges) and feature arcs (runs of sharp
// edges between nodes, or closed loops without a node), with the paper's manual edits.
#pragma once

#include "dsm/Types.h"

namespace dsm
{
struct FeatureGraphEdits
{
  std::vector<std::array<int, 2>> AddedArcEdges; // surface edges made into feature edges
  std::vector<int> AddedNodes;                   // vertices on arcs made into nodes (splits the arc)
  std::vector<int> RemovedNodes;                 // nodes of exactly two arcs (merges them)
  std::vector<int> IsolatedNodes;                // nodes on no arc
  // Arcs dropped, by their IDs in the graph the other edits give (as dsm-layout --features lists
  // it); the nodes they leave with two arcs or none go too.
  std::vector<int> RemovedArcs;
  // Arcs dropped by one of their surface edges (what the feature-graph tool picks; unlike an
  // arc ID it stays right when other edits renumber the arcs).
  std::vector<std::array<int, 2>> RemovedArcEdges;
};

struct FeatureGraph
{
  std::vector<int> Nodes;             // surface vertex IDs; node ID = index
  std::vector<std::vector<int>> Arcs; // vertex sequences; closed loops repeat the first vertex last
  bool IsClosedLoop(size_t arc) const { return Arcs[arc].size() > 2 && Arcs[arc].front() == Arcs[arc].back() && NodeOfVertex(Arcs[arc].front()) < 0; }
  int NodeOfVertex(int vertex) const;
};

// Throws InputError when an edit names an edge that is not a surface edge, a vertex out of
// range, or a node that cannot be removed.
FeatureGraph ExtractFeatureGraph(const SurfaceMesh& surface, double featureAngleDegrees,
  const FeatureGraphEdits& edits = {});

// The surface split by the feature arcs into patches (the faces a solver's boundary conditions
// go on): per triangle its patch ID. Patches are numbered by the arcs they lie beside (left, then
// right of arc 0's first edge, then arc 1's, ...), those beside no arc after, by smallest vertex:
// the same numbers on the input surface and on the domain's boundary (TetGen's points added).
std::vector<int> SurfacePatches(const SurfaceMesh& surface, const FeatureGraph& features);

// What a designer needs to know of the features to place sheets (dsm-layout --features, the
// feature graph output's arrays): per node its position and arcs; per arc its end nodes, length,
// crease angle (between the faces' normals, what feature_angle compares; negative where the
// surface is concave there) and the two patches beside it.
struct FeatureSummary
{
  struct Node
  {
    int Vertex = -1;
    Vec3 Position = Vec3::Zero();
    std::vector<int> Arcs;
  };
  struct Arc
  {
    std::array<int, 2> Nodes{ -1, -1 }; // end nodes; -1 -1 for a closed loop
    Vec3 Start = Vec3::Zero(), End = Vec3::Zero();
    int Edges = 0;
    double Length = 0;
    double MinCreaseDegrees = 0, MaxCreaseDegrees = 0, MeanCreaseDegrees = 0; // mean by length
    std::array<int, 2> Patches{ -1, -1 }; // on its left and right (the same where one patch wraps)
  };
  std::vector<Node> Nodes;
  std::vector<Arc> Arcs;
  std::vector<int> TrianglePatch; // SurfacePatches
  int Patches = 0;
};
FeatureSummary SummarizeFeatures(const SurfaceMesh& surface, const FeatureGraph& features);

// The summary as two tables (nodes, arcs) of text.
std::string DescribeFeatures(const FeatureSummary& summary);
}
