// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSheetStrokeWidget.h"

#include "vtkSheetStrokeRepresentation.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSheetStrokeWidget);

namespace
{
// One degree per pixel of mouse motion.
constexpr double TurnPerPixel = 3.14159265358979323846 / 180.0;
}

vtkSheetStrokeWidget::vtkSheetStrokeWidget() = default;

vtkSheetStrokeWidget::~vtkSheetStrokeWidget() = default;

void vtkSheetStrokeWidget::SetRepresentation(vtkSheetStrokeRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

void vtkSheetStrokeWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
    this->WidgetRep = vtkSheetStrokeRepresentation::New();
}

vtkSheetStrokeRepresentation* vtkSheetStrokeWidget::Representation() const
{
  return vtkSheetStrokeRepresentation::SafeDownCast(this->WidgetRep);
}

vtkSheetToolWidget::Press vtkSheetStrokeWidget::OnPress(Modifier modifier, const double display[2])
{
  auto* rep = this->Representation();
  switch (modifier)
  {
    case Modifier::Shift:
      rep->StartStroke(display);
      this->State = Mode::Stroking;
      return Press::Drag;
    case Modifier::None:
      if (!rep->SelectHandle(display))
        return Press::Ignored;
      this->State = Mode::Moving;
      return Press::Drag;
    case Modifier::Control:
      this->State = rep->SelectHandle(display) && rep->GetMode() == vtkSheetStrokeRepresentation::Sketch &&
          rep->GetSelectedHandle() >= 1
        ? Mode::Turning
        : Mode::TurningCanvas;
      return Press::Drag;
  }
  return Press::Ignored;
}

bool vtkSheetStrokeWidget::OnDrag(const double display[2], const int delta[2])
{
  auto* rep = this->Representation();
  switch (this->State)
  {
    case Mode::Stroking:
      rep->ExtendStroke(display);
      return false; // the sheet changes on release
    case Mode::Moving:
      return rep->MoveSelectedHandle(display);
    case Mode::Turning:
      return rep->TurnSelectedConstraint(delta[0] * TurnPerPixel);
    case Mode::TurningCanvas:
      return rep->RotateCanvas(delta[0] * TurnPerPixel, -delta[1] * TurnPerPixel);
  }
  return false;
}

bool vtkSheetStrokeWidget::OnRelease()
{
  if (this->State != Mode::Stroking)
    return false;
  auto* rep = this->Representation();
  if (rep->EndStroke())
    return true;
  vtkWarningMacro(<< "The stroke was not used: " << rep->GetStrokeError());
  return false;
}

bool vtkSheetStrokeWidget::OnDelete()
{
  return this->Representation()->RemoveSelectedConstraint();
}

bool vtkSheetStrokeWidget::RemoveSelectedConstraint()
{
  if (!this->OnDelete())
    return false;
  this->Changed();
  return true;
}

void vtkSheetStrokeWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
