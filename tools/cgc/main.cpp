// cgc: the command-line driver, a drop-in for NVIDIA's discontinued cgc.
//
// Design note
// -----------
// This file is a thin layer over the library API (include/cgc/compiler.h) and owns
// only what is command-line specific:
//   * parseArgs() (options.cpp) turns argv into an Options (a CompileOptions plus driver settings)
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
#include "batch.h"
#include "cgc/compiler.h"
#include "cgc/reflection_output.h"
#include "compile_job.h"
#include "diagnostic_output.h"
#include "options.h"
#include "standard_streams.h"
#include "text_out.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

using namespace cgc_cli;

void printUsage(TextOut& os, bool longForm) {
    os << "Usage: cgc [options] file\n"
          "\n"
          "Compiles a Cg program (file, or - for stdin) to GLSL.\n"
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
          "    -batch JOBS [-j N]   compile each line of JOBS (cgc options) in one process\n"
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

void printVersion(TextOut& os) {
    os << "cgc: open-source Cg compiler (compatible with NVIDIA cgc)\n"
       << "version " << cgc::versionString() << '\n';
}

std::string errnoText(int e) {
    return std::strerror(e);
}

int run(const Options& o) {
    // Messages go to the listing file (created even when empty) or stderr.
    std::optional<TextOut> listing;
    if (!o.listingFile.empty() && !listing.emplace(TextOut::NewFile{o.listingFile}).open()) {
        standardError() << "cgc: error C0005: cannot open listing file \"" << o.listingFile
                        << "\": " << errnoText(errno) << '\n';
        return 1;
    }
    TextOut& msgs = listing ? *listing : standardError();
    bool json = o.compile.diagnosticFormat == cgc::DiagnosticFormat::Json;
    if (o.versionFirst && !json) printVersion(msgs);
    int status = 0;
    {
        cgc_cli::DiagnosticSink sink(msgs, o.compile.diagnosticFormat);
        if (o.versionFirst && json) // the listing stays one JSON array
            sink.driverMessage("note", "", std::string("version ") + cgc::versionString(), "");
        for (auto& w : o.warnings) sink.driverMessage("warning", "", w, "cgc: warning: " + w);
        // Each file in turn; one that fails does not stop the others (input_files.h).
        for (size_t i = 0; i < o.inputs.size(); ++i) status |= compileOne(o, i, sink, nullptr);
        sink.finish();
    }
    if (!msgs.close()) {
        standardError() << "cgc: error C0005: cannot write listing file \"" << o.listingFile
                        << "\"\n";
        return 1;
    }
    return status;
}

} // namespace

int main(int argc, char** argv) {
    // No iostreams: the driver writes through TextOut (text_out.h, standard_streams.h).
    if (cgc_cli::isBatchCommand(argc, argv)) return cgc_cli::runBatch(argc, argv);
    Options options;
    if (auto err = parseArgs(argc, argv, options)) {
        standardError() << "cgc: error " << err->code << ": " << err->message << '\n';
        if (err->message == "no input file")
            standardError() << "Usage: cgc [options] file (-h for help)\n";
        return 1;
    }
    switch (options.action) {
    case Action::ShortHelp:
    case Action::LongHelp:
        printUsage(standardOutput(), options.action == Action::LongHelp);
        return 0;
    case Action::Version:
        printVersion(standardOutput());
        return 0;
    case Action::ListProfiles:
        for (auto& p : cgc::supportedProfiles()) standardOutput() << p << '\n';
        return 0;
    case Action::Compile:
        break;
    }
    return run(options);
}
