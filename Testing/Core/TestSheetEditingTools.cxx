// SPDX-License-Identifier: AGPL-3.0-or-later
// The geometry of the sheet-editing tools (paper section 4.1, Fig. 6-7), without a widget.
#include "TestSupport.h"

#include "dsm/SheetEditingTools.h"

#include <cmath>

using dsm::Vec2;
using dsm::Vec3;

namespace
{
const std::array<Vec3, 3> Up = { Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1) };
const double Pi = 3.14159265358979323846;
}

TEST(SheetEditingTools, FieldDirectionIsTheRotationClosestToTheReference)
{
  // Corners whose field differs by the 4-RoSy symmetry (90 degrees) still agree.
  const std::array<Vec3, 3> d = { Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0) };
  const Vec3 w(0.2, 0.3, 0.5);
  EXPECT_TRUE(dsm::FieldDirectionAt(d, Up, w, Vec3(1, 0.2, 0)).isApprox(Vec3(1, 0, 0), 1e-12));
  EXPECT_TRUE(dsm::FieldDirectionAt(d, Up, w, Vec3(0.1, -1, 0)).isApprox(Vec3(0, -1, 0), 1e-12));
  // No reference: a new sheet follows the first corner's direction.
  EXPECT_TRUE(dsm::FieldDirectionAt(d, Up, w, Vec3::Zero()).isApprox(Vec3(1, 0, 0), 1e-12));
  // The result is tangent to the surface even where the corners' directions are not.
  const std::array<Vec3, 3> tilted = { Vec3(1, 0, 0.5), Vec3(1, 0, 0.5), Vec3(1, 0, 0.5) };
  const Vec3 t = dsm::FieldDirectionAt(tilted, Up, w, Vec3(1, 0, 0));
  EXPECT_NEAR(t.z(), 0, 1e-12);
  EXPECT_NEAR(t.norm(), 1, 1e-12);
}

TEST(SheetEditingTools, QuarterTurnAboutTheNormal)
{
  const Vec3 g = dsm::RotateAbout(Vec3(1, 0, 0), Vec3(0, 0, 2), Pi / 2);
  EXPECT_TRUE(g.isApprox(Vec3(0, 1, 0), 1e-12));
  // Four quarter turns: back where it started (the 4-RoSy symmetry).
  Vec3 v(0.3, -0.7, 0);
  for (int k = 0; k < 4; ++k)
    v = dsm::RotateAbout(v, Vec3(0, 0, 1), Pi / 2);
  EXPECT_TRUE(v.isApprox(Vec3(0.3, -0.7, 0), 1e-12));
}

TEST(SheetEditingTools, FirstZeroCrossingAlongARay)
{
  const auto sphere = [](const Vec3& p) { return p.norm() - 0.5; };
  const auto hit = dsm::FirstZeroCrossing(sphere, Vec3(-2, 0.1, 0), Vec3(2, 0.1, 0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), -std::sqrt(0.25 - 0.01), 1e-9); // the near side, not the far one
  EXPECT_FALSE(dsm::FirstZeroCrossing(sphere, Vec3(-2, 1, 0), Vec3(2, 1, 0)).has_value());
  const auto nan = [](const Vec3&) { return std::nan(""); };
  EXPECT_FALSE(dsm::FirstZeroCrossing(nan, Vec3(0, 0, 0), Vec3(1, 0, 0)).has_value());
}

TEST(SheetEditingTools, BestFitCircleOfAJitteredStroke)
{
  // Three quarters of a circle drawn by hand: +-2% radial jitter.
  std::vector<Vec2> stroke;
  for (int k = 0; k <= 60; ++k)
  {
    const double a = 1.5 * Pi * k / 60;
    const double r = 0.3 * (1 + 0.02 * std::sin(7.0 * k));
    stroke.push_back(Vec2(0.1, -0.2) + r * Vec2(std::cos(a), std::sin(a)));
  }
  const dsm::Circle2 c = dsm::FitCircle(stroke);
  EXPECT_NEAR(c.Center.x(), 0.1, 0.005);
  EXPECT_NEAR(c.Center.y(), -0.2, 0.005);
  EXPECT_NEAR(c.Radius, 0.3, 0.003);
  EXPECT_THROW(dsm::FitCircle({ Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3) }), dsm::InputError);
  EXPECT_THROW(dsm::FitCircle({ Vec2(0, 0), Vec2(1, 1) }), dsm::InputError);
}

TEST(SheetEditingTools, StrokeBecomesEvenlySpacedHermiteConstraints)
{
  // An L-shaped stroke with repeated samples, as a mouse produces them.
  const std::vector<Vec2> stroke = { Vec2(0, 0), Vec2(0.5, 0), Vec2(0.5, 0), Vec2(1, 0),
    Vec2(1, 0.5), Vec2(1, 1) };
  const auto c = dsm::StrokeConstraints(stroke, 5);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_TRUE(c.front().Position.isApprox(Vec2(0, 0)));
  EXPECT_TRUE(c.back().Position.isApprox(Vec2(1, 1)));
  EXPECT_TRUE(c[1].Position.isApprox(Vec2(0.5, 0)));
  EXPECT_TRUE(c[3].Position.isApprox(Vec2(1, 0.5)));
  // Left normals: up along the first leg, toward -x along the second.
  EXPECT_TRUE(c[0].Gradient.isApprox(Vec2(0, 1), 1e-12));
  EXPECT_TRUE(c[4].Gradient.isApprox(Vec2(-1, 0), 1e-12));
  for (const auto& k : c)
    EXPECT_NEAR(k.Gradient.norm(), 1, 1e-12);
  // At the corner the tangent is the average of both legs.
  EXPECT_TRUE(c[2].Gradient.isApprox(Vec2(-1, 1).normalized(), 1e-12));
  EXPECT_THROW(dsm::StrokeConstraints({ Vec2(0, 0), Vec2(0, 0) }, 4), dsm::InputError);
  EXPECT_THROW(dsm::StrokeConstraints(stroke, 1), dsm::InputError);
}

TEST(SheetEditingTools, FeatureGraphPicksTheNearestCornerAndEdge)
{
  const std::array<Vec3, 3> t = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  EXPECT_EQ(dsm::NearestCorner(t, Vec3(0.1, 0.1, 0)), 0);
  EXPECT_EQ(dsm::NearestCorner(t, Vec3(0.7, 0.2, 0)), 1);
  EXPECT_EQ(dsm::NearestCorner(t, Vec3(0.2, 0.6, 0)), 2);
  EXPECT_EQ(dsm::NearestEdge(t, Vec3(0.5, 0.05, 0)), 0);  // along y = 0
  EXPECT_EQ(dsm::NearestEdge(t, Vec3(0.45, 0.45, 0)), 1); // the hypotenuse
  EXPECT_EQ(dsm::NearestEdge(t, Vec3(0.05, 0.5, 0)), 2);  // along x = 0
}
