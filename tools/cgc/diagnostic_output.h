// Where cgc's messages go, in the format -fdiagnostics-format asks for.
//
// Design note: the library formats each compile's diagnostics itself; the driver adds its own
// messages (unimplemented options, unreadable inputs, output files it cannot write) and, with
// several input files, one compile's messages after another. In cgc's and gcc's formats that
// is just text, written at once. JSON must stay one array on the listing whatever happens, so
// the sink keeps every entry (the compiles' arrays merged, the driver's messages as entries
// with no location) and writes the array when the run ends, an empty `[]` included.
#pragma once

#include "cgc/diagnostics.h"
#include "text_out.h"

#include <memory>
#include <string>

namespace cgc_cli {

class DiagnosticSink {
public:
    DiagnosticSink(TextOut& out, cgc::DiagnosticFormat format);
    ~DiagnosticSink();
    DiagnosticSink(const DiagnosticSink&) = delete;
    DiagnosticSink& operator=(const DiagnosticSink&) = delete;

    // A message of the driver: `text` as it reads in cgc's format (one line, no newline); in
    // gcc's `cgc: severity: code: message`; in JSON an entry {file: null, severity, code,
    // message}.
    void driverMessage(const std::string& severity, const std::string& code,
                       const std::string& message, const std::string& text);
    // One compile's CompileResult::diagnosticText.
    void compilerDiagnostics(const std::string& text);
    // JSON: writes the array. Nothing for the other formats.
    void finish();

private:
    struct JsonEntries;
    TextOut& out_;
    cgc::DiagnosticFormat format_;
    std::unique_ptr<JsonEntries> json_;
};

} // namespace cgc_cli
