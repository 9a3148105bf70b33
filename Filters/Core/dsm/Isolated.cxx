// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Isolated.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>

extern char** environ;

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
    throw InputError("isolated computation: truncated data");
  if (size == 0) // an empty payload: data may be null, which memcpy must not get
    return;
  std::memcpy(data, Bytes.data() + Offset, size);
  Offset += size;
}

namespace
{
// All `size` bytes through `step(offset, left)` (a send or a read), again after a signal; false
// at an error or the end of the stream.
template <class Step>
bool Whole(size_t size, Step step)
{
  size_t done = 0;
  while (done < size)
  {
    const ssize_t n = step(done, size - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    done += size_t(n);
  }
  return true;
}

// Sockets rather than pipes: send() with MSG_NOSIGNAL, so a child that died early is an error
// here and never a SIGPIPE that ends the whole process (ParaView).
bool SendAll(int fd, const char* data, size_t size)
{
  return Whole(size, [&](size_t at, size_t left) { return send(fd, data + at, left, MSG_NOSIGNAL); });
}

bool ReadAll(int fd, char* data, size_t size)
{
  return Whole(size, [&](size_t at, size_t left) { return read(fd, data + at, left); });
}

// An unnamed temporary file for the child's standard error: what a crashing TetGen prints (its
// assertion) goes into the error message, not onto the terminal of a run whose retry succeeds.
int CaptureFile()
{
  int fd = open(P_tmpdir, O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0)
    return fd;
  char name[] = P_tmpdir "/dsm-child-XXXXXX";
  fd = mkostemp(name, O_CLOEXEC);
  if (fd >= 0)
    unlink(name);
  return fd;
}

// The last line the child wrote to its standard error (at most 300 characters), or "".
std::string LastLine(int fd)
{
  if (fd < 0)
    return {};
  const off_t size = lseek(fd, 0, SEEK_END);
  const off_t from = std::max<off_t>(0, size - 4096);
  std::string text(size_t(size - from), '\0');
  if (size <= 0 || pread(fd, text.data(), text.size(), from) != ssize_t(text.size()))
    return {};
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  text = text.substr(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
  return text.size() > 300 ? text.substr(0, 300) + "..." : text;
}

// The child's end of a socket pair as its standard input and output; `errorFd` (if any) as its
// standard error.
pid_t Spawn(const std::string& program, int childEnd, int errorFd, const std::string& what)
{
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, childEnd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, childEnd, STDOUT_FILENO);
  if (errorFd >= 0)
    posix_spawn_file_actions_adddup2(&actions, errorFd, STDERR_FILENO);
  std::string name = program;
  char* argv[] = { name.data(), nullptr };
  pid_t child = -1;
  const int error = posix_spawn(&child, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
    throw InputError(what + ": cannot start " + program + " (" + std::strerror(error) + ")");
  return child;
}

int Reap(pid_t child)
{
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  return status;
}
}

std::vector<char> RunProgram(const std::string& program, const std::vector<char>& request, const std::string& what,
  double timeLimitSeconds, const std::function<void()>& whileWaiting)
{
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw InputError(what + ": cannot create a socket pair (" + std::strerror(errno) + ")");
  pid_t child = -1;
  const int errorFd = CaptureFile(); // without one (no temporary folder) the child's stderr is ours
  try
  {
    child = Spawn(program, ends[1], errorFd, what);
  }
  catch (...)
  {
    close(ends[0]);
    close(ends[1]);
    if (errorFd >= 0)
      close(errorFd);
    throw;
  }
  close(ends[1]);
  const int fd = ends[0];
  const size_t length = request.size();
  bool sent = SendAll(fd, reinterpret_cast<const char*>(&length), sizeof length) && SendAll(fd, request.data(), length);
  // The result, up to the time limit. The socket stays open meanwhile: the child's lifeline.
  std::vector<char> bytes;
  const auto start = std::chrono::steady_clock::now();
  bool timedOut = false;
  std::exception_ptr stopped; // what `whileWaiting` threw
  while (sent)
  {
    int wait = -1;
    if (timeLimitSeconds > 0)
    {
      const double left = timeLimitSeconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0)
      {
        timedOut = true;
        break;
      }
      wait = int(std::ceil(left * 1000));
    }
    if (whileWaiting)
    {
      try
      {
        whileWaiting();
      }
      catch (...)
      {
        stopped = std::current_exception();
        break;
      }
      wait = wait < 0 ? 100 : std::min(wait, 100);
    }
    pollfd p{ fd, POLLIN, 0 };
    const int ready = poll(&p, 1, wait);
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready == 0)
      continue; // the time left is checked above
    char buffer[1 << 16];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  if (timedOut || stopped)
    kill(child, SIGKILL);
  close(fd);
  const int status = Reap(child);
  const std::string said = LastLine(errorFd);
  if (errorFd >= 0)
    close(errorFd);
  if (stopped)
    std::rethrow_exception(stopped);
  const std::string saying = said.empty() ? "" : ": " + said;
  if (timedOut)
  {
    std::ostringstream s;
    s << what << " took longer than its time limit of " << timeLimitSeconds << " s and was stopped";
    throw ProcessTimedOut(s.str());
  }
  if (WIFSIGNALED(status))
    throw ProcessCrashed(what + " crashed (signal " + std::to_string(WTERMSIG(status)) + ")" + saying);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty())
    throw InputError(what + " failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")" + saying);
  if (bytes[0] == 1)
    throw InputError(std::string(bytes.begin() + 1, bytes.end()));
  return std::vector<char>(bytes.begin() + 1, bytes.end());
}

int ChildMain(const std::function<std::vector<char>(const std::vector<char>&)>& work)
{
  size_t length = 0;
  if (!ReadAll(STDIN_FILENO, reinterpret_cast<char*>(&length), sizeof length))
    return 2;
  std::vector<char> request(length);
  if (!ReadAll(STDIN_FILENO, request.data(), length))
    return 2;
  // The parent sends nothing more and keeps the socket open until it has the result: a read
  // that returns means it is gone (killed, or it gave up), and so is the point of going on.
  std::thread([] {
    char byte;
    while (read(STDIN_FILENO, &byte, 1) < 0 && errno == EINTR)
    {
    }
    _exit(9);
  }).detach();
  // Byte 0: 0 = the result follows, 1 = an error message follows.
  char status = 0;
  std::vector<char> result;
  try
  {
    result = work(request);
  }
  catch (const std::exception& e)
  {
    status = 1;
    result.assign(e.what(), e.what() + std::strlen(e.what()));
  }
  if (!SendAll(STDOUT_FILENO, &status, 1) || !SendAll(STDOUT_FILENO, result.data(), result.size()))
    _exit(3);
  _exit(0);
}
}
