#include "harness/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace safegym::harness {
namespace {

namespace fs = std::filesystem;

std::string lock_path(const std::string& record_path) {
  const fs::path record(record_path);
  return (record.parent_path() / ("." + record.filename().string() + ".lock")).string();
}

int open_lock_file(const std::string& record_path) {
  const std::string path = lock_path(record_path);
  std::error_code ignored;  // a folder that cannot be made shows in the open below
  fs::create_directories(fs::path(path).parent_path(), ignored);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create the run lock '" + path + "': " + std::strerror(errno));
  return fd;
}

}  // namespace

RunLock::RunLock(const std::string& record_path) : fd_(open_lock_file(record_path)) {
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    ::close(fd_);
    throw std::runtime_error("cannot lock '" + lock_path(record_path) + "': " + std::strerror(error));
  }
}

RunLock::~RunLock() { ::close(fd_); }  // closing the descriptor releases the flock

bool run_locked_elsewhere(const std::string& record_path) {
  const int fd = ::open(lock_path(record_path).c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;  // no lock file: nobody has run it
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace safegym::harness
