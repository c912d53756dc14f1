// MatricesAsRowArrays (ir/passes/matrices_as_row_arrays.h): Cg snippets lowered to IR, the pass
// run with the config raise.cpp gives it (nonSquareFloat before GLSL 1.20 / ES 3.00, bool
// matrices only otherwise), the printed module compared before and after, and the result
// verified. A function returning a non-square matrix would return an array after the pass, so
// raise runs ReturnThroughOutParam first; the last test does the same.
#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/passes/return_through_out_param.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, MatricesAsRowArraysRewritesNonSquareMatrices) {
    // uniform float3x2 M: mul(M, v), mul(transpose(M), M) (a float2x2), M * k (componentwise,
    // with a splat), a row p[1] and an element s[2][1].
    auto l = lowerCg(R"(uniform float3x2 M;
uniform float k;
float4 main_f() : COLOR
{
    float3 a = mul(M, float2(1, 2));
    float2x2 p = mul(transpose(M), M);
    float3x2 s = M * k;
    return float4(p[1], s[2][1], a.x);
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find("%M = var uniform float3x2 @cgname(\"M\")\n"), std::string::npos)
        << before;
    EXPECT_EQ(function(before, "main_f"), R"(func main_f() -> float4 {
  %1:float3x2 = load %M
  %2:float3 = builtin mul#0 %1, float2(1, 2)
  %a = var function float3, %2
  %3:float3x2 = load %M
  %4:float2x3 = builtin transpose#0 %3
  %5:float3x2 = load %M
  %6:float2x2 = builtin mul#2 %4, %5
  %p = var function float2x2, %6
  %7:float3x2 = load %M
  %8:float = load %k
  %9:float3x2 = splat %8
  %10:float3x2 = mul %7, %9
  %s = var function float3x2, %10
  %11:ptr<function, float2> = access %p, 1i
  %12:float2 = load %11
  %13:ptr<function, float2> = access %s, 2i
  %14:ptr<function, float> = access %13, 1i
  %15:float = load %14
  %16:float3 = load %a
  %17:float = swizzle %16 .x
  %18:float4 = construct %12, %15, %17
  return %18
}
)");
    passes::GlobalReplacements replaced;
    passes::MatricesAsRowArraysConfig config;
    config.replaced = &replaced;
    config.nonSquareFloat = true; // GLSL 1.10
    EXPECT_TRUE(passes::MatricesAsRowArrays(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%M = var uniform float2[3] @cgname(\"M\")\n"), std::string::npos)
        << after;
    EXPECT_EQ(after.find("float3x2"), std::string::npos) << after;
    // mul(M, v): one dot product per row. transpose(M): row j gathers component j of every
    // row (kept as rows). mul(transpose(M), M): row i is the sum of M's rows scaled by row
    // i's components; the float2x2 result is a GLSL matrix built from its rows. M * k: the
    // splat and the product per row; [2][1] takes row 2's element 1.
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
  %1:float2[3] = load %M
  %2:float2 = access %1, 0i
  %3:float = builtin dot#0 %2, float2(1, 2)
  %4:float2 = access %1, 1i
  %5:float = builtin dot#0 %4, float2(1, 2)
  %6:float2 = access %1, 2i
  %7:float = builtin dot#0 %6, float2(1, 2)
  %8:float3 = construct %3, %5, %7
  %a = var function float3, %8
  %9:float2[3] = load %M
  %10:float2 = access %9, 0i
  %11:float = swizzle %10 .x
  %12:float2 = access %9, 1i
  %13:float = swizzle %12 .x
  %14:float2 = access %9, 2i
  %15:float = swizzle %14 .x
  %16:float3 = construct %11, %13, %15
  %17:float2 = access %9, 0i
  %18:float = swizzle %17 .y
  %19:float2 = access %9, 1i
  %20:float = swizzle %19 .y
  %21:float2 = access %9, 2i
  %22:float = swizzle %21 .y
  %23:float3 = construct %18, %20, %22
  %24:float2[3] = load %M
  %25:float = swizzle %16 .x
  %26:float2 = access %24, 0i
  %27:float2 = splat %25
  %28:float2 = mul %26, %27
  %29:float = swizzle %16 .y
  %30:float2 = access %24, 1i
  %31:float2 = splat %29
  %32:float2 = mul %30, %31
  %33:float = swizzle %16 .z
  %34:float2 = access %24, 2i
  %35:float2 = splat %33
  %36:float2 = mul %34, %35
  %37:float2 = add %28, %32
  %38:float2 = add %37, %36
  %39:float = swizzle %23 .x
  %40:float2 = access %24, 0i
  %41:float2 = splat %39
  %42:float2 = mul %40, %41
  %43:float = swizzle %23 .y
  %44:float2 = access %24, 1i
  %45:float2 = splat %43
  %46:float2 = mul %44, %45
  %47:float = swizzle %23 .z
  %48:float2 = access %24, 2i
  %49:float2 = splat %47
  %50:float2 = mul %48, %49
  %51:float2 = add %42, %46
  %52:float2 = add %51, %50
  %53:float2x2 = construct %38, %52
  %p = var function float2x2, %53
  %54:float2[3] = load %M
  %55:float = load %k
  %56:float2 = splat %55
  %57:float2 = splat %55
  %58:float2 = splat %55
  %59:float2 = access %54, 0i
  %60:float2 = mul %59, %56
  %61:float2 = access %54, 1i
  %62:float2 = mul %61, %57
  %63:float2 = access %54, 2i
  %64:float2 = mul %63, %58
  %65:float2[3] = construct %60, %62, %64
  %s = var function float2[3], %65
  %66:ptr<function, float2> = access %p, 1i
  %67:float2 = load %66
  %68:ptr<function, float2> = access %s, 2i
  %69:ptr<function, float> = access %68, 1i
  %70:float = load %69
  %71:float3 = load %a
  %72:float = swizzle %71 .x
  %73:float4 = construct %67, %70, %72
  return %73
}
)");
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->second->type()->element()->str(), "float2[3]");
    EXPECT_EQ(replaced.begin()->second->uniform().cgName, "M");
    EXPECT_FALSE(passes::MatricesAsRowArrays(m));
    EXPECT_EQ(l->text(), after);
}

// Bool matrices are arrays of bool rows on every target (GLSL and SPIR-V have none); the
// bool-only mode (GLSL 1.20+, SPIR-V) leaves float matrices, square or not, as they are.
TEST(IrPasses, MatricesAsRowArraysBoolOnlyModeRewritesBoolMatricesOnly) {
    auto l = lowerCg(R"(uniform float3x2 A;
static bool3x2 flags;
float4 main_f() : COLOR
{
    flags = A < A * 2;
    return flags[2][1] ? A[0].xyxy : 0;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find("%flags = var private bool3x2\n"), std::string::npos) << before;
    EXPECT_NE(before.find("%4:bool3x2 = lt %1, %3\n"), std::string::npos) << before;
    passes::MatricesAsRowArraysConfig config;
    config.nonSquareFloat = false;
    EXPECT_TRUE(passes::MatricesAsRowArrays(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%flags = var private bool2[3]\n"), std::string::npos) << after;
    EXPECT_NE(after.find("%A = var uniform float3x2 @cgname(\"A\")\n"), std::string::npos) << after;
    EXPECT_EQ(after.find("bool3x2"), std::string::npos) << after;
    // The comparison is made per row, the float matrix's rows read by access, and the rows
    // gathered into the bool2[3]; flags[2][1] reads the same element as before.
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
  %1:float3x2 = load %A
  %2:float3x2 = load %A
  %3:float3x2 = mul %2, float3x2(2, 2, 2, 2, 2, 2)
  %4:float2 = access %3, 0i
  %5:float2 = access %1, 0i
  %6:bool2 = lt %5, %4
  %7:float2 = access %3, 1i
  %8:float2 = access %1, 1i
  %9:bool2 = lt %8, %7
  %10:float2 = access %3, 2i
  %11:float2 = access %1, 2i
  %12:bool2 = lt %11, %10
  %13:bool2[3] = construct %6, %9, %12
  store %flags, %13
  %14:ptr<private, bool2> = access %flags, 2i
  %15:ptr<private, bool> = access %14, 1i
  %16:bool = load %15
  %17:ptr<uniform, float2> = access %A, 0i
  %18:float2 = load %17
  %19:float4 = swizzle %18 .xyxy
  %20:float4 = select %16, %19, float4(0, 0, 0, 0)
  return %20
}
)");
    EXPECT_FALSE(passes::MatricesAsRowArrays(m, config));
    EXPECT_EQ(l->text(), after);
    // The default mode rewrites the non-square float matrix too.
    EXPECT_TRUE(passes::MatricesAsRowArrays(m));
    EXPECT_EQ(l->verifierErrors(), "");
    after = l->text();
    EXPECT_NE(after.find("%A = var uniform float2[3] @cgname(\"A\")\n"), std::string::npos)
        << after;
    EXPECT_EQ(after.find("float3x2"), std::string::npos) << after;
}

TEST(IrPasses, MatricesAsRowArraysAfterReturnThroughOutParam) {
    // twice returns a float3x2: raise (GLSL 1.10) first makes it return through an out
    // parameter, which then becomes a float2[3] like every other value of the type.
    auto l = lowerCg(R"(uniform float3x2 M;
float3x2 twice(float3x2 x) { return x * 2; }
float4 main_f() : COLOR
{
    float3x2 t = twice(M);
    return t[0].xyxy;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    passes::ReturnThroughOutParamConfig rc;
    rc.rewrite = [](const Type* rt) {
        return (rt->isStruct() && passes::holdsArray(rt)) || passes::holdsRowArrayMatrix(rt) ||
               passes::holdsBoolMatrix(rt);
    };
    EXPECT_TRUE(passes::ReturnThroughOutParam(m, rc));
    std::string before = l->text();
    EXPECT_EQ(function(before, "twice"),
              R"(func twice(%x: float3x2, %result: ptr<function, float3x2> out) -> void {
  %1:float3x2 = mul %x, float3x2(2, 2, 2, 2, 2, 2)
  store %result, %1
  return
}
)");
    passes::MatricesAsRowArraysConfig config;
    config.nonSquareFloat = true;
    EXPECT_TRUE(passes::MatricesAsRowArrays(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "twice"),
              R"(func twice(%x: float2[3], %result: ptr<function, float2[3]> out) -> void {
  %1:float2 = access %x, 0i
  %2:float2 = mul %1, float2(2, 2)
  %3:float2 = access %x, 1i
  %4:float2 = mul %3, float2(2, 2)
  %5:float2 = access %x, 2i
  %6:float2 = mul %5, float2(2, 2)
  %7:float2[3] = construct %2, %4, %6
  store %result, %7
  return
}
)");
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
  %1:float2[3] = load %M
  %twice_result = var function float2[3]
  call twice(%1, %twice_result)
  %2:float2[3] = load %twice_result
  %t = var function float2[3], %2
  %3:ptr<function, float2> = access %t, 0i
  %4:float2 = load %3
  %5:float4 = swizzle %4 .xyxy
  return %5
}
)");
    EXPECT_EQ(after.find("float3x2"), std::string::npos) << after;
}

} // namespace
} // namespace cgc::ir
