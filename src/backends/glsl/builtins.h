// The Cg standard library in GLSL: one lowering per BuiltinFn, plus cg_* helpers.
//
// Design: a table indexed by BuiltinFn (static_asserts check it has exactly one entry
// per builtins.def id, in order) maps each call to GLSL text, choosing by version.
// Where GLSL's namesake means something else, the Cg meaning is kept (fmod's sign,
// smoothstep with a > b, frexp's float exponent, ...), either inline or with a helper
// function emitted once before the user's functions. canGenerate asks
// builtinUnsupported() for the calls a target cannot express. The per-builtin
// decisions are listed in builtins.cpp.
#pragma once

#include "glsl_emit.h"
#include "ir/passes/builtin_polyfill.h"
#include "printer.h"

#include <optional>
#include <string>

namespace cgc::glsl {

// Prints one Builtin instruction; returns its value, or nullopt when it printed
// statements instead (sincos, clip, debug).
std::optional<Expr> lowerBuiltin(FunctionPrinter& fp, const ir::Instruction& inst);

// The library functions raise spells out for `t` (ir/passes/builtin_polyfill.h): those GLSL
// has no function of the Cg meaning for.
ir::passes::BuiltinPolyfillConfig polyfillsFor(const Target& t);

// Why `inst` cannot be printed for `t` (empty: it can). Stage rules included. `shadow`: the
// lookup compares (its sampler will be a shadow sampler, passes/shadow_samplers.h).
std::string builtinUnsupported(const Target& t, const ir::Instruction& inst, bool shadow);

// Helpers used by the operator printer too; each returns the helper's name.
std::string requireFmodHelper(EmitContext& ctx, const ir::Type* t);
std::string requireIntModHelper(EmitContext& ctx, const ir::Type* t);
std::string requireBoolVectorHelper(EmitContext& ctx, const ir::Type* t, bool isAnd);
std::string requireSelectHelper(EmitContext& ctx, const ir::Type* t);

} // namespace cgc::glsl
