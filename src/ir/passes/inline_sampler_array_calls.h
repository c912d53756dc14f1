// InlineSamplerArrayCalls: calls to helpers that index an array-of-samplers parameter with a
// non-constant index are replaced by the helper's body, so that the index reaches the
// caller's loop and UnrollLoops can fold it.
//
// Design: GLSL before 4.00, GLSL ES and SPIR-V without shaderSampledImageArrayDynamicIndexing
// only allow constant indices into arrays of samplers; UnrollLoops (unroll_loops.h) makes a
// loop counter a literal in each copy of the loop body, but only within one function. Cg
// programs also pass the whole array to a helper with the index (`float4 pick(sampler2D t[4],
// int i, float2 uv) { return tex2D(t[i], uv); }` called as `pick(layers, i, uv)` in a loop):
// the index `t[i]` is a parameter there, which no unrolling of the helper can fold. Inlining
// the helper puts `layers[i]` in the loop. (SPIR-V also cannot pass an array of samplers to a
// function at all, C3604; with `everySamplerAggregate` every such call is inlined.)
//
// Which functions are inlined (the candidates):
//   - a function (other than the program's entry point) with an index into an array of samplers (or
//   of structs holding them) that stays non-constant
//     after UnrollLoops (analyzeDynamicSamplerIndices) and whose base is one of its own
//     parameters (`t[i]`, `s.layers[i]`);
//   - with `everySamplerAggregate`, also every function taking an array of samplers or a
//     struct holding samplers;
//   - with `everyArrayOutParameter`, also every function with an out / inout parameter of
//     array type;
//   - a function passing one of its own sampler-holding parameters (or part of one) to a
//     candidate (`f(t, i) { return pick(t, i + 1, uv); }`): at any depth of calls.
// Every call to a candidate is inlined, the inlined body's calls to candidates too, and the
// candidates are then removed (nothing calls them). If the chain of candidate calls is longer
// than `maxDepth`, would grow a function past `maxInstructions` (helpers that each call the
// one before twice double per level), or is recursive (Cg has no recursion; guarded
// anyway), nothing is inlined, so
// that the index stays where UnrollLoops reports it (C3510 / C3614) and a second run of the
// pass does exactly what the first did (canGenerate runs it before generate does).
//
// How a call is inlined, where it was:
//   - an `in` parameter (an SSA value in the IR) maps to its argument. A sampler-holding
//     argument that is a load (`load %layers`) is not loaded as a whole: each index into the
//     parameter becomes an index into the argument's storage and a load of the one sampler
//     (`access %layers, %i` + `load`), which is what GLSL and SPIR-V can express; any other
//     use of the parameter loads the whole value right there;
//   - `out` / `inout` parameters are pointers to the caller's function storage and map to
//     them (the callee cannot see that storage any other way), unless two of the call's
//     pointer arguments share a variable: then each goes through a local copy (`inout`:
//     initialised from the argument) stored back after the body, Cg's copy-out;
//   - a body whose only `return` is its last instruction is copied as is and the returned
//     value replaces the call's result. Otherwise the body becomes a loop that runs once
//     (`loop { body; break; }`, structured control flow has no goto) and `return v` becomes
//     `<f>_result = v; break;`, the call's result a load of `<f>_result`. A return inside a
//     loop of the callee also sets `<f>_returned = true`, and every loop of the callee that
//     holds a return is followed by `if (<f>_returned) break;`, up to the run-once loop;
//   - `discard` stays (it ends the fragment, inlined or not); a body that ends in one runs in
//     the run-once loop too, so that the caller's code after the call is not after it.
// The pass changes nothing (returns false) when there is no candidate.
#pragma once

#include "rebuild.h"

namespace cgc::ir::passes {

struct InlineSamplerArrayCallsConfig {
    // Also inline every call to a function taking an array of samplers or a struct holding
    // samplers (SPIR-V cannot pass them).
    bool everySamplerAggregate = false;
    // Also inline every call to a function with an array `out` / `inout` parameter (GLSL
    // 1.10 allows arrays as `in` parameters only). The same inliner: such a parameter is a
    // pointer to the caller's storage either way.
    bool everyArrayOutParameter = false;
    int maxDepth = 16; // longest chain of inlined calls
    // Instructions a function may grow to by inlining (each copy counted).
    int maxInstructions = 65536;
};

// Returns true if the module changed.
bool InlineSamplerArrayCalls(Module& m, const InlineSamplerArrayCallsConfig& config = {});

} // namespace cgc::ir::passes
