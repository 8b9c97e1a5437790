#pragma once
// Files that must never be half-written or silently lost (issue 16: full disks): fsync(2) before
// a rename publishes a file, and the whole write-check-sync-rename sequence for a file held in
// memory. Here in flight_common, not in the service library, because DDS-free writers (history.csv
// in flight_log, the MCAP writer, the fluid's flow checkpoints and VTU snapshots) need them too.
#include <string>
#include <string_view>

namespace flight {

// fsync(2) of a file written by other means (a stream), so that its data is on the disk before a
// rename publishes it. Throws std::runtime_error naming the file and the system's reason.
void sync_file(const std::string& path);

// Writes bytes to path through path.tmp, which is written, checked, fsynced and closed before it
// is renamed into place, so a reader never sees half a file and a full disk never replaces a
// good file with an empty one. Throws std::runtime_error naming the file and the system's reason
// ("No space left on device") when it cannot be written, and leaves no temporary file behind.
void write_file_atomically(const std::string& path, std::string_view bytes);

// Throws std::runtime_error("cannot WHAT PATH: REASON") with the system's reason for the errno
// value `error` (a stream that failed leaves write(2)'s errno behind: pass errno right after).
[[noreturn]] void throw_file_error(const std::string& what, const std::string& path, int error);

}  // namespace flight
