#include "kicker/env/world/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kicker {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

void write_file_atomic(const std::filesystem::path& file, std::string_view text) {
  // a temporary name of this process beside the target: same file system,
  // so the rename is atomic; another process saving at once cannot clash
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(file, "cannot create " + tmp.string());
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(file, "write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // the data reaches the disk before the name points at it
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    fail(file, "cannot flush " + tmp.string());
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    ::unlink(tmp.c_str());
    fail(file, "cannot replace");
  }
  // and the rename itself is made durable
  std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace kicker
