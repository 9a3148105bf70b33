// SPDX-License-Identifier: AGPL-3.0-or-later
// Feature graph editing in the view (paper section 4.1.2): clicks on the cube's boundary become
// the domain's edits, and the domain accepts them.
#include "vtkFeatureGraphEditRepresentation.h"

#include "WidgetTestSupport.h"

#include <gtest/gtest.h>

#include <vtkAutoInit.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

using namespace dsmtest;

namespace
{
// Looking down -z onto the face z = 0.5, slightly off its center.
struct FeatureScene : CubeDomain, ToolView
{
  vtkNew<vtkFeatureGraphEditRepresentation> tool;

  FeatureScene()
    : ToolView(Vec3(0.1, 0.05, 5), Vec3(0.1, 0.05, 0))
  {
    tool->SetRenderer(this->Renderer);
    tool->SetSurface(this->Boundary());
  }

  double Z(int vertex) { return this->Boundary()->GetPoint(vertex)[2]; }

  vtkIdType FeatureNodes()
  {
    this->Domain->Update();
    return vtkPolyData::SafeDownCast(this->Domain->GetOutputDataObject(1))->GetNumberOfVerts();
  }
};
const double Center[2] = { 200, 200 };
}

TEST(FeatureGraphTool, ClickMakesAnIsolatedNodeTheDomainAccepts)
{
  FeatureScene scene;
  const vtkIdType before = scene.FeatureNodes();
  EXPECT_EQ(before, 8); // the cube's corners
  scene.tool->SetEditMode(vtkFeatureGraphEditRepresentation::IsolatedNode);
  ASSERT_TRUE(scene.tool->ToggleEdit(Center));
  const auto& nodes = scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::IsolatedNode);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_NEAR(scene.Z(nodes[0]), 0.5, 1e-12);
  scene.Domain->AddIsolatedNode(nodes[0]);
  EXPECT_EQ(scene.FeatureNodes(), before + 1);

  // The same click again takes the edit back.
  ASSERT_TRUE(scene.tool->ToggleEdit(Center));
  EXPECT_TRUE(scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::IsolatedNode).empty());
  // Off the model: nothing.
  const double corner[2] = { 3, 3 };
  EXPECT_FALSE(scene.tool->ToggleEdit(corner));
}

TEST(FeatureGraphTool, ClickMakesASurfaceEdgeAnArc)
{
  FeatureScene scene;
  scene.tool->SetEditMode(vtkFeatureGraphEditRepresentation::ArcEdge);
  ASSERT_TRUE(scene.tool->ToggleEdit(Center));
  const auto& edges = scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::ArcEdge);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_NE(edges[0], edges[1]);
  EXPECT_NEAR(scene.Z(edges[0]), 0.5, 1e-12);
  EXPECT_NEAR(scene.Z(edges[1]), 0.5, 1e-12);
  // A surface edge of the picked face: the domain takes it as a new arc with two new end nodes.
  const vtkIdType before = scene.FeatureNodes();
  scene.Domain->AddArcEdge(edges[0], edges[1]);
  EXPECT_EQ(scene.FeatureNodes(), before + 2);
  ASSERT_TRUE(scene.tool->ToggleEdit(Center));
  EXPECT_TRUE(scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::ArcEdge).empty());
}

// A click next to one of the cube's edges, in the mode that removes arcs, picks a surface edge of
// that arc; the domain drops the arc, and its two corners, left with two arcs each, stop being nodes.
TEST(FeatureGraphTool, ClickNextToAnArcRemovesIt)
{
  FeatureScene scene;
  EXPECT_EQ(scene.FeatureNodes(), 8);
  scene.Renderer->SetWorldPoint(0.495, 0.05, 0.5, 1);
  scene.Renderer->WorldToDisplay();
  const double* p = scene.Renderer->GetDisplayPoint();
  const double nearEdge[2] = { p[0], p[1] };
  scene.tool->SetEditMode(vtkFeatureGraphEditRepresentation::RemovedArcEdge);
  ASSERT_TRUE(scene.tool->ToggleEdit(nearEdge));
  const auto edges = scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::RemovedArcEdge);
  ASSERT_EQ(edges.size(), 2u);
  for (int v : edges)
  {
    EXPECT_NEAR(scene.Boundary()->GetPoint(v)[0], 0.5, 1e-12);
    EXPECT_NEAR(scene.Z(v), 0.5, 1e-12);
  }
  scene.tool->BuildRepresentation(); // drawn in red beside the added arcs' green
  scene.Domain->AddRemovedArcEdge(edges[0], edges[1]);
  EXPECT_EQ(scene.FeatureNodes(), 6);
  ASSERT_TRUE(scene.tool->ToggleEdit(nearEdge));
  EXPECT_TRUE(scene.tool->GetEdits(vtkFeatureGraphEditRepresentation::RemovedArcEdge).empty());
}
