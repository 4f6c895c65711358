// A file written whole under a unique temporary name, put in place only by commit().
//
// The bytes go to PATH.tmp-<pid> (fsync'ed); commit() renames that over PATH and fsyncs the
// directory. Until then PATH is untouched, whatever fails (a full disk, a file-size limit, a
// signal): the temporary file is removed and the error names PATH and the system's reason.
// Several files that belong together (a packing and its .vtp) are all written first and
// committed together, so a failure in any of them leaves every earlier file as it was.
#pragma once
#include <string>
#include <vector>

namespace packsim {

class PendingFile {
 public:
  // Writes `bytes` to the temporary file. Throws std::runtime_error naming `path`.
  PendingFile(std::string path, const char* bytes, std::size_t size);
  PendingFile(std::string path, const std::vector<char>& bytes) : PendingFile(std::move(path), bytes.data(), bytes.size()) {}
  PendingFile(std::string path, const std::string& bytes) : PendingFile(std::move(path), bytes.data(), bytes.size()) {}
  ~PendingFile();  // removes the temporary file unless committed
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  // Renames the temporary file over the path. Throws std::runtime_error naming it.
  void commit();

  const std::string& temporary_path() const { return tmp_; }

 private:
  std::string path_, tmp_;
  bool committed_ = false;
};

// "PATH.tmp-<pid>" for this process.
std::string temporary_path_for(const std::string& path);

// fsync of a path (a file or a directory); errors are ignored (a directory may refuse it).
void sync_path(const std::string& path);

std::string directory_of(const std::string& path);

}  // namespace packsim
