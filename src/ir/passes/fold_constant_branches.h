// FoldConstantBranches: `if` and `?:` whose condition is a constant keep only the side taken
// (-O1 and up, docs/optimization.md).
//
// Design note (why): `if (true)`, `#define USE_FOG 0 ... if (USE_FOG)` and `cond ? a : b` with
// a literal condition are how Cg programs select features at compile time; the untaken side
// is dead code the GPU compiler may or may not see through. Conditions are often small scalar
// expressions of constants (`if (2 > 1)`, `!false`), so scalar operators whose operands are
// all constants are folded first, by constant_fold.h (the one folder: it declines what the
// target might compute differently, so a folded result is the one the GPU would give).
//   - an `if` with a constant condition becomes its taken block, copied in place (its locals
//     keep their names; code after a `return`, `break` or `discard` it brings along is
//     unreachable and dropped);
//   - a Select with a constant condition (all lanes equal) is its chosen operand. Cg's `?:`
//     evaluates both sides, and both are still computed before the Select: dropping the other
//     is EliminateDeadCode's job, and only for pure values, so nothing observable is lost.
// Loops are left alone (a constant-false `while` still costs nothing at run time).
#pragma once

#include "ir/ir.h"

namespace cgc::ir::passes {

// Returns whether the module changed.
bool FoldConstantBranches(Module& m);

} // namespace cgc::ir::passes
