// SPDX-License-Identifier: AGPL-3.0-or-later
// Sheet functions (paper section 4.1) and their front/back conventions.
#include "TestSupport.h"

using namespace dsmtest;
using dsm::Vec2;
using dsm::Vec3;

TEST(Sheets, FrontSides)
{
  EXPECT_GT(dsm::PlaneSheet(Vec3(0, 0, 0), Vec3(2, 0, 0)).Value(Vec3(0.1, 5, 5)), 0);
  EXPECT_NEAR(dsm::PlaneSheet(Vec3(1, 0, 0), Vec3(2, 0, 0)).Value(Vec3(3, 0, 0)), 2, 1e-12);
  EXPECT_NEAR(dsm::SphereSheet(Vec3(0, 0, 0), 0.5).Value(Vec3(1, 0, 0)), 0.5, 1e-12);
  EXPECT_LT(dsm::SphereSheet(Vec3(0, 0, 0), 0.5).Value(Vec3(0, 0, 0)), 0);
  const dsm::CylinderSheet cylinder(Vec3(0, 0, 0), Vec3(0, 0, 3), 0.25);
  EXPECT_NEAR(cylinder.Value(Vec3(0.5, 0, 100)), 0.25, 1e-12);
  EXPECT_LT(cylinder.Value(Vec3(0, 0.1, -7)), 0);
  EXPECT_THROW(dsm::PlaneSheet(Vec3(0, 0, 0), Vec3(0, 0, 0)), dsm::InputError);
  EXPECT_THROW(dsm::SphereSheet(Vec3(0, 0, 0), -1), dsm::InputError);
}

TEST(Sheets, HermiteRBFInterpolatesPositionsAndGradients)
{
  // [MGV11]: zero at each constraint, gradient equal to the constraint's there.
  std::vector<dsm::HermiteRBF<3>::Constraint> c = { { Vec3(0, 0, 0), Vec3(1, 0, 0) },
    { Vec3(0.1, 0.3, 0), Vec3(0.9, -0.3, 0) }, { Vec3(-0.1, -0.2, 0.3), Vec3(1, 0.2, 0.1) } };
  const dsm::HermiteRBFSheet sheet(c);
  for (const auto& k : c)
  {
    EXPECT_NEAR(sheet.Value(k.Position), 0, 1e-9);
    EXPECT_NEAR((sheet.Gradient(k.Position) - k.Gradient).norm(), 0, 1e-8);
  }
  // Front: along the gradients.
  EXPECT_GT(sheet.Value(Vec3(0.2, 0, 0)), 0);
  EXPECT_LT(sheet.Value(Vec3(-0.2, 0, 0)), 0);
}

TEST(Sheets, OneHermiteConstraintIsAPlane)
{
  const dsm::HermiteRBFSheet sheet({ { Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 2) } });
  for (const Vec3& p : { Vec3(1, 1, 0.3), Vec3(-3, 2, 0.3), Vec3(0, 0, 1.3) })
    EXPECT_NEAR(sheet.Value(p), 2 * (p[2] - 0.3), 1e-9);
}

TEST(Sheets, HermiteRBFRejectsBadConstraints)
{
  EXPECT_THROW(dsm::HermiteRBFSheet({}), dsm::InputError);
  EXPECT_THROW(dsm::HermiteRBFSheet({ { Vec3(0, 0, 0), Vec3(0, 0, 0) } }), dsm::InputError);
  EXPECT_THROW(dsm::HermiteRBFSheet({ { Vec3(0, 0, 0), Vec3(1, 0, 0) }, { Vec3(0, 0, 0), Vec3(0, 1, 0) } }), dsm::InputError);
}

TEST(Sheets, SketchIsExtrudedAlongTheCanvasNormal)
{
  // A circle-ish stroke on the z = 0 canvas: the sheet is a cylinder-like surface along z.
  std::vector<dsm::HermiteRBF<2>::Constraint> c;
  for (int k = 0; k < 8; ++k)
  {
    const double a = 2 * M_PI * k / 8;
    c.push_back({ Vec2(0.3 * std::cos(a), 0.3 * std::sin(a)), Vec2(std::cos(a), std::sin(a)) });
  }
  const dsm::SketchSheet sheet(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0), c);
  for (const auto& k : c)
  {
    const Vec3 p = sheet.FromCanvas(k.Position);
    EXPECT_NEAR(sheet.Value(p), 0, 1e-9);
    EXPECT_NEAR(sheet.Value(p + Vec3(0, 0, 5)), 0, 1e-9);
    EXPECT_NEAR((sheet.ToCanvas(p) - k.Position).norm(), 0, 1e-12);
  }
  EXPECT_LT(sheet.Value(Vec3(0, 0, 0.7)), 0);
  EXPECT_GT(sheet.Value(Vec3(0.5, 0, -0.4)), 0);
  EXPECT_THROW(dsm::SketchSheet(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 0, 1), c), dsm::InputError);
}

TEST(Sheets, BoundaryOffsetIsPositiveTowardTheBoundary)
{
  const dsm::SurfaceMesh cube = dsm::ReadOFF(DataPath("cube.off"));
  const dsm::BoundaryOffsetSheet sheet(cube, 0.1);
  EXPECT_NEAR(sheet.Value(Vec3(0, 0, 0)), 0.1 - 0.5, 1e-9);
  EXPECT_NEAR(sheet.Value(Vec3(0.4, 0, 0)), 0, 1e-9);
  EXPECT_NEAR(sheet.Value(Vec3(0.45, 0.1, 0)), 0.05, 1e-9);
  EXPECT_NEAR(sheet.Value(Vec3(1, 0, 0)), 0.6, 1e-9); // outside: beyond the boundary, still front
}

TEST(Sheets, EvaluateOverPoints)
{
  const dsm::PlaneSheet plane(Vec3(0, 0, 0), Vec3(0, 1, 0));
  const auto v = dsm::EvaluateSheet(plane, { Vec3(0, 1, 0), Vec3(0, -2, 0) });
  EXPECT_EQ(v, (std::vector<double>{ 1, -2 }));
}
