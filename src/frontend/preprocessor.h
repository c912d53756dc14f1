// Preprocessor with C99 semantics over lexer tokens.
#pragma once

#include "token.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cgc {

struct MacroSetting {
    std::string name;
    std::optional<std::string> value; // -DNAME=value; nullopt value + undefine=false means "1"
    bool undefine = false;            // -UNAME
};

struct PreprocessorOptions {
    std::vector<std::string> includeDirs; // -I, searched in order after the includer's folder
    std::vector<MacroSetting> macros;     // -D / -U in command-line order
    int maxIncludeDepth = 64;
    int maxExpansionDepth = 200;
    size_t maxOutputTokens = 2'000'000;     // bound on total expansion, against macro bombs;
                                            // also on one directive line and on all macro bodies
    size_t maxFileBytes = size_t{64} << 20; // one source file (C0116)
    size_t maxTotalSourceBytes = size_t{256} << 20; // all distinct files read (C0116)
};

struct Pragma {
    SourceLoc loc;
    std::string text; // everything after "#pragma", spaces normalised
};

struct PreprocessResult {
    std::vector<Token> tokens; // ends with EndOfFile; no Hash/HashHash tokens remain
    std::vector<Pragma> pragmas;
    std::vector<std::string> includedFiles; // paths read by #include, in order, once each
};

PreprocessResult preprocess(SourceManager& sm, uint32_t mainFile, const PreprocessorOptions& opts,
                            DiagnosticEngine& diags);

// Text for -E: tokens separated as in the source, with `#line` markers where the
// file or line jumps so the output can be compiled again with the same locations.
// Without lineMarkers (-P) a jump is only a line break.
std::string printPreprocessed(const std::vector<Token>& tokens, const SourceManager& sm,
                              bool lineMarkers = true);

} // namespace cgc
