// The output lock and the clean-up after dead writers (see output_lock.hpp).
#include "io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/output.hpp"
#include "io/output_set.hpp"
#include "io/pending_file.hpp"
#include "scene/scene.hpp"

namespace packsim {

std::string lock_path_for(const std::string& output) { return output_stem(output) + ".lock"; }

namespace {

// A lock file holds nothing or a PID line: anything else (another program's file of that
// name) is not ours to take, truncate or remove.
bool looks_like_a_lock(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > 32) return false;
  char text[33] = {0};
  const ssize_t got = ::pread(fd, text, 32, 0);
  if (got < 0) return false;
  for (ssize_t k = 0; k < got; ++k)
    if (!((text[k] >= '0' && text[k] <= '9') || text[k] == '\n')) return false;
  return true;
}

}  // namespace

OutputLock::OutputLock(const std::string& output) : lock_path_(lock_path_for(output)) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Not through a symbolic link, never blocking on a FIFO.
    fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw SceneError("-o " + output + ": cannot create the lock file " + lock_path_ + ": " + std::strerror(errno) +
                       (errno == ELOOP ? " (it is a symbolic link)" : ""));
    if (!looks_like_a_lock(fd_)) {
      ::close(fd_);
      fd_ = -1;
      throw SceneError("-o " + output + ": " + lock_path_ + " exists and is not a packsim lock file (not a regular "
                       "file holding a PID); packsim does not replace it: choose another -o, or remove it");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char pid[32] = {0};
      const ssize_t got = ::pread(fd_, pid, sizeof pid - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK)
        throw SceneError("-o " + output + ": cannot lock " + lock_path_ + ": " + std::strerror(err));
      std::string holder(pid, got > 0 ? static_cast<std::size_t>(got) : 0);
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      throw SceneError("-o " + output + ": another packsim (PID " + (holder.empty() ? "unknown" : holder) +
                       ") is writing this output (it holds " + lock_path_ +
                       "); wait for it to end or stop it, or choose another -o");
    }
    struct stat held {}, now {};
    if (::fstat(fd_, &held) == 0 && ::stat(lock_path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev)
      break;
    ::close(fd_);  // a writer that was releasing removed the file we locked: take the new one
    fd_ = -1;
  }
  if (fd_ < 0) throw SceneError("-o " + output + ": cannot take the lock " + lock_path_);
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    // The lock holds without the PID; a second writer's message then says "unknown".
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // before the release: a waiter then finds its file gone and retries
  ::close(fd_);
}

std::vector<std::string> remove_leftovers(const std::string& output, const std::string& checkpoint) {
  namespace fs = std::filesystem;
  std::vector<std::string> removed;
  const fs::path dir = directory_of(output);
  const std::string h5 = fs::path(output).filename().string(), ckpt = fs::path(checkpoint).filename().string();
  const auto is_run_file = [&](const std::string& name) {
    return name == h5 || name == ckpt || is_paraview_file_of(output, name);
  };
  // NAME.tmp-<digits> of one of the run's files.
  const auto is_temporary = [&](const std::string& name) {
    const std::size_t at = name.rfind(".tmp-");
    if (at == std::string::npos || at + 5 == name.size()) return false;
    return name.find_first_not_of("0123456789", at + 5) == std::string::npos && is_run_file(name.substr(0, at));
  };
  // Without OUT.h5, its ParaView files: the fixed names and the snapshots its .pvd lists
  // (another file named like a snapshot is not known to be ours).
  const bool complete = fs::exists(fs::symlink_status(output));
  std::vector<std::string> orphans;
  if (!complete) {
    orphans = pvd_listing(pvd_path_for(output));
    for (const std::string& path : {vtp_path_for(output), pvd_path_for(output), box_vtp_path_for(output)})
      orphans.push_back(fs::path(path).filename().string());
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool orphan = is_paraview_file_of(output, name) &&
                        std::find(orphans.begin(), orphans.end(), name) != orphans.end();
    const bool stale = name == ckpt + ".tmp" || is_temporary(name) || orphan;
    if (stale && entry.is_regular_file(ec) && !entry.is_symlink(ec) && fs::remove(entry.path(), ec))
      removed.push_back(entry.path().string());
  }
  return removed;
}

}  // namespace packsim
