// MatricesAsRowArrays (ir/passes/matrices_as_row_arrays.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "ir_fixtures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

using SK = ScalarKind;
using test::interfaceVar;

TEST(IrPasses, MatricesAsRowArraysRewritesNonSquareMatrices) {
    // uniform float3x2 M; mul(M, v), transpose(M), mul(transpose(M), M) (a float2x2),
    // M * 2 (componentwise, with a splat) and M's element [2][1].
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f = T.floatType();
    const Type* f2 = T.vector(SK::Float, 2);
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    const Type* m32 = T.matrix(SK::Float, 3, 2);
    const Type* m23 = T.matrix(SK::Float, 2, 3);
    const Type* m22 = T.matrix(SK::Float, 2, 2);
    Instruction* u = m.addGlobal("M", m32, AddressSpace::Uniform);
    m.uniformOf(u).cgName = "M";
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    Value* M = b.load(u);
    Value* a = b.builtin(BuiltinFn::Mul, 0, f3, {M, m.constant(f2, {1, 2})});
    Value* t = b.builtin(BuiltinFn::Transpose, 0, m23, {M});
    Value* p = b.builtin(BuiltinFn::Mul, 2, m22, {t, M});
    Value* s = b.binary(BinaryOp::Mul, m32, M, b.splat(m32, b.constFloat(2)));
    Value* x = b.access(s, {b.constInt(2), b.constInt(1)}, f);
    Value* y = b.access(p, {b.constInt(1)}, f2);
    b.store(out, b.construct(f4, {y, x, b.swizzle(a, {0})}));
    b.ret();
    EXPECT_VALID(m);
    passes::GlobalReplacements replaced;
    passes::MatricesAsRowArraysConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::MatricesAsRowArrays(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m),
              "stage fragment\n"
              "\n"
              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
              "%M = var uniform float2[3] @cgname(\"M\")\n"
              "\n"
              "func main() -> void {\n"
              // mul(M, v): one dot product per row.
              "  %1:float2[3] = load %M\n"
              "  %2:float2 = access %1, 0i\n"
              "  %3:float = builtin dot#0 %2, float2(1, 2)\n"
              "  %4:float2 = access %1, 1i\n"
              "  %5:float = builtin dot#0 %4, float2(1, 2)\n"
              "  %6:float2 = access %1, 2i\n"
              "  %7:float = builtin dot#0 %6, float2(1, 2)\n"
              "  %8:float3 = construct %3, %5, %7\n"
              // transpose(M): row j gathers component j of every row (kept as rows).
              "  %9:float2 = access %1, 0i\n"
              "  %10:float = swizzle %9 .x\n"
              "  %11:float2 = access %1, 1i\n"
              "  %12:float = swizzle %11 .x\n"
              "  %13:float2 = access %1, 2i\n"
              "  %14:float = swizzle %13 .x\n"
              "  %15:float3 = construct %10, %12, %14\n"
              "  %16:float2 = access %1, 0i\n"
              "  %17:float = swizzle %16 .y\n"
              "  %18:float2 = access %1, 1i\n"
              "  %19:float = swizzle %18 .y\n"
              "  %20:float2 = access %1, 2i\n"
              "  %21:float = swizzle %20 .y\n"
              "  %22:float3 = construct %17, %19, %21\n"
              // mul(transpose(M), M): row i is the sum of M's rows scaled by row i's
              // components; the float2x2 result is a GLSL matrix built from its rows.
              "  %23:float = swizzle %15 .x\n"
              "  %24:float2 = access %1, 0i\n"
              "  %25:float2 = splat %23\n"
              "  %26:float2 = mul %24, %25\n"
              "  %27:float = swizzle %15 .y\n"
              "  %28:float2 = access %1, 1i\n"
              "  %29:float2 = splat %27\n"
              "  %30:float2 = mul %28, %29\n"
              "  %31:float = swizzle %15 .z\n"
              "  %32:float2 = access %1, 2i\n"
              "  %33:float2 = splat %31\n"
              "  %34:float2 = mul %32, %33\n"
              "  %35:float2 = add %26, %30\n"
              "  %36:float2 = add %35, %34\n"
              "  %37:float = swizzle %22 .x\n"
              "  %38:float2 = access %1, 0i\n"
              "  %39:float2 = splat %37\n"
              "  %40:float2 = mul %38, %39\n"
              "  %41:float = swizzle %22 .y\n"
              "  %42:float2 = access %1, 1i\n"
              "  %43:float2 = splat %41\n"
              "  %44:float2 = mul %42, %43\n"
              "  %45:float = swizzle %22 .z\n"
              "  %46:float2 = access %1, 2i\n"
              "  %47:float2 = splat %45\n"
              "  %48:float2 = mul %46, %47\n"
              "  %49:float2 = add %40, %44\n"
              "  %50:float2 = add %49, %48\n"
              "  %51:float2x2 = construct %36, %50\n"
              // M * 2: the splat and the product per row; [2][1] takes row 2's .y.
              "  %52:float2 = splat 2.0f\n"
              "  %53:float2 = splat 2.0f\n"
              "  %54:float2 = splat 2.0f\n"
              "  %55:float2 = access %1, 0i\n"
              "  %56:float2 = mul %55, %52\n"
              "  %57:float2 = access %1, 1i\n"
              "  %58:float2 = mul %57, %53\n"
              "  %59:float2 = access %1, 2i\n"
              "  %60:float2 = mul %59, %54\n"
              "  %61:float = access %60, 1i\n"
              "  %62:float2 = access %51, 1i\n"
              "  %63:float = swizzle %8 .x\n"
              "  %64:float4 = construct %62, %61, %63\n"
              "  store %out_COLOR0, %64\n"
              "  return\n"
              "}\n"
              "\n"
              "entry main\n");
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->second->type()->element()->str(), "float2[3]");
    EXPECT_EQ(replaced.begin()->second->uniform().cgName, "M");
    EXPECT_FALSE(passes::MatricesAsRowArrays(m));
}

// Bool matrices are arrays of bool rows on every target (GLSL and SPIR-V have none); the
// bool-only mode (GLSL 1.20+, SPIR-V) leaves float matrices, square or not, as they are.
TEST(IrPasses, MatricesAsRowArraysBoolOnlyModeRewritesBoolMatricesOnly) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    const Type* b2 = T.vector(SK::Bool, 2);
    const Type* b32 = T.matrix(SK::Bool, 3, 2);
    const Type* m32 = T.matrix(SK::Float, 3, 2);
    Instruction* a = m.addGlobal("A", m32, AddressSpace::Uniform);
    m.uniformOf(a).cgName = "A";
    Instruction* flags = m.addGlobal("flags", b32, AddressSpace::Private);
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    // flags = A < A * 2 (componentwise, a bool3x2); out = flags[2][1] ? A[0].xyxy : 0.
    Value* A = b.load(a);
    Value* twice = b.binary(BinaryOp::Mul, m32, A, b.splat(m32, b.constFloat(2)));
    b.store(flags, b.binary(BinaryOp::Less, b32, A, twice));
    Value* row = b.access(b.load(flags), {b.constInt(2)}, b2);
    Value* pick = b.access(row, {b.constInt(1)}, T.boolType());
    Value* r0 = b.access(A, {b.constInt(0)}, T.vector(SK::Float, 2));
    b.store(out, b.select(pick, b.construct(f4, {r0, r0}), m.splatConstant(f4, 0.0)));
    b.ret();
    EXPECT_VALID(m);
    passes::MatricesAsRowArraysConfig config;
    config.nonSquareFloat = false;
    EXPECT_TRUE(passes::MatricesAsRowArrays(m, config));
    EXPECT_VALID(m);
    std::string text = printModule(m);
    EXPECT_NE(text.find("%flags = var private bool2[3]"), std::string::npos) << text;
    EXPECT_NE(text.find("%A = var uniform float3x2"), std::string::npos) << text;
    // The comparison is made per row, the float matrix's rows read by access.
    EXPECT_NE(text.find(":bool2 = lt "), std::string::npos) << text;
    EXPECT_EQ(text.find("bool3x2"), std::string::npos) << text;
    EXPECT_FALSE(passes::MatricesAsRowArrays(m, config));
    // The default mode rewrites the non-square float matrix too.
    EXPECT_TRUE(passes::MatricesAsRowArrays(m));
    EXPECT_NE(printModule(m).find("%A = var uniform float2[3]"), std::string::npos);
}

// ShadowSamplers: a uniform read by a compare lookup through a helper's parameter and a local
// sampler variable; every value carrying it becomes the depth-compare sampler type, the other
// sampler is left alone, and the module still verifies.

} // namespace
} // namespace cgc::ir
