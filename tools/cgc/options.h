// cgc's command-line options: argv -> Options, shared by the normal command line (main.cpp)
// and every job of `cgc -batch` (batch.cpp), so a batch line means exactly what the same
// words mean on the command line. Parsing performs no I/O. See main.cpp's design note for
// the matching rules.
#pragma once

#include "cgc/compiler.h"
#include "input_files.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cgc_cli {

enum class Action { Compile, ShortHelp, LongHelp, Version, ListProfiles };

struct Options {
    cgc::CompileOptions compile;
    std::vector<std::string> inputs; // exactly one is required to compile
    std::string outputFile;          // empty or "-": stdout
    std::string listingFile;         // empty: stderr
    std::string reflectFile;         // -reflect: the JSON reflection (docs/reflection.md)
    bool comments = true;            // the reflection header; -nocomments / -po nocomments
    std::string commandLine;         // the options, for the header's "command line args"
    bool emitIr = false;             // -ir: print CompileResult::ir instead of the code
    bool quiet = false;              // -quiet: we print no banner anyway
    Action action = Action::Compile;
    std::vector<std::string> warnings; // driver warnings, reported on the listing
    bool versionFirst = false;         // -v with input files: the version, then compile
    bool depfile = false;              // -MD (or -MF): write a make depfile
    std::string depfilePath;           // -MF; empty: the -o file's name with .d
    std::string depTarget;             // -MT; empty: the -o file
    // Several input files: the values of the per-file options (tools/cgc/input_files.h).
    cgc_cli::PerFileOption entries{"-entry", true, {}};
    cgc_cli::PerFileOption profiles{"-profile", true, {}};
    cgc_cli::PerFileOption outputs{"-o", false, {}};
    cgc_cli::PerFileOption reflects{"-reflect", false, {}};
    cgc_cli::PerFileOption depfiles{"-MF", false, {}};
    cgc_cli::PerFileOption depTargets{"-MT", false, {}};
};

// Documented cgc options we accept but do not implement.
// clang-format off
inline constexpr std::array kIgnoredFlags = {
    "-fastmath", "-nofastmath", "-fastprecision", "-nofastprecision", "-bestprecision",
    "-d3d", "-oglsl", "-ogles", "-glslWarning", "-nostdlib",
    "-no_uniform_blocks", "-longprogs", "-debug", "-debuglast", "-deprecated", "-posinv",
    "-bindless", "-C", "-MG", "-M", "-MM", "-MMD", "-MP",
};
inline constexpr std::array kIgnoredWithArgument = {
    "-unroll", "-inline", "-ifcvt", "-looplimit", "-MaxInstInBasicBlock", "-maxunrollcount",
    "-type", "-typefile", "-dumpinputbind", "-MQ",
};
// clang-format on
// Joined forms: -debugdefault=VALUE.
inline constexpr std::array kIgnoredPrefixes = {"-debugdefault="};

template <typename Table> bool contains(const Table& table, std::string_view s) {
    return std::find(table.begin(), table.end(), s) != table.end();
}

struct UsageError {
    const char* code; // C0004 (command line), C0001 (profile)
    std::string message;
};

// Parses argv into `o`. Returns a usage error or nullopt. Help / version / profile
// listing set `o.action`.
std::optional<UsageError> parseArgs(int argc, char** argv, Options& o);

} // namespace cgc_cli
