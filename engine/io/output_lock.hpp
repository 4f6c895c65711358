// One writer per output: an exclusive lock on OUT.lock for the whole run, and the clean-up
// of what a dead writer left behind.
//
// The lock is one per output stem (output_set.hpp): -o OUT.h5 and -o OUT both take OUT.lock,
// as they would write the same ParaView files. It is flock(2) on OUT.lock, which holds the writer's PID as text; the kernel drops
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

// "OUT.h5" → "OUT.lock" (and "OUT" → "OUT.lock").
std::string lock_path_for(const std::string& output);

// With the lock held: removes the temporary files of earlier writers of `output` (which are
// dead, as they no longer hold the lock): NAME.tmp-<pid> of OUT.h5, OUT.h5.ckpt and each
// ParaView file (output.hpp), OUT.h5.ckpt.tmp of older builds, and the ParaView files of an
// OUT.h5 that is not there (a writer killed between the renames): OUT.vtp, OUT.pvd,
// OUT_box.vtp and the snapshots OUT.pvd lists. Returns the paths removed.
std::vector<std::string> remove_leftovers(const std::string& output, const std::string& checkpoint);

}  // namespace packsim
