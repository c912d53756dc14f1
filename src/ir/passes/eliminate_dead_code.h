// EliminateDeadCode: removes what cannot change the program's outputs (-O1 and up,
// docs/optimization.md).
//
// Design note (why): lowering keeps every Cg statement (names survive, `cgc -ir` mirrors the
// source), so a program carries the leftovers of its macros and `if (false)` branches: values
// nobody reads, locals written but never read, parameters the entry ignores and the uniforms
// and vertex inputs only those touched. Removing them is a mark-and-sweep over the reachable
// functions rather than a fixpoint of local rules, so a chain of dead copies goes in one run:
//   - roots are the instructions with an effect: control flow, calls, builtins that write
//     (out parameters) or return nothing (clip), and stores to memory the program does not own
//     privately (stage outputs, pointer parameters);
//   - a store to a local (or a `static` global) is live only once something live reads that
//     variable (a load, a call or builtin given a pointer into it);
//   - an `if` whose blocks hold nothing live goes with its condition;
//   - an `in` parameter of a function other than `main` that nothing live reads is removed
//     from the function and from every call (so the entry's unused inputs lose their loads);
//   - afterwards, uniforms, samplers, stage inputs and statics no function uses are removed
//     from the module. Stage outputs stay: a separately compiled next stage may read them, and
//     every remaining interface variable keeps its semantic and location, so stages still
//     link. Reflection then lists a removed uniform as unreferenced (api/
//     unreferenced_uniforms.h), as NVIDIA's cgc did.
// Functions the entry point does not reach are removed too. Nothing is reordered and no value
// is recomputed, so no result changes.
#pragma once

#include "ir/ir.h"

namespace cgc::ir::passes {

// Returns whether the module changed.
bool EliminateDeadCode(Module& m);

} // namespace cgc::ir::passes
