// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/AtomicWrite.h"

#include "dsm/Types.h"

#include <unistd.h>

#include <filesystem>

namespace dsm
{
void WriteAtomically(const std::string& path, const std::function<bool(const std::string&)>& write)
{
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, error))
    throw InputError("cannot write " + path + ": the folder " + folder.string() + " does not exist");
  const bool direct = fs::exists(target, error) && !fs::is_regular_file(target, error);
  const std::string name =
    direct ? path : (folder / ("." + target.filename().string() + ".part-" + std::to_string(getpid()))).string();
  bool written = false;
  std::string why = "the writer failed: no space, no permission, or a cut-off write";
  try
  {
    written = write(name);
  }
  catch (const std::exception& e)
  {
    why = e.what();
  }
  if (written && !direct)
    written = fs::is_regular_file(name, error) && fs::file_size(name, error) > 0 && !error;
  if (!written)
  {
    if (!direct)
      fs::remove(name, error);
    throw InputError("cannot write " + path + " (" + why + ")");
  }
  if (!direct)
  {
    fs::rename(name, target, error);
    if (error)
    {
      const std::string message = error.message();
      fs::remove(name, error);
      throw InputError("cannot write " + path + ": " + message);
    }
  }
}
}
