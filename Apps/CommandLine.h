// SPDX-License-Identifier: AGPL-3.0-or-later
// What the command-line tools share: VTK's messages as plain lines, running a pipeline stage
// with progress lines and timing, parsing options with their ranges, and writing files so that
// a failure loses nothing.
#pragma once

#include "dsm/AtomicWrite.h"
#include "dsm/Tetrahedralize.h"
#include "DualSheetConversion.h"
#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"
#include "vtkHexLayoutExtract.h"
#include "vtkHexMeshValidator.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstdarg>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace dsmcli
{
// What a tool prints. By default: progress, stage lines and reports on stdout, errors and
// warnings on stderr. --quiet: errors and warnings only. --json: one JSON report on stdout at the
// end (exit code, errors, warnings, diagnostics, layout, mesh, timings, files written), the
// human lines on stderr unless --quiet.
struct OutputMode
{
  bool Quiet = false;
  bool Json = false;
  nlohmann::json Report = nlohmann::json::object();
};

inline OutputMode& Output()
{
  static OutputMode mode;
  return mode;
}

// A human line (printf format).
inline void Say(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline void Say(const char* format, ...)
{
  if (Output().Quiet)
    return;
  FILE* to = Output().Json ? stderr : stdout;
  va_list arguments;
  va_start(arguments, format);
  std::vfprintf(to, format, arguments);
  va_end(arguments);
  std::fflush(to);
}

// An error of the tool itself (a bad option, a file it cannot write): on stderr, and in the report.
inline void Complain(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline void Complain(const char* format, ...)
{
  char text[4096];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text, sizeof(text), format, arguments);
  va_end(arguments);
  std::string line = text;
  while (!line.empty() && line.back() == '\n')
    line.pop_back();
  std::fprintf(stderr, "%s\n", line.c_str());
  Output().Report["errors"].push_back(line);
}

// The exit code, after the JSON report when --json asked for one.
inline int Finish(int code)
{
  if (Output().Json)
  {
    nlohmann::json& report = Output().Report;
    report["exit_code"] = code;
    for (const char* list : { "errors", "warnings", "written" })
      if (!report.contains(list))
        report[list] = nlohmann::json::array();
    std::printf("%s\n", report.dump(2).c_str());
    std::fflush(stdout);
  }
  return code;
}
// VTK's errors and warnings as a person reads them: "error: <message>" on stderr, without the
// source file and line, the object's class and address, or the executive's "returned failure
// for request" dump that follows every filter error (the filter's own message says what
// failed); red or yellow only on a terminal.
class MessageWindow : public vtkOutputWindow
{
public:
  static MessageWindow* New()
  {
    auto* window = new MessageWindow;
    window->InitializeObjectBase();
    return window;
  }
  vtkTypeMacro(MessageWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { Show("error", text, "\033[31m"); }
  void DisplayWarningText(const char* text) override { Show("warning", text, "\033[33m"); }
  void DisplayGenericWarningText(const char* text) override { Show("warning", text, "\033[33m"); }

  // "ERROR: In file.cxx, line 12\nvtkClass (0x55d2...): message\n\n" -> "message".
  static std::string Clean(std::string text)
  {
    for (const char* prefix : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
      if (text.rfind(prefix, 0) == 0 && text.find('\n') != std::string::npos)
        text.erase(0, text.find('\n') + 1);
    const size_t address = text.find(" (0x"), colon = text.find("): ");
    if (text.rfind("vtk", 0) == 0 && address != std::string::npos && colon != std::string::npos &&
      address < text.find('\n') && colon < text.find('\n'))
      text.erase(0, colon + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    return text;
  }

private:
  static void Show(const char* kind, const char* text, const char* colour)
  {
    const std::string message = Clean(text);
    if (message.find("returned failure for request") != std::string::npos)
      return;
    Output().Report[std::string(kind) + "s"].push_back(message);
    const bool terminal = isatty(STDERR_FILENO) != 0;
    std::fprintf(stderr, "%s%s:%s %s\n", terminal ? colour : "", kind, terminal ? "\033[0m" : "", message.c_str());
    std::fflush(stderr);
  }
};

// Installs MessageWindow and silences VTK's logger on stderr (it would print every message a
// second time, with a timestamp and thread name).
// Debian's ParaView builds VTK's threaded SMP backend but starts on the sequential one: the tools
// use the threads unless VTK_SMP_BACKEND_IN_USE chooses (the result is the same, point for point;
// fandisk at 2 per side 9.9 s -> 8.7 s).
inline void UseTheCores()
{
  if (dsm::vtk::SequentialByDefault())
    vtkSMPTools::SetBackend("STDThread");
}

inline void InstallMessages()
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<MessageWindow> window;
  window->PromptUserOff();
  vtkOutputWindow::SetInstance(window);
}

// Progress lines for long stages: "  vtkDualSheetRefine 40%".
inline void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  const double p = *static_cast<double*>(callData);
  int& last = *static_cast<int*>(clientData);
  const int percent = static_cast<int>(p * 100);
  if (percent >= last + 20 || (percent == 100 && last < 100))
  {
    Say("  %s %d%%\n", caller->GetClassName(), percent);
    last = percent;
  }
}

// Runs one stage; false if it failed (its error has been printed).
inline bool Stage(const char* name, vtkAlgorithm* algorithm)
{
  int last = -100;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(OnProgress);
  progress->SetClientData(&last);
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  const auto start = std::chrono::steady_clock::now();
  Say("%s...\n", name);
  const bool ok = algorithm->GetExecutive()->Update() != 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Say("%s: %.3f s%s\n", name, seconds, ok ? "" : " (failed)");
  Output().Report["timings"][name] = seconds;
  algorithm->RemoveObserver(tag);
  return ok;
}

// The hex layout stage after `intersect`, with its summary line; null if it failed.
inline vtkUnstructuredGrid* RunLayout(vtkHexLayoutExtract* layout, vtkAlgorithm* intersect)
{
  layout->SetInputConnection(intersect->GetOutputPort(0));
  if (!Stage("hex layout", layout))
    return nullptr;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(layout->GetOutputDataObject(0));
  auto* edges = vtkPolyData::SafeDownCast(layout->GetOutputDataObject(1));
  Say("layout: %lld hexes, %lld vertices, %lld edges\n", static_cast<long long>(grid->GetNumberOfCells()),
    static_cast<long long>(grid->GetNumberOfPoints()), static_cast<long long>(edges->GetNumberOfCells()));
  Output().Report["layout"] = { { "hexes", grid->GetNumberOfCells() }, { "vertices", grid->GetNumberOfPoints() },
    { "edges", edges->GetNumberOfCells() } };
  return grid;
}

// The domain options the tools take: --tet-edge-length, --tets-across-walls, --max-tets,
// --tetgen-time-limit.
struct DomainLimits
{
  double TetEdgeLength = 0;
  double TetsAcrossWalls = 0;
  double MaximumTets = dsm::DefaultMaximumTets;
  double TetGenTimeLimit = 0;
};

// The validator's figures and the report text into the JSON report.
inline void ReportMesh(vtkHexMeshValidator* validator, const std::string& text)
{
  auto* grid = vtkUnstructuredGrid::SafeDownCast(validator->GetOutputDataObject(0));
  nlohmann::json mesh = { { "valid", validator->GetValid() }, { "report", text } };
  if (grid)
  {
    mesh["hexes"] = grid->GetNumberOfCells();
    mesh["points"] = grid->GetNumberOfPoints();
    auto number = [&](const char* name) {
      vtkDataArray* a = grid->GetFieldData()->GetArray(name);
      return a ? a->GetTuple1(0) : std::nan("");
    };
    for (const auto& [key, name] : { std::pair{ "min_scaled_jacobian", "MinScaledJacobian" },
           { "mean_scaled_jacobian", "MeanScaledJacobian" }, { "percentile1_scaled_jacobian", "Percentile1ScaledJacobian" },
           { "percentile5_scaled_jacobian", "Percentile5ScaledJacobian" }, { "quality_threshold", "QualityThreshold" } })
      mesh[key] = number(name);
    for (const auto& [key, name] : { std::pair{ "inverted", "InvertedCells" }, { "below_floor", "BelowFloorCells" },
           { "non_hex", "NonHexCells" }, { "singular_interior_edges", "SingularInteriorEdges" },
           { "below_quality_threshold", "BelowQualityThreshold" } })
      mesh[key] = static_cast<long long>(number(name));
  }
  // The histogram table (output 1): one {from, to, hexes} per bin, the first "<= 0".
  if (auto* table = vtkTable::SafeDownCast(validator->GetOutputDataObject(1)); table && table->GetNumberOfRows() > 0)
  {
    nlohmann::json& bins = mesh["scaled_jacobian_histogram"] = nlohmann::json::array();
    for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
      bins.push_back({ { "bin", table->GetValueByName(row, "Bin").ToString() },
        { "from", table->GetValueByName(row, "From").ToDouble() }, { "to", table->GetValueByName(row, "To").ToDouble() },
        { "hexes", table->GetValueByName(row, "Hexes").ToInt() } });
  }
  Output().Report["mesh"] = mesh;
}

// The checks' diagnostics (Dual Sheet Intersect's second output) into the JSON report.
inline void ReportDiagnostics(vtkPolyData* diagnostics)
{
  nlohmann::json& list = Output().Report["diagnostics"] = nlohmann::json::array();
  if (!diagnostics)
    return;
  vtkPointData* data = diagnostics->GetPointData();
  auto text = [&](const char* name, vtkIdType i) {
    auto* a = vtkStringArray::SafeDownCast(data->GetAbstractArray(name));
    return a ? a->GetValue(i) : std::string();
  };
  auto ids = [&](const char* name, vtkIdType i) {
    nlohmann::json values = nlohmann::json::array();
    std::istringstream in(text(name, i)); // "3 7 12"
    int id = 0;
    while (in >> id)
      values.push_back(id);
    return values;
  };
  auto* warning = vtkIntArray::SafeDownCast(data->GetArray("Warning"));
  auto* cause = vtkIntArray::SafeDownCast(data->GetArray("CauseSheetId"));
  auto* replaces = vtkIntArray::SafeDownCast(data->GetArray("ReplacesSheet"));
  for (vtkIdType i = 0; i < diagnostics->GetNumberOfPoints(); ++i)
  {
    double p[3];
    diagnostics->GetPoint(i, p);
    nlohmann::json item = { { "type", text("Type", i) }, { "warning", warning && warning->GetValue(i) != 0 },
      { "message", text("Message", i) }, { "sheets", ids("SheetIds", i) }, { "arcs", ids("ArcIds", i) },
      { "nodes", ids("NodeIds", i) }, { "location", { p[0], p[1], p[2] } } };
    if (cause && cause->GetValue(i) >= 0)
      item["probable_cause_sheet"] = cause->GetValue(i); // this violation names the sheet in most of them
    if (const std::string sheet = text("SuggestedSheet", i); !sheet.empty())
    {
      item["suggested_sheet"] = nlohmann::json::parse(sheet); // ready to add to "sheets"
      if (replaces && replaces->GetValue(i) >= 0)
        item["replaces_sheet"] = replaces->GetValue(i); // ... in place of that sheet
    }
    list.push_back(std::move(item));
  }
}

// Reads the configuration into `reader` and runs `intersect` on it: 0 when the configuration
// is valid, 1 for bad input, 2 for an invalid configuration (after printing why).
inline int ReadAndCheck(const std::string& config, const DomainLimits& limits, vtkDualSheetConfigurationReader* reader,
  vtkDualSheetIntersect* intersect)
{
  reader->SetFileName(config.c_str());
  reader->SetTargetEdgeLength(limits.TetEdgeLength);
  reader->SetTetsAcrossWalls(limits.TetsAcrossWalls);
  reader->SetMaximumTets(limits.MaximumTets);
  reader->SetTetGenTimeLimit(limits.TetGenTimeLimit);
  if (!Stage("domain and sheets", reader))
    return 1;
  auto domain = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  Say("  %lld points, %lld tets\n", static_cast<long long>(domain->GetNumberOfPoints()),
    static_cast<long long>(domain->GetNumberOfCells()));
  Output().Report["domain"] = { { "points", domain->GetNumberOfPoints() }, { "tets", domain->GetNumberOfCells() } };
  intersect->SetInputConnection(0, reader->GetOutputPort(0));
  intersect->SetInputConnection(1, reader->GetOutputPort(1));
  if (!Stage("topology extraction", intersect))
    return 1;
  ReportDiagnostics(vtkPolyData::SafeDownCast(intersect->GetOutputDataObject(1)));
  if (intersect->GetNumberOfDiagnostics() > 0)
  {
    Say("INVALID sheet configuration: %d violation(s); see the messages above.\n",
      intersect->GetNumberOfDiagnostics());
    return 2;
  }
  return 0;
}

// Parses "CONFIG -o OUTPUT [--option value ...] [--flag ...]" with the options in `values`
// (each fills its string) and the `flags` (each set when given); --quiet and --json set the
// output mode. Returns -1 to go on, else the
// exit code: 0 after --help, 1 for a bad command line.
// `outputOptional` (if any) is a flag that, set, lets -o be left out.
inline int ParseArguments(int argc, char* argv[], std::string& config, std::string& output,
  const std::map<std::string, std::string*>& values, void (*usage)(), const std::map<std::string, bool*>& flags = {},
  const bool* outputOptional = nullptr)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto option = values.find(a);
    const auto flag = flags.find(a);
    if ((a == "-o" || a == "--output") && i + 1 < argc)
      output = argv[++i];
    else if (a == "--quiet")
      Output().Quiet = true;
    else if (a == "--json")
      Output().Json = true;
    else if (option != values.end() && i + 1 < argc)
      *option->second = argv[++i];
    else if (flag != flags.end())
      *flag->second = true;
    else if (a == "-h" || a == "--help")
    {
      usage();
      return 0;
    }
    else if (config.empty() && !a.empty() && a[0] != '-')
      config = a;
    else
    {
      usage();
      return 1;
    }
  }
  if (config.empty() || (output.empty() && !(outputOptional && *outputOptional)))
  {
    usage();
    return 1;
  }
  return -1;
}

// A number given on the command line; false (after saying so) when it is not one.
template <class T>
bool ParseNumber(const std::string& text, const char* option, T& value)
{
  if (text.empty())
    return true;
  try
  {
    size_t used = 0;
    const double parsed = std::stod(text, &used);
    if (used == text.size() && std::isfinite(parsed))
    {
      value = static_cast<T>(parsed);
      return true;
    }
  }
  catch (const std::exception&)
  {
  }
  Complain("%s: '%s' is not a number\n", option, text.c_str());
  return false;
}

// An integer option in [lowest, highest]; empty text leaves `value` as it is.
inline bool ParseInteger(const std::string& text, const char* option, int& value, int lowest, int highest)
{
  double parsed = 0;
  if (text.empty())
    return true;
  if (!ParseNumber(text, option, parsed))
    return false;
  if (parsed != std::floor(parsed) || parsed < lowest || parsed > highest)
  {
    Complain("%s: '%s' must be an integer in [%d, %d]\n", option, text.c_str(), lowest, highest);
    return false;
  }
  value = static_cast<int>(parsed);
  return true;
}

// A positive number (`what`: "length", "number"); empty text leaves `value` as it is.
inline bool ParsePositive(const std::string& text, const char* option, double& value, const char* what = "number")
{
  if (!ParseNumber(text, option, value))
    return false;
  if (!text.empty() && !(value > 0))
  {
    Complain("%s: '%s' must be a positive %s\n", option, text.c_str(), what);
    return false;
  }
  return true;
}

// A length option: a positive number; empty text leaves `value` as it is.
inline bool ParseLength(const std::string& text, const char* option, double& value)
{
  return ParsePositive(text, option, value, "length");
}

// A limit option (--max-tets, --max-hexes): a number of at least 1; empty text leaves `value`.
inline bool ParseLimit(const std::string& text, const char* option, double& value)
{
  if (!ParseNumber(text, option, value))
    return false;
  if (!text.empty() && !(value >= 1))
  {
    Complain("%s: '%s' must be a count of at least 1\n", option, text.c_str());
    return false;
  }
  return true;
}

// The domain options' texts as ParseArguments fills them, and their parsing.
struct DomainLimitTexts
{
  std::string TetEdgeLength, TetsAcrossWalls, MaximumTets, TetGenTimeLimit;
  std::map<std::string, std::string*> Options()
  {
    return { { "--tet-edge-length", &TetEdgeLength }, { "--tets-across-walls", &TetsAcrossWalls },
      { "--max-tets", &MaximumTets },
      { "--tetgen-time-limit", &TetGenTimeLimit } };
  }
};

inline bool ParseDomainLimits(const DomainLimitTexts& texts, DomainLimits& limits)
{
  return ParseLength(texts.TetEdgeLength, "--tet-edge-length", limits.TetEdgeLength) &&
    ParsePositive(texts.TetsAcrossWalls, "--tets-across-walls", limits.TetsAcrossWalls) &&
    ParseLimit(texts.MaximumTets, "--max-tets", limits.MaximumTets) &&
    ParseLength(texts.TetGenTimeLimit, "--tetgen-time-limit", limits.TetGenTimeLimit);
}

// The usage lines of those options.
constexpr const char* DomainLimitUsage =
  "  --tet-edge-length T  tet edge length of the domain (default: the file's)\n"
  "  --tets-across-walls K  where the material is thinner than K tets, smaller tets there so that\n"
  "                       K fit across it (default: the file's tets_across_walls, else off)\n"
  "  --max-tets N         refuse a tet edge length that needs more than N tets (default 2e7)\n"
  "  --tetgen-time-limit S  stop TetGen (its own process) after S seconds (default: none)\n";

inline bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The scaled-Jacobian floor of --min-scaled-jacobian: a number in [0, 1).
// A scaled Jacobian option (--min-scaled-jacobian, --quality-threshold): a number in [0, 1).
inline bool ParseScaledJacobian(const std::string& text, const char* option, double& value)
{
  if (!ParseNumber(text, option, value))
    return false;
  if (!(value >= 0 && value < 1))
  {
    Complain("%s: '%s' is not a number in [0, 1)\n", option, text.c_str());
    return false;
  }
  return true;
}

// The output's extension is one of `extensions` (".vtu", ...): a name the tool does not write
// is an error, not a file of another format under that name. A device or a pipe (no name to
// go by) gets the first format.
inline bool HasExtension(const std::string& path, std::initializer_list<const char*> extensions)
{
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error) &&
    !std::filesystem::is_directory(path, error))
    return true;
  for (const char* e : extensions)
    if (EndsWith(path, e))
      return true;
  std::string list;
  for (const char* e : extensions)
    list += (list.empty() ? "" : ", ") + std::string(e);
  Complain("%s: this tool writes %s files only\n", path.c_str(), list.c_str());
  return false;
}

// Writes `bytes` to `name` and says whether every byte reached the disk.
inline bool WriteBytes(const std::string& name, const std::string& bytes)
{
  FILE* file = std::fopen(name.c_str(), "wb");
  if (!file)
    return false;
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() && std::fflush(file) == 0;
  ok = ok && (fsync(fileno(file)) == 0 || errno == EINVAL); // EINVAL: a device such as /dev/full
  return std::fclose(file) == 0 && ok;
}

// Writes a VTK XML file through memory: this VTK's XML writers crash on their own error path
// (a full disk, a file-size limit), so they write a string and WriteBytes checks the file.
template <class Writer>
bool WriteXML(Writer* writer, const std::string& name)
{
  writer->WriteToOutputStringOn();
  return writer->Write() != 0 && writer->GetErrorCode() == 0 && WriteBytes(name, writer->GetOutputString());
}

// Writes a file the way a user's earlier result survives a failure (dsm::WriteAtomically):
// `write(name)` sets the writer's file name, writes, and says whether the writer reported
// success. On failure the reason is printed and false returned.
inline bool WriteFile(const std::string& path, const std::function<bool(const std::string&)>& write)
{
  try
  {
    dsm::WriteAtomically(path, write);
    return true;
  }
  catch (const std::exception& e)
  {
    Complain("%s", e.what());
    return false;
  }
}

// An unstructured grid to .vtu through WriteFile, saying "wrote PATH" when it did.
inline bool WriteGrid(const std::string& path, vtkAlgorithmOutput* grid)
{
  const bool written = WriteFile(path, [&](const std::string& name) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputConnection(grid);
    // Appended (zlib) mode cannot be read back by this ParaView for larger grids.
    writer->SetDataModeToBinary();
    return WriteXML(writer.GetPointer(), name);
  });
  if (written)
  {
    Say("wrote %s\n", path.c_str());
    Output().Report["written"].push_back(path);
  }
  return written;
}
}
