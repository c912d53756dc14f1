// One compile of the cgc driver (compile_job.h).
#include "compile_job.h"

#include "base/output_file.h"
#include "base/source_file.h"
#include "cgc/compiler.h"
#include "cgc/reflection_output.h"
#include "depfile.h"
#include "input_files.h"
#include "standard_streams.h"
#include "text_out.h"

#include <exception>
#include <optional>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace cgc_cli {

namespace {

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

bool writeStdout(std::string_view data) {
    TextOut& out = standardOutput();
    out << data;
    return out.flush();
}

} // namespace

int compileOne(const Options& all, size_t index, DiagnosticSink& sink, std::string* program) {
    Options o = all;
    size_t n = all.inputs.size();
    o.compile.entry = valueForFile(all.entries, index, n, all.compile.entry);
    o.compile.profile = valueForFile(all.profiles, index, n, all.compile.profile);
    o.outputFile = valueForFile(all.outputs, index, n, all.outputFile);
    o.reflectFile = valueForFile(all.reflects, index, n, all.reflectFile);
    o.depfilePath = valueForFile(all.depfiles, index, n, all.depfilePath);
    o.depTarget = valueForFile(all.depTargets, index, n, all.depTarget);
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
    if (profileNeedsStandardStreams(copts.profile)) enableStandardStreams();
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
        std::string path = o.depfilePath.empty() ? defaultDepfilePath(o.outputFile) : o.depfilePath;
        if (auto err = cgc::writeOutputFile(path, formatDepfile(target, deps)))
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
        if (program)
            *program += text;
        else if (!writeStdout(text))
            return driverError("C0005", "cannot write to standard output");
    } else if (auto err = cgc::writeOutputFile(o.outputFile, text)) {
        return driverError("C0005", *err);
    }
    return 0;
}

} // namespace cgc_cli
