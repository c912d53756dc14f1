// Shared by the preprocessor*_test.cpp files: a preprocessor over a virtual file loader (PP),
// and pp() / ifValue() for the common "text in, text out" and "#if value" cases.
#pragma once

#include "frontend/preprocessor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace cgc;

namespace {

using Strings = std::vector<std::string>;

struct PP {
    std::map<std::string, std::string> files; // the virtual file system
    std::vector<std::string> loads;           // every path the loader was asked for
    SourceManager sm{[this](const std::string& path) -> std::optional<std::string> {
        loads.push_back(path);
        auto it = files.find(path);
        if (it == files.end()) return std::nullopt;
        return it->second;
    }};
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    PreprocessResult result;
    uint32_t mainFile = 0;

    PP& run(const std::string& text, const std::string& name = "main.cg") {
        mainFile = sm.addFile(name, text);
        result = preprocess(sm, mainFile, opts, diags);
        return *this;
    }
    const std::vector<Token>& toks() const { return result.tokens; }
    // Token texts joined by one space (the EndOfFile excluded).
    std::string text() const {
        std::string s;
        for (const Token& t : result.tokens) {
            if (t.kind == TokenKind::EndOfFile) break;
            if (!s.empty()) s += ' ';
            s += t.text;
        }
        return s;
    }
    // Token texts with no separator: compares with the standard's examples regardless of
    // their spacing.
    std::string compact() const {
        std::string s;
        for (const Token& t : result.tokens)
            if (t.kind != TokenKind::EndOfFile) s += t.text;
        return s;
    }
    Strings codes() const {
        Strings r;
        for (const Diagnostic& d : diags.all())
            if (!d.code.empty()) r.push_back(d.code);
        return r;
    }
    bool has(const std::string& code) const {
        for (const Diagnostic& d : diags.all())
            if (d.code == code) return true;
        return false;
    }
    const Diagnostic& first(const std::string& code) const {
        for (const Diagnostic& d : diags.all())
            if (d.code == code) return d;
        static Diagnostic none;
        ADD_FAILURE() << "no diagnostic " << code;
        return none;
    }
    const Token& tok(const std::string& text, int nth = 0) const {
        for (const Token& t : result.tokens)
            if (t.text == text && nth-- == 0) return t;
        static Token none;
        ADD_FAILURE() << "no token " << text;
        return none;
    }
    std::string printed() const { return printPreprocessed(result.tokens, sm); }
};

inline std::string pp(const std::string& text) {
    PP p;
    p.run(text);
    EXPECT_FALSE(p.diags.hasErrors()) << formatDiagnostics(p.diags.all(), p.sm, false);
    return p.text();
}

// Evaluates `expr` in #if: "yes", "no", or "error".
inline std::string ifValue(const std::string& expr, const std::string& prelude = "") {
    PP p;
    p.run(prelude + "#if " + expr + "\nyes\n#else\nno\n#endif\n");
    if (p.diags.hasErrors()) return "error";
    return p.text();
}

} // namespace
