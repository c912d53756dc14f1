// MatricesAsRowArrays: non-square matrices become arrays of their row vectors.
//
// Design: GLSL 1.10 has only the square matrices mat2, mat3 and mat4; Cg also has every
// RxC shape (float2x3, float4x3, ...). This pass replaces each float-like RxC matrix type
// with R != C (and R, C >= 2) by an array of its R rows, `floatC[R]`: Cg's float4x3 is
// stored as `vec3 m[4]` (m[i] is Cg row i, m[i][j] its element j). Square matrices stay
// GLSL matrices.
//
// Why rows and not a padded square matrix (float3x2 as a mat3 whose third column is 0):
//   - every Cg access pattern already goes through rows: M[i] and M[i][j] are the same
//     indices on the array, the lowering builds constructors, matrix swizzles (_m01),
//     casts and kind conversions from rows (src/sema/lower.cpp), so those need no rewrite;
//   - nothing has to keep padding at zero: with a padded matrix, componentwise `/`, exp()
//     and friends would put NaN or 1 into the padding and a later mul() would read it;
//   - a uniform is a plain `uniform vec3 m[4]` that a host fills row by row, Cg's own
//     element order (padding would change the uniform's size and layout);
//   - GLSL 1.10 has no matrix-from-matrix constructors to resize a padded square matrix
//     for mul(float2x3, float3x4), while the row form needs no resizing.
// The cost is that operators on whole matrices become one operation per row:
//   - componentwise Unary / Binary / Convert / Splat / Select: per row, rebuilt with Construct;
//   - mul(M, v) = (dot(M[0], v), ..., dot(M[R-1], v));
//   - mul(v, M) = M[0] * v.x + M[1] * v.y + ...;
//   - mul(A, B): row i = B[0] * A[i][0] + B[1] * A[i][1] + ... (a square result is a GLSL
//     matrix built from those rows, as lowering builds matrices);
//   - transpose(M): row j = (M[0][j], M[1][j], ...).
// Constants of these types are built from row constants where they are used; a module-scope
// static with a constant initializer is initialised by a store at the start of the entry
// point (GLSL 1.10 has no array initializers). An array of such matrices becomes an array of
// arrays (FlattenArrays then makes it one array: float3x2 a[4] is `vec2 a[12]`, row r of
// a[i] at i * 3 + r).
//
// Reflection: a replaced uniform keeps its Cg name and UniformInfo; the emitted uniform is
// the row array, so `uniform float3x2 m` is reported as `m`, type float2, array size 3, and
// its default value (row-major) is already in that element order.
//
// GLSL 1.10 functions cannot return arrays: the GLSL backend first makes functions returning
// such a matrix return it through an `out` parameter (return_through_out_param.h). Stage
// inputs/outputs of such a type are split per row (split_interface_slots.h) or refused (C3501)
// before this pass runs. Returns true if the module
// changed.
#pragma once

#include "rebuild.h"

namespace cgc::ir::passes {

// Bool matrices (`bool2x2`, any shape with both dimensions >= 2) become arrays of their bool
// rows on every target: neither GLSL nor SPIR-V has bool matrices (OpTypeMatrix takes float
// columns only). Cg gives them no arithmetic, so rows are all they need: construction,
// M[i], M[i][j], componentwise logic and comparisons, all()/any() of a row, conversions to
// and from float matrices (per row).
struct MatricesAsRowArraysConfig {
    GlobalReplacements* replaced = nullptr; // optional: old var -> new var
    // False: only bool matrices (GLSL 1.20+ and SPIR-V have the non-square float ones).
    bool nonSquareFloat = true;
};

bool MatricesAsRowArrays(Module& m, const MatricesAsRowArraysConfig& config = {});

// True for the types the pass replaces: float-like matrices with rows != cols, both >= 2.
bool isRowArrayMatrix(const Type* t);
// True if t is, or holds at any depth (array elements, struct members), such a matrix.
bool holdsRowArrayMatrix(const Type* t);
// True for bool matrices with both dimensions >= 2 (replaced on every target).
bool isBoolMatrix(const Type* t);
bool holdsBoolMatrix(const Type* t);

} // namespace cgc::ir::passes
