// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Domain.h"

#include "dsm/SurfaceCheck.h"

namespace dsm
{
Domain PrepareDomain(SurfaceMesh surface, const std::string& name, const DomainOptions& options,
  const ProgressCallback& progress)
{
  Domain d;
  RequireValidSurface(surface, name);
  if (progress) progress(0.1);
  d.Features = ExtractFeatureGraph(surface, options.FeatureAngle, options.FeatureEdits);
  if (progress) progress(0.2);
  TetrahedralizeOptions tetgen;
  tetgen.TargetEdgeLength = options.TargetEdgeLength;
  tetgen.MaximumTets = options.MaximumTets;
  tetgen.TimeLimitSeconds = options.TetGenTimeLimit;
  tetgen.TetsAcrossWalls = options.TetsAcrossWalls;
  if (progress)
    tetgen.WhileWaiting = [&progress] { progress(0.2); };
  d.Tets = Tetrahedralize(surface, tetgen);
  if (progress) progress(0.8);
  d.Field = ComputeOrientationField(surface, d.Features);
  d.Surface = std::move(surface);
  if (progress) progress(1.0);
  return d;
}

SheetValues EvaluateSheets(const std::vector<DualSheet>& sheets, const std::vector<Vec3>& points)
{
  SheetValues values;
  for (const DualSheet& s : sheets)
    values.push_back(EvaluateSheet(*s.Function, points));
  return values;
}

SheetEvaluator EvaluatorOf(std::vector<DualSheet> sheets)
{
  return [sheets = std::move(sheets)](const std::vector<Vec3>& points) { return EvaluateSheets(sheets, points); };
}

std::vector<int> SheetIds(const std::vector<DualSheet>& sheets)
{
  std::vector<int> ids;
  for (const DualSheet& s : sheets)
    ids.push_back(s.Id);
  return ids;
}
}
