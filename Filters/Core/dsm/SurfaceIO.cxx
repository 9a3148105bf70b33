// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SurfaceIO.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace dsm
{
namespace
{
// Next line that holds data (OFF allows '#' comments and blank lines).
bool NextDataLine(std::istream& in, std::string& line, int& lineNumber)
{
  while (std::getline(in, line))
  {
    ++lineNumber;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
}

SurfaceMesh ReadOFF(std::istream& in, const std::string& name)
{
  std::string line;
  int lineNumber = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(name + ":" + std::to_string(lineNumber) + ": " + what);
  };
  if (!NextDataLine(in, line, lineNumber))
  {
    fail("empty file, not an OFF mesh");
  }
  std::istringstream header(line);
  std::string magic;
  header >> magic;
  if (magic != "OFF")
  {
    fail("not an OFF mesh (the first word is '" + magic.substr(0, 20) + "', expected 'OFF')");
  }
  long long nv = -1, nf = -1;
  if (!(header >> nv))
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      fail("missing the vertex and face counts");
    }
    header = std::istringstream(line);
    header >> nv;
  }
  if (!(header >> nf) || nv < 0 || nf < 0)
  {
    fail("malformed vertex and face counts");
  }
  if (nv > std::numeric_limits<int>::max())
  {
    fail("claims " + std::to_string(nv) + " vertices, more than 2^31");
  }
  SurfaceMesh mesh;
  // The header is not trusted with the memory: a file that claims billions of vertices ends
  // with an error below instead of an allocation that fails.
  mesh.Points.reserve(static_cast<size_t>(std::min<long long>(nv, 1 << 20)));
  for (long long i = 0; i < nv; ++i)
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    std::istringstream row(line);
    Vec3 p;
    if (!(row >> p[0] >> p[1] >> p[2]) || !p.allFinite())
    {
      fail("vertex " + std::to_string(i) + " is not three finite numbers");
    }
    mesh.Points.push_back(p);
  }
  for (long long f = 0; f < nf; ++f)
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    }
    std::istringstream row(line);
    int n = 0;
    if (!(row >> n) || n < 3)
    {
      fail("face " + std::to_string(f) + " does not start with a corner count of 3 or more");
    }
    if (n > nv)
    {
      fail("face " + std::to_string(f) + " claims " + std::to_string(n) + " corners, more than the " +
        std::to_string(nv) + " vertices");
    }
    std::vector<int> corners(static_cast<size_t>(n));
    for (int& c : corners)
    {
      if (!(row >> c) || c < 0 || c >= nv)
      {
        fail("face " + std::to_string(f) + " has a vertex index that is missing or out of range");
      }
    }
    for (int k = 1; k + 1 < n; ++k)
    {
      mesh.Triangles.push_back({ corners[0], corners[k], corners[k + 1] });
    }
  }
  return mesh;
}

void CheckReadableFile(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error == std::errc::too_many_symbolic_link_levels)
    throw InputError(path + ": a loop of symbolic links, not a file");
  if (status.type() == fs::file_type::not_found)
    throw InputError(path + ": no such file");
  if (status.type() == fs::file_type::directory)
    throw InputError(path + ": a folder, not a surface file");
  if (error || status.type() != fs::file_type::regular)
    throw InputError(path + ": not a regular file" + (error ? " (" + error.message() + ")" : std::string()));
}

SurfaceMesh ReadOFF(const std::string& path)
{
  CheckReadableFile(path);
  std::ifstream in(path);
  if (!in)
  {
    throw InputError(path + ": cannot open the file");
  }
  return ReadOFF(in, path);
}

void WriteOFF(const SurfaceMesh& mesh, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    throw InputError(path + ": cannot write the file");
  }
  out.precision(17);
  out << "OFF\n" << mesh.Points.size() << ' ' << mesh.Triangles.size() << " 0\n";
  for (const Vec3& p : mesh.Points)
  {
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  for (const auto& t : mesh.Triangles)
  {
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  out.close();
  if (!out)
    throw InputError(path + ": the write failed (no space, or a file-size limit)");
}

SurfaceMesh WithoutUnusedVertices(const SurfaceMesh& mesh)
{
  std::vector<int> newId(mesh.Points.size(), -1);
  for (const auto& t : mesh.Triangles)
    for (int v : t)
      newId.at(size_t(v)) = 0;
  SurfaceMesh compact;
  for (size_t v = 0; v < mesh.Points.size(); ++v)
    if (newId[v] == 0)
    {
      newId[v] = int(compact.Points.size());
      compact.Points.push_back(mesh.Points[v]);
    }
  compact.Triangles.reserve(mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
    compact.Triangles.push_back({ newId[t[0]], newId[t[1]], newId[t[2]] });
  return compact;
}
}
