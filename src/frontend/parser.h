// Recursive-descent parser for the Cg language (Appendix A of the Cg User's Manual).
#pragma once

#include "ast.h"
#include "token.h"

#include <memory>

namespace cgc {

struct ParserOptions {
    int maxNestingDepth = 256; // statements + expressions + brace lists, against stack overflow
    // CgFX effect syntax (techniques, passes, sampler_state, annotations, `texture` and
    // effect-level `string` declarations), as cgc's -fx mode and .cgfx files. Off: such syntax
    // is C0502 (docs/cgfx.md).
    bool effects = false;
};

// Parses preprocessed tokens into a translation unit. Syntax errors are reported
// (C0000 "syntax error, unexpected ... at token ...", C0501 "type name expected ...")
// and the parser resynchronises at `;` / `}` to report further errors.
std::unique_ptr<ast::TranslationUnit>
parse(const std::vector<Token>& tokens, DiagnosticEngine& diags, const ParserOptions& options = {});

// True for Cg's built-in type words: float, float3, half4x4, int2, bool1, fixed3x2,
// sampler2D, samplerCUBE, string, void ...
bool isBuiltinTypeName(std::string_view word);

} // namespace cgc
