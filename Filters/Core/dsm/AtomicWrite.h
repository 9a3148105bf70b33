// SPDX-License-Identifier: AGPL-3.0-or-later
// Writing a file so that a failed write never leaves a broken one where a good one was.
#pragma once

#include <functional>
#include <string>

namespace dsm
{
// Calls `write` with a temporary name in the target's folder and renames that file onto `path`
// only when `write` returned and left a non-empty file: a failed or cut-off write (no space, no
// permission, a file-size limit) leaves an earlier file as it was. A target that exists and is
// not a regular file (a device, a pipe) is written directly. `write` throws (or returns false)
// on failure; InputError then names the path and why.
void WriteAtomically(const std::string& path, const std::function<bool(const std::string&)>& write);
}
