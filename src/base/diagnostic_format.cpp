// Diagnostics for machines: gcc's one-line format and JSON (-fdiagnostics-format=).
//
// Design note: cgc's own format (diagnostics.cpp) is for people and stays the default, since
// build logs and scripts written for NVIDIA's cgc match on it. Editors and IDEs, though,
// understand `file:line:col: severity: message` out of the box, and tools want a structure
// they need not parse with regular expressions. Both formats are built from the same
// Diagnostic list, so they can never disagree with the cgc text about a location. Notes
// belong to the diagnostic before them (that is how every phase reports them), which is how
// the JSON groups them; a macro expansion becomes a note, as in cgc's text.
#include "cgc/diagnostics.h"

#include <nlohmann/json.hpp>

namespace cgc {

namespace {

using Json = nlohmann::ordered_json;

// Where a diagnostic is shown: inside a macro expansion, the macro's use.
SourceLoc shownLoc(const Diagnostic& d) {
    return d.expansionLoc.valid() ? d.expansionLoc : d.loc;
}

const char* const kExpansionNote = "in expansion of a macro defined here";

void appendGccLine(std::string& out, const SourceManager& sm, SourceLoc loc, Severity severity,
                   const std::string& code, const std::string& message) {
    if (loc.valid()) {
        out += sm.name(loc.file);
        out += ':';
        out += std::to_string(loc.line);
        out += ':';
        out += std::to_string(loc.column == 0 ? 1 : loc.column);
        out += ": ";
    } else {
        out += "cgc: ";
    }
    out += severityName(severity);
    out += ": ";
    if (!code.empty()) {
        out += code;
        out += ": ";
    }
    out += message;
    out += '\n';
}

std::string formatGcc(const std::vector<Diagnostic>& ds, const SourceManager& sm) {
    std::string out;
    for (const Diagnostic& d : ds) {
        appendGccLine(out, sm, shownLoc(d), d.severity, d.code, d.message);
        if (d.expansionLoc.valid())
            appendGccLine(out, sm, d.loc, Severity::Note, "", kExpansionNote);
    }
    return out;
}

Json located(const SourceManager& sm, SourceLoc loc) {
    Json j = Json::object();
    if (loc.valid()) {
        j["file"] = sm.name(loc.file);
        j["line"] = loc.line;
        j["column"] = loc.column;
    } else {
        j["file"] = nullptr;
        j["line"] = nullptr;
        j["column"] = nullptr;
    }
    return j;
}

std::string formatJson(const std::vector<Diagnostic>& ds, const SourceManager& sm) {
    Json all = Json::array();
    for (const Diagnostic& d : ds) {
        Json note = located(sm, d.loc);
        note["message"] = d.message;
        if (d.severity == Severity::Note && !all.empty()) {
            all.back()["notes"].push_back(std::move(note));
            continue;
        }
        Json j = located(sm, shownLoc(d));
        j["severity"] = severityName(d.severity);
        j["code"] = d.code;
        j["message"] = d.message;
        j["notes"] = Json::array();
        if (d.expansionLoc.valid()) {
            Json expansion = located(sm, d.loc);
            expansion["message"] = kExpansionNote;
            j["notes"].push_back(std::move(expansion));
        }
        all.push_back(std::move(j));
    }
    // Invalid UTF-8 in a message (an identifier spelled in Latin-1) must not throw.
    return all.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace

std::optional<DiagnosticFormat> parseDiagnosticFormat(std::string_view name) {
    if (name == "cgc") return DiagnosticFormat::Cgc;
    if (name == "gcc") return DiagnosticFormat::Gcc;
    if (name == "json") return DiagnosticFormat::Json;
    return std::nullopt;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                              DiagnosticFormat format) {
    switch (format) {
    case DiagnosticFormat::Cgc:
        return formatDiagnostics(ds, sm, true);
    case DiagnosticFormat::Gcc:
        return formatGcc(ds, sm);
    case DiagnosticFormat::Json:
        return formatJson(ds, sm);
    }
    return formatDiagnostics(ds, sm, true);
}

} // namespace cgc
