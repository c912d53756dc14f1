// PropagateCopies: a local stored once and then read is replaced, at the reads its store
// reaches in straight-line order, by the value stored (-O2 and up, docs/optimization.md).
//
// Design note (why): lowering turns every Cg local into a variable, so `float t = 2;`,
// `float3 n = N;` and the `tmp` copies of `out` arguments each cost a store and loads that
// hide a constant from FoldConstantBranches and keep a variable alive. Only copies are
// propagated, so the GLSL stays readable: the stored value must be a constant, a parameter
// or a load of another variable (`b = a`), unless the local is one lowering made up (`tmp`);
// an expression the user named (`float d = dot(N, L);`) keeps its name. The loaded value
// inherits the local's name, so where the printer still needs a temporary it is called what
// the user called it.
//   - candidates: locals (function storage) of scalar, vector or matrix type whose only uses
//     are loads and one store of the whole variable (or just the initializer): no partial
//     stores, no pointer passed to a call or builtin, no access into it;
//   - a load is replaced when the store reaches it in straight-line order: later in the
//     store's block, or inside a statement after it there (the variable is never written
//     again, so nothing in between can change it). Other loads (before the store, or in
//     another branch) keep reading the variable;
//   - the value is the SSA value the store wrote, as it was when written: a later store to
//     the variable a copy was loaded from does not change it (the printers order reads and
//     writes of memory themselves).
// The variable, once nothing reads it, is EliminateDeadCode's to remove.
#pragma once

#include "ir/ir.h"

namespace cgc::ir::passes {

// Returns whether the module changed.
bool PropagateCopies(Module& m);

} // namespace cgc::ir::passes
