// SPDX-License-Identifier: AGPL-3.0-or-later
// Domain preparation (paper section 4): the checked surface, its tetrahedralization, feature
// graph and 4-RoSy field, and the discretization of dual sheets over the tet mesh.
#pragma once

#include "dsm/FeatureGraph.h"
#include "dsm/OrientationField.h"
#include "dsm/SheetFunctions.h"
#include "dsm/Tetrahedralize.h"
#include "dsm/TopologyExtraction.h"

namespace dsm
{
struct DomainOptions
{
  double FeatureAngle = 30;
  double TargetEdgeLength = 0;
  FeatureGraphEdits FeatureEdits;
  double MaximumTets = DefaultMaximumTets; // TetrahedralizeOptions
  double TetGenTimeLimit = 0;               // TetrahedralizeOptions::TimeLimitSeconds
  double TetsAcrossWalls = 0;               // TetrahedralizeOptions
};

struct Domain
{
  SurfaceMesh Surface;
  TetMesh Tets;
  FeatureGraph Features;
  OrientationField Field;
};

// Throws InputError for a surface that does not bound a volume, or bad feature edits.
Domain PrepareDomain(SurfaceMesh surface, const std::string& name, const DomainOptions& options,
  const ProgressCallback& progress = {});

SheetValues EvaluateSheets(const std::vector<DualSheet>& sheets, const std::vector<Vec3>& points);
SheetEvaluator EvaluatorOf(std::vector<DualSheet> sheets); // EvaluateSheets on given points
std::vector<int> SheetIds(const std::vector<DualSheet>& sheets);
}
