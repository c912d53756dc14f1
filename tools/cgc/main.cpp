// cgc: the command-line driver, a drop-in for NVIDIA's discontinued cgc.
//
// Design note
// -----------
// This file is a thin layer over the library API (include/cgc/compiler.h) and owns
// only what is command-line specific:
//   * parseArgs() turns argv into an Options (a CompileOptions plus driver settings)
//     or returns a usage error; it performs no I/O. Options are matched the way cgc
//     does: `-profile glslv` / `-entry main` take the next word, `-DNAME[=V]`,
//     `-UNAME`, `-Idir` may be joined or separate, `-po a,b` is repeatable and split at
//     commas. Every other documented cgc option is accepted with a "not implemented"
//     warning (its argument, if any, is consumed) so existing build scripts keep
//     working; anything else is an error.
//   * run() compiles each input file in turn (tools/cgc/input_files.h says which -entry,
//     -profile and -o each gets); compileOne() reads the file (or stdin for "-") itself and calls
//     compileSource() with the file's name, so that a missing file is reported the
//     way cgc did ("fatal error C9999: Can't open file:NAME"). Includes still resolve
//     relative to that name inside the library. Only regular files of at most 64 MiB
//     are read (C0116, C0117), so /dev/zero or a directory is an error, not a hang.
//   * Every error has a code: C0004 for the command line, C0001 for the profile, C0005
//     for output and listing files, C9999/C0116/C0117 for the input.
//   * Messages (option warnings and the library's diagnosticText) go to the listing
//     file given by -l, else stderr, in -fdiagnostics-format's format (diagnostic_output.h). stdout
//     carries only the program text (or help / version text), so `cgc ... > out.vert` is clean.
//   * -o follows base/output_file.h: a device, FIFO or /dev/stdout is written through, a
//     symbolic link's target is written, and a regular file gets a temporary beside it
//     renamed over it (mode kept), so a failed compile or write leaves an existing output
//     byte-identical and no temporary file behind. -reflect FILE.json is written the same way.
//   * GLSL output starts with NVIDIA cgc's reflection header (`//var ...` comments,
//     docs/reflection.md) unless -nocomments or -po nocomments; SPIR-V gets none.
// Exit status: 0 on success, 1 on any error (usage, I/O, compile).
#include "base/output_file.h"
#include "base/source_file.h"
#include "cgc/compiler.h"
#include "cgc/reflection_output.h"
#include "depfile.h"
#include "diagnostic_output.h"
#include "input_files.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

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
constexpr std::array kIgnoredFlags = {
    "-fastmath", "-nofastmath", "-fastprecision", "-nofastprecision", "-bestprecision",
    "-d3d", "-oglsl", "-ogles", "-glslWarning", "-nostdlib",
    "-no_uniform_blocks", "-longprogs", "-debug", "-debuglast", "-deprecated", "-posinv",
    "-bindless", "-C", "-MG", "-M", "-MM", "-MMD", "-MP",
};
constexpr std::array kIgnoredWithArgument = {
    "-unroll", "-inline", "-ifcvt", "-looplimit", "-MaxInstInBasicBlock", "-maxunrollcount",
    "-type", "-typefile", "-dumpinputbind", "-MQ",
};
// clang-format on
// Joined forms: -debugdefault=VALUE.
constexpr std::array kIgnoredPrefixes = {"-debugdefault="};

template <typename Table> bool contains(const Table& table, std::string_view s) {
    return std::find(table.begin(), table.end(), s) != table.end();
}

std::vector<std::string> splitCommas(std::string_view s) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= s.size()) {
        size_t comma = s.find(',', start);
        if (comma == std::string_view::npos) comma = s.size();
        if (comma > start) parts.emplace_back(s.substr(start, comma - start));
        start = comma + 1;
    }
    return parts;
}

std::string notImplemented(std::string_view opt) {
    return "option \"" + std::string(opt) + "\" is not implemented; ignored";
}

// -DNAME, -DNAME=VALUE, -UNAME (text after the -D / -U).
std::optional<std::string> addMacro(Options& o, std::string_view text, bool undefine) {
    cgc::MacroDefinition m;
    size_t eq = text.find('=');
    m.name = std::string(text.substr(0, eq));
    if (m.name.empty()) return std::string(undefine ? "-U" : "-D") + " requires a macro name";
    if (eq != std::string_view::npos) {
        if (undefine) return "-U" + std::string(text) + ": a macro to undefine takes no value";
        m.value = std::string(text.substr(eq + 1));
    }
    m.undefine = undefine;
    o.compile.macros.push_back(std::move(m));
    return std::nullopt;
}

struct UsageError {
    const char* code; // C0004 (command line), C0001 (profile)
    std::string message;
};

// Parses argv into `o`. Returns a usage error or nullopt. Help / version / profile
// listing set `o.action`.
std::optional<UsageError> parseArgs(int argc, char** argv, Options& o) {
    bool onlyFiles = false;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (onlyFiles || arg == "-" || arg.empty() || arg[0] != '-') {
            o.inputs.emplace_back(arg);
            continue;
        }
        if (arg == "--") {
            onlyFiles = true;
            continue;
        }
        // The value of an option that takes the next word.
        auto next = [&](std::string& out) -> std::optional<std::string> {
            if (i + 1 >= argc) return "option \"" + std::string(arg) + "\" requires an argument";
            out = argv[++i];
            return std::nullopt;
        };
        std::optional<std::string> err;
        std::string value;
        // Per-file options also keep every value given (several input files).
        auto perFile = [&](cgc_cli::PerFileOption& list, std::string& out) {
            auto e = next(out);
            if (!e) list.values.push_back(out);
            return e;
        };
        if (arg == "-profile") {
            err = perFile(o.profiles, o.compile.profile);
        } else if (arg == "-entry") {
            err = perFile(o.entries, o.compile.entry);
        } else if (arg == "-o") {
            err = perFile(o.outputs, o.outputFile);
        } else if (arg == "-l") {
            err = next(o.listingFile);
        } else if (arg == "-reflect") {
            err = perFile(o.reflects, o.reflectFile);
        } else if (arg == "-P") {
            o.compile.lineMarkers = false; // with -E: no #line markers
        } else if (arg == "-MD") {
            o.depfile = true;
        } else if (arg == "-MF") {
            o.depfile = true;
            err = perFile(o.depfiles, o.depfilePath);
        } else if (arg == "-MT") {
            err = perFile(o.depTargets, o.depTarget);
        } else if (arg.starts_with("-fdiagnostics-format=")) {
            auto f = cgc::parseDiagnosticFormat(arg.substr(arg.find('=') + 1));
            if (f)
                o.compile.diagnosticFormat = *f;
            else
                err = "option \"" + std::string(arg) + "\": the format is cgc, gcc or json";
        } else if (arg == "-nocomments") {
            o.comments = false;
        } else if (arg == "-profileopts" || arg == "-po") {
            if (!(err = next(value))) {
                for (auto& p : splitCommas(value)) {
                    if (p == "nocomments")
                        o.comments = false; // the driver's, not the profile's
                    else
                        o.compile.profileOptions.push_back(p);
                }
            }
        } else if (arg == "-D" || arg == "-U" || arg == "-I") {
            if (!(err = next(value))) {
                if (arg == "-I")
                    o.compile.includeDirs.push_back(value);
                else
                    err = addMacro(o, value, arg == "-U");
            }
        } else if (arg.starts_with("-D") || arg.starts_with("-U")) {
            err = addMacro(o, arg.substr(2), arg[1] == 'U');
        } else if (arg.starts_with("-I")) {
            o.compile.includeDirs.emplace_back(arg.substr(2));
        } else if (arg == "-E") {
            o.compile.preprocessOnly = true;
        } else if (arg == "-nocode") {
            o.compile.noCode = true;
        } else if (arg == "-noentry") {
            o.compile.noEntry = true;
        } else if (arg == "-quiet" || arg == "-q") {
            o.quiet = true;
        } else if (arg == "-nowarn") {
            o.compile.noWarnings = true;
        } else if (arg.starts_with("-nowarn=")) {
            for (const std::string& n : splitCommas(arg.substr(8))) {
                if (!cgc::normalizeDiagnosticCode(n)) {
                    err = "option \"" + std::string(arg) + "\": \"" + n +
                          "\" is not a warning number (write -nowarn=7011 or -nowarn=C7011)";
                    break;
                }
                o.compile.suppressedWarnings.push_back(n);
            }
            if (!err && o.compile.suppressedWarnings.empty())
                err = "option \"" + std::string(arg) + "\" names no warning number";
        } else if (arg == "-strict") {
            o.compile.strict = true; // extra warnings, not errors (docs/compatibility.md)
        } else if (arg == "-nostrict") {
            o.compile.strict = false;
        } else if (arg == "-Werror" || arg == "-glslWerror") {
            o.compile.warningsAsErrors = true;
        } else if (arg == "-O" || arg == "-O1" || arg == "-O2" || arg == "-O3") {
            o.compile.optimize = true; // SPIR-V only; GLSL profiles ignore it
        } else if (arg == "-O0") {
            o.compile.optimize = false;
        } else if (arg == "-fx") {
            o.compile.effects = cgc::CompileOptions::EffectSyntax::On;
        } else if (arg == "-nofx") {
            o.compile.effects = cgc::CompileOptions::EffectSyntax::Off;
        } else if (arg == "-ir") {
            o.emitIr = true;
        } else if (arg == "-v") {
            o.versionFirst = true; // cgc.txt: "print version information to listing"; goes on
        } else if (arg == "--version" || arg == "-version") {
            o.action = Action::Version;
        } else if (arg == "-h" || arg == "--help") {
            o.action = Action::ShortHelp;
        } else if (arg == "-help") {
            o.action = Action::LongHelp;
        } else if (arg == "-profiles") {
            o.action = Action::ListProfiles;
        } else if (contains(kIgnoredFlags, arg)) {
            o.warnings.push_back(notImplemented(arg));
        } else if (contains(kIgnoredWithArgument, arg)) {
            if (!(err = next(value))) o.warnings.push_back(notImplemented(arg));
        } else if (std::any_of(kIgnoredPrefixes.begin(), kIgnoredPrefixes.end(),
                               [&](std::string_view p) { return arg.starts_with(p); })) {
            o.warnings.push_back(notImplemented(arg.substr(0, arg.find('=') + 1)));
        } else {
            return UsageError{"C0004", "unknown option \"" + std::string(arg) + "\""};
        }
        if (err) return UsageError{"C0004", *err};
    }
    if (o.action != Action::Compile) return std::nullopt;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (std::find(o.inputs.begin(), o.inputs.end(), arg) != o.inputs.end()) continue;
        o.commandLine += (o.commandLine.empty() ? "" : " ") + std::string(arg);
    }
    if (o.inputs.empty()) {
        if (o.versionFirst) o.action = Action::Version; // `cgc -v` alone: just the version
        if (o.versionFirst) return std::nullopt;
        return UsageError{"C0004", "no input file"};
    }
    if (auto e = cgc_cli::checkPerFileCounts(
            {o.entries, o.profiles, o.outputs, o.reflects, o.depfiles, o.depTargets},
            o.inputs.size()))
        return UsageError{"C0004", *e};
    // The depfile's target is the -o file (or -MT), its name the -o file's with .d (or -MF).
    bool outputNamed =
        !o.outputs.values.empty() && std::none_of(o.outputs.values.begin(), o.outputs.values.end(),
                                                  [](const std::string& f) { return f == "-"; });
    if (o.depfile && !outputNamed && o.depTargets.values.empty())
        return UsageError{"C0004", "option \"-MD\" / \"-MF\" needs -o FILE (the make target) "
                                   "or -MT TARGET"};
    if (o.depfile && !outputNamed && o.depfiles.values.empty())
        return UsageError{"C0004", "option \"-MD\" needs -o FILE or -MF FILE (where to write "
                                   "the dependencies)"};
    auto profiles = cgc::supportedProfiles();
    std::vector<std::string> wanted = o.profiles.values;
    if (wanted.empty()) wanted.push_back(o.compile.profile);
    for (const std::string& profile : wanted)
        if (!contains(profiles, profile)) {
            std::string list;
            for (auto& p : profiles) list += (list.empty() ? "" : ", ") + p;
            return UsageError{"C0001",
                              "unsupported profile \"" + profile + "\" (supported: " + list + ")"};
        }
    return std::nullopt;
}

void printUsage(std::ostream& os, bool longForm) {
    os << "Usage: cgc [options] file ...\n"
          "\n"
          "Compiles a Cg program (file, or - for stdin) to GLSL. Several files are compiled\n"
          "in turn; -entry/-profile once or once per file, -o/-reflect once per file.\n"
          "\n"
          "----- Basic Command Line Options -----\n"
          "    -profile id          target profile (default glslv)\n"
          "    -entry id            entry function (default main)\n"
          "    -noentry             check every function, emit no code\n"
          "    -o ofile             output file (default stdout)\n"
          "    -l lfile             listing file for messages (default stderr)\n"
          "    -reflect file.json   write the reflection as JSON (docs/reflection.md)\n"
          "    -nocomments          no reflection header before GLSL (also -po nocomments)\n"
          "    -profileopts opt1,opt2,...  (also -po) profile options, e.g. version=110\n"
          "    -O | -O1 | -O2 | -O3 optimise SPIR-V (spirvv/spirvf: SPIRV-Tools performance\n"
          "                         passes); -O0 no optimisation (default); GLSL profiles\n"
          "                         accept and ignore it\n"
          "\n"
          "----- Language Options -----\n"
          "    -strict | -nostrict  flag questionable constructs as warnings (or not)\n"
          "    -Werror | -glslWerror  treat warnings as errors\n"
          "    -nowarn              suppress all warnings\n"
          "    -nowarn=N[,N...]     suppress the warnings of these numbers (7011 or C7011)\n"
          "    -fdiagnostics-format=cgc|gcc|json  messages as cgc prints them (default), as\n"
          "                         gcc does (file:line:col: error: CNNNN: text), or one\n"
          "                         JSON array (docs/cli.md)\n"
          "\n"
          "----- Preprocessor Options -----\n"
          "    -Dmacro[=value]      define a macro (also -D macro)\n"
          "    -Umacro              undefine a macro\n"
          "    -Iinclude_dir        add an include directory (also -I dir)\n"
          "    -E                   preprocess only\n"
          "    -P                   with -E, no #line markers\n"
          "    -MD | -MF file       write a make depfile (default: the -o file with .d):\n"
          "                         the -o file depends on the input and its #includes\n"
          "    -MT target           the depfile's target (default: the -o file)\n"
          "\n"
          "----- Miscellaneous Options -----\n"
          "    -quiet | -q          no noise output\n"
          "    -nocode              compile and check, write no code\n"
          "    -fx | -nofx          CgFX effect syntax on / off (default: on, as NVIDIA's cgc)\n"
          "    -ir                  print the intermediate representation instead of GLSL\n"
          "    -profiles            list supported profiles\n"
          "    -v                   print the version to the listing, then compile\n"
          "    --version            print version and exit\n"
          "    -h | -help           print this help and exit\n";
    if (!longForm) return;
    os << "\nSupported profiles:";
    for (auto& p : cgc::supportedProfiles()) os << ' ' << p;
    os << "\nglslv/glslf profile options: version=N (e.g. 110, 120, 130, 140, 150, 330),\n"
          "    userTexCoord, ATI_draw_buffers, EXT_gpu_shader4\n"
          "\nAccepted for compatibility but not implemented (warn and ignore):\n   ";
    size_t col = 3;
    auto put = [&](std::string_view s) {
        if (col + s.size() + 1 > 78) {
            os << "\n   ";
            col = 3;
        }
        os << ' ' << s;
        col += s.size() + 1;
    };
    for (std::string_view f : kIgnoredFlags) put(f);
    for (std::string_view f : kIgnoredWithArgument) put(std::string(f) + " arg");
    for (std::string_view f : kIgnoredPrefixes) put(std::string(f) + "value");
    os << '\n';
}

void printVersion(std::ostream& os) {
    os << "cgc: open-source Cg compiler (compatible with NVIDIA cgc)\n"
       << "version " << cgc::versionString() << '\n';
}

// The input file (or stdin for "-"), or the diagnostic line that says why not. Only
// regular files (and stdin) are read, at most 64 MiB (base/source_file.h).
std::optional<std::string> readInput(const std::string& path, std::string& error) {
    cgc::SourceFileRead r =
        path == "-" ? cgc::readSourceStream(STDIN_FILENO) : cgc::readSourceFile(path);
    using S = cgc::SourceFileRead::Status;
    const std::string shown = path == "-" ? "<stdin>" : path;
    switch (r.status) {
    case S::Ok:
        return std::move(r.text);
    case S::NotFound:
        error = "fatal error C9999: Can't open file:" + shown; // cgc's words
        break;
    case S::ReadError:
        error = "fatal error C9999: Can't read file \"" + shown + "\": " + r.reason;
        break;
    case S::NotRegular:
        error = "fatal error C0117: Can't read file \"" + shown + "\": " + r.reason +
                ", not a regular file";
        break;
    case S::TooLarge:
        error = "fatal error C0116: Can't read file \"" + shown + "\": " + r.reason;
        break;
    }
    return std::nullopt;
}

std::string errnoText(int e) {
    return std::strerror(e);
}

bool writeStdout(std::string_view data) {
    std::cout.write(data.data(), static_cast<std::streamsize>(data.size()));
    std::cout.flush();
    return static_cast<bool>(std::cout);
}

// Compiles input `index` with its own per-file options; messages go to `sink`.
int compileOne(const Options& all, size_t index, cgc_cli::DiagnosticSink& sink) {
    Options o = all;
    size_t n = all.inputs.size();
    o.compile.entry = cgc_cli::valueForFile(all.entries, index, n, all.compile.entry);
    o.compile.profile = cgc_cli::valueForFile(all.profiles, index, n, all.compile.profile);
    o.outputFile = cgc_cli::valueForFile(all.outputs, index, n, all.outputFile);
    o.reflectFile = cgc_cli::valueForFile(all.reflects, index, n, all.reflectFile);
    o.depfilePath = cgc_cli::valueForFile(all.depfiles, index, n, all.depfilePath);
    o.depTarget = cgc_cli::valueForFile(all.depTargets, index, n, all.depTarget);
    auto driverError = [&](const std::string& code, const std::string& message) {
        sink.driverMessage("error", code, message, "cgc: error " + code + ": " + message);
        return 1;
    };

    const std::string& input = o.inputs[index];
    std::string inputError;
    std::optional<std::string> source = readInput(input, inputError);
    if (!source) {
        // "fatal error C9999: Can't open file:NAME": the code is the third word.
        std::string code = inputError.substr(12, 5);
        sink.driverMessage("fatal error", code, inputError.substr(19), inputError);
        return 1;
    }

    cgc::CompileOptions copts = o.compile;
    copts.dumpIr = o.emitIr && !copts.preprocessOnly;
    copts.reflectionHeader = o.comments && !copts.dumpIr;
    copts.headerCommandLine = o.commandLine;
    cgc::CompileResult result;
    try {
        result = cgc::compileSource(*source, input == "-" ? "<stdin>" : input, copts);
    } catch (const std::exception& e) {
        sink.driverMessage("fatal error", "", std::string("internal error: ") + e.what(),
                           std::string("cgc: internal error: ") + e.what());
        return 1;
    } catch (...) {
        sink.driverMessage("fatal error", "", "internal error: unknown exception",
                           "cgc: internal error: unknown exception");
        return 1;
    }
    sink.compilerDiagnostics(result.diagnosticText);
    if (!result.success) {
        if (result.diagnosticText.empty())
            sink.driverMessage("error", "", "compilation failed", "cgc: error: compilation failed");
        return 1;
    }
    // The reflection first: like -o, a failed compile above left an existing file as it was.
    if (!o.reflectFile.empty()) {
        cgc::ReflectionContext context{copts.profile, copts.entry, input, o.commandLine};
        std::string json = cgc::formatReflectionJson(result.reflection, context);
        if (auto err = cgc::writeOutputFile(o.reflectFile, json)) return driverError("C0005", *err);
    }
    if (o.depfile) {
        std::vector<std::string> deps;
        if (input != "-") deps.push_back(input);
        deps.insert(deps.end(), result.includedFiles.begin(), result.includedFiles.end());
        std::string target = o.depTarget.empty() ? o.outputFile : o.depTarget;
        std::string path =
            o.depfilePath.empty() ? cgc_cli::defaultDepfilePath(o.outputFile) : o.depfilePath;
        if (auto err = cgc::writeOutputFile(path, cgc_cli::formatDepfile(target, deps)))
            return driverError("C0005", *err);
    }
    if (copts.noCode || copts.noEntry) return 0;

    // SPIR-V profiles write the binary unless `-po text` asked for the disassembly.
    std::string binary;
    if (!copts.dumpIr && result.output.empty() && !result.spirv.empty())
        binary.assign(reinterpret_cast<const char*>(result.spirv.data()),
                      result.spirv.size() * sizeof(uint32_t));
    const std::string& text = copts.dumpIr ? result.ir : binary.empty() ? result.output : binary;
    if (o.outputFile.empty() || o.outputFile == "-") {
        if (!writeStdout(text)) return driverError("C0005", "cannot write to standard output");
    } else if (auto err = cgc::writeOutputFile(o.outputFile, text)) {
        return driverError("C0005", *err);
    }
    return 0;
}

int run(const Options& o) {
    // Messages go to the listing file (created even when empty) or stderr.
    std::ofstream listing;
    if (!o.listingFile.empty()) {
        listing.open(o.listingFile, std::ios::binary | std::ios::trunc);
        if (!listing) {
            std::cerr << "cgc: error C0005: cannot open listing file \"" << o.listingFile
                      << "\": " << errnoText(errno) << '\n';
            return 1;
        }
    }
    std::ostream& msgs = o.listingFile.empty() ? std::cerr : listing;
    bool json = o.compile.diagnosticFormat == cgc::DiagnosticFormat::Json;
    if (o.versionFirst && !json) printVersion(msgs);
    int status = 0;
    {
        cgc_cli::DiagnosticSink sink(msgs, o.compile.diagnosticFormat);
        if (o.versionFirst && json) // the listing stays one JSON array
            sink.driverMessage("note", "", std::string("version ") + cgc::versionString(), "");
        for (auto& w : o.warnings) sink.driverMessage("warning", "", w, "cgc: warning: " + w);
        // Each file in turn; one that fails does not stop the others (input_files.h).
        for (size_t i = 0; i < o.inputs.size(); ++i) status |= compileOne(o, i, sink);
        sink.finish();
    }
    msgs.flush();
    if (!msgs) {
        std::cerr << "cgc: error C0005: cannot write listing file \"" << o.listingFile << "\"\n";
        return 1;
    }
    return status;
}

} // namespace

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    Options options;
    if (auto err = parseArgs(argc, argv, options)) {
        std::cerr << "cgc: error " << err->code << ": " << err->message << '\n';
        if (err->message == "no input file")
            std::cerr << "Usage: cgc [options] file (-h for help)\n";
        return 1;
    }
    switch (options.action) {
    case Action::ShortHelp:
    case Action::LongHelp:
        printUsage(std::cout, options.action == Action::LongHelp);
        return 0;
    case Action::Version:
        printVersion(std::cout);
        return 0;
    case Action::ListProfiles:
        for (auto& p : cgc::supportedProfiles()) std::cout << p << '\n';
        return 0;
    case Action::Compile:
        break;
    }
    return run(options);
}
