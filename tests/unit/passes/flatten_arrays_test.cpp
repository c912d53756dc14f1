// FlattenArrays (ir/passes/flatten_arrays.h): a Cg snippet lowered to IR, the pass run alone
// (GLSL before 4.30 runs it; nothing before it in raise.cpp touches this program), the printed
// module compared before and after, and the result verified.
#include "ir/passes/flatten_arrays.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

using test::globalNamed;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, FlattenArraysMakesOneDimensionalArrays) {
    // A uniform float[2][3] with a default, a function taking one whole and reading a row of
    // it, a local with a brace initialiser, a constant grid[1][2], a row read grid[k], a row
    // store a[1] = r and a dynamic a[k][2].
    auto l = lowerCg(R"(uniform float grid[2][3] = {{1, 2, 3}, {4, 5, 6}};
float rowSum(float g[2][3], int i)
{
    float r[3] = g[i];
    return r[0] + r[1] + r[2];
}
float4 main_f() : COLOR
{
    float a[2][3] = {{1, 2, 3}, {4, 5, 6}};
    int k = (int)grid[1][2];
    float r[3] = grid[k];
    a[1] = r;
    return float4(a[k][2], rowSum(grid, k), 0, 1);
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find(
                  "%grid = var uniform float[2][3] @cgname(\"grid\") @default(1, 2, 3, 4, 5, 6)\n"),
              std::string::npos)
        << before;
    EXPECT_EQ(function(before, "rowSum"), R"(func rowSum(%g: float[2][3], %i: int) -> float {
  %1:float[3] = access %g, %i
  %r = var function float[3], %1
  %2:ptr<function, float> = access %r, 0i
  %3:float = load %2
  %4:ptr<function, float> = access %r, 1i
  %5:float = load %4
  %6:float = add %3, %5
  %7:ptr<function, float> = access %r, 2i
  %8:float = load %7
  %9:float = add %6, %8
  return %9
}
)");
    EXPECT_EQ(function(before, "main_f"), R"(func main_f() -> float4 {
  %1:float[3] = construct 1.0f, 2.0f, 3.0f
  %2:float[3] = construct 4.0f, 5.0f, 6.0f
  %3:float[2][3] = construct %1, %2
  %a = var function float[2][3], %3
  %4:ptr<uniform, float[3]> = access %grid, 1i
  %5:ptr<uniform, float> = access %4, 2i
  %6:float = load %5
  %7:int = convert %6
  %k = var function int, %7
  %8:int = load %k
  %9:ptr<uniform, float[3]> = access %grid, %8
  %10:float[3] = load %9
  %r = var function float[3], %10
  %11:ptr<function, float[3]> = access %a, 1i
  %12:float[3] = load %r
  store %11, %12
  %13:int = load %k
  %14:ptr<function, float[3]> = access %a, %13
  %15:ptr<function, float> = access %14, 2i
  %16:float = load %15
  %17:float[2][3] = load %grid
  %18:int = load %k
  %19:float = call rowSum(%17, %18)
  %20:float4 = construct %16, %19, 0.0f, 1.0f
  return %20
}
)");
    Instruction* grid = globalNamed(m, "grid");
    ASSERT_NE(grid, nullptr);

    passes::GlobalReplacements replaced;
    passes::FlattenArraysConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::FlattenArrays(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(
        after.find("%grid = var uniform float[6] @cgname(\"grid\") @default(1, 2, 3, 4, 5, 6)\n"),
        std::string::npos)
        << after;
    // g[i] of a parameter: its three elements at i * 3 + k, gathered into a float[3].
    EXPECT_EQ(function(after, "rowSum"), R"(func rowSum(%g: float[6], %i: int) -> float {
  %1:int = mul %i, 3i
  %2:float = access %g, %1
  %3:int = add %1, 1i
  %4:float = access %g, %3
  %5:int = add %1, 2i
  %6:float = access %g, %5
  %7:float[3] = construct %2, %4, %6
  %r = var function float[3], %7
  %8:ptr<function, float> = access %r, 0i
  %9:float = load %8
  %10:ptr<function, float> = access %r, 1i
  %11:float = load %10
  %12:float = add %9, %11
  %13:ptr<function, float> = access %r, 2i
  %14:float = load %13
  %15:float = add %12, %14
  return %15
}
)");
    // The brace initialiser takes its rows' elements (the row constructors are left unused);
    // grid[1][2] folds to element 5; grid[k] loads elements k * 3 + 0..2; a[1] = r stores
    // elements 3..5; a[k][2] is a[k * 3 + 2].
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
  %1:float[3] = construct 1.0f, 2.0f, 3.0f
  %2:float[3] = construct 4.0f, 5.0f, 6.0f
  %3:float[6] = construct 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f
  %a = var function float[6], %3
  %4:ptr<uniform, float> = access %grid, 5i
  %5:float = load %4
  %6:int = convert %5
  %k = var function int, %6
  %7:int = load %k
  %8:int = mul %7, 3i
  %9:ptr<uniform, float> = access %grid, %8
  %10:float = load %9
  %11:int = add %8, 1i
  %12:ptr<uniform, float> = access %grid, %11
  %13:float = load %12
  %14:int = add %8, 2i
  %15:ptr<uniform, float> = access %grid, %14
  %16:float = load %15
  %17:float[3] = construct %10, %13, %16
  %r = var function float[3], %17
  %18:float[3] = load %r
  %19:float = access %18, 0i
  %20:float = access %18, 1i
  %21:float = access %18, 2i
  %22:ptr<function, float> = access %a, 3i
  store %22, %19
  %23:ptr<function, float> = access %a, 4i
  store %23, %20
  %24:ptr<function, float> = access %a, 5i
  store %24, %21
  %25:int = load %k
  %26:int = mul %25, 3i
  %27:int = add %26, 2i
  %28:ptr<function, float> = access %a, %27
  %29:float = load %28
  %30:float[6] = load %grid
  %31:int = load %k
  %32:float = call rowSum(%30, %31)
  %33:float4 = construct %29, %32, 0.0f, 1.0f
  return %33
}
)");
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->first, grid);
    const Instruction* now = replaced.begin()->second;
    EXPECT_EQ(now->type()->element()->str(), "float[6]");
    EXPECT_EQ(now->uniform().cgName, "grid");
    EXPECT_EQ(now->uniform().defaultValue, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    // Nothing left to flatten.
    EXPECT_FALSE(passes::FlattenArrays(m));
    EXPECT_EQ(l->text(), after);
}

} // namespace
} // namespace cgc::ir
