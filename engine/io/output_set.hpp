// The set of files one run writes, and the rules that keep a run to its own files.
//
// A run writing OUT.h5 writes, in OUT.h5's folder, the files of its output stem OUT (OUT.h5
// without ".h5"; the name itself if it has no ".h5"): the packing OUT.h5, its checkpoint
// OUT.h5.ckpt, the lock OUT.lock and the ParaView files OUT.vtp, OUT.pvd, OUT_box.vtp and
// OUT_NNNN.vtp (one per snapshot). Before it simulates, it refuses (SceneError, exit 2):
// - a name of its set that exists and is not a regular file (a device, a FIFO, a folder, a
//   symbolic link): rename(2) would replace it by a file;
// - a twin: -o OUT when OUT.h5 is a packing, or -o OUT.h5 when OUT is one; both would write
//   OUT.vtp, OUT.pvd and OUT_box.vtp;
// - a name that belongs to another output in the folder: one whose stem has an output there
//   (STEM.h5 or STEM.pvd exists, or a live packsim holds STEM.lock) and for which the name is
//   its packing, checkpoint, lock, .pvd, final .vtp or box, or a snapshot its .pvd lists (or
//   may list, while it runs). E.g. -o a_box.h5 beside a.h5 (a_box.vtp is a.h5's box).
// The lock (output_lock.hpp) is one per stem, so -o a and -o a.h5 exclude each other.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace packsim {

// Every path of the set of `output` with `snapshot_count` snapshot names.
std::vector<std::string> output_file_names(const std::string& output, std::size_t snapshot_count);

// The checks above. Throws SceneError naming the file and the reason.
void check_output_files(const std::string& output, std::size_t snapshot_count);

// What the output files can hold: each snapshot adds two datasets to the packing and to the
// checkpoint, whose integrity header (file_integrity.hpp) has room for so many; the
// snapshots' names have four digits. Throws SceneError naming output.snapshot_times_s and
// the most it may hold, before anything runs (packsim check and run).
void check_output_capacity(std::size_t snapshot_count);
// The most snapshots check_output_capacity passes.
std::size_t max_snapshots();

// The file names (no folder) that a .pvd lists as file="...", read up to 16 MiB from a
// regular file; empty if it is absent or not one. Names with a '/' are left out.
std::vector<std::string> pvd_listing(const std::string& pvd_path);

// After a run's files are in place: removes the snapshot files that the output's earlier .pvd
// listed (`earlier`, read before the run) and this run did not write (`written`, paths): an
// earlier run with more snapshots. Only regular files named as this output's snapshots.
// Returns the paths removed.
std::vector<std::string> remove_stale_snapshots(const std::string& output, const std::vector<std::string>& earlier,
                                                const std::vector<std::string>& written);

}  // namespace packsim
