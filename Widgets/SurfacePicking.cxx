// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SurfacePicking.h"

#include <vtkGenericCell.h>
#include <vtkInteractorObserver.h>

#include <cmath>

namespace dsm
{
namespace widgets
{
std::pair<Vec3, Vec3> RayAt(vtkRenderer* renderer, const double display[2])
{
  double nearPoint[4], farPoint[4];
  vtkInteractorObserver::ComputeDisplayToWorld(renderer, display[0], display[1], 0.0, nearPoint);
  vtkInteractorObserver::ComputeDisplayToWorld(renderer, display[0], display[1], 1.0, farPoint);
  return { Vec3(nearPoint[0], nearPoint[1], nearPoint[2]), Vec3(farPoint[0], farPoint[1], farPoint[2]) };
}

int NearestOnScreen(vtkRenderer* renderer, const std::vector<Vec3>& points, const double display[2],
  double tolerance)
{
  int best = -1;
  double bestDistance = tolerance;
  for (size_t i = 0; renderer && i < points.size(); ++i)
  {
    double d[3];
    vtkInteractorObserver::ComputeWorldToDisplay(renderer, points[i][0], points[i][1], points[i][2], d);
    const double distance = std::hypot(d[0] - display[0], d[1] - display[1]);
    if (distance < bestDistance)
    {
      best = static_cast<int>(i);
      bestDistance = distance;
    }
  }
  return best;
}

void SurfacePicker::SetSurface(vtkPolyData* surface)
{
  if (surface == this->Surface_ && (!surface || surface->GetMTime() <= this->BuiltAt_))
    return;
  this->Surface_ = surface;
  if (!this->Empty())
  {
    this->Locator_->SetDataSet(surface);
    this->Locator_->BuildLocator();
    this->BuiltAt_ = surface->GetMTime();
  }
}

std::optional<SurfaceHit> SurfacePicker::Pick(const Vec3& from, const Vec3& to) const
{
  if (this->Empty())
    return std::nullopt;
  double t, x[3], pcoords[3];
  int subId;
  vtkIdType cell = -1;
  vtkNew<vtkGenericCell> scratch;
  if (!this->Locator_->IntersectWithLine(from.data(), to.data(), 0.0, t, x, pcoords, subId, cell, scratch))
    return std::nullopt;
  return SurfaceHit{ Vec3(x[0], x[1], x[2]), cell };
}

vtkIdType SurfacePicker::Attach(const Vec3& x, double tolerance) const
{
  if (this->Empty())
    return -1;
  double closest[3], d2;
  vtkIdType cell;
  int subId;
  this->Locator_->FindClosestPoint(x.data(), closest, cell, subId, d2);
  return std::sqrt(d2) <= tolerance ? cell : -1;
}

std::array<vtkIdType, 3> SurfacePicker::CornerIds(vtkIdType cell) const
{
  const vtkIdType* ids;
  vtkIdType n;
  this->Surface_->GetCellPoints(cell, n, ids);
  return { ids[0], ids[1], ids[2] };
}

std::array<Vec3, 3> SurfacePicker::Corners(vtkIdType cell) const
{
  std::array<Vec3, 3> p;
  const auto ids = this->CornerIds(cell);
  for (int c = 0; c < 3; ++c)
    this->Surface_->GetPoint(ids[c], p[c].data());
  return p;
}
}
}
