// SPDX-License-Identifier: AGPL-3.0-or-later
// What the editing tools' representations share: they draw a fixed set of actors, rebuilt by
// BuildRepresentation before each render.
#ifndef vtkSheetToolRepresentation_h
#define vtkSheetToolRepresentation_h

#include "DualSheetWidgetsModule.h"
#include "vtkWidgetRepresentation.h"

#include <vector>

class vtkActor;

class DUALSHEETWIDGETS_EXPORT vtkSheetToolRepresentation : public vtkWidgetRepresentation
{
public:
  vtkTypeMacro(vtkSheetToolRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void GetActors(vtkPropCollection* actors) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override;

protected:
  vtkSheetToolRepresentation();
  ~vtkSheetToolRepresentation() override;

  // The subclass's actors, which it owns; registered once, in its constructor.
  void AddActor(vtkActor* actor);

private:
  std::vector<vtkActor*> Actors;
  vtkSheetToolRepresentation(const vtkSheetToolRepresentation&) = delete;
  void operator=(const vtkSheetToolRepresentation&) = delete;
};

#endif
