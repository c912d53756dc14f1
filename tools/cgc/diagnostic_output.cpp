// The driver's diagnostic sink (design note in diagnostic_output.h).
#include "diagnostic_output.h"

#include <nlohmann/json.hpp>

namespace cgc_cli {

struct DiagnosticSink::JsonEntries {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
};

DiagnosticSink::DiagnosticSink(TextOut& out, cgc::DiagnosticFormat format)
    : out_(out), format_(format) {
    if (format_ == cgc::DiagnosticFormat::Json) json_ = std::make_unique<JsonEntries>();
}

DiagnosticSink::~DiagnosticSink() = default;

void DiagnosticSink::driverMessage(const std::string& severity, const std::string& code,
                                   const std::string& message, const std::string& text) {
    if (format_ == cgc::DiagnosticFormat::Gcc) {
        out_ << "cgc: " << severity << ": " << (code.empty() ? "" : code + ": ") << message << '\n';
        return;
    }
    if (!json_) {
        out_ << text << '\n';
        return;
    }
    nlohmann::ordered_json j;
    j["file"] = nullptr;
    j["line"] = nullptr;
    j["column"] = nullptr;
    j["severity"] = severity;
    j["code"] = code;
    j["message"] = message;
    j["notes"] = nlohmann::ordered_json::array();
    json_->array.push_back(std::move(j));
}

void DiagnosticSink::compilerDiagnostics(const std::string& text) {
    if (!json_) {
        out_ << text;
        if (!text.empty() && text.back() != '\n') out_ << '\n';
        return;
    }
    if (text.empty()) return;
    auto parsed = nlohmann::ordered_json::parse(text, nullptr, false);
    if (!parsed.is_array()) return; // the library writes an array; nothing else to merge
    for (auto& entry : parsed) json_->array.push_back(std::move(entry));
}

void DiagnosticSink::finish() {
    if (!json_) return;
    out_ << json_->array.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
         << '\n';
    json_->array = nlohmann::ordered_json::array();
}

} // namespace cgc_cli
