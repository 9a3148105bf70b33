// SPDX-License-Identifier: AGPL-3.0-or-later
// Topology extraction (paper section 5.2): the sheets' functions, discretized piecewise
// linearly over the tet mesh, are intersected with every tet; the intersection of every triplet
// of sheets is found by the 4x4 barycentric solve, and the signs of the other sheets give its
// cell code.
#pragma once

#include "dsm/ElementCode.h"
#include "dsm/Types.h"

namespace dsm
{
// Sheet values, one vector per sheet, one value per tet-mesh point.
using SheetValues = std::vector<std::vector<double>>;
// The sheets' values at points (per sheet, in the order of the sheet IDs; per point): what local
// refinement of the domain evaluates at its new points.
using SheetEvaluator = std::function<SheetValues(const std::vector<Vec3>& points)>;

// A dual vertex: the intersection of three sheets, a future layout hex.
struct TriplePoint
{
  std::array<int, 3> Sheets; // sheet indices, ascending
  Vec3 Position;
  ElementCode CellCode;
  int Tet;
  // Sign of det(grad a, grad b, grad c): orients the hex consistently (paper section 5.2).
  int Orientation;
};

// A piece of the intersection curve of two sheets inside one tet (dual edges are made of them).
struct CurveSegment
{
  std::array<int, 2> Sheets;
  std::array<Vec3, 2> Ends;
  ElementCode FaceCode; // at the midpoint
  double AngleDegrees;  // between the two sheets, in [0, 90]
  int Tet;
};

// A piece of a sheet inside one tet, split by every other sheet that crosses the tet
// (Algorithm 1's recursive polygon splitting); a dual face is made of the pieces of one code.
struct SheetPatch
{
  int Sheet;
  std::vector<Vec3> Corners;
  ElementCode EdgeCode;
};

// A connected region of the volume with one vertex code (found through tet vertices and the
// pieces of tet edges between sheet crossings; Points counts the vertices only).
struct CodeRegion
{
  ElementCode VertexCode;
  int Points = 0;
  Vec3 Centroid = Vec3::Zero();
  int BoundaryPoints = 0;
  Vec3 BoundaryCentroid = Vec3::Zero();
  // The centroid of each connected piece of the region's part of the boundary (a boundary dual
  // face, section 6.1, is one piece: a disk).
  std::vector<Vec3> BoundaryPieces;
  std::vector<int> BoundingSheets; // sheets whose sign changes across the region's border
};

struct DualStructure
{
  int NumberOfSheets = 0;
  double MeanEdgeLength = 0;
  std::vector<ElementCode> PointCodes; // vertex code of every tet-mesh point
  std::vector<int> PointRegion;        // index into Regions
  std::vector<CodeRegion> Regions;
  std::vector<TriplePoint> TriplePoints;
  std::vector<CurveSegment> Curves;
  std::vector<SheetPatch> Patches;
  std::vector<char> SheetCutsVolume; // per sheet: changes sign somewhere in the volume
};

struct ExtractionOptions
{
  bool Curves = true;  // for viewing and for C1
  bool Patches = true; // for viewing only
};

// Throws InputError when the values do not match the mesh.
DualStructure ExtractDualStructure(const TetMesh& mesh, const SheetValues& values,
  const ExtractionOptions& options = {}, const ProgressCallback& progress = {});
}
