// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSheetStrokeRepresentation.h"

#include "SurfacePicking.h"
#include "dsm/HermiteRBF.h"
#include "dsm/SheetEditingTools.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkInteractorObserver.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>

vtkStandardNewMacro(vtkSheetStrokeRepresentation);

namespace
{
using dsm::Vec2;
using dsm::Vec3;

struct CanvasConstraint
{
  Vec2 Position = Vec2::Zero();
  Vec2 Gradient = Vec2::UnitX();
};

struct LineActor
{
  vtkNew<vtkPolyData> Lines;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  LineActor(double r, double g, double b, double width)
  {
    this->Mapper->SetInputData(this->Lines);
    this->Mapper->ScalarVisibilityOff();
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetColor(r, g, b);
    this->Actor->GetProperty()->SetLineWidth(width);
    this->Actor->GetProperty()->LightingOff();
  }
  void SetPolyline(const std::vector<Vec3>& points, bool closed)
  {
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> cells;
    cells->InsertNextCell(static_cast<int>(points.size() + (closed ? 1 : 0)));
    for (const Vec3& x : points)
      cells->InsertCellPoint(p->InsertNextPoint(x.data()));
    if (closed && !points.empty())
      cells->InsertCellPoint(0);
    this->Lines->Initialize();
    this->Lines->SetPoints(p);
    if (points.size() >= 2)
      this->Lines->SetLines(cells);
  }
};

struct GlyphActor
{
  vtkNew<vtkPolyData> Points;
  vtkNew<vtkGlyph3D> Glyph;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  GlyphActor(vtkAlgorithm* shape, double r, double g, double b)
  {
    this->Glyph->SetInputData(this->Points);
    this->Glyph->SetSourceConnection(shape->GetOutputPort());
    this->Glyph->SetScaleModeToDataScalingOff();
    this->Glyph->SetVectorModeToUseVector();
    this->Mapper->SetInputConnection(this->Glyph->GetOutputPort());
    this->Mapper->ScalarVisibilityOff();
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetColor(r, g, b);
  }
  void Set(const std::vector<Vec3>& positions, const std::vector<Vec3>& directions)
  {
    vtkNew<vtkPoints> p;
    vtkNew<vtkDoubleArray> d;
    d->SetNumberOfComponents(3);
    for (size_t i = 0; i < positions.size(); ++i)
    {
      p->InsertNextPoint(positions[i].data());
      d->InsertNextTuple(directions[i].data());
    }
    this->Points->Initialize();
    this->Points->SetPoints(p);
    this->Points->GetPointData()->SetVectors(d);
  }
};
}

struct vtkSheetStrokeRepresentation::Internals
{
  // The canvas: origin (the cylinder's center), unit normal (its axis), unit up; U = Up x N.
  Vec3 Origin = Vec3::Zero();
  Vec3 Normal = Vec3::UnitY();
  Vec3 Up = Vec3::UnitZ();
  double Radius = 0.5;
  std::vector<CanvasConstraint> Constraints;
  std::vector<Vec2> StrokeDisplay;
  bool Stroking = false;
  std::array<Vec3, 3> Before; // the canvas before the stroke: kept when the stroke fits nothing
  std::string StrokeError;
  double PlacedBounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  double Out[3];
  vtkNew<vtkDoubleArray> Values;

  LineActor Canvas{ 0.75, 0.8, 1.0, 1 };
  LineActor Curve{ 1.0, 0.55, 0.1, 3 };
  LineActor Stroke{ 1.0, 1.0, 0.3, 2 };
  vtkNew<vtkSphereSource> Ball;
  vtkNew<vtkArrowSource> Arrow;
  GlyphActor Handles{ this->Ball, 0.9, 0.2, 0.15 };
  GlyphActor Arrows{ this->Arrow, 0.9, 0.2, 0.15 };
  vtkMTimeType BuiltAt = 0;
  std::vector<double> CurveKey; // what the sketch curve was sampled for

  Internals()
  {
    this->Values->SetNumberOfComponents(4);
  }

  Vec3 U() const { return this->Up.cross(this->Normal); }
  Vec2 ToCanvas(const Vec3& x) const { return Vec2((x - this->Origin).dot(this->U()), (x - this->Origin).dot(this->Up)); }
  Vec3 FromCanvas(const Vec2& uv) const { return this->Origin + uv.x() * this->U() + uv.y() * this->Up; }

  // Keeps Up unit and orthogonal to the normal (any perpendicular when they are parallel).
  void Orthogonalize()
  {
    this->Normal.normalize();
    Vec3 up = this->Up - this->Up.dot(this->Normal) * this->Normal;
    if (up.norm() < 1e-9)
      up = this->Normal.unitOrthogonal();
    this->Up = up.normalized();
  }

  double Diagonal() const { return std::max(vtkBoundingBox(this->PlacedBounds).GetDiagonalLength(), 1e-12); }

  std::optional<Vec2> CanvasAt(vtkRenderer* renderer, const double display[2]) const
  {
    double a[4], b[4];
    vtkInteractorObserver::ComputeDisplayToWorld(renderer, display[0], display[1], 0.0, a);
    vtkInteractorObserver::ComputeDisplayToWorld(renderer, display[0], display[1], 1.0, b);
    const Vec3 from(a[0], a[1], a[2]);
    const Vec3 direction = Vec3(b[0], b[1], b[2]) - from;
    const double along = direction.dot(this->Normal);
    if (std::abs(along) < 1e-12 * direction.norm())
      return std::nullopt; // the canvas is seen edge-on
    const double t = (this->Origin - from).dot(this->Normal) / along;
    return this->ToCanvas(from + t * direction);
  }

  std::array<vtkActor*, 5> Actors()
  {
    return { this->Canvas.Actor, this->Curve.Actor, this->Stroke.Actor, this->Handles.Actor, this->Arrows.Actor };
  }

  std::vector<Vec3> HandlePositions(int mode) const
  {
    std::vector<Vec3> p{ this->Origin };
    if (mode == Cylinder)
      p.push_back(this->Origin + this->Radius * this->U());
    else
      for (const auto& c : this->Constraints)
        p.push_back(this->FromCanvas(c.Position));
    return p;
  }
};

vtkSheetStrokeRepresentation::vtkSheetStrokeRepresentation()
  : Internal(std::make_unique<Internals>())
{
  for (vtkActor* a : this->Internal->Actors())
    this->AddActor(a);
}

vtkSheetStrokeRepresentation::~vtkSheetStrokeRepresentation() = default;

void vtkSheetStrokeRepresentation::SetMode(int mode)
{
  this->Mode = mode == Sketch ? Sketch : Cylinder;
  this->Modified();
}

void vtkSheetStrokeRepresentation::SetCenter(double x, double y, double z)
{
  this->Internal->Origin = Vec3(x, y, z);
  this->Modified();
}

void vtkSheetStrokeRepresentation::SetOrigin(double x, double y, double z)
{
  this->SetCenter(x, y, z);
}

void vtkSheetStrokeRepresentation::SetAxis(double x, double y, double z)
{
  if (!(Vec3(x, y, z).norm() > 0))
    return;
  this->Internal->Normal = Vec3(x, y, z);
  this->Internal->Orthogonalize();
  this->Modified();
}

void vtkSheetStrokeRepresentation::SetNormal(double x, double y, double z)
{
  this->SetAxis(x, y, z);
}

void vtkSheetStrokeRepresentation::SetUp(double x, double y, double z)
{
  this->Internal->Up = Vec3(x, y, z);
  this->Internal->Orthogonalize();
  this->Modified();
}

void vtkSheetStrokeRepresentation::SetRadius(double radius)
{
  this->Internal->Radius = std::max(radius, 0.0);
  this->Modified();
}

double* vtkSheetStrokeRepresentation::GetCenter()
{
  std::copy(this->Internal->Origin.data(), this->Internal->Origin.data() + 3, this->Internal->Out);
  return this->Internal->Out;
}

double* vtkSheetStrokeRepresentation::GetOrigin()
{
  return this->GetCenter();
}

double* vtkSheetStrokeRepresentation::GetAxis()
{
  std::copy(this->Internal->Normal.data(), this->Internal->Normal.data() + 3, this->Internal->Out);
  return this->Internal->Out;
}

double* vtkSheetStrokeRepresentation::GetNormal()
{
  return this->GetAxis();
}

double* vtkSheetStrokeRepresentation::GetUp()
{
  std::copy(this->Internal->Up.data(), this->Internal->Up.data() + 3, this->Internal->Out);
  return this->Internal->Out;
}

double vtkSheetStrokeRepresentation::GetRadius() const
{
  return this->Internal->Radius;
}

void vtkSheetStrokeRepresentation::SetNumberOfConstraints(int count)
{
  this->Internal->Constraints.resize(std::max(count, 0));
  this->SelectedHandle = -1;
  this->Modified();
}

void vtkSheetStrokeRepresentation::SetConstraint(int index, double u, double v, double gu, double gv)
{
  auto& c = this->Internal->Constraints;
  if (index < 0)
    return;
  if (index >= static_cast<int>(c.size()))
    c.resize(index + 1);
  c[index] = { Vec2(u, v), Vec2(gu, gv) };
  this->Modified();
}

int vtkSheetStrokeRepresentation::GetNumberOfConstraints() const
{
  return static_cast<int>(this->Internal->Constraints.size());
}

vtkDoubleArray* vtkSheetStrokeRepresentation::GetConstraints()
{
  auto& in = *this->Internal;
  in.Values->SetNumberOfTuples(static_cast<vtkIdType>(in.Constraints.size()));
  for (size_t i = 0; i < in.Constraints.size(); ++i)
  {
    const auto& c = in.Constraints[i];
    const double t[4] = { c.Position.x(), c.Position.y(), c.Gradient.x(), c.Gradient.y() };
    in.Values->SetTypedTuple(static_cast<vtkIdType>(i), t);
  }
  return in.Values;
}

void vtkSheetStrokeRepresentation::StartStroke(const double display[2])
{
  auto& in = *this->Internal;
  if (!this->Renderer)
    return;
  // The canvas: parallel to the screen, through the model's center.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  Vec3 direction, up;
  camera->GetDirectionOfProjection(direction.data());
  camera->GetViewUp(up.data());
  const double* b = in.PlacedBounds;
  in.Before = { in.Origin, in.Normal, in.Up };
  in.Origin = Vec3(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  in.Normal = -direction;
  in.Up = up;
  in.Orthogonalize();
  in.StrokeDisplay.assign(1, Vec2(display[0], display[1]));
  in.Stroking = true;
  in.StrokeError.clear();
  this->Modified();
}

void vtkSheetStrokeRepresentation::ExtendStroke(const double display[2])
{
  auto& in = *this->Internal;
  if (!in.Stroking)
    return;
  in.StrokeDisplay.push_back(Vec2(display[0], display[1]));
  this->Modified();
}

bool vtkSheetStrokeRepresentation::IsStroking() const
{
  return this->Internal->Stroking;
}

const char* vtkSheetStrokeRepresentation::GetStrokeError() const
{
  return this->Internal->StrokeError.c_str();
}

bool vtkSheetStrokeRepresentation::EndStroke()
{
  auto& in = *this->Internal;
  if (!in.Stroking || !this->Renderer)
    return false;
  in.Stroking = false;
  std::vector<Vec2> stroke;
  for (const Vec2& d : in.StrokeDisplay)
    if (const auto uv = in.CanvasAt(this->Renderer, d.data()))
      stroke.push_back(*uv);
  in.StrokeDisplay.clear();
  this->Modified();
  try
  {
    if (this->Mode == Cylinder)
    {
      const dsm::Circle2 circle = dsm::FitCircle(stroke);
      in.Origin = in.FromCanvas(circle.Center);
      in.Radius = circle.Radius;
    }
    else
    {
      in.Constraints.clear();
      for (const auto& c : dsm::StrokeConstraints(stroke, this->StrokeConstraintCount))
        in.Constraints.push_back({ c.Position, c.Gradient });
    }
  }
  catch (const dsm::InputError& e)
  {
    in.StrokeError = e.what();
    in.Origin = in.Before[0];
    in.Normal = in.Before[1];
    in.Up = in.Before[2];
    return false;
  }
  this->SelectedHandle = -1;
  return true;
}

bool vtkSheetStrokeRepresentation::SelectHandle(const double display[2])
{
  const int best =
    dsm::widgets::NearestOnScreen(this->Renderer, this->Internal->HandlePositions(this->Mode), display);
  if (best != this->SelectedHandle)
  {
    this->SelectedHandle = best;
    this->Modified();
  }
  return best >= 0;
}

bool vtkSheetStrokeRepresentation::MoveSelectedHandle(const double display[2])
{
  auto& in = *this->Internal;
  if (this->SelectedHandle < 0 || !this->Renderer)
    return false;
  const auto uv = in.CanvasAt(this->Renderer, display);
  if (!uv)
    return false;
  if (this->SelectedHandle == 0)
    in.Origin = in.FromCanvas(*uv); // the canvas moves in its plane, the sheet with it
  else if (this->Mode == Cylinder)
    in.Radius = uv->norm();
  else
    in.Constraints[this->SelectedHandle - 1].Position = *uv;
  this->Modified();
  return true;
}

bool vtkSheetStrokeRepresentation::TurnSelectedConstraint(double radians)
{
  auto& in = *this->Internal;
  if (this->Mode != Sketch || this->SelectedHandle < 1)
    return false;
  Vec2& g = in.Constraints[this->SelectedHandle - 1].Gradient;
  g = Eigen::Rotation2Dd(radians) * g;
  this->Modified();
  return true;
}

bool vtkSheetStrokeRepresentation::RemoveSelectedConstraint()
{
  auto& in = *this->Internal;
  // A sketch keeps one constraint at least: a sheet needs it.
  if (this->Mode != Sketch || this->SelectedHandle < 1 || in.Constraints.size() < 2)
    return false;
  in.Constraints.erase(in.Constraints.begin() + (this->SelectedHandle - 1));
  this->SelectedHandle = -1;
  this->Modified();
  return true;
}

bool vtkSheetStrokeRepresentation::RotateCanvas(double aboutV, double aboutU)
{
  auto& in = *this->Internal;
  const Eigen::Matrix3d r =
    (Eigen::AngleAxisd(aboutV, in.Up) * Eigen::AngleAxisd(aboutU, in.U())).toRotationMatrix();
  in.Normal = r * in.Normal;
  in.Up = r * in.Up;
  in.Orthogonalize();
  this->Modified();
  return true;
}

void vtkSheetStrokeRepresentation::PlaceWidget(double bounds[6])
{
  std::copy(bounds, bounds + 6, this->Internal->PlacedBounds);
  this->Modified();
}

int vtkSheetStrokeRepresentation::ComputeInteractionState(int x, int y, int)
{
  const double display[2] = { double(x), double(y) };
  const int selected = this->SelectedHandle;
  this->InteractionState = this->SelectHandle(display) ? 1 : 0;
  this->SelectedHandle = selected;
  return this->InteractionState;
}

void vtkSheetStrokeRepresentation::BuildRepresentation()
{
  auto& in = *this->Internal;
  if (in.BuiltAt >= this->GetMTime())
    return;
  in.BuiltAt = this->GetMTime();
  // The canvas: a frame as wide as the model's diagonal.
  const double half = 0.5 * in.Diagonal();
  const Vec3 u = in.U();
  in.Canvas.SetPolyline({ in.FromCanvas(Vec2(-half, -half)), in.FromCanvas(Vec2(half, -half)),
                          in.FromCanvas(Vec2(half, half)), in.FromCanvas(Vec2(-half, half)) },
    true);

  std::vector<Vec3> stroke;
  for (const Vec2& d : in.StrokeDisplay)
    if (this->Renderer)
      if (const auto uv = in.CanvasAt(this->Renderer, d.data()))
        stroke.push_back(in.FromCanvas(*uv));
  in.Stroke.SetPolyline(stroke, false);

  const double size = 0.04 * in.Diagonal();
  const auto handles = in.HandlePositions(this->Mode);
  in.Handles.Set(handles, std::vector<Vec3>(handles.size(), in.Normal));
  in.Handles.Glyph->SetScaleFactor(size);
  if (this->Mode == Cylinder)
  {
    std::vector<Vec3> circle;
    for (int k = 0; k < 96; ++k)
    {
      const double a = 2 * 3.14159265358979323846 * k / 96;
      circle.push_back(in.FromCanvas(in.Radius * Vec2(std::cos(a), std::sin(a))));
    }
    in.Curve.SetPolyline(circle, true);
    in.CurveKey.clear();
    in.Arrows.Set({}, {});
    return;
  }
  std::vector<Vec3> arrows, directions;
  std::vector<dsm::HermiteRBF<2>::Constraint> constraints;
  for (const auto& c : in.Constraints)
  {
    arrows.push_back(in.FromCanvas(c.Position));
    directions.push_back(c.Gradient.x() * u + c.Gradient.y() * in.Up);
    constraints.push_back({ c.Position, c.Gradient });
  }
  in.Arrows.Set(arrows, directions);
  in.Arrows.Glyph->SetScaleFactor(3 * size);
  // The sketch curve: the 2D RBF's zero set on the canvas, sampled again only when the sketch or
  // its canvas changed (not while a stroke is drawn or a handle selected).
  std::vector<double> key(in.Origin.data(), in.Origin.data() + 3);
  key.insert(key.end(), in.Normal.data(), in.Normal.data() + 3);
  key.insert(key.end(), in.Up.data(), in.Up.data() + 3);
  key.push_back(half);
  for (const auto& c : in.Constraints)
    key.insert(key.end(), { c.Position.x(), c.Position.y(), c.Gradient.x(), c.Gradient.y() });
  if (key == in.CurveKey)
    return;
  in.CurveKey = key;
  in.Curve.Lines->Initialize();
  try
  {
    const dsm::HermiteRBF<2> rbf(constraints);
    vtkNew<vtkPlaneSource> grid;
    grid->SetOrigin(in.FromCanvas(Vec2(-half, -half)).data());
    grid->SetPoint1(in.FromCanvas(Vec2(half, -half)).data());
    grid->SetPoint2(in.FromCanvas(Vec2(-half, half)).data());
    grid->SetResolution(120, 120);
    grid->Update();
    vtkPolyData* plane = grid->GetOutput();
    vtkNew<vtkDoubleArray> values;
    values->SetNumberOfTuples(plane->GetNumberOfPoints());
    for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
    {
      Vec3 x;
      plane->GetPoint(i, x.data());
      values->SetValue(i, rbf.Value(in.ToCanvas(x)));
    }
    plane->GetPointData()->SetScalars(values);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(plane);
    contour->SetValue(0, 0.0);
    contour->Update();
    in.Curve.Lines->ShallowCopy(contour->GetOutput());
  }
  catch (const dsm::InputError&)
  {
    // No sketch yet: nothing to draw.
  }
}

double* vtkSheetStrokeRepresentation::GetBounds()
{
  return this->Internal->PlacedBounds;
}


void vtkSheetStrokeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == Cylinder ? "Cylinder" : "Sketch") << "\n";
  os << indent << "Constraints: " << this->Internal->Constraints.size() << "\n";
  os << indent << "SelectedHandle: " << this->SelectedHandle << "\n";
}
