// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFreeformSheetRepresentation.h"

#include "dsm/SheetEditingTools.h"
#include "dsm/SheetFunctions.h"
#include "SurfacePicking.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBoundingBox.h>
#include <vtkBox.h>
#include <vtkCamera.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkInteractorObserver.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <optional>

vtkStandardNewMacro(vtkFreeformSheetRepresentation);

namespace
{
using dsm::Vec3;

struct Constraint
{
  Vec3 Position = Vec3::Zero();
  Vec3 Gradient = Vec3::UnitX();
  vtkIdType Cell = -1; // the boundary triangle it lies on; -1 inside the volume
};

// A glyph actor for the constraints, colored per point.
struct GlyphActor
{
  vtkNew<vtkGlyph3D> Glyph;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;

  GlyphActor(vtkPolyData* points, vtkAlgorithm* shape)
  {
    this->Glyph->SetInputData(points);
    this->Glyph->SetSourceConnection(shape->GetOutputPort());
    this->Glyph->SetScaleModeToDataScalingOff();
    this->Glyph->SetColorModeToColorByScalar();
    this->Glyph->SetVectorModeToUseVector();
    this->Glyph->OrientOn();
    this->Mapper->SetInputConnection(this->Glyph->GetOutputPort());
    this->Mapper->SetColorModeToDirectScalars();
    this->Actor->SetMapper(this->Mapper);
  }
};
}

struct vtkFreeformSheetRepresentation::Internals
{
  std::vector<Constraint> Constraints;
  dsm::widgets::SurfacePicker Boundary;
  vtkNew<vtkDoubleArray> Values;
  double PlacedBounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  double Bounds[6];

  vtkNew<vtkPolyData> Points;
  vtkNew<vtkArrowSource> ArrowShape;
  vtkNew<vtkSphereSource> BallShape;
  GlyphActor Arrows{ this->Points, this->ArrowShape };
  GlyphActor Balls{ this->Points, this->BallShape };
  vtkNew<vtkImageData> Grid;
  vtkNew<vtkContourFilter> Contour;
  vtkNew<vtkPolyDataMapper> PreviewMapper;
  vtkNew<vtkActor> Preview;
  vtkMTimeType BuiltAt = 0;

  Internals()
  {
    this->Values->SetNumberOfComponents(6);
    this->BallShape->SetThetaResolution(16);
    this->BallShape->SetPhiResolution(12);
    this->Contour->SetInputData(this->Grid);
    this->Contour->SetValue(0, 0.0);
    this->PreviewMapper->SetInputConnection(this->Contour->GetOutputPort());
    this->PreviewMapper->ScalarVisibilityOff();
    this->Preview->SetMapper(this->PreviewMapper);
    this->Preview->GetProperty()->SetColor(0.35, 0.65, 1.0);
    this->Preview->GetProperty()->SetOpacity(0.4);
  }

  const double* ModelBounds()
  {
    if (!this->Boundary.Empty())
      this->Boundary.Surface()->GetBounds(this->Bounds);
    else
      std::copy(this->PlacedBounds, this->PlacedBounds + 6, this->Bounds);
    return this->Bounds;
  }

  double Diagonal() { return std::max(vtkBoundingBox(this->ModelBounds()).GetDiagonalLength(), 1e-12); }

  // The sheet through the current constraints, or nothing while they do not define one. Solved
  // again only when a constraint changed: selecting, hovering and redrawing reuse it.
  const std::optional<dsm::HermiteRBFSheet>& Sheet()
  {
    std::vector<dsm::HermiteRBF<3>::Constraint> c;
    for (const auto& k : this->Constraints)
      c.push_back({ k.Position, k.Gradient });
    const auto same = [](const dsm::HermiteRBF<3>::Constraint& a, const dsm::HermiteRBF<3>::Constraint& b) {
      return a.Position == b.Position && a.Gradient == b.Gradient;
    };
    if (this->Generation > 0 && std::equal(c.begin(), c.end(), this->SheetOf.begin(), this->SheetOf.end(), same))
      return this->Solved;
    ++this->Generation;
    this->SheetOf = c;
    this->Solved.reset();
    if (!c.empty())
      try
      {
        this->Solved.emplace(std::move(c));
      }
      catch (const dsm::InputError&)
      {
        // Not a sheet yet (e.g. two constraints at one place): nothing to preview or follow.
      }
    return this->Solved;
  }
  std::optional<dsm::HermiteRBFSheet> Solved;
  std::vector<dsm::HermiteRBF<3>::Constraint> SheetOf;
  int Generation = 0; // counts the solves
  // What the preview grid was last sampled for: the solve and the box.
  int SampledGeneration = -1;
  std::array<double, 6> SampledBounds{};

  // The corners' field of a boundary triangle and the barycentric weights of `x` in it.
  void Corners(vtkIdType cell, const Vec3& x, std::array<Vec3, 3>& directions,
    std::array<Vec3, 3>& normals, Vec3& weights) const
  {
    const auto ids = this->Boundary.CornerIds(cell);
    const auto p = this->Boundary.Corners(cell);
    const Vec3 faceNormal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    vtkDataArray* normalArray = this->Boundary.Surface()->GetPointData()->GetArray("Normals");
    vtkDataArray* directionArray = this->Boundary.Surface()->GetPointData()->GetArray("Direction");
    for (int c = 0; c < 3; ++c)
    {
      normals[c] = faceNormal;
      directions[c] = (p[1] - p[0]).normalized();
      if (normalArray && directionArray)
      {
        normalArray->GetTuple(ids[c], normals[c].data());
        directionArray->GetTuple(ids[c], directions[c].data());
      }
    }
    // Barycentric weights from the sub-triangle areas (x lies on the triangle).
    const double area = faceNormal.dot((p[1] - p[0]).cross(p[2] - p[0]));
    for (int c = 0; c < 3; ++c)
      weights[c] = faceNormal.dot((p[(c + 1) % 3] - x).cross(p[(c + 2) % 3] - x)) / area;
  }

  Vec3 NormalAt(const Constraint& c) const
  {
    std::array<Vec3, 3> d, n;
    Vec3 w;
    this->Corners(c.Cell, c.Position, d, n, w);
    const Vec3 normal = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
    return normal.normalized();
  }

  vtkIdType Attach(const Vec3& x) { return this->Boundary.Attach(x, 1e-6 * this->Diagonal()); }

  std::vector<Vec3> Positions() const
  {
    std::vector<Vec3> p;
    for (const auto& c : this->Constraints)
      p.push_back(c.Position);
    return p;
  }
};

vtkFreeformSheetRepresentation::vtkFreeformSheetRepresentation()
  : Internal(std::make_unique<Internals>())
{
  this->InteractionState = Outside;
  this->AddActor(this->Internal->Arrows.Actor);
  this->AddActor(this->Internal->Balls.Actor);
  this->AddActor(this->Internal->Preview);
  this->Internal->Preview->SetVisibility(false);
}

void vtkFreeformSheetRepresentation::SetPreviewVisible(bool visible)
{
  this->Internal->Preview->SetVisibility(visible);
  this->Modified();
}

bool vtkFreeformSheetRepresentation::GetPreviewVisible() const
{
  return this->Internal->Preview->GetVisibility() != 0;
}

vtkFreeformSheetRepresentation::~vtkFreeformSheetRepresentation() = default;

void vtkFreeformSheetRepresentation::SetBoundary(vtkPolyData* boundary)
{
  auto& in = *this->Internal;
  in.Boundary.SetSurface(boundary);
  for (auto& c : in.Constraints)
    c.Cell = in.Attach(c.Position);
  this->Modified();
}

void vtkFreeformSheetRepresentation::SetNumberOfConstraints(int count)
{
  this->Internal->Constraints.resize(std::max(count, 0));
  if (this->SelectedConstraint >= count)
    this->SelectedConstraint = -1;
  this->Modified();
}

void vtkFreeformSheetRepresentation::SetConstraint(
  int index, double x, double y, double z, double gx, double gy, double gz)
{
  auto& in = *this->Internal;
  if (index < 0)
    return;
  if (index >= static_cast<int>(in.Constraints.size()))
    in.Constraints.resize(index + 1);
  auto& c = in.Constraints[index];
  c.Position = Vec3(x, y, z);
  c.Gradient = Vec3(gx, gy, gz);
  c.Cell = in.Attach(c.Position);
  this->Modified();
}

int vtkFreeformSheetRepresentation::GetNumberOfConstraints() const
{
  return static_cast<int>(this->Internal->Constraints.size());
}

vtkDoubleArray* vtkFreeformSheetRepresentation::GetConstraints()
{
  auto& in = *this->Internal;
  in.Values->SetNumberOfTuples(static_cast<vtkIdType>(in.Constraints.size()));
  for (size_t i = 0; i < in.Constraints.size(); ++i)
  {
    const auto& c = in.Constraints[i];
    const double t[6] = { c.Position[0], c.Position[1], c.Position[2], c.Gradient[0], c.Gradient[1],
      c.Gradient[2] };
    in.Values->SetTypedTuple(static_cast<vtkIdType>(i), t);
  }
  return in.Values;
}

bool vtkFreeformSheetRepresentation::AddConstraint(const double display[2])
{
  auto& in = *this->Internal;
  if (!this->Renderer)
    return false;
  const auto [from, to] = dsm::widgets::RayAt(this->Renderer, display);
  const auto& sheet = in.Sheet();
  Constraint added;
  if (!this->BoundaryHidden)
  {
    const auto hit = in.Boundary.Pick(from, to);
    if (!hit)
      return false;
    std::array<Vec3, 3> directions, normals;
    Vec3 weights;
    in.Corners(hit->Cell, hit->Position, directions, normals, weights);
    const Vec3 reference = sheet ? sheet->Gradient(hit->Position) : Vec3::Zero();
    added = { hit->Position, dsm::FieldDirectionAt(directions, normals, weights, reference), hit->Cell };
  }
  else
  {
    // On the sheet: the first crossing of its zero set along the ray, inside the model's box.
    double t1, t2, x1[3], x2[3];
    int plane1, plane2;
    double bounds[6];
    std::copy(in.ModelBounds(), in.ModelBounds() + 6, bounds);
    if (!sheet ||
      !vtkBox::IntersectWithLine(bounds, from.data(), to.data(), t1, t2, x1, x2, plane1, plane2))
      return false;
    const auto f = [&](const Vec3& x) { return sheet->Value(x); };
    const auto hit = dsm::FirstZeroCrossing(f, Vec3(x1[0], x1[1], x1[2]), Vec3(x2[0], x2[1], x2[2]));
    if (!hit)
      return false;
    const Vec3 g = sheet->Gradient(*hit);
    if (!(g.norm() > 0))
      return false;
    added = { *hit, g.normalized(), in.Attach(*hit) };
  }
  in.Constraints.push_back(added);
  this->SelectedConstraint = static_cast<int>(in.Constraints.size()) - 1;
  this->Modified();
  return true;
}

bool vtkFreeformSheetRepresentation::SelectConstraint(const double display[2])
{
  const int best = dsm::widgets::NearestOnScreen(this->Renderer, this->Internal->Positions(), display);
  if (best != this->SelectedConstraint)
  {
    this->SelectedConstraint = best;
    this->Modified();
  }
  return best >= 0;
}

bool vtkFreeformSheetRepresentation::MoveSelectedConstraint(const double display[2])
{
  auto& in = *this->Internal;
  if (this->SelectedConstraint < 0 || !this->Renderer)
    return false;
  Constraint& c = in.Constraints[this->SelectedConstraint];
  if (c.Cell >= 0)
  {
    const auto [from, to] = dsm::widgets::RayAt(this->Renderer, display);
    const auto hit = in.Boundary.Pick(from, to);
    if (!hit)
      return false;
    c.Position = hit->Position;
    c.Cell = hit->Cell;
    // Carried along the surface: the old gradient in the new tangent plane.
    const Vec3 n = in.NormalAt(c);
    const Vec3 tangent = c.Gradient - c.Gradient.dot(n) * n;
    if (tangent.norm() > 1e-9)
      c.Gradient = tangent.normalized();
  }
  else
  {
    double d[3], w[4];
    vtkInteractorObserver::ComputeWorldToDisplay(
      this->Renderer, c.Position[0], c.Position[1], c.Position[2], d);
    vtkInteractorObserver::ComputeDisplayToWorld(this->Renderer, display[0], display[1], d[2], w);
    c.Position = Vec3(w[0], w[1], w[2]);
  }
  this->Modified();
  return true;
}

bool vtkFreeformSheetRepresentation::TurnSelectedConstraint(double radians)
{
  auto& in = *this->Internal;
  if (this->SelectedConstraint < 0)
    return false;
  Constraint& c = in.Constraints[this->SelectedConstraint];
  Vec3 axis = Vec3::UnitZ();
  if (c.Cell >= 0)
    axis = in.NormalAt(c);
  else if (this->Renderer)
    this->Renderer->GetActiveCamera()->GetDirectionOfProjection(axis.data());
  c.Gradient = dsm::RotateAbout(c.Gradient, axis, radians);
  this->Modified();
  return true;
}

bool vtkFreeformSheetRepresentation::RemoveSelectedConstraint()
{
  auto& in = *this->Internal;
  if (this->SelectedConstraint < 0)
    return false;
  in.Constraints.erase(in.Constraints.begin() + this->SelectedConstraint);
  this->SelectedConstraint = -1;
  this->Modified();
  return true;
}

void vtkFreeformSheetRepresentation::PlaceWidget(double bounds[6])
{
  std::copy(bounds, bounds + 6, this->Internal->PlacedBounds);
  this->Modified();
}

int vtkFreeformSheetRepresentation::ComputeInteractionState(int x, int y, int)
{
  const double display[2] = { double(x), double(y) };
  const bool on = dsm::widgets::NearestOnScreen(this->Renderer, this->Internal->Positions(), display) >= 0;
  return this->InteractionState = on ? OnConstraint : Outside;
}

void vtkFreeformSheetRepresentation::BuildRepresentation()
{
  auto& in = *this->Internal;
  if (in.BuiltAt >= this->GetMTime())
    return;
  in.BuiltAt = this->GetMTime();
  const double size = 0.06 * in.Diagonal();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> gradients;
  gradients->SetName("Gradient");
  gradients->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  for (size_t i = 0; i < in.Constraints.size(); ++i)
  {
    points->InsertNextPoint(in.Constraints[i].Position.data());
    gradients->InsertNextTuple(in.Constraints[i].Gradient.normalized().data());
    const bool selected = static_cast<int>(i) == this->SelectedConstraint;
    const unsigned char color[3] = { 255, static_cast<unsigned char>(selected ? 230 : 80),
      static_cast<unsigned char>(selected ? 0 : 40) };
    colors->InsertNextTypedTuple(color);
  }
  in.Points->SetPoints(points);
  in.Points->GetPointData()->SetVectors(gradients);
  in.Points->GetPointData()->SetScalars(colors);
  in.Arrows.Glyph->SetScaleFactor(2 * size);
  in.Balls.Glyph->SetScaleFactor(0.5 * size);

  // The sheet preview, sampled over the model's box while it is shown, again only for a new sheet
  // or box.
  if (!this->GetPreviewVisible())
    return;
  const auto& sheet = in.Sheet();
  std::array<double, 6> b;
  std::copy(in.ModelBounds(), in.ModelBounds() + 6, b.begin());
  if (in.SampledGeneration == in.Generation && in.SampledBounds == b)
    return;
  in.SampledGeneration = in.Generation;
  in.SampledBounds = b;
  const int n = 40;
  in.Grid->SetDimensions(n, n, n);
  in.Grid->SetOrigin(b[0], b[2], b[4]);
  in.Grid->SetSpacing((b[1] - b[0]) / (n - 1), (b[3] - b[2]) / (n - 1), (b[5] - b[4]) / (n - 1));
  vtkNew<vtkDoubleArray> values;
  values->SetNumberOfTuples(vtkIdType(n) * n * n);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    double x[3];
    in.Grid->GetPoint(id, x);
    values->SetValue(id, sheet ? sheet->Value(Vec3(x[0], x[1], x[2])) : 1.0);
  }
  in.Grid->GetPointData()->SetScalars(values);
  in.Grid->Modified();
}

double* vtkFreeformSheetRepresentation::GetBounds()
{
  return const_cast<double*>(this->Internal->ModelBounds());
}

void vtkFreeformSheetRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Constraints: " << this->Internal->Constraints.size() << "\n";
  os << indent << "SelectedConstraint: " << this->SelectedConstraint << "\n";
  os << indent << "BoundaryHidden: " << this->BoundaryHidden << "\n";
  os << indent << "PreviewVisible: " << this->GetPreviewVisible() << "\n";
}
