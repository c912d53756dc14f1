// The cg_* helper functions the builtin lowerings emit once per program (truncation, frexp,
// integer dot, the pre-1.30 forms of GLSL functions), shared by builtins.cpp and
// builtin_helpers.cpp; what Cg means on every target is ir/passes/builtin_polyfill.h. Apart from
// the lowerings because each helper is GLSL source text to emit, not a rewrite of a call: its body
// is the place to read for a helper's exact formula.
#pragma once

#include "glsl_emit.h"

#include <string>

namespace cgc::glsl {

std::string requireTrunc(EmitContext& ctx, const ir::Type* t);
std::string simpleHelper(EmitContext& ctx, const std::string& name, const ir::Type* t,
                         const std::string& params, const std::string& body,
                         const std::string& ret = "");
std::string requireFrexp(EmitContext& ctx, const ir::Type* t);
std::string requireDot(EmitContext& ctx, const ir::Type* t);
bool nativeBitFns(const Target& t);

} // namespace cgc::glsl
