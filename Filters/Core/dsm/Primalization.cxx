// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Primalization.h"

#include "dsm/ConfigurationCheck.h"
#include "dsm/CellRefinement.h"
#include "dsm/ConformingRefinement.h"
#include "dsm/Tetrahedralize.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <sstream>

namespace dsm
{
namespace
{
// Appends "stage seconds" lines.
class StageClock
{
public:
  explicit StageClock(std::string& timings)
    : Timings(timings)
  {
  }
  // The time since the last lap, less `excluded` (spent inside it on a stage Add records).
  void Lap(const char* stage, double excluded = 0)
  {
    const auto now = std::chrono::steady_clock::now();
    Add(stage, std::chrono::duration<double>(now - Start).count() - excluded);
    Start = now;
  }
  void Add(const char* stage, double seconds)
  {
    std::ostringstream line;
    line << stage << " " << seconds << " s\n";
    Timings += line.str();
  }

private:
  std::string& Timings;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

// "seconds s", as StageClock writes them.
std::string SecondsSince(const std::chrono::steady_clock::time_point& start)
{
  std::ostringstream text;
  text << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s";
  return text.str();
}

// Per dual face or cell: 0 where `mine` or a share `read` filled it, 1 where it is still missing.
template <class Read>
std::vector<char> StillMissing(const std::vector<char>& mine, size_t count, const std::vector<std::string>& shares, const Read& read)
{
  std::vector<char> missing(count, 1);
  for (size_t i = 0; i < count; ++i)
    missing[i] = i < mine.size() && mine[i] ? 0 : 1;
  for (const std::string& bytes : shares)
    try
    {
      for (int i : read(bytes))
        missing[size_t(i)] = 0;
    }
    catch (const InputError&)
    {
      // an empty or unfitting share: what it should have held is mapped here
    }
  return missing;
}

// Section 6.1's maps of every dual face, here or shared between processes (MapSharing): every
// process ends with all of them, and so with the same verdict on the refinement. `shared` says how.
std::vector<DualFaceMap> MapDualFaces(const RefinedMesh& refined, const FeatureGraph& features,
  const MapSharing& sharing, const ProgressCallback& progress, std::string& shared)
{
  shared.clear();
  if (!sharing.Active())
    return ParameterizeDualFaces(refined, features, progress);
  DualFaceAttempts attempts = GroupDualFaces(refined);
  std::vector<size_t> sizes;
  for (const DualFaceMap& face : attempts.Faces)
    sizes.push_back(face.Triangles.size());
  const std::vector<char> mine = sharing.Mine(sizes);
  const auto start = std::chrono::steady_clock::now();
  MapEachDualFace(attempts, refined, features, mine, progress);
  const std::string mapped = SecondsSince(start);
  const auto exchangeStart = std::chrono::steady_clock::now();
  const std::vector<std::string> others = sharing.ShareFaces(WriteFaceMaps(attempts, mine, refined));
  const std::string exchanged = SecondsSince(exchangeStart);
  const std::vector<char> missing = StillMissing(mine, attempts.Faces.size(), others,
    [&](const std::string& bytes) { return ReadFaceMaps(attempts, bytes, refined); });
  const long long again = std::count(missing.begin(), missing.end(), char(1));
  if (again > 0)
    MapEachDualFace(attempts, refined, features, missing);
  shared = "2D maps shared by " + std::to_string(others.size() + 1) + " processes: " +
    std::to_string(std::count(mine.begin(), mine.end(), char(1))) + " of " + std::to_string(attempts.Faces.size()) +
    " dual faces mapped here, " + std::to_string(again) + " again for a missing share (" + mapped + " mapping, " +
    exchanged + " sharing)\n";
  return CombineDualFaces(std::move(attempts));
}

// The check (section 4.1.1: only a valid configuration is primalized), then the conforming
// refinement with the 2D maps as its acceptance: a refined mesh with a dual face that is not a
// disk (or another defect the 2D maps find) is ours, not the design's, and the refinement's next
// attempt is made (ConformingRefinement.h). Returns the check's and the 2D maps' seconds.
// With `sharing`, the 2D maps are spread over processes; `faceSharing` says how.
std::array<double, 2> CheckRefineAndMapFaces(const TetMesh& mesh, const SheetValues& values, const std::vector<int>& sheetIds,
  const FeatureGraph& features, const ConfigurationThresholds& thresholds, const ProgressCallback& progress,
  const MapSharing& sharing, PrimalizationMaps& maps, std::string& faceSharing)
{
  const auto checkStart = std::chrono::steady_clock::now();
  if (progress)
    progress(0);
  ConfigurationThresholds violationsOnly = thresholds; // the design-help warnings were shown by the checks
  violationsOnly.ThinRegionTets = violationsOnly.NodeNearSheetTets = 0;
  const auto violations = Violations(CheckConfiguration(mesh, values, sheetIds, features, violationsOnly));
  if (progress)
    progress(0.02);
  if (!violations.empty())
    throw InputError("the sheet configuration is invalid:\n" + Describe(violations));
  const double checkSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - checkStart).count();
  double faceSeconds = 0;
  maps.Refined = RefineConforming(mesh, values, {}, ProgressPart(progress, 0.02, 0.55), [&](const RefinedMesh& refined) {
    const auto start = std::chrono::steady_clock::now();
    maps.Faces = MapDualFaces(refined, features, sharing, ProgressPart(progress, 0.55, 0.72), faceSharing);
    faceSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
  return { checkSeconds, faceSeconds };
}

// Splits the domain's tets around `e`'s places and evaluates the sheets at the new points.
// Returns how many were added.
int RefineLocally(TetMesh& mesh, SheetValues& values, const ResolutionError& e, double reach,
  const SheetEvaluator& evaluate)
{
  const size_t first = mesh.Points.size();
  const int added = RefineDomainAround(mesh, e.Where, reach);
  const SheetValues more = evaluate({ mesh.Points.begin() + long(first), mesh.Points.end() });
  for (size_t s = 0; s < values.size(); ++s)
  {
    if (more.size() != values.size() || more[s].size() != mesh.Points.size() - first)
      throw std::logic_error("local refinement: the sheet evaluator gave the wrong number of values");
    values[s].insert(values[s].end(), more[s].begin(), more[s].end());
  }
  return added;
}

// Section 6.2-6.3's maps of every dual cell, here or shared between processes (MapSharing).
std::vector<DualCellMap> MapDualCells(const RefinedMesh& refined, const std::vector<DualFaceMap>& faces,
  const MapSharing& sharing, const UntanglingOptions& untangling, const ProgressCallback& progress, std::string& timings)
{
  if (!sharing.Active())
    return ParameterizeDualCells(refined, faces, progress, untangling);
  std::vector<size_t> cellTets(refined.DualCellCodes.size(), 0);
  for (int c : refined.TetDualCell)
    ++cellTets[size_t(c)];
  const std::vector<char> mine = sharing.Mine(cellTets);
  std::vector<DualCellMap> cells;
  std::string share;
  std::exception_ptr failure; // thrown after the exchange, which every process must reach
  const auto start = std::chrono::steady_clock::now();
  std::string mapped, written;
  try
  {
    cells = ParameterizeDualCells(refined, faces, progress, untangling, mine);
    mapped = SecondsSince(start);
    const auto writeStart = std::chrono::steady_clock::now();
    share = WriteCellMaps(cells, mine, refined);
    written = SecondsSince(writeStart);
  }
  catch (...)
  {
    failure = std::current_exception();
  }
  const auto exchangeStart = std::chrono::steady_clock::now();
  const std::vector<std::string> others = sharing.ShareCells(share);
  const std::string exchanged = SecondsSince(exchangeStart);
  const auto readStart = std::chrono::steady_clock::now();
  if (failure)
    std::rethrow_exception(failure);
  if (others.empty())
    return cells; // another process goes on
  const std::vector<char> missing = StillMissing(mine, cells.size(), others,
    [&](const std::string& bytes) { return ReadCellMaps(cells, bytes, refined, faces); });
  const long long again = std::count(missing.begin(), missing.end(), char(1));
  if (again > 0)
  {
    std::vector<DualCellMap> rest = ParameterizeDualCells(refined, faces, {}, untangling, missing);
    for (size_t c = 0; c < cells.size(); ++c)
      if (missing[c])
        cells[c] = std::move(rest[c]);
  }
  timings += "3D maps shared by " + std::to_string(others.size() + 1) + " processes: " +
    std::to_string(std::count(mine.begin(), mine.end(), char(1))) + " of " + std::to_string(cells.size()) +
    " dual cells mapped here, " + std::to_string(again) + " again for a missing share (" + mapped + " mapping, " +
    written + " writing its share, " + exchanged + " waiting for the others, " + SecondsSince(readStart) + " reading them)\n";
  return cells;
}
}

int InvertedMapTets(const PrimalizationMaps& maps)
{
  int inverted = 0;
  for (const DualCellMap& cell : maps.Cells)
    inverted += cell.InvertedTets;
  return inverted;
}

PrimalizationMaps ComputePrimalizationMaps(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const FeatureGraph& features, const ConfigurationThresholds& thresholds,
  const ProgressCallback& progress, const LocalRefinementOptions& local, const MapSharing& sharing,
  const UntanglingOptions& cellMaps)
{
  PrimalizationMaps maps;
  StageClock clock(maps.Timings);
  // The domain as given, until local refinement needs a copy of its own.
  TetMesh finer;
  SheetValues finerValues;
  const TetMesh* domain = &mesh;
  const SheetValues* domainValues = &values;
  std::array<double, 2> seconds{ 0, 0 }; // the last round's check and 2D maps
  std::string faceSharing;               // and how its 2D maps were shared
  for (int round = 0;; ++round)
    try
    {
      seconds = CheckRefineAndMapFaces(*domain, *domainValues, sheetIds, features, thresholds, progress, sharing, maps, faceSharing);
      break;
    }
    catch (const ResolutionError& e)
    {
      if (!local.Evaluate || round >= local.Rounds || e.Where.empty())
        throw InputError(std::string(e.what()) +
          (round > 0          ? "; after " + std::to_string(round) + " local refinements of the domain there"
            : local.Evaluate ? std::string()
                             : "; the domain is not refined locally (that is off, or a sheet has no definition to evaluate)"));
      if (round == 0)
      {
        finer = mesh;
        finerValues = values;
        domain = &finer;
        domainValues = &finerValues;
      }
      const int added = RefineLocally(finer, finerValues, e, local.Reach * MeanEdgeLength(mesh), local.Evaluate);
      maps.DomainPointsAdded += added;
      const std::string what = e.what();
      maps.Timings += "domain refined locally (" + what.substr(0, what.find(" (the refinement")) + "): " +
        std::to_string(added) + " points added\n";
      if (added == 0)
        throw InputError(what + "; no tets to refine there");
    }
    catch (const InputError& e)
    {
      if (round == 0)
        throw;
      // Found on the finer domain: a violation the coarse tets hid, or what the 2D maps refuse.
      throw InputError(std::string(e.what()) + " (after " + std::to_string(round) +
        " local refinement" + (round > 1 ? "s" : "") + " of the domain, for a dual face the tets could not represent)");
    }
  clock.Add("topology check", seconds[0]);
  clock.Lap("refinement (7.1)", seconds[0] + seconds[1]);
  maps.Timings += "refined mesh " + std::to_string(maps.Refined.Tets.Points.size()) + " points, " +
    std::to_string(maps.Refined.Tets.Tets.size()) + " tets\n";
  clock.Add("2D parameterization (6.1)", seconds[1]);
  maps.Timings += faceSharing;
  maps.Cells = MapDualCells(maps.Refined, maps.Faces, sharing, cellMaps, ProgressPart(progress, 0.72, 1), maps.Timings);
  clock.Lap("3D parameterization (6.2, 6.3)");
  int refinedCells = 0, added = 0, before = 0, remeshed = 0;
  for (const DualCellMap& cell : maps.Cells)
  {
    remeshed += cell.Remeshed;
    refinedCells += cell.AddedPoints > 0;
    added += cell.AddedPoints;
    before += cell.AddedPoints > 0 ? cell.InvertedBeforeRefinement : cell.InvertedTets;
  }
  const int after = InvertedMapTets(maps);
  maps.Timings += "3D maps refined where they fold: " + std::to_string(refinedCells) + " of " +
    std::to_string(maps.Cells.size()) + " dual cells, " + std::to_string(added) + " points added; inverted map tets " +
    std::to_string(before) + " -> " + std::to_string(after) +
    (cellMaps.RemeshFoldedCells ? "; " + std::to_string(remeshed) + " dual cells remeshed inside their faces" : "") + "\n";
  maps.Boundary = { domain->Points, domain->BoundaryTriangles };
  maps.Features = features;
  maps.BoundaryPatches = SurfacePatches(maps.Boundary, maps.Features);
  maps.SheetIds = sheetIds;
  maps.SheetNames = thresholds.SheetNames;
  maps.FoldedCellsRemeshed = cellMaps.RemeshFoldedCells;
  return maps;
}

std::vector<std::array<int, 2>> ChooseSubdivisions(const PrimalizationMaps& maps,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const PrimalizationOptions& options)
{
  if (options.SubdivisionOverride > MaximumSubdivisions)
    throw InputError("subdivisions " + std::to_string(options.SubdivisionOverride) + " per side: at most " +
      std::to_string(MaximumSubdivisions));
  if (options.SubdivisionOverride > 0)
    return std::vector<std::array<int, 2>>(
      sheetSubdivisions.size(), { options.SubdivisionOverride, options.SubdivisionOverride });
  if (options.TargetEdgeLength > 0)
    return SubdivisionsForEdgeLength(maps.Refined, maps.Cells, int(sheetSubdivisions.size()), options.TargetEdgeLength);
  return sheetSubdivisions;
}

namespace
{
using Subdivisions = std::vector<std::array<int, 2>>;

// About half the subdivisions on every sheet side (at least 1).
Subdivisions Halved(Subdivisions subdivisions)
{
  for (auto& side : subdivisions)
    for (int& n : side)
      n = std::max(1, (n + 1) / 2);
  return subdivisions;
}

// The nested start (ours, not the paper's): a lattice of more than NestedStartHexes hexes
// starts its final adjustment from the adjusted lattice at half the subdivisions (itself
// started so), its moves interpolated. L-BFGS carries a move across the mesh in about as many
// iterations as there are hexes along it (the O-grid's first shape round: 126 at 12 per side),
// so the coarse moves cost an eighth of the hexes per level, and the fine rounds are left with
// what only the fine lattice has.
AdjustedLattice CoarseLatticeMoves(const PrimalizationMaps& maps, const Subdivisions& subdivisions,
  const FinalAdjustmentOptions& options, const ProgressCallback& progress);

bool HasNestedStart(const PrimalizationMaps& maps, const Subdivisions& subdivisions, const FinalAdjustmentOptions& options)
{
  return options.NestedStartHexes > 0 && Halved(subdivisions) != subdivisions &&
    CountLatticeHexes(maps.Cells, subdivisions) > options.NestedStartHexes;
}

// Empty without a nested start.
std::vector<Vec3> NestedStartMoves(const PrimalizationMaps& maps, const Subdivisions& subdivisions,
  const std::vector<LatticeBlockPoints>& blocks, size_t points, const FinalAdjustmentOptions& options,
  const ProgressCallback& progress)
{
  if (!HasNestedStart(maps, subdivisions, options))
    return {};
  const AdjustedLattice coarse = CoarseLatticeMoves(maps, Halved(subdivisions), options, progress);
  return InterpolateLatticeMoves(coarse.Blocks, coarse.Moves, blocks, points);
}

// The last run's moves in this lattice; the points of regular subregions whose size did not
// change are where that run left them, among the same neighbours: settled.
AdjustmentStart WarmStart(const AdjustedLattice& previous, const std::vector<LatticeBlockPoints>& blocks, size_t points)
{
  AdjustmentStart start{ InterpolateLatticeMoves(previous.Blocks, previous.Moves, blocks, points),
    std::vector<char>(points, 1) };
  for (size_t b = 0; b < blocks.size(); ++b)
    if (blocks[b].Size != previous.Blocks[b].Size)
      for (int v : blocks[b].Points)
        start.Settled[size_t(v)] = 0;
  return start;
}

AdjustedLattice CoarseLatticeMoves(const PrimalizationMaps& maps, const Subdivisions& subdivisions,
  const FinalAdjustmentOptions& options, const ProgressCallback& progress)
{
  AdjustedLattice coarse;
  HexMesh mesh = GenerateHexLattice(maps.Refined, maps.Cells, subdivisions, {}, &coarse.Blocks);
  std::vector<Vec3> start =
    NestedStartMoves(maps, subdivisions, coarse.Blocks, mesh.Points.size(), options, ProgressPart(progress, 0, 0.15));
  coarse.Moves = mesh.Points;
  SmoothHexMesh(mesh.Points, mesh.Hexes, maps.Boundary, maps.Features, options, ProgressPart(progress, 0.15, 1),
    { std::move(start), {} });
  for (size_t v = 0; v < mesh.Points.size(); ++v)
    coarse.Moves[v] = mesh.Points[v] - coarse.Moves[v];
  return coarse;
}
}

namespace
{
PrimalizationResult LatticeAndAdjustment(const PrimalizationMaps& maps,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const PrimalizationOptions& options,
  const ProgressCallback& progress, const AdjustedLattice* previous, AdjustedLattice* adjusted)
{
  PrimalizationResult result;
  StageClock clock(result.Timings);
  const auto subdivisions = ChooseSubdivisions(maps, sheetSubdivisions, options);
  const double hexes = CountLatticeHexes(maps.Cells, subdivisions);
  if (!(hexes <= options.MaximumHexes))
  {
    std::ostringstream what;
    what.precision(3);
    what << "these subdivisions make " << hexes << " hexes, more than the limit of " << options.MaximumHexes
         << ": use fewer (subdivisions, --subdivisions, or a longer --edge-length), or raise the limit (--max-hexes, "
            "Maximum Hexes)";
    throw InputError(what.str());
  }
  std::vector<LatticeBlockPoints> blocks;
  result.Mesh = GenerateHexLattice(maps.Refined, maps.Cells, subdivisions, ProgressPart(progress, 0, 0.02), &blocks);
  clock.Lap("lattice (6.3, 7.2)");
  const FinalAdjustmentOptions& adjustment = options.Adjustment;
  const double adjusting = HasNestedStart(maps, subdivisions, adjustment) ? 0.15 : 0.02; // progress
  AdjustmentStart start{ NestedStartMoves(maps, subdivisions, blocks, result.Mesh.Points.size(), adjustment,
                           ProgressPart(progress, 0.02, adjusting)),
    {} };
  const bool nested = !start.Moves.empty();
  if (nested)
    clock.Lap("nested start: coarser lattices adjusted");
  else if (previous && !previous->Moves.empty() && previous->Blocks.size() == blocks.size()) // the same maps'
    start = WarmStart(*previous, blocks, result.Mesh.Points.size());
  const std::vector<Vec3> lattice = adjusted ? result.Mesh.Points : std::vector<Vec3>();
  if (adjusted)
    adjusted->Blocks = std::move(blocks);
  std::vector<LatticeBlockPoints>().swap(blocks);
  // The final adjustment runs with no smoothing too: it recovers features and untangles.
  result.Adjustment = SmoothHexMesh(result.Mesh.Points, result.Mesh.Hexes, maps.Boundary, maps.Features, adjustment,
    ProgressPart(progress, adjusting, 0.95), std::move(start));
  clock.Lap("final adjustment (4.3)");
  if (adjusted)
  {
    adjusted->Moves.resize(lattice.size());
    for (size_t v = 0; v < lattice.size(); ++v)
      adjusted->Moves[v] = result.Mesh.Points[v] - lattice[v];
  }
  if (progress)
    progress(0.95); // validation next
  const SmoothingResult& a = result.Adjustment;
  std::ostringstream line;
  if (a.StartMovesGiven)
    line << (nested ? "nested start: the coarser lattice's moves " : "warm start: the last run's moves ")
         << (a.StartMovesTaken ? "taken" : "not taken (more hexes below the floor)") << "\n";
  line << "hexes below the floor " << a.BelowFloorBefore << " -> " << a.BelowFloorAfterUntangling << " after untangling ("
       << a.UntanglingRounds << " rounds, " << a.UntangledVertices << " vertices"
       << (a.UntanglingKept ? "" : "; not kept: the one-by-one moves alone did better") << ")\nmin scaled Jacobian "
       << a.MinScaledJacobianBefore << " -> " << a.MinScaledJacobianAfter << "\nsteps of the final adjustment: recovery "
       << a.RecoverySeconds << " s, untangling " << a.UntanglingSeconds << " s, shape optimization " << a.ShapeSeconds
       << " s (" << a.ShapeRoundsKept << " rounds kept, " << a.ShapeRoundsHalved << " tried again with half the iterations, " << a.ShapeIterations << " L-BFGS iterations over "
       << a.ShapeHexesMoved << " hexes in all), smoothing and worst hexes " << a.SmoothingSeconds << " s\n";
  result.Timings += line.str();
  result.Report = ValidateHexMesh(result.Mesh.Points, result.Mesh.Hexes, adjustment.ScaledJacobianFloor, options.QualityThreshold);
  if (!result.Report.Valid())
  {
    result.Refusal = "the hex mesh is not valid, so it is not output:\n" + result.Report.Describe() + "\n" +
      DescribeDegenerateHexes(result.Mesh, maps.Cells, adjustment.ScaledJacobianFloor, [&maps](const ElementCode& code) {
        return SpellCode(code, maps.SheetIds, maps.SheetNames);
      }) + "final adjustment: " + line.str();
    return result;
  }
  CheckAgainstSurface(result.Report, result.Mesh.Points, result.Mesh.Hexes, maps.Boundary, maps.Features);
  clock.Lap("validation");
  if (!result.Report.FeaturesKept())
  {
    if (!options.AllowMissingFeatures)
    {
      result.Refusal = "the hex mesh misses features of the input, so it is not output (Allow Missing Features "
                       "lets it through):\n" + result.Report.Describe();
      return result;
    }
    result.Report.FeaturesRequired = false;
    result.Warning = "the mesh misses features of the input (let through):\n" + result.Report.Describe();
  }
  result.Boundary = FindBoundaryFaces(result.Mesh.Points, result.Mesh.Hexes, maps.Boundary, maps.BoundaryPatches);
  clock.Lap("boundary patches");
  if (progress)
    progress(1);
  return result;
}

// The dual cells whose maps fold and were not remeshed. Those of the refused hexes alone are not
// enough: random sphere seed 6499's refused hex lies in a cell whose remeshed map folds as much,
// and the mesh is valid once the folded cells around it are remeshed too.
std::vector<char> FoldedCells(const PrimalizationMaps& maps)
{
  std::vector<char> folded(maps.Cells.size(), 0);
  for (size_t c = 0; c < maps.Cells.size(); ++c)
    folded[c] = maps.Cells[c].InvertedTets > 0 && !maps.Cells[c].Remeshed;
  return folded;
}
}

PrimalizationResult PrimalizeWithMaps(const PrimalizationMaps& maps,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const PrimalizationOptions& options,
  const ProgressCallback& progress, const AdjustedLattice* previous, AdjustedLattice* adjusted)
{
  PrimalizationResult result = LatticeAndAdjustment(maps, sheetSubdivisions, options, progress, previous, adjusted);
  result.InvertedMapTets = InvertedMapTets(maps);
  if (result.Accepted() || result.Report.Valid() || !options.RemeshFoldedCellsWhereRefused || maps.FoldedCellsRemeshed)
    return result;
  const std::vector<char> folded = FoldedCells(maps);
  const long long cells = std::count(folded.begin(), folded.end(), char(1));
  if (cells == 0)
    return result;
  // A copy: the maps given stay as they are, so that the mesh at any subdivisions does not
  // depend on which were refused before.
  PrimalizationMaps repaired = maps;
  const ProgressCallback stillWanted = ProgressPart(progress, 1, 1); // no new progress, but an abort stops it
  std::vector<DualCellMap> again = ParameterizeDualCells(repaired.Refined, repaired.Faces, stillWanted, CellMapUntangling(true), folded);
  int before = 0, after = 0;
  for (size_t c = 0; c < folded.size(); ++c)
    if (folded[c])
    {
      before += repaired.Cells[c].InvertedTets;
      after += again[c].InvertedTets;
      repaired.Cells[c] = std::move(again[c]);
    }
  PrimalizationResult second =
    LatticeAndAdjustment(repaired, sheetSubdivisions, options, stillWanted, previous, adjusted);
  const std::string line = "refused with hexes below the floor: the " + std::to_string(cells) +
    " dual cells whose maps fold remeshed inside their faces and mapped again (inverted map tets " +
    std::to_string(before) + " -> " + std::to_string(after) + "), the lattice made and adjusted again: " +
    (second.Accepted() ? "accepted" : "refused again") + "\n";
  if (!second.Accepted())
  {
    result.Timings += line;
    result.Refusal += "(" + line.substr(0, line.size() - 1) + ")\n";
    return result;
  }
  second.Timings = result.Timings + line + second.Timings;
  second.MapsRepaired = int(cells);
  second.InvertedMapTets = InvertedMapTets(repaired);
  return second;
}

PrimalizationResult Primalize(const TetMesh& mesh, const SheetValues& values, const std::vector<int>& sheetIds,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const FeatureGraph& features,
  const PrimalizationOptions& options, const ConfigurationThresholds& thresholds, const ProgressCallback& progress)
{
  const PrimalizationMaps maps =
    ComputePrimalizationMaps(mesh, values, sheetIds, features, thresholds, ProgressPart(progress, 0, MapsShareOfProgress));
  PrimalizationResult result =
    PrimalizeWithMaps(maps, sheetSubdivisions, options, ProgressPart(progress, MapsShareOfProgress, 1));
  result.Timings = maps.Timings + result.Timings;
  return result;
}
}
