#include "harness/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace safegym::harness {
namespace {

// write() may write less than asked (signals, pipes); loop until everything is out.
bool write_all(int fd, const std::string& content) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t result = ::write(fd, content.data() + written, content.size() - written);
    if (result < 0 && errno == EINTR) continue;
    if (result <= 0) return false;
    written += static_cast<std::size_t>(result);
  }
  return true;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& reason) {
    ::unlink(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + reason);
  };

  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(std::strerror(errno));
  // fsync before the rename: otherwise a power loss can leave the new name pointing at an empty file.
  const bool written = write_all(fd, content) && ::fsync(fd) == 0;
  const int saved_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) fail(std::strerror(written ? errno : saved_errno));

  if (::rename(temporary.c_str(), path.c_str()) != 0) fail(std::strerror(errno));
  // Make the rename itself durable. A folder that cannot be synced is reported: `path` holds the whole new
  // content, but a power loss could still bring back the old.
  std::string directory = std::filesystem::path(path).parent_path().string();
  if (directory.empty()) directory = ".";
  const int directory_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd < 0) return;  // some file systems do not open folders; nothing more can be done there
  const bool synced = ::fsync(directory_fd) == 0;
  const int sync_errno = errno;
  ::close(directory_fd);
  if (!synced) {
    throw std::runtime_error("cannot write '" + path + "': the new file is in place but its folder '" + directory +
                             "' could not be synced: " + std::strerror(sync_errno));
  }
}

}  // namespace safegym::harness
