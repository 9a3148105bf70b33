// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSheetToolRepresentation.h"

#include <vtkActor.h>
#include <vtkPropCollection.h>

vtkSheetToolRepresentation::vtkSheetToolRepresentation() = default;

vtkSheetToolRepresentation::~vtkSheetToolRepresentation() = default;

void vtkSheetToolRepresentation::AddActor(vtkActor* actor)
{
  this->Actors.push_back(actor);
}

void vtkSheetToolRepresentation::GetActors(vtkPropCollection* actors)
{
  for (vtkActor* a : this->Actors)
    actors->AddItem(a);
}

void vtkSheetToolRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  for (vtkActor* a : this->Actors)
    a->ReleaseGraphicsResources(window);
}

int vtkSheetToolRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  this->BuildRepresentation();
  int count = 0;
  for (vtkActor* a : this->Actors)
    if (a->GetVisibility())
      count += a->RenderOpaqueGeometry(viewport);
  return count;
}

int vtkSheetToolRepresentation::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  this->BuildRepresentation();
  int count = 0;
  for (vtkActor* a : this->Actors)
    if (a->GetVisibility() && a->HasTranslucentPolygonalGeometry())
      count += a->RenderTranslucentPolygonalGeometry(viewport);
  return count;
}

vtkTypeBool vtkSheetToolRepresentation::HasTranslucentPolygonalGeometry()
{
  for (vtkActor* a : this->Actors)
    if (a->GetVisibility() && a->HasTranslucentPolygonalGeometry())
      return 1;
  return 0;
}

void vtkSheetToolRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Actors: " << this->Actors.size() << "\n";
}
