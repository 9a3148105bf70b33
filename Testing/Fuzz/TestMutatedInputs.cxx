// SPDX-License-Identifier: AGPL-3.0-or-later
// Seeded mutation fuzzing of what a user hands the tools: the surface readers (OFF, and STL,
// OBJ, PLY through VTK's readers) and the configuration parser. 10,000 mutated inputs in all
// (3,000 surfaces, 7,000 configurations):
// each is read or refused with an InputError that says what is wrong; nothing crashes, hangs or
// throws anything else.
#include "DualSheetConversion.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>

#include <unistd.h>

namespace
{
std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One mutation: flip bytes, cut, repeat or drop a piece, put a hostile number in, or truncate.
std::string Mutate(std::string text, std::mt19937& rng)
{
  static const char* const hostile[] = { "2000000000", "-1", "nan", "inf", "1e308", "-0", "4294967297", "1e-320",
    "99999999999999999999", "\"", "{", "]", "\n", " ", "" };
  std::uniform_int_distribution<int> kind(0, 5);
  const int rounds = 1 + int(rng() % 3);
  for (int r = 0; r < rounds && !text.empty(); ++r)
  {
    const size_t at = rng() % text.size();
    const size_t length = std::min(text.size() - at, size_t(1 + rng() % 16));
    switch (kind(rng))
    {
      case 0:
        text[at] = char(rng() % 256);
        break;
      case 1:
        text.erase(at, length);
        break;
      case 2:
        text.insert(at, text.substr(at, length));
        break;
      case 3:
        text.insert(at, hostile[rng() % (sizeof hostile / sizeof *hostile)]);
        break;
      case 4:
        text.replace(at, length, hostile[rng() % (sizeof hostile / sizeof *hostile)]);
        break;
      default:
        text.resize(at);
    }
  }
  return text;
}

// The unit cube's surface in each format the domain reads.
std::string AsFormat(const dsm::SurfaceMesh& m, const std::string& format)
{
  std::ostringstream s;
  s.precision(9);
  if (format == "stl")
  {
    s << "solid cube\n";
    for (const auto& t : m.Triangles)
    {
      const dsm::Vec3 n = (m.Points[t[1]] - m.Points[t[0]]).cross(m.Points[t[2]] - m.Points[t[0]]).normalized();
      s << " facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n  outer loop\n";
      for (int v : t)
        s << "   vertex " << m.Points[v][0] << ' ' << m.Points[v][1] << ' ' << m.Points[v][2] << "\n";
      s << "  endloop\n endfacet\n";
    }
    s << "endsolid cube\n";
  }
  else if (format == "obj")
  {
    for (const auto& p : m.Points)
      s << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    for (const auto& t : m.Triangles)
      s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
  }
  else if (format == "ply")
  {
    s << "ply\nformat ascii 1.0\nelement vertex " << m.Points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.Triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : m.Points)
      s << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    for (const auto& t : m.Triangles)
      s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << "\n";
  }
  return s.str();
}

struct Tally
{
  int Read = 0, Refused = 0;
};

// Reads `text` as a file of `extension`: the surface, or an InputError with a message.
void ExpectReadOrNamedError(const std::string& text, const std::string& extension, Tally& tally, int seed)
{
  const auto path = std::filesystem::temp_directory_path() / ("dsm-fuzz-" + std::to_string(::getpid()) + extension);
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  try
  {
    const dsm::SurfaceMesh mesh = dsm::vtk::ReadSurfaceFile(path.string());
    for (const auto& t : mesh.Triangles)
      for (int v : t)
        ASSERT_TRUE(v >= 0 && v < int(mesh.Points.size())) << extension << " seed " << seed << ": a triangle past the points";
    ++tally.Read;
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_GT(std::string(e.what()).size(), 10u) << extension << " seed " << seed;
    ++tally.Refused;
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << extension << " seed " << seed << ": " << typeid(e).name() << ": " << e.what();
  }
  std::filesystem::remove(path);
}

class Quiet : public ::testing::Environment
{
public:
  void SetUp() override
  {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkOutputWindow::SetGlobalWarningDisplay(0); // VTK's readers complain about every bad file
  }
};
const auto* const quiet = ::testing::AddGlobalTestEnvironment(new Quiet);
}

TEST(Fuzz, SurfaceReadersReadOrNameTheDefect)
{
  const dsm::SurfaceMesh cube = dsm::ReadOFF(std::string(DSM_DATA_DIR) + "/cube.off");
  // VTK's readers run in a program of their own for each file (about 30 ms to start): fewer.
  const std::tuple<std::string, std::string, int> formats[] = {
    { ".off", ReadText(std::string(DSM_DATA_DIR) + "/cube.off"), 1500 }, { ".stl", AsFormat(cube, "stl"), 500 },
    { ".obj", AsFormat(cube, "obj"), 500 }, { ".ply", AsFormat(cube, "ply"), 500 } };
  for (const auto& [extension, text, count] : formats)
  {
    Tally tally;
    ExpectReadOrNamedError(text, extension, tally, -1);
    ASSERT_EQ(tally.Read, 1) << extension << ": the unmutated file is read";
    for (int seed = 0; seed < count; ++seed)
    {
      std::mt19937 rng(seed);
      ExpectReadOrNamedError(Mutate(text, rng), extension, tally, seed);
    }
    std::cout << extension << ": " << tally.Read << " read, " << tally.Refused << " refused" << std::endl;
    EXPECT_GT(tally.Refused, 0) << extension;
  }
}

TEST(Fuzz, ConfigurationParserParsesOrNamesTheDefect)
{
  const std::string text = ReadText(std::string(DSM_DATA_DIR) + "/fandisk.json");
  Tally tally;
  for (int seed = 0; seed < 7000; ++seed)
  {
    std::mt19937 rng(seed);
    try
    {
      dsm::ParseSheetConfiguration(Mutate(text, rng), DSM_DATA_DIR, "fuzzed.json");
      ++tally.Read;
    }
    catch (const dsm::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("fuzzed.json"), std::string::npos) << "seed " << seed << ": " << e.what();
      ++tally.Refused;
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << "seed " << seed << ": " << typeid(e).name() << ": " << e.what();
    }
  }
  std::cout << "configurations: " << tally.Read << " parsed, " << tally.Refused << " refused" << std::endl;
  EXPECT_GT(tally.Refused, 3500);
}
