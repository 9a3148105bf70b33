// SPDX-License-Identifier: AGPL-3.0-or-later
// Closest points on segments and polylines, and points by arc length: feature arcs (final
// adjustment, validation) and hand-drawn strokes (the sketch tool) use the same helpers.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

namespace dsm
{
// The parameter in [0, 1] of the point of segment ab closest to x (0 for a point segment).
template <class V>
double ClosestOnSegment(const V& a, const V& b, const V& x)
{
  const V d = b - a;
  const double length2 = d.squaredNorm();
  return length2 > 0 ? std::clamp((x - a).dot(d) / length2, 0.0, 1.0) : 0.0;
}

template <class V>
struct PolylinePoint
{
  V Point;
  V Direction;        // unit direction of its segment (zero on a polyline of one point)
  size_t Segment = 0; // from vertex Segment to Segment + 1
  double T = 0;       // along that segment, in [0, 1]
  double Distance = std::numeric_limits<double>::infinity();
};

// The point of the polyline closest to x; the first of equally close ones.
template <class V>
PolylinePoint<V> ClosestOnPolyline(const std::vector<V>& line, const V& x)
{
  PolylinePoint<V> best;
  best.Point = line.front();
  best.Direction = V::Zero();
  if (line.size() == 1)
    best.Distance = (line.front() - x).norm();
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const V d = line[i + 1] - line[i];
    const double t = ClosestOnSegment(line[i], line[i + 1], x);
    const V p = line[i] + t * d;
    const double distance = (p - x).norm();
    if (distance < best.Distance)
    {
      best.Point = p;
      best.Direction = d.squaredNorm() > 0 ? V(d.normalized()) : V(V::Zero());
      best.Segment = i;
      best.T = t;
      best.Distance = distance;
    }
  }
  return best;
}

// A polyline parameterized by arc length.
template <class V>
class ArcLength
{
public:
  explicit ArcLength(const std::vector<V>& line)
    : Line(line)
    , Length(1, 0.0)
  {
    for (size_t i = 1; i < line.size(); ++i)
      Length.push_back(Length.back() + (line[i] - line[i - 1]).norm());
  }
  double Total() const { return Length.back(); }
  // The point at arc length s, clamped to [0, Total()].
  V At(double s) const
  {
    if (Line.size() < 2)
      return Line.front();
    s = std::clamp(s, 0.0, Total());
    const size_t b = std::min<size_t>(std::upper_bound(Length.begin(), Length.end(), s) - Length.begin(), Line.size() - 1);
    const size_t a = b - 1;
    const double span = Length[b] - Length[a];
    const double t = span > 0 ? (s - Length[a]) / span : 0.0;
    return V(Line[a] + t * (Line[b] - Line[a]));
  }
  // The arc length of the point at parameter t of segment i.
  double AtSegment(size_t i, double t) const { return Length[i] + t * (Length[i + 1] - Length[i]); }

private:
  const std::vector<V>& Line;
  std::vector<double> Length;
};
}
