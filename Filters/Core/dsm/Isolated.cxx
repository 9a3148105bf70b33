// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Isolated.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dsm
{
void ByteWriter::Append(const void* data, size_t size)
{
  const char* p = static_cast<const char*>(data);
  Bytes.insert(Bytes.end(), p, p + size);
}

void ByteReader::Read(void* data, size_t size)
{
  if (Offset + size > Bytes.size())
    throw InputError("isolated computation: truncated result");
  if (size == 0) // an empty payload: data may be null, which memcpy must not get
    return;
  std::memcpy(data, Bytes.data() + Offset, size);
  Offset += size;
}

namespace
{
void WriteAll(int fd, const char* data, size_t size)
{
  while (size > 0)
  {
    const ssize_t n = write(fd, data, size);
    if (n <= 0 && errno != EINTR)
      _exit(3);
    if (n > 0)
    {
      data += n;
      size -= size_t(n);
    }
  }
}
}

std::vector<char> RunIsolated(const std::string& what, const std::function<std::vector<char>()>& work)
{
  int fds[2];
  if (pipe(fds) != 0)
    throw InputError(what + ": cannot create a pipe (" + std::strerror(errno) + ")");
  const pid_t child = fork();
  if (child < 0)
  {
    close(fds[0]);
    close(fds[1]);
    throw InputError(what + ": cannot fork (" + std::strerror(errno) + ")");
  }
  if (child == 0)
  {
    close(fds[0]);
    // Byte 0: 0 = result follows, 1 = an error message follows.
    char status = 0;
    std::vector<char> result;
    try
    {
      result = work();
    }
    catch (const std::exception& e)
    {
      status = 1;
      result.assign(e.what(), e.what() + std::strlen(e.what()));
    }
    WriteAll(fds[1], &status, 1);
    WriteAll(fds[1], result.data(), result.size());
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::vector<char> bytes;
  char buffer[1 << 16];
  while (true)
  {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0)
      bytes.insert(bytes.end(), buffer, buffer + n);
    else if (n == 0 || errno != EINTR)
      break;
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status))
    throw ProcessCrashed(what + " crashed (signal " + std::to_string(WTERMSIG(status)) + ")");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty())
    throw InputError(what + " failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
  if (bytes[0] == 1)
    throw InputError(std::string(bytes.begin() + 1, bytes.end()));
  return std::vector<char>(bytes.begin() + 1, bytes.end());
}
}
