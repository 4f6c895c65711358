// The files of one run's output and the refusals that keep a run to them (see output_set.hpp).
#include "io/output_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/file_integrity.hpp"
#include "io/output.hpp"
#include "io/output_lock.hpp"
#include "io/pending_file.hpp"
#include "scene/scene.hpp"

namespace packsim {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string name_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string in_folder(const std::string& folder, const std::string& name) {
  return folder == "." ? name : (folder == "/" ? "/" + name : folder + "/" + name);
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

// At most `limit` bytes of a regular file (not following a final symbolic link, never
// blocking on a FIFO); empty if it is absent or not a regular file.
std::string read_regular(const std::string& path, std::size_t limit) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {};
  struct stat st {};
  std::string out;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    out.resize(std::min<std::size_t>(limit, static_cast<std::size_t>(st.st_size)));
    std::size_t got = 0;
    while (got < out.size()) {
      const ssize_t r = ::read(fd, &out[got], out.size() - got);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      got += static_cast<std::size_t>(r);
    }
    out.resize(got);
  }
  ::close(fd);
  return out;
}

// A packing or checkpoint packsim sealed (file_integrity.hpp): its first line.
bool is_sealed_by_packsim(const std::string& path) {
  return read_regular(path, 32).rfind("finepack-integrity ", 0) == 0;
}

// A lock file whose PID is a live process (output_lock.hpp).
bool live_lock(const std::string& path) {
  const std::string text = read_regular(path, 64);
  char* end = nullptr;
  const long pid = std::strtol(text.c_str(), &end, 10);
  return pid > 0 && end != text.c_str() && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

struct Role {
  std::string stem;  // in the folder, no path
  std::string what;  // "packing", "box outline", ...
  bool snapshot = false;
};

// Every (stem, role) for which a file of this name is part of that stem's output.
std::vector<Role> roles_of(const std::string& name) {
  std::vector<Role> r;
  if (ends_with(name, ".h5")) r.push_back({name.substr(0, name.size() - 3), "packing"});
  else r.push_back({name, "packing"});  // -o NAME without .h5
  if (ends_with(name, ".ckpt")) r.push_back({output_stem(name.substr(0, name.size() - 5)), "checkpoint"});
  if (ends_with(name, ".lock")) r.push_back({name.substr(0, name.size() - 5), "lock"});
  if (ends_with(name, ".pvd")) r.push_back({name.substr(0, name.size() - 4), "ParaView collection"});
  if (ends_with(name, ".vtp")) {
    const std::string x = name.substr(0, name.size() - 4);
    r.push_back({x, "final state (.vtp)"});
    if (ends_with(x, "_box")) r.push_back({x.substr(0, x.size() - 4), "box outline"});
    const std::size_t u = x.size() >= 5 ? x.size() - 5 : std::string::npos;
    if (u != std::string::npos && x[u] == '_' &&
        std::all_of(x.begin() + static_cast<std::ptrdiff_t>(u) + 1, x.end(), [](char c) { return c >= '0' && c <= '9'; }))
      r.push_back({x.substr(0, u), "snapshot", true});
  }
  return r;
}

}  // namespace

std::vector<std::string> output_file_names(const std::string& output, std::size_t snapshot_count) {
  std::vector<std::string> names{output, checkpoint_path_for(output), lock_path_for(output),
                                 vtp_path_for(output), pvd_path_for(output), box_vtp_path_for(output)};
  // Only NNNN names exist (output_vtp.cpp prints %04zu): beyond 10^4 snapshots are refused.
  for (std::size_t k = 0; k < std::min<std::size_t>(snapshot_count, 10000); ++k)
    names.push_back(snapshot_vtp_path_for(output, k));
  return names;
}

std::size_t max_snapshots() {
  // The checkpoint has the more datasets besides its snapshots (checkpoint.cpp's layout: 12
  // particle, 17 pair, 4 time-series, floor, far force, 2 warm-start, window start: 38; 48
  // leaves room); its longest name is a snapshot's, "/snapshots/NNNN/position" (24).
  constexpr std::size_t kOtherDatasets = 48, kLongestName = 24;
  const std::size_t by_header = (finepack::max_sealed_datasets(kLongestName) - kOtherDatasets) / 2;
  return std::min<std::size_t>(by_header, 10000);  // NNNN
}

void check_output_capacity(std::size_t snapshot_count) {
  if (snapshot_count > max_snapshots())
    throw SceneError("scene: output.snapshot_times_s: " + std::to_string(snapshot_count) +
                     " snapshot times, more than the output can hold (at most " + std::to_string(max_snapshots()) +
                     ": each is two datasets of the packing and of the checkpoint, whose integrity header has "
                     "a line for each); take fewer");
}

std::vector<std::string> pvd_listing(const std::string& pvd_path) {
  const std::string text = read_regular(pvd_path, std::size_t{16} << 20);
  std::vector<std::string> names;
  const std::string key = "file=\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    at += key.size();
    const std::size_t end = text.find('"', at);
    if (end == std::string::npos) break;
    const std::string name = text.substr(at, end - at);
    if (!name.empty() && name.find('/') == std::string::npos) names.push_back(name);
    at = end;
  }
  return names;
}

void check_output_files(const std::string& output, std::size_t snapshot_count) {
  const std::string folder = directory_of(output);
  const std::string stem = name_of(output_stem(output));
  const std::vector<std::string> names = output_file_names(output, snapshot_count);
  for (const std::string& path : names) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      throw SceneError("-o " + output + ": " + path + " exists and is " + kind_of(st.st_mode) +
                       ", not a regular file; packsim replaces only regular files it wrote (choose another -o)");
  }
  // The twin: OUT and OUT.h5 share the ParaView names.
  const std::string h5 = name_of(output);
  const std::string twin = in_folder(folder, h5 == stem + ".h5" ? stem : stem + ".h5");
  if (is_sealed_by_packsim(twin))
    throw SceneError("-o " + output + ": " + twin + " is another packing with the same ParaView files (" +
                     vtp_path_for(output) + ", " + pvd_path_for(output) + ", " + box_vtp_path_for(output) +
                     "); choose another -o, or remove " + twin);
  // Another output's files. Each stem is looked at once.
  std::vector<std::string> seen{stem};
  std::vector<std::string> listing;
  for (const std::string& path : names) {
    const std::string name = name_of(path);
    for (const Role& role : roles_of(name)) {
      if (role.stem.empty() || std::find(seen.begin(), seen.end(), role.stem) != seen.end()) continue;
      const std::string other = in_folder(folder, role.stem);
      const bool packing = exists(other + ".h5"), collection = exists(other + ".pvd");
      const bool running = live_lock(lock_path_for(other + ".h5"));
      if (!packing && !collection && !running) {
        seen.push_back(role.stem);  // no output: none of its roles can claim a name
        continue;
      }
      if (role.snapshot && !running) {
        listing = pvd_listing(other + ".pvd");
        if (std::find(listing.begin(), listing.end(), name) == listing.end()) continue;
      }
      throw SceneError("-o " + output + ": " + path + ", which this run would write, is the " + role.what +
                       " of another output, " + (packing ? other + ".h5" : collection ? other + ".pvd" : lock_path_for(other + ".h5")) +
                       (running ? " (a packsim is writing it)" : "") +
                       "; a run writes only its own files: choose another -o");
    }
  }
}

std::vector<std::string> remove_stale_snapshots(const std::string& output, const std::vector<std::string>& earlier,
                                                const std::vector<std::string>& written) {
  std::vector<std::string> removed;
  const std::string folder = directory_of(output);
  const std::string own[] = {name_of(vtp_path_for(output)), name_of(pvd_path_for(output)),
                             name_of(box_vtp_path_for(output))};
  for (const std::string& name : earlier) {
    if (!is_paraview_file_of(output, name) || std::find(std::begin(own), std::end(own), name) != std::end(own))
      continue;  // a snapshot name of this output only
    const std::string path = in_folder(folder, name);
    if (std::any_of(written.begin(), written.end(), [&](const std::string& w) { return name_of(w) == name; })) continue;
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::unlink(path.c_str()) == 0) removed.push_back(path);
  }
  return removed;
}

}  // namespace packsim
