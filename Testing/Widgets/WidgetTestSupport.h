// SPDX-License-Identifier: AGPL-3.0-or-later
// What the tools' tests share: a 400 x 400 view (no window shown) and the cube's domain.
#pragma once

#include "vtkDualSheetDomain.h"
#include "vtkOFFReader.h"

#include <vtkCamera.h>
#include <vtkInteractorObserver.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>

namespace dsmtest
{
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
constexpr double Pi = 3.14159265358979323846;

struct ToolView
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;

  ToolView(const Vec3& eye, const Vec3& focus)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(400, 400);
    this->Window->AddRenderer(this->Renderer);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(focus.data());
    camera->SetViewUp(0, 1, 0);
    camera->SetClippingRange(0.5, 20);
  }

  Vec2 Display(const Vec3& x)
  {
    double d[3];
    vtkInteractorObserver::ComputeWorldToDisplay(this->Renderer, x[0], x[1], x[2], d);
    return Vec2(d[0], d[1]);
  }
};

// The unit cube [-0.5, 0.5]^3 prepared by Dual Sheet Domain (tets of edge 0.25).
struct CubeDomain
{
  vtkNew<vtkOFFReader> Reader;
  vtkNew<vtkDualSheetDomain> Domain;

  CubeDomain()
  {
    this->Reader->SetFileName(DSM_DATA_DIR "/cube.off");
    this->Domain->SetInputConnection(this->Reader->GetOutputPort());
    this->Domain->SetTargetEdgeLength(0.25);
    this->Domain->Update();
  }
  // The boundary with its 4-RoSy field, vertices numbered as the feature edits number them.
  vtkPolyData* Boundary() { return vtkPolyData::SafeDownCast(this->Domain->GetOutputDataObject(2)); }
};
}
