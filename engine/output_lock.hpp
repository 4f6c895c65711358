// One writer per output: an exclusive lock on OUT.h5.lock for the whole run, and the clean-up
// of what a dead writer left behind.
//
// The lock is flock(2) on OUT.h5.lock, which holds the writer's PID as text; the kernel drops
// it when the process ends in any way (kill -9 included), so a lock file left behind does not
// block the next run. The file is removed when the lock is released; acquiring re-checks that
// the locked file is still the one at the path (another writer may have removed it between
// our open and our flock).
#pragma once
#include <string>
#include <vector>

namespace packsim {

class OutputLock {
 public:
  // Takes the lock of `output` or throws SceneError naming the output and the holder's PID.
  explicit OutputLock(const std::string& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return lock_path_; }

 private:
  std::string lock_path_;
  int fd_ = -1;
};

// "OUT.h5" → "OUT.h5.lock".
std::string lock_path_for(const std::string& output);

// With the lock held: removes the temporary files of earlier writers of `output` (which are
// dead, as they no longer hold the lock): NAME.tmp-<pid> of OUT.h5, OUT.h5.ckpt and each
// ParaView file (output.hpp), OUT.h5.ckpt.tmp of older builds, and ParaView files without
// their OUT.h5 (a writer killed between the renames). Returns the paths removed.
std::vector<std::string> remove_leftovers(const std::string& output, const std::string& checkpoint);

}  // namespace packsim
