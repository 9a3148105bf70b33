// SPDX-License-Identifier: AGPL-3.0-or-later
// The geometry behind the editing tools of paper section 4.1 (Fig. 6-7), apart from any widget:
// a Freeform constraint oriented by the 4-RoSy field and turned about the surface normal, the
// sheet under the cursor, a screen stroke on the canvas made into a cylinder (best-fit circle) or
// into 2D Hermite constraints, and the surface vertex or edge picked for the feature graph (4.1.2).
#pragma once

#include "dsm/Types.h"

#include <optional>

namespace dsm
{
// Of the four field directions at each corner of a boundary triangle (d, n x d, -d, -n x d), the
// one closest to `reference`, blended by the barycentric `weights` and made tangent to the blended
// normal. A zero reference takes the first corner's d: a new sheet follows the field as it is.
Vec3 FieldDirectionAt(const std::array<Vec3, 3>& directions, const std::array<Vec3, 3>& normals,
  const Vec3& weights, const Vec3& reference);

// `v` turned by `radians` about `axis` (right-handed; the axis need not be unit).
Vec3 RotateAbout(const Vec3& v, const Vec3& axis, double radians);

// The first point from `from` toward `to` where `f` changes sign (sampled, then bisected), or
// nothing: the sheet under the cursor when the boundary is hidden.
std::optional<Vec3> FirstZeroCrossing(
  const std::function<double(const Vec3&)>& f, const Vec3& from, const Vec3& to, int samples = 256);

struct Circle2
{
  Vec2 Center = Vec2::Zero();
  double Radius = 0;
};
// The least-squares circle of a stroke: the algebraic fit, refined by Gauss-Newton on the
// geometric distance. Throws InputError for fewer than three distinct points or a straight stroke.
Circle2 FitCircle(const std::vector<Vec2>& stroke);

struct StrokeConstraint
{
  Vec2 Position;
  Vec2 Gradient; // unit, the stroke's left normal: the sheet's front is on the stroke's left
};
// The stroke resampled to `count` points evenly spaced along its length, each a 2D Hermite
// constraint. Throws InputError for a stroke shorter than a point or a count below 2.
std::vector<StrokeConstraint> StrokeConstraints(const std::vector<Vec2>& stroke, int count);

// Of a triangle picked at `x`, the corner nearest to it (0, 1, 2) and the edge nearest to it
// (k: from corner k to corner k + 1 mod 3): what a click on the surface means to the feature
// graph tool.
int NearestCorner(const std::array<Vec3, 3>& corners, const Vec3& x);
int NearestEdge(const std::array<Vec3, 3>& corners, const Vec3& x);
}
