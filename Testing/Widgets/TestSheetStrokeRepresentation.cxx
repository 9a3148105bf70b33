// SPDX-License-Identifier: AGPL-3.0-or-later
// The Cylinder and 2D Sketch tools' representation (paper section 4.1, Fig. 7) driven through its
// actions with display coordinates, as vtkSheetStrokeWidget does for the mouse.
#include "vtkSheetStrokeRepresentation.h"

#include "WidgetTestSupport.h"
#include "dsm/HermiteRBF.h"

#include <gtest/gtest.h>

#include <vtkAutoInit.h>
#include <vtkDoubleArray.h>

#include <cmath>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

using namespace dsmtest;

namespace
{
// The tool over the unit cube [-0.5, 0.5]^3, seen from `eye`.
struct StrokeScene : ToolView
{
  vtkNew<vtkSheetStrokeRepresentation> tool;

  StrokeScene(int mode, const Vec3& eye)
    : ToolView(eye, Vec3::Zero())
  {
    tool->SetRenderer(this->Renderer);
    tool->SetMode(mode);
    double bounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
    tool->PlaceWidget(bounds);
  }

  void Stroke(const std::vector<Vec2>& display)
  {
    tool->StartStroke(display.front().data());
    for (size_t i = 1; i < display.size(); ++i)
      tool->ExtendStroke(display[i].data());
  }
};

std::vector<Vec2> Circle(const Vec2& center, double radius, double jitter)
{
  std::vector<Vec2> points;
  for (int k = 0; k <= 40; ++k)
  {
    const double a = 2 * Pi * k / 40;
    points.push_back(center + radius * (1 + jitter * std::sin(7.0 * k)) * Vec2(std::cos(a), std::sin(a)));
  }
  return points;
}
}

TEST(CylinderTool, StrokeBecomesACylinderAlongTheView)
{
  StrokeScene scene(vtkSheetStrokeRepresentation::Cylinder, Vec3(1, 2, 4));
  // A circle drawn around the cube's center, 60 pixels across in radius, 3% jitter.
  const Vec2 center = scene.Display(Vec3::Zero());
  scene.Stroke(Circle(center, 60, 0.03));
  ASSERT_TRUE(scene.tool->EndStroke()) << scene.tool->GetStrokeError();
  const Vec3 axis(scene.tool->GetAxis());
  EXPECT_GT(axis.dot(Vec3(1, 2, 4).normalized()), 1 - 1e-9); // along the view, toward the camera
  EXPECT_LT(Vec3(scene.tool->GetCenter()).norm(), 0.01);      // on the canvas through the center
  // The radius is the circle's: 60 pixels at the center's depth.
  const Vec3 u = Vec3(0, 1, 0).cross(axis).normalized();
  const double r = scene.tool->GetRadius();
  EXPECT_NEAR((scene.Display(r * u) - center).norm(), 60, 2);

  // The radius handle, then the center handle, dragged on the canvas.
  const Vec2 handle = scene.Display(Vec3(scene.tool->GetCenter()) + r * Vec3(0, 1, 0).cross(axis).normalized());
  ASSERT_TRUE(scene.tool->SelectHandle(handle.data()));
  EXPECT_EQ(scene.tool->GetSelectedHandle(), 1);
  const Vec2 middle = scene.Display(Vec3(scene.tool->GetCenter()));
  const Vec2 outward = middle + 1.5 * (handle - middle);
  ASSERT_TRUE(scene.tool->MoveSelectedHandle(outward.data()));
  EXPECT_NEAR(scene.tool->GetRadius(), 1.5 * r, 1e-6);
  ASSERT_TRUE(scene.tool->SelectHandle(middle.data()));
  EXPECT_EQ(scene.tool->GetSelectedHandle(), 0);
  const Vec2 moved = middle + Vec2(-30, 20);
  ASSERT_TRUE(scene.tool->MoveSelectedHandle(moved.data()));
  EXPECT_LT((scene.Display(Vec3(scene.tool->GetCenter())) - moved).norm(), 1e-6);
  EXPECT_GT(Vec3(scene.tool->GetAxis()).dot(axis), 1 - 1e-9); // the axis stays

  // Ctrl+drag turns the canvas: the axis turns with it.
  ASSERT_TRUE(scene.tool->RotateCanvas(Pi / 6, 0));
  EXPECT_NEAR(Vec3(scene.tool->GetAxis()).dot(axis), std::cos(Pi / 6), 1e-9);
}

TEST(CylinderTool, AStraightStrokeLeavesTheCylinderAsItWas)
{
  StrokeScene scene(vtkSheetStrokeRepresentation::Cylinder, Vec3(0, 0, 5));
  scene.tool->SetRadius(0.3);
  scene.tool->SetCenter(0.1, 0.2, 0.3);
  scene.tool->SetAxis(1, 0, 0);
  scene.Stroke({ Vec2(100, 100), Vec2(150, 150), Vec2(200, 200), Vec2(250, 250) });
  EXPECT_FALSE(scene.tool->EndStroke());
  EXPECT_NE(std::string(scene.tool->GetStrokeError()).find("straight"), std::string::npos);
  EXPECT_DOUBLE_EQ(scene.tool->GetRadius(), 0.3);
  EXPECT_TRUE(Vec3(scene.tool->GetCenter()).isApprox(Vec3(0.1, 0.2, 0.3)));
  EXPECT_TRUE(Vec3(scene.tool->GetAxis()).isApprox(Vec3(1, 0, 0)));
}

TEST(SketchTool, StrokeBecomesHermiteConstraintsOnTheCanvas)
{
  StrokeScene scene(vtkSheetStrokeRepresentation::Sketch, Vec3(0, 0, 5));
  scene.tool->SetStrokeConstraintCount(5);
  // A horizontal stroke across the screen, left to right, 50 pixels above the center.
  const Vec2 center = scene.Display(Vec3::Zero());
  std::vector<Vec2> stroke;
  for (int k = 0; k <= 20; ++k)
    stroke.push_back(center + Vec2(-100 + 10 * k, 50));
  scene.Stroke(stroke);
  ASSERT_TRUE(scene.tool->EndStroke()) << scene.tool->GetStrokeError();
  ASSERT_EQ(scene.tool->GetNumberOfConstraints(), 5);
  // The canvas: parallel to the screen through the model's center; U to the right, V up.
  EXPECT_TRUE(Vec3(scene.tool->GetNormal()).isApprox(Vec3(0, 0, 1), 1e-9));
  EXPECT_TRUE(Vec3(scene.tool->GetUp()).isApprox(Vec3(0, 1, 0), 1e-9));
  EXPECT_LT(Vec3(scene.tool->GetOrigin()).norm(), 1e-9);
  // u v gu gv per constraint (GetTuple's buffer is shared: copy each out).
  const auto constraint = [&](int i) {
    Eigen::Vector4d t;
    scene.tool->GetConstraints()->GetTuple(i, t.data());
    return t;
  };
  std::vector<dsm::HermiteRBF<2>::Constraint> constraints;
  for (int i = 0; i < 5; ++i)
  {
    const Eigen::Vector4d t = constraint(i);
    EXPECT_GT(t[1], 0.05); // above the center, on a horizontal line
    EXPECT_NEAR(t[1], constraint(0)[1], 1e-9);
    EXPECT_TRUE(Vec2(t[2], t[3]).isApprox(Vec2(0, 1), 1e-9)); // the stroke's left: up
    if (i > 0)
      EXPECT_GT(t[0], constraint(i - 1)[0] + 0.1);
    constraints.push_back({ Vec2(t[0], t[1]), Vec2(t[2], t[3]) });
  }
  // The sheet is that line on the canvas: the 2D RBF vanishes along it.
  const dsm::HermiteRBF<2> rbf(constraints);
  EXPECT_NEAR(rbf.Value(Vec2(0.5 * (constraint(1)[0] + constraint(2)[0]), constraint(0)[1])), 0, 1e-6);

  // Drag the third constraint down, turn it, delete the first.
  const Vec2 third = scene.Display(Vec3(constraint(2)[0], constraint(2)[1], 0));
  ASSERT_TRUE(scene.tool->SelectHandle(third.data()));
  EXPECT_EQ(scene.tool->GetSelectedHandle(), 3);
  const Vec2 down = third - Vec2(0, 40);
  ASSERT_TRUE(scene.tool->MoveSelectedHandle(down.data()));
  EXPECT_LT(constraint(2)[1], constraints[2].Position.y() - 0.05);
  ASSERT_TRUE(scene.tool->TurnSelectedConstraint(Pi / 2));
  EXPECT_TRUE(Vec2(constraint(2)[2], constraint(2)[3]).isApprox(Vec2(-1, 0), 1e-9));
  const Vec2 first = scene.Display(Vec3(constraint(0)[0], constraint(0)[1], 0));
  ASSERT_TRUE(scene.tool->SelectHandle(first.data()));
  ASSERT_TRUE(scene.tool->RemoveSelectedConstraint());
  EXPECT_EQ(scene.tool->GetNumberOfConstraints(), 4);
  // The canvas center handle moves the canvas, the constraints with it.
  ASSERT_TRUE(scene.tool->SelectHandle(center.data()));
  EXPECT_EQ(scene.tool->GetSelectedHandle(), 0);
  const Vec2 right = center + Vec2(40, 0);
  ASSERT_TRUE(scene.tool->MoveSelectedHandle(right.data()));
  EXPECT_GT(scene.tool->GetOrigin()[0], 0.05);
  EXPECT_EQ(scene.tool->GetNumberOfConstraints(), 4);
}
