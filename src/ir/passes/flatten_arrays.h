// FlattenArrays: arrays of arrays become one-dimensional arrays.
//
// Design: GLSL before 4.30 (and GLSL ES before 3.10) has only one-dimensional arrays, while
// Cg has arrays of arrays (`float a[2][3]`). This pass rewrites every array of arrays in the
// module -- module-scope variables (uniforms, statics), locals, parameters and return types,
// struct members -- as one array of the innermost element type, in row-major order: Cg's
// a[i][j] of `T a[N][M]` is element i * M + j of `T a[N * M]` (and a[i][j][k] of
// `T a[N][M][K]` is element (i * M + j) * K + k). The innermost element type is flattened
// in turn (a struct with an array-of-arrays member becomes a new struct of the same name).
//
// Uses are rewritten as follows (the values a pass sees are those of the old module):
//   - An index into an array of arrays that does not reach the innermost element (a[i] of
//     `float a[2][3]`) makes no code: it becomes a "view" of the flat storage (the flat
//     pointer or value, the offset of its first element, its Cg type). Further indices add
//     to the offset; the index that reaches an element accesses the flat array there, so
//     a[i][j] is one access at i * 3 + j (folded when both indices are constants).
//   - A view used as a whole (loaded, stored to, passed to a function, returned, an operand
//     of a constructor) is copied element by element: a load of a[1] builds
//     float[3](a[3], a[4], a[5]), a store to a[1] stores each element, a view passed to an
//     out/inout parameter goes through a temporary copied in before and out after the call.
//     A view of more than 16 elements (and a brace initialiser of more) is copied into a
//     temporary element by element instead, so that the code stays linear in its length.
//   - Brace initialisers and other constructors of arrays of arrays (`{{1, 2, 3}, {4, 5, 6}}`)
//     build the flat array from the elements of their rows.
//   - Whole-array loads, stores and copies of a flattened variable stay whole (float[6]).
//
// Reflection: a replaced uniform keeps its Cg name and UniformInfo (default values are
// already flattened in Cg element order, which is this layout); the emitted uniform is the
// flat array, so `uniform float a[2][3]` is reported as `a`, type float, array size 6, and a
// host sets Cg's a[i][j] at element i * 3 + j (docs/architecture.md, "Target passes").
//
// Every variable is flattened, stage inputs and outputs included (the GLSL backend refuses
// arrays of arrays there, as varyings must match between stages); unsized arrays of arrays
// are left alone. The caller keeps the flattened element
// count within its limits (the GLSL backend refuses more than 65536 elements). Returns true
// if the module changed.
#pragma once

#include "rebuild.h"

namespace cgc::ir::passes {

struct FlattenArraysConfig {
    GlobalReplacements* replaced = nullptr; // optional: old var -> new var
};

bool FlattenArrays(Module& m, const FlattenArraysConfig& config = {});

// The number of innermost elements of an array of arrays (1 for a non-array type; 0 when
// some dimension is unsized), saturating at INT64_MAX / 2.
long long flattenedLength(const Type* t);

} // namespace cgc::ir::passes
