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
        if (arg == "-profile") {
            err = next(o.compile.profile);
        } else if (arg == "-entry") {
            err = next(o.compile.entry);
        } else if (arg == "-o") {
            err = next(o.outputFile);
        } else if (arg == "-l") {
            err = next(o.listingFile);
        } else if (arg == "-reflect") {
            err = next(o.reflectFile);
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
            o.compile.noWarnings = true;
            o.warnings.push_back("option \"" + std::string(arg) +
                                 "\": filtering by warning number is not implemented; all "
                                 "warnings are suppressed");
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
        } else if (arg == "-v" || arg == "--version" || arg == "-version") {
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
    if (o.inputs.empty()) return UsageError{"C0004", "no input file"};
    if (o.inputs.size() > 1)
        return UsageError{"C0004", "more than one input file (\"" + o.inputs[0] + "\", \"" +
                                       o.inputs[1] + "\")"};
    auto profiles = cgc::supportedProfiles();
    if (!contains(profiles, o.compile.profile)) {
        std::string list;
        for (auto& p : profiles) list += (list.empty() ? "" : ", ") + p;
        return UsageError{"C0001", "unsupported profile \"" + o.compile.profile +
                                       "\" (supported: " + list + ")"};
    }
    return std::nullopt;
}

} // namespace cgc_cli
