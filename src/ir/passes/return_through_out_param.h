// ReturnThroughOutParam: a function whose return type the target cannot return becomes a
// void function with a trailing `out` parameter.
//
// Design: GLSL 1.10 (and ES 1.00) functions cannot return arrays, nor structs that hold
// one ("array in function return type"); Cg programs do it all the time (an entry point
// returning its output struct with a `float4 uv[2] : TEXCOORD4` member). For every
// function other than the entry point whose return type `config.rewrite` selects:
//   - the copy returns void and gets a last parameter `out T result`;
//   - `return v;` becomes `result = v; return;`;
//   - every call `x = f(args)` becomes a local `f_result` of type T, `f(args, f_result)`,
//     and a load of the local where the result was used.
// The meaning is unchanged: Cg's out parameters are copied out at the return, and the
// call's result is read right after it. Returns true if the module changed.
#pragma once

#include "rebuild.h"

#include <functional>

namespace cgc::ir::passes {

struct ReturnThroughOutParamConfig {
    // Which return types to rewrite (null: arrays and structs holding an array).
    std::function<bool(const Type* returnType)> rewrite;
};

bool ReturnThroughOutParam(Module& m, const ReturnThroughOutParamConfig& config = {});

// True if t is an array or a struct that holds one (at any depth).
bool holdsArray(const Type* t);

} // namespace cgc::ir::passes
