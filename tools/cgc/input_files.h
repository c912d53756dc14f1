// cgc [options] file ...: several input files, each compiled in turn.
//
// Design note: NVIDIA's synopsis is `cgc [options] file ...` (cg-docs reference/cgc.txt) and
// says no more; the driver compiles the files one after the other with the same options,
// as a compiler driver does, and goes on after a file that fails (the exit status is 1 if
// any did). What differs between a vertex and a fragment file is the entry, the profile and
// where the results go, so those options are per file: -entry and -profile given once apply
// to every file, given once per file they pair with the files in order (the first -entry
// with the first file). -o, -reflect, -MF and -MT name one file each, so with several inputs
// they must be given once per input or not at all (program text then goes to stdout, file
// after file). Any other count is a command-line error (C0004), never a guess.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cgc_cli {

struct PerFileOption {
    const char* name;                // "-entry"
    bool sharedWhenGivenOnce;        // -entry, -profile: once = every file
    std::vector<std::string> values; // in command-line order
};

// The C0004 message when an option's count fits neither rule; nullopt when all fit.
std::optional<std::string> checkPerFileCounts(const std::vector<PerFileOption>& options,
                                              size_t fileCount);

// The value of `option` for file `index`: its own, the shared one, or `fallback`.
std::string valueForFile(const PerFileOption& option, size_t index, size_t fileCount,
                         const std::string& fallback);

} // namespace cgc_cli
