// cgc -MD / -MF / -MT: a make dependency file, as gcc writes one.
//
// Design note: build systems (make, ninja's `deps = gcc`) rebuild a shader when any file it
// #included changes only if the compiler tells them which files those were; the library
// already knows (CompileResult::includedFiles, in the order the include search found them),
// so the driver only has to write them in make's syntax. The rule names the output file as
// its target, as gcc does for an object file, and lists the input first.
#pragma once

#include <string>
#include <vector>

namespace cgc_cli {

// `target: input include1 include2 ...` with make's escapes (a space is `\ `, `$` is `$$`,
// `#` is `\#`), continued over lines with ` \`, ending in a newline.
std::string formatDepfile(const std::string& target, const std::vector<std::string>& deps);

// Where -MD writes without -MF: the output file with its extension replaced by `.d`
// (`out/shader.vert` -> `out/shader.d`; no extension: `.d` appended).
std::string defaultDepfilePath(const std::string& outputFile);

} // namespace cgc_cli
