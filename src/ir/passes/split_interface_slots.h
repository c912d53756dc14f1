// SplitInterfaceSlots: a matrix or array stage input/output becomes one variable per slot.
//
// Design: Cg binds a matrix or array varying/attribute to consecutive semantics (NVIDIA's
// cgc): `float3x3 m : TEXCOORD1` occupies TEXCOORD1..3, one row each; `float4 t[2] :
// TEXCOORD4` occupies TEXCOORD4..5; `float4x4 w : TEXCOORD4` (a vertex attribute) is read
// from TEXCOORD4..7. Targets whose interface is made of fixed four-component slots (GLSL
// 1.10/1.20's gl_TexCoord[n] and gl_MultiTexCoordn) cannot hold such a variable in one
// name, so this pass replaces each selected variable with one variable per slot:
//   - the slots of a type: a scalar or vector is one slot; a matrix RxC has R slots of
//     type vecC (its rows, in Cg's row order); an array has its elements' slots in order;
//   - slot i gets the semantic base + (n + i) of the variable's `baseN` semantic and the
//     location + i (when it has one), its name is the old name + "_" + i;
//   - the old variable becomes a private variable of the old type (so every access, row,
//     element or component, is unchanged); the entry point copies each input slot into it
//     at its start, and each output slot out of it before every return.
// The slot variables are scalars/vectors, so WidenVaryings/RetypeInterfaceVars treat them
// like any other (run this pass first). Variables whose semantic has no trailing number,
// that are built-ins or structs, or that have one slot are left alone; so is everything
// when the module has no entry point. Returns true if the module changed.
#pragma once

#include "rebuild.h"

#include <functional>
#include <string>

namespace cgc::ir::passes {

struct SplitInterfaceConfig {
    // Which stage inputs/outputs to split (null: every splittable one).
    std::function<bool(const Instruction* var)> select;
    GlobalReplacements* replaced = nullptr; // optional: old var -> its first slot variable
};

bool SplitInterfaceSlots(Module& m, const SplitInterfaceConfig& config = {});

// The number of consecutive slots a stage variable of type t occupies (0 for a struct or
// an array of structs, which have no slots).
int interfaceSlotCount(const Type* t);

// "TEXCOORD1" + 2 -> "TEXCOORD3"; "" when the semantic has no trailing number.
std::string offsetSemantic(const std::string& semantic, int offset);

} // namespace cgc::ir::passes
