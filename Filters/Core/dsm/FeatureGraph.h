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
}
