// SPDX-License-Identifier: AGPL-3.0-or-later
// Validity of an all-hex mesh for a solver: conforming, closed 2-manifold boundary, no
// duplicate points, positively oriented cells (scaled Jacobian as Verdict computes it).
#pragma once

#include "dsm/FeatureGraph.h"

#include <array>
#include <map>
#include <string>

namespace dsm
{
// A hex whose scaled Jacobian is below this is degenerate: positive, but too flat for a solver
// (its Jacobian matrix is near singular at some corner), so the mesh is not valid. An option of
// the validator, the primalization filter and the command-line tools (--min-scaled-jacobian).
constexpr double DefaultScaledJacobianFloor = 1e-3;
// The quality report counts the hexes below this scaled Jacobian (issue tables and solvers'
// rules of thumb use 0.3); the validator's --quality-threshold / QualityThreshold.
constexpr double DefaultQualityThreshold = 0.3;
// Scaled Jacobian histogram: bin 0 holds the hexes <= 0, bin k (1..10) those in ((k-1)/10, k/10].
constexpr int HistogramBins = 11;
std::string HistogramBinLabel(int bin);

struct HexMeshReport
{
  int Cells = 0;
  int Points = 0;
  int NonHexCells = 0;        // set by callers that start from mixed cells
  int DuplicatePoints = 0;    // distinct point IDs at one position
  int UnusedPoints = 0;
  int DegenerateCells = 0;    // a point used twice by one cell
  int OverSharedFaces = 0;    // quads shared by more than two cells
  int MisorientedFaces = 0;   // interior quads used in the same direction by both cells
  int BoundaryFaces = 0;
  int NonManifoldBoundaryEdges = 0; // boundary edges not in exactly two boundary quads
  int InvertedCells = 0;      // scaled Jacobian <= 0
  int BelowFloorCells = 0;    // 0 < scaled Jacobian < ScaledJacobianFloor
  double ScaledJacobianFloor = DefaultScaledJacobianFloor;
  double MinScaledJacobian = 0, MeanScaledJacobian = 0, Percentile1ScaledJacobian = 0, Percentile5ScaledJacobian = 0;
  std::array<int, HistogramBins> ScaledJacobianHistogram{};
  double QualityThreshold = DefaultQualityThreshold;
  int BelowQualityThreshold = 0; // scaled Jacobian < QualityThreshold
  std::map<int, int> InteriorEdgeValences; // valence -> count
  std::map<int, int> BoundaryEdgeValences;
  double BoundaryDistance = -1; // max distance of hex boundary points to the input surface / its diagonal; -1: not measured
  double SurfaceCoverage = -1;  // the other way: max distance of the input's vertices and triangle centers to the
                                // hex boundary / the diagonal (a part of the volume the mesh leaves out shows here)
  int FeatureNodes = 0, FeatureNodesMissing = 0; // nodes that are not a hex vertex
  int FeatureArcs = 0, FeatureArcsMissing = 0;   // arcs not covered by hex boundary edges
  std::vector<int> MissingFeatureNodes, MissingFeatureArcs; // which (surface vertex IDs; arc IDs)
  std::vector<int> MissingFeatureNodeIds;                   // the missing nodes' IDs in the feature graph
  // A mesh that misses feature nodes or arcs is not valid unless this is false (the user let
  // it through: AllowMissingFeatures, --allow-missing-features).
  bool FeaturesRequired = true;

  bool Conforming() const
  {
    return NonHexCells == 0 && DuplicatePoints == 0 && DegenerateCells == 0 && OverSharedFaces == 0 &&
      MisorientedFaces == 0 && NonManifoldBoundaryEdges == 0 && Cells > 0;
  }
  bool FeaturesKept() const { return FeatureNodesMissing + FeatureArcsMissing == 0; }
  bool Valid() const
  {
    return Conforming() && InvertedCells == 0 && BelowFloorCells == 0 && MinScaledJacobian > 0 &&
      (FeaturesKept() || !FeaturesRequired);
  }
  int SingularInteriorEdges() const;
  int SingularBoundaryEdges() const;
  std::string Describe() const;
};

// Verdict's hex scaled Jacobian: the minimum over the 8 corners and the center of the
// determinant of the normalized Jacobian.
double HexScaledJacobian(const std::array<Vec3, 8>& corners);
// The same for the hex `hex` of a mesh's `points`.
double HexScaledJacobian(const std::vector<Vec3>& points, const std::array<int, 8>& hex);
// Every hex's, in hex order, over the cores (dsm::ParallelFor); the hexes' point IDs must exist.
std::vector<double> HexScaledJacobians(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes);

// Throws InputError for a floor or a quality threshold outside [0, 1).
HexMeshReport ValidateHexMesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  double scaledJacobianFloor = DefaultScaledJacobianFloor, double qualityThreshold = DefaultQualityThreshold);

// Adds the comparison with the input: boundary distance, surface coverage and CheckFeatures.
void CheckAgainstSurface(HexMeshReport& report, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 8>>& hexes, const SurfaceMesh& surface, const FeatureGraph& features);

// Only the feature part: which feature nodes are no hex vertex and which arcs no run of edges.
void CheckFeatures(HexMeshReport& report, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features);
}
