// Writing an output file (-o) the way compilers do.
//
// Design note (why): an output path names whatever the user's system has there, and
// replacing it blindly is dangerous. Run as root, "rename a temporary over the path"
// turned -o /dev/null into a regular file and broke the machine. So:
// - a path that is (or leads to) something other than a regular file -- a device, a FIFO,
//   /dev/stdout -- is written through: opened and written, never replaced;
// - a symbolic link stays a link: its final target is what gets written;
// - a regular file (or a new one) gets a temporary beside it and an atomic rename, so a
//   failed write leaves the old file whole and no temporary behind; the old file's mode
//   is kept. An existing file is exchanged with the temporary (renameat2 RENAME_EXCHANGE)
//   and then unlinked, which readers see as a rename, but which ext4 does not answer by
//   writing the new file out at once as it does a rename over a file. No fsync: compilers leave
//   durability to the file system (a crash right after a build loses the build anyway), and fsync
//   makes every -o cost a disk flush.
// - a regular file that already holds exactly the bytes (a rebuild that reproduces its
//   output) only gets its times set to now: same content, and new to make, without a
//   temporary and a rename (the bytes-in-memory overload only).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace cgc {

// Writes the file at `path` (a temporary, or the target itself); returns why it failed
// (strerror text) or nullopt.
using OutputWriter = std::function<std::optional<std::string>(const std::string& path)>;

// Writes `path` through `write` following the rules above. `tempSuffix` ends the
// temporary's name (".png": for writers that pick a format by extension). Returns a
// message naming the path on failure; the target is then untouched (regular files).
std::optional<std::string> writeOutputFile(const std::string& path, const OutputWriter& write,
                                           const std::string& tempSuffix = "");

// The same for bytes in memory.
std::optional<std::string> writeOutputFile(const std::string& path, std::string_view data);

} // namespace cgc
