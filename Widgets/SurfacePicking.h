// SPDX-License-Identifier: AGPL-3.0-or-later
// Picking from a display position, shared by the tools: on the boundary surface (Freeform, feature
// graph) and among handles (Freeform constraints, stroke handles).
#pragma once

#include "dsm/Types.h"

#include <vtkCellLocator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <optional>

class vtkRenderer;

namespace dsm
{
namespace widgets
{
// The pick ray through a display point, from the near to the far clipping plane.
std::pair<Vec3, Vec3> RayAt(vtkRenderer* renderer, const double display[2]);

// The index of the point nearest to `display` on the screen, within `tolerance` pixels, or -1.
int NearestOnScreen(vtkRenderer* renderer, const std::vector<Vec3>& points, const double display[2],
  double tolerance = 12.0);

struct SurfaceHit
{
  Vec3 Position;
  vtkIdType Cell;
};

class SurfacePicker
{
public:
  // (Re)builds the locator when the surface is new or was modified since.
  void SetSurface(vtkPolyData* surface);
  vtkPolyData* Surface() const { return this->Surface_; }
  bool Empty() const { return !this->Surface_ || this->Surface_->GetNumberOfCells() == 0; }
  // The first surface point along the segment.
  std::optional<SurfaceHit> Pick(const Vec3& from, const Vec3& to) const;
  // The triangle `x` lies on (within `tolerance`), or -1.
  vtkIdType Attach(const Vec3& x, double tolerance) const;
  std::array<vtkIdType, 3> CornerIds(vtkIdType cell) const;
  std::array<Vec3, 3> Corners(vtkIdType cell) const;

private:
  vtkSmartPointer<vtkPolyData> Surface_;
  vtkNew<vtkCellLocator> Locator_;
  vtkMTimeType BuiltAt_ = 0;
};
}
}
