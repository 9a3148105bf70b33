// SPDX-License-Identifier: AGPL-3.0-or-later
// The Freeform tool's representation (paper section 4.1, Fig. 6) driven through its actions with
// display coordinates, as the widget does for the mouse: on the cube's domain and 4-RoSy field.
#include "vtkFreeformSheetRepresentation.h"

#include "WidgetTestSupport.h"

#include <gtest/gtest.h>

#include <vtkAutoInit.h>
#include <vtkDoubleArray.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

using namespace dsmtest;

namespace
{
struct FreeformScene : CubeDomain, ToolView
{
  vtkNew<vtkFreeformSheetRepresentation> tool;

  explicit FreeformScene(const Vec3& eye)
    : ToolView(eye, Vec3::Zero())
  {
    tool->SetRenderer(this->Renderer);
    tool->SetBoundary(this->Boundary());
  }

  Vec3 Position(int i) { return Vec3(tool->GetConstraints()->GetTuple(i)); }
  Vec3 Gradient(int i) { return Vec3(tool->GetConstraints()->GetTuple(i) + 3); }
  bool Add(double x, double y)
  {
    const double d[2] = { x, y };
    return tool->AddConstraint(d);
  }
};
}

TEST(FreeformTool, ShiftClickPlacesConstraintsAlongTheField)
{
  FreeformScene scene(Vec3(0, 0, 5)); // looking down -z onto the face z = 0.5
  ASSERT_TRUE(scene.Add(200, 200));
  ASSERT_EQ(scene.tool->GetNumberOfConstraints(), 1);
  EXPECT_NEAR(scene.Position(0).z(), 0.5, 1e-9);
  EXPECT_NEAR(scene.Position(0).head<2>().norm(), 0, 1e-6);
  // Tangent to the face, unit: one of the field's four directions.
  EXPECT_NEAR(scene.Gradient(0).z(), 0, 1e-9);
  EXPECT_NEAR(scene.Gradient(0).norm(), 1, 1e-9);
  EXPECT_EQ(scene.tool->GetSelectedConstraint(), 0);

  // The second follows the field direction closest to the sheet's gradient there.
  ASSERT_TRUE(scene.Add(260, 230));
  EXPECT_NEAR(scene.Position(1).z(), 0.5, 1e-9);
  EXPECT_GT(scene.Gradient(1).dot(scene.Gradient(0)), 0.99);
  EXPECT_EQ(scene.tool->GetSelectedConstraint(), 1);

  // Off the model: nothing.
  EXPECT_FALSE(scene.Add(5, 5));
  EXPECT_EQ(scene.tool->GetNumberOfConstraints(), 2);
}

TEST(FreeformTool, TurnDragAndDelete)
{
  FreeformScene scene(Vec3(0, 0, 5));
  ASSERT_TRUE(scene.Add(200, 200));
  ASSERT_TRUE(scene.Add(260, 230));
  const Vec3 before = scene.Gradient(1);
  ASSERT_TRUE(scene.tool->TurnSelectedConstraint(Pi / 2)); // R: a quarter turn about the normal
  EXPECT_NEAR(scene.Gradient(1).dot(before), 0, 1e-9);
  EXPECT_NEAR(scene.Gradient(1).z(), 0, 1e-9);

  // Press on the first, drag it: it stays on the face, its gradient tangent.
  const double press[2] = { 200, 200 };
  ASSERT_TRUE(scene.tool->SelectConstraint(press));
  EXPECT_EQ(scene.tool->GetSelectedConstraint(), 0);
  const double to[2] = { 150, 260 };
  ASSERT_TRUE(scene.tool->MoveSelectedConstraint(to));
  EXPECT_NEAR(scene.Position(0).z(), 0.5, 1e-9);
  EXPECT_LT(scene.Position(0).x(), -0.05);
  EXPECT_GT(scene.Position(0).y(), 0.05);
  EXPECT_NEAR(scene.Gradient(0).z(), 0, 1e-9);

  const double nowhere[2] = { 390, 10 };
  EXPECT_FALSE(scene.tool->SelectConstraint(nowhere));
  EXPECT_FALSE(scene.tool->RemoveSelectedConstraint());
  ASSERT_TRUE(scene.tool->SelectConstraint(press) || scene.tool->SelectConstraint(to));
  ASSERT_TRUE(scene.tool->RemoveSelectedConstraint());
  EXPECT_EQ(scene.tool->GetNumberOfConstraints(), 1);
}

TEST(FreeformTool, HiddenBoundaryPicksTheSheetInside)
{
  FreeformScene scene(Vec3(3, 1, 5));
  // The sheet x + y = 0 through the cube's center.
  scene.tool->SetNumberOfConstraints(1);
  scene.tool->SetConstraint(0, 0, 0, 0, 1, 1, 0);
  scene.tool->SetBoundaryHidden(true);
  const Vec2 center = scene.Display(Vec3::Zero());
  ASSERT_TRUE(scene.Add(center[0], center[1]));
  ASSERT_EQ(scene.tool->GetNumberOfConstraints(), 2);
  EXPECT_LT(scene.Position(1).norm(), 0.01);
  EXPECT_GT(scene.Gradient(1).dot(Vec3(1, 1, 0).normalized()), 0.999);
  // A ray that misses the sheet inside the box adds nothing.
  scene.tool->SetConstraint(0, 0.45, 0.45, 0, 1, 1, 0);
  EXPECT_FALSE(scene.Add(10, 390));
}
