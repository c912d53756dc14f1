// Diagnostics: what every phase reports, in cgc's format.
//
// A diagnostic carries a stable cgc-style code ("C1008"); codes are listed in
// docs/diagnostics.md. Locations are 1-based (line, column) in a file known to the
// SourceManager, so the printer can show the source line with a caret.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cgc {

struct SourceLoc {
    uint32_t file = 0; // 0 = no location; otherwise a SourceManager file id
    uint32_t line = 0;
    uint32_t column = 0;
    bool valid() const { return file != 0; }
};

// Owns every source file's text for the whole compile (tokens and diagnostics refer
// into it). Files are read through a loader so that the library can compile from
// strings and tests can supply virtual include files.
class SourceManager {
public:
    using Loader = std::function<std::optional<std::string>(const std::string& path)>;

    SourceManager();
    explicit SourceManager(Loader loader);

    // Adds a file with the given name and contents; returns its id (>= 1).
    uint32_t addFile(std::string name, std::string contents);
    // Why loadFile failed. The default (disk) loader tells; a custom loader's nullopt is
    // NotFound.
    struct LoadFailure {
        enum class Kind { NotFound, NotRegular, TooLarge, ReadError };
        Kind kind = Kind::NotFound;
        std::string reason; // "is a directory", "Permission denied", ...
    };
    // Loads a file through the loader; nullopt if it cannot be read (and why, in `failure`).
    // The default loader reads regular files of at most 64 MiB only (base/source_file.h).
    std::optional<uint32_t> loadFile(const std::string& path, LoadFailure* failure = nullptr);
    // Whether files come from the disk (no custom loader), so paths can be listed.
    bool readsFromDisk() const { return readsFromDisk_; }

    const std::string& name(uint32_t file) const { return files_.at(file - 1).name; }
    const std::string& text(uint32_t file) const { return files_.at(file - 1).text; }
    // Text of a 1-based line, without its newline; empty if out of range.
    std::string_view lineText(uint32_t file, uint32_t line) const;
    size_t fileCount() const { return files_.size(); }

private:
    struct File {
        std::string name;
        std::string text;
        std::vector<uint32_t> lineStarts;
    };
    std::vector<File> files_;
    Loader loader_;
    bool readsFromDisk_ = false;
};

enum class Severity { Note, Warning, Error, Fatal };

// As cgc prints it: "note", "warning", "error", "fatal error".
const char* severityName(Severity s);

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string code; // "C1008"; empty for notes
    SourceLoc loc;
    std::string message;
    // For a location inside a macro expansion: where the macro was used.
    SourceLoc expansionLoc;
};

// Collects diagnostics. Phases report and go on where recovery is sound; the driver
// decides success by hasErrors().
// Reporting is marked cold: a compile that succeeds reports nothing, and the compiler then
// moves the message-building code at every report site out of the functions' hot paths,
// which keeps the code a cold cgc process maps small (docs/performance.md, "Third round").
class DiagnosticEngine {
public:
    [[gnu::cold]] void report(Severity severity, std::string code, SourceLoc loc,
                              std::string message, SourceLoc expansionLoc = {});
    [[gnu::cold]] void error(std::string code, SourceLoc loc, std::string message) {
        report(Severity::Error, std::move(code), loc, std::move(message));
    }
    [[gnu::cold]] void warning(std::string code, SourceLoc loc, std::string message) {
        report(Severity::Warning, std::move(code), loc, std::move(message));
    }
    [[gnu::cold]] void note(SourceLoc loc, std::string message) {
        report(Severity::Note, "", loc, std::move(message));
    }

    bool hasErrors() const { return errorCount_ > 0; }
    int errorCount() const { return errorCount_; }
    const std::vector<Diagnostic>& all() const { return diags_; }

    // Warnings are dropped (and not counted) when suppressed (-nowarn).
    void setWarningsSuppressed(bool s) { warningsSuppressed_ = s; }
    // -nowarn=N,N...: only the warnings of these codes are dropped ("C7011"; a bare number
    // such as "7011" means the same code). A note that follows a dropped diagnostic is
    // dropped with it.
    void setSuppressedWarningCodes(const std::vector<std::string>& codes);
    // -Werror / -glslWerror: warnings count as errors.
    void setWarningsAsErrors(bool s) { warningsAsErrors_ = s; }
    // Stops collecting after this many errors (one more, fatal, says so).
    void setErrorLimit(int n) { errorLimit_ = n; }
    bool reachedErrorLimit() const { return errorCount_ >= errorLimit_; }

private:
    std::vector<Diagnostic> diags_;
    int errorCount_ = 0;
    int errorLimit_ = 100;
    bool warningsSuppressed_ = false;
    bool warningsAsErrors_ = false;
    std::vector<std::string> suppressedCodes_;
    bool lastDropped_ = false; // the notes of a dropped diagnostic are dropped too
};

// "7011", "c7011" and "C7011" all name warning C7011; nullopt for anything else.
std::optional<std::string> normalizeDiagnosticCode(std::string_view text);

// cgc's format: `file(line) : error C1008: message`, then the source line and a caret
// under the column. Macro-expanded locations add a note naming the expansion site. A note at
// the location of the diagnostic before it (a "did you mean" hint) does not repeat the line.
std::string formatDiagnostic(const Diagnostic& d, const SourceManager& sm, bool withSourceLine);
std::string formatDiagnostics(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                              bool withSourceLine);

// -fdiagnostics-format= (src/base/diagnostic_format.cpp): cgc's own (above), gcc's one line
// per diagnostic for editors (`file:line:col: error: C1008: message`, notes as
// `file:line:col: note: message`), or one JSON array of {file, line, column, severity, code,
// message, notes: [{file, line, column, message}]}, the notes being those that follow it.
enum class DiagnosticFormat { Cgc, Gcc, Json };
std::optional<DiagnosticFormat> parseDiagnosticFormat(std::string_view name);
std::string formatDiagnostics(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                              DiagnosticFormat format);

} // namespace cgc
