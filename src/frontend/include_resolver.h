// Finding the file an #include names.
//
// Design note (why): the preprocessor must tell a user *why* an include failed, because
// "cannot open" for a directory, a device or a 4 GB file hides the mistake (and reading
// such a thing whole used to be silently empty or exhaust memory). So every candidate
// path is loaded through SourceManager::loadFile with its failure reason, and a candidate
// that exists but cannot be used stops the search with that reason rather than falling
// through to the next folder. Two conveniences for code written elsewhere, both only when
// files come from the disk (a custom loader has no folders to list):
// - Windows file systems ignore case, so shaders say `#include "Common.CGH"` for
//   common.cgh. When no folder has the exact name, each path component is matched
//   ignoring case (a unique match only); the preprocessor warns and names the real file.
// - `..` above / is silently / on POSIX, so "../../../../etc/passwd" from a shallow folder
//   reads a system file; a candidate that climbs above the root is refused with a hint.
#pragma once

#include "cgc/diagnostics.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace cgc {

struct IncludeSearch {
    enum class Outcome { Found, NotFound, NotRegular, TooLarge, ReadError, EscapesRoot };
    Outcome outcome = Outcome::NotFound;
    uint32_t file = 0;  // Found: the SourceManager id
    std::string path;   // the path found, or the one that failed
    std::string reason; // a failure's reason ("is a directory", strerror text)
    std::string hint;   // EscapesRoot: how deep the includer's folder is
    bool foundIgnoringCase = false;
};

class IncludeResolver {
public:
    IncludeResolver(SourceManager& sm, const std::vector<std::string>& includeDirs)
        : sm_(sm), includeDirs_(includeDirs) {}

    // `includer`: path of the file holding the #include (its folder is searched first for
    // a quoted name).
    IncludeSearch find(const std::string& name, bool angled, const std::string& includer);
    // Every file an #include read, once each, in the order first read (a make depfile's
    // dependencies, -MD).
    const std::vector<std::string>& loadedFiles() const { return loadedOrder_; }

private:
    // Loads `path` (cached); false with `out` set to the failure otherwise.
    bool load(const std::string& path, IncludeSearch& out);

    SourceManager& sm_;
    const std::vector<std::string>& includeDirs_;
    std::unordered_map<std::string, uint32_t> loaded_;
    std::vector<std::string> loadedOrder_;
};

// The diagnostic for a search that failed, or that found a file only by ignoring case
// (C0118, a warning): code and message for the #include naming `name`; a file over the size
// limit stops preprocessing (C0116).
struct IncludeProblem {
    const char* code;
    std::string message;
    bool stopsPreprocessing = false;
};
IncludeProblem describeIncludeProblem(const IncludeSearch& search, const std::string& name);

// Folder part of a path ("" if none), and a name joined to a folder.
std::string includeDirOf(const std::string& path);
std::string joinIncludePath(const std::string& dir, const std::string& name);

} // namespace cgc
