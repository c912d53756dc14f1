// Whether cgrender can write an image to a path, asked before anything is rendered.
//
// Design note: writeImage() finds an unknown extension or a missing folder only after the
// scene has been compiled and rendered, which for a large scene or a slow device is a long
// wait for a typo (`-o out.jpg`). This check asks the same questions up front, from the path
// alone: an extension writeImage knows (and this build's image library can write: PNG needs
// OpenImageIO), a folder that exists and may be written, and not a folder itself. It creates
// nothing, so a check that passes can still meet a full disk; writeImage reports that.
#pragma once

#include <optional>
#include <string>

namespace cgrender {

// Why `path` cannot take an image ("cannot write out.jpg: unknown image extension ..."), or
// nullopt when it looks writable.
std::optional<std::string> imageOutputProblem(const std::string& path);

} // namespace cgrender
