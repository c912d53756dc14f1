// cgc's option parser (options.h).
#include "options.h"

namespace cgc_cli {

namespace {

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

} // namespace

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
        } else if (arg == "-O" || arg == "-O0" || arg == "-O1" || arg == "-O2" || arg == "-O3") {
            // docs/optimization.md; -O is -O3. The SPIR-V optimiser runs at -O3 only.
            o.compile.optimizationLevel = arg == "-O" ? 3 : arg[2] - '0';
            o.compile.optimize = o.compile.optimizationLevel == 3;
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

} // namespace cgc_cli
