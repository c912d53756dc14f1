// One compile of the cgc driver: input `index` of an Options read, compiled, and its outputs
// (-o, -reflect, the -MD depfile) written, messages to a DiagnosticSink. The command line
// (main.cpp) runs it for each input file, `cgc -batch` (batch.cpp) for each input of each job,
// so a batch line does exactly what the same cgc command does.
#pragma once

#include "diagnostic_output.h"
#include "options.h"

#include <string>

namespace cgc_cli {

// Compiles input `index` with its own per-file options (input_files.h). The program text of
// a compile without -o goes to stdout, or is appended to `*program` when that is given (a
// batch prints it in job order). Returns 0 on success, 1 on any error (already reported).
int compileOne(const Options& all, size_t index, DiagnosticSink& sink, std::string* program);

} // namespace cgc_cli
