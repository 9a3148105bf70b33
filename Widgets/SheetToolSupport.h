// SPDX-License-Identifier: AGPL-3.0-or-later
// What the sheet-tool panels and the diagnostic picking share: the pipeline upstream of a sheet,
// the domain it is built on, and showing or hiding it.
// The widgets read the boundary from the pipeline's objects in this process, which a separate
// pvserver delivers (OutputData); see Widgets/README.md.
#ifndef SheetToolSupport_h
#define SheetToolSupport_h

#include <vtkSMNewWidgetRepresentationProxy.h>
#include <vtkSmartPointer.h>

#include <QObject>
#include <QVariant>

class QString;
class QVBoxLayout;
class pqInteractivePropertyWidget;
class pqView;
class vtkDataObject;
class vtkPolyData;
class vtkSMProxy;

namespace dsm
{
namespace gui
{
// A tool panel's top: a "Show ..." check box (object name ShowWidget) that shows the 3D widget,
// and the tool's help. Returns the panel's layout, for what follows.
QVBoxLayout* ToolPanel(pqInteractivePropertyWidget* panel, const QString& show, bool visible, const QString& help);

// The proxy connected to `proxy`'s Input, or null.
vtkSMProxy* Upstream(vtkSMProxy* proxy);

// Output `port` of `source` in this process. In the built-in session the pipeline's own object;
// with a separate pvserver (all ranks) a copy delivered to the client as ParaView's Fetch does it:
// a Reduction Filter gathers the pieces, a Client Server Move Data brings them here. Null for a
// port that does not exist.
vtkSmartPointer<vtkDataObject> OutputData(vtkSMProxy* source, int port);

// The boundary with its 4-RoSy field (the third output of a Dual Sheet Domain or a configuration
// reader) upstream of `source`, or null.
vtkSmartPointer<vtkPolyData> DomainBoundary(vtkSMProxy* source);

// Shows or hides the domain in `view`: the first output of the sheets using `sheetFunction`,
// `source` and everything upstream of it. Space in the Freeform tool.
void SetBoundaryVisibility(vtkSMProxy* sheetFunction, vtkSMProxy* source, pqView* view, bool visible);

// One property's value as a Qt property, so that the panel applies what a widget changed
// (pqPropertyWidget::addPropertyLink over the whole property: a list, or one value).
class LinkedValue : public QObject
{
  Q_OBJECT
  Q_PROPERTY(QVariant value READ value WRITE setValue NOTIFY valueChanged)

public:
  using QObject::QObject;
  QVariant value() const { return this->Value; }
  void setValue(const QVariant& value)
  {
    if (value == this->Value)
      return;
    this->Value = value;
    Q_EMIT this->valueChanged();
  }

Q_SIGNALS:
  void valueChanged();

private:
  QVariant Value;
};

template <class Representation>
Representation* WidgetRepresentation(vtkSMNewWidgetRepresentationProxy* widget)
{
  vtkSMProxy* prop = widget ? widget->GetRepresentationProxy() : nullptr;
  return prop ? Representation::SafeDownCast(prop->GetClientSideObject()) : nullptr;
}
}
}

#endif
