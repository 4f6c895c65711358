// Files written whole, then renamed into place (see pending_file.hpp).
#include "io/pending_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace packsim {

std::string temporary_path_for(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

PendingFile::PendingFile(std::string path, const char* bytes, std::size_t size)
    : path_(std::move(path)), tmp_(temporary_path_for(path_)) {
  const auto fail = [this](const char* what, int err) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot " + what + " " + tmp_ + ": " + std::strerror(err) +
                             " (" + path_ + " is left as it was)");
  };
  // A new file of our own: a regular one of this name is a leftover of ours (this PID); a
  // FIFO, device or link there is not ours to open (a FIFO would block the open).
  struct stat st {};
  if (::lstat(tmp_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::unlink(tmp_.c_str());
  const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    throw std::runtime_error(path_ + ": cannot create " + tmp_ + ": " + std::strerror(err) + " (" + path_ +
                             " is left as it was)");
  }
  std::size_t done = 0;
  while (done < size) {
    const ssize_t w = ::write(fd, bytes + done, size - done);
    if (w < 0 && errno == EINTR) continue;  // a SIGTERM's handler ran: the write goes on
    if (w <= 0) {
      const int err = w < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("write", err);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("write", err);
  }
  if (::close(fd) != 0) fail("write", errno);
}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(tmp_.c_str());
}

void PendingFile::commit() {
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    throw std::runtime_error(path_ + ": cannot rename " + tmp_ + " to it: " + std::strerror(err));
  }
  committed_ = true;
  sync_path(directory_of(path_));  // the rename itself on disk
}

}  // namespace packsim
