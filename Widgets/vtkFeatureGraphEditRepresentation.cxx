// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFeatureGraphEditRepresentation.h"

#include "SurfacePicking.h"
#include "dsm/SheetEditingTools.h"

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCellArray.h>
#include <vtkGlyph3D.h>
#include <vtkObjectFactory.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkFeatureGraphEditRepresentation);

namespace
{
// Colors of the edit types: arcs and nodes added green, removed nodes and arcs red, isolated
// nodes blue.
double Colors[vtkFeatureGraphEditRepresentation::NumberOfEditTypes][3] = { { 0.1, 0.85, 0.2 },
  { 0.1, 0.85, 0.2 }, { 0.95, 0.15, 0.1 }, { 0.1, 0.85, 1.0 }, { 0.95, 0.15, 0.1 } };

bool IsEdgeEdit(int type)
{
  return type == vtkFeatureGraphEditRepresentation::ArcEdge || type == vtkFeatureGraphEditRepresentation::RemovedArcEdge;
}
}

struct vtkFeatureGraphEditRepresentation::Internals
{
  dsm::widgets::SurfacePicker Surface;
  std::array<std::vector<int>, NumberOfEditTypes> Edits;
  double Bounds[6] = { -1, 1, -1, 1, -1, 1 };

  // The edge edits' lines: arc edges added, arc edges removed.
  std::array<vtkNew<vtkPolyData>, 2> Arcs;
  std::array<vtkNew<vtkPolyDataMapper>, 2> ArcMappers;
  std::array<vtkNew<vtkActor>, 2> ArcActors;
  vtkNew<vtkSphereSource> Ball;
  std::array<vtkNew<vtkPolyData>, 3> NodePoints;
  std::array<vtkNew<vtkGlyph3D>, 3> NodeGlyphs;
  std::array<vtkNew<vtkPolyDataMapper>, 3> NodeMappers;
  std::array<vtkNew<vtkActor>, 3> NodeActors;
  vtkMTimeType BuiltAt = 0;

  Internals()
  {
    for (int k = 0; k < 2; ++k)
    {
      this->ArcMappers[k]->SetInputData(this->Arcs[k]);
      this->ArcActors[k]->SetMapper(this->ArcMappers[k]);
      this->ArcActors[k]->GetProperty()->SetColor(Colors[k == 0 ? ArcEdge : RemovedArcEdge]);
      this->ArcActors[k]->GetProperty()->SetLineWidth(5);
      this->ArcActors[k]->GetProperty()->LightingOff();
    }
    for (int k = 0; k < 3; ++k)
    {
      this->NodeGlyphs[k]->SetInputData(this->NodePoints[k]);
      this->NodeGlyphs[k]->SetSourceConnection(this->Ball->GetOutputPort());
      this->NodeGlyphs[k]->SetScaleModeToDataScalingOff();
      this->NodeMappers[k]->SetInputConnection(this->NodeGlyphs[k]->GetOutputPort());
      this->NodeMappers[k]->ScalarVisibilityOff();
      this->NodeActors[k]->SetMapper(this->NodeMappers[k]);
      this->NodeActors[k]->GetProperty()->SetColor(Colors[k + 1]);
    }
  }

  std::vector<vtkActor*> Actors()
  {
    return { this->ArcActors[0], this->ArcActors[1], this->NodeActors[0], this->NodeActors[1], this->NodeActors[2] };
  }
};

vtkFeatureGraphEditRepresentation::vtkFeatureGraphEditRepresentation()
  : Internal(std::make_unique<Internals>())
{
  for (vtkActor* a : this->Internal->Actors())
    this->AddActor(a);
}

vtkFeatureGraphEditRepresentation::~vtkFeatureGraphEditRepresentation() = default;

void vtkFeatureGraphEditRepresentation::SetSurface(vtkPolyData* surface)
{
  this->Internal->Surface.SetSurface(surface);
  this->Modified();
}

void vtkFeatureGraphEditRepresentation::SetEdits(int type, const std::vector<int>& ids)
{
  if (type < 0 || type >= NumberOfEditTypes || this->Internal->Edits[type] == ids)
    return;
  this->Internal->Edits[type] = ids;
  this->Modified();
}

const std::vector<int>& vtkFeatureGraphEditRepresentation::GetEdits(int type) const
{
  return this->Internal->Edits[std::clamp(type, 0, NumberOfEditTypes - 1)];
}

bool vtkFeatureGraphEditRepresentation::ToggleEdit(const double display[2])
{
  auto& in = *this->Internal;
  if (!this->Renderer)
    return false;
  const auto [from, to] = dsm::widgets::RayAt(this->Renderer, display);
  const auto hit = in.Surface.Pick(from, to);
  if (!hit)
    return false;
  const auto ids = in.Surface.CornerIds(hit->Cell);
  const auto corners = in.Surface.Corners(hit->Cell);
  std::vector<int>& edits = in.Edits[this->EditMode];
  if (IsEdgeEdit(this->EditMode))
  {
    const int k = dsm::NearestEdge(corners, hit->Position);
    const int a = static_cast<int>(ids[k]);
    const int b = static_cast<int>(ids[(k + 1) % 3]);
    for (size_t i = 0; i + 1 < edits.size(); i += 2)
      if ((edits[i] == a && edits[i + 1] == b) || (edits[i] == b && edits[i + 1] == a))
      {
        edits.erase(edits.begin() + i, edits.begin() + i + 2);
        this->Modified();
        return true;
      }
    edits.insert(edits.end(), { a, b });
  }
  else
  {
    const int v = static_cast<int>(ids[dsm::NearestCorner(corners, hit->Position)]);
    const auto at = std::find(edits.begin(), edits.end(), v);
    if (at != edits.end())
      edits.erase(at);
    else
      edits.push_back(v);
  }
  this->Modified();
  return true;
}

void vtkFeatureGraphEditRepresentation::BuildRepresentation()
{
  auto& in = *this->Internal;
  if (in.BuiltAt >= this->GetMTime() || in.Surface.Empty())
    return;
  in.BuiltAt = this->GetMTime();
  vtkPolyData* surface = in.Surface.Surface();
  const vtkIdType n = surface->GetNumberOfPoints();
  const auto valid = [n](int v) { return v >= 0 && v < n; };
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkPoints> arcPoints;
    vtkNew<vtkCellArray> lines;
    const auto& arcs = in.Edits[k == 0 ? ArcEdge : RemovedArcEdge];
    for (size_t i = 0; i + 1 < arcs.size(); i += 2)
      if (valid(arcs[i]) && valid(arcs[i + 1]))
      {
        const vtkIdType line[2] = { arcPoints->InsertNextPoint(surface->GetPoint(arcs[i])),
          arcPoints->InsertNextPoint(surface->GetPoint(arcs[i + 1])) };
        lines->InsertNextCell(2, line);
      }
    in.Arcs[k]->Initialize();
    in.Arcs[k]->SetPoints(arcPoints);
    in.Arcs[k]->SetLines(lines);
  }
  const double size = 0.035 * vtkBoundingBox(surface->GetBounds()).GetDiagonalLength();
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkPoints> points;
    for (int v : in.Edits[k + 1])
      if (valid(v))
        points->InsertNextPoint(surface->GetPoint(v));
    in.NodePoints[k]->Initialize();
    in.NodePoints[k]->SetPoints(points);
    in.NodeGlyphs[k]->SetScaleFactor(size);
  }
}

int vtkFeatureGraphEditRepresentation::ComputeInteractionState(int, int, int)
{
  return this->InteractionState = 0;
}

double* vtkFeatureGraphEditRepresentation::GetBounds()
{
  if (!this->Internal->Surface.Empty())
    this->Internal->Surface.Surface()->GetBounds(this->Internal->Bounds);
  return this->Internal->Bounds;
}

void vtkFeatureGraphEditRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EditMode: " << this->EditMode << "\n";
  for (int k = 0; k < NumberOfEditTypes; ++k)
    os << indent << "Edits[" << k << "]: " << this->Internal->Edits[k].size() << "\n";
}
