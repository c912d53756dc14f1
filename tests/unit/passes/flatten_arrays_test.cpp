// FlattenArrays (ir/passes/flatten_arrays.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/flatten_arrays.h"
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

// A uniform float[2][3], a function taking one and returning a row, a local with a brace
// initialiser, a row store, a constant and a dynamic a[i][j].
struct GridFixture {
    Module m{Stage::Fragment};
    Instruction* grid = nullptr;
    GridFixture() {
        TypeTable& T = m.types();
        const Type* f = T.floatType();
        const Type* row = T.array(f, 3);
        const Type* g23 = T.array(row, 2);
        grid = m.addGlobal("grid", g23, AddressSpace::Uniform);
        m.uniformOf(grid).cgName = "grid";
        m.uniformOf(grid).defaultValue = {1, 2, 3, 4, 5, 6};
        Instruction* out = interfaceVar(m, "out_COLOR0", T.vector(SK::Float, 4),
                                        AddressSpace::Output, "COLOR0", 0);
        Function* rowOf = m.createFunction(
            "rowOf", row, {{g23, ParamDirection::In}, {T.intType(), ParamDirection::In}},
            {"g", "i"});
        Builder b(m);
        b.setInsertBlock(rowOf->body());
        b.ret(b.access(rowOf->params()[0], {rowOf->params()[1]}, row));
        Function* main = m.createFunction("main", T.voidType(), {}, {});
        m.setEntryPoint(main);
        b.setInsertBlock(main->body());
        Value* r0 = b.construct(row, {b.constFloat(1), b.constFloat(2), b.constFloat(3)});
        Value* r1 = b.construct(row, {b.constFloat(4), b.constFloat(5), b.constFloat(6)});
        Instruction* a = b.var("a", g23, b.construct(g23, {r0, r1}));
        Value* g = b.load(grid);
        Value* k =
            b.convert(T.intType(), b.load(b.access(grid, {b.constInt(1), b.constInt(2)}, f)));
        Value* rowValue = b.call(rowOf, {g, k}); // before the access, on every compiler
        b.store(b.access(a, {b.constInt(1)}, row), rowValue);
        Value* p = b.access(b.access(a, {k}, row), {b.constInt(2)}, f);
        b.store(out, b.splat(T.vector(SK::Float, 4), b.load(p)));
        b.ret();
    }
};

TEST(IrPasses, FlattenArraysMakesOneDimensionalArrays) {
    GridFixture f;
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m),
              "stage fragment\n"
              "\n"
              "%grid = var uniform float[2][3] @cgname(\"grid\") @default(1, 2, 3, 4, 5, 6)\n"
              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
              "\n"
              "func rowOf(%g: float[2][3], %i: int) -> float[3] {\n"
              "  %1:float[3] = access %g, %i\n"
              "  return %1\n"
              "}\n"
              "\n"
              "func main() -> void {\n"
              "  %1:float[3] = construct 1.0f, 2.0f, 3.0f\n"
              "  %2:float[3] = construct 4.0f, 5.0f, 6.0f\n"
              "  %3:float[2][3] = construct %1, %2\n"
              "  %a = var function float[2][3], %3\n"
              "  %4:float[2][3] = load %grid\n"
              "  %5:ptr<uniform, float> = access %grid, 1i, 2i\n"
              "  %6:float = load %5\n"
              "  %7:int = convert %6\n"
              "  %8:float[3] = call rowOf(%4, %7)\n"
              "  %9:ptr<function, float[3]> = access %a, 1i\n"
              "  store %9, %8\n"
              "  %10:ptr<function, float[3]> = access %a, %7\n"
              "  %11:ptr<function, float> = access %10, 2i\n"
              "  %12:float = load %11\n"
              "  %13:float4 = splat %12\n"
              "  store %out_COLOR0, %13\n"
              "  return\n"
              "}\n"
              "\n"
              "entry main\n");
    passes::GlobalReplacements replaced;
    passes::FlattenArraysConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::FlattenArrays(f.m, config));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m),
              "stage fragment\n"
              "\n"
              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
              "%grid = var uniform float[6] @cgname(\"grid\") @default(1, 2, 3, 4, 5, 6)\n"
              "\n"
              // g[i] passed on as a whole: its three elements at i * 3 + k.
              "func rowOf(%g: float[6], %i: int) -> float[3] {\n"
              "  %1:int = mul %i, 3i\n"
              "  %2:float = access %g, %1\n"
              "  %3:int = add %1, 1i\n"
              "  %4:float = access %g, %3\n"
              "  %5:int = add %1, 2i\n"
              "  %6:float = access %g, %5\n"
              "  %7:float[3] = construct %2, %4, %6\n"
              "  return %7\n"
              "}\n"
              "\n"
              // The brace initialiser takes its rows' elements (the row constructors are
              // left unused); grid[1][2] folds to element 5; a[1] = row stores elements 3..5;
              // a[k][2] is a[k * 3 + 2].
              "func main() -> void {\n"
              "  %1:float[3] = construct 1.0f, 2.0f, 3.0f\n"
              "  %2:float[3] = construct 4.0f, 5.0f, 6.0f\n"
              "  %3:float[6] = construct 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f\n"
              "  %a = var function float[6], %3\n"
              "  %4:float[6] = load %grid\n"
              "  %5:ptr<uniform, float> = access %grid, 5i\n"
              "  %6:float = load %5\n"
              "  %7:int = convert %6\n"
              "  %8:float[3] = call rowOf(%4, %7)\n"
              "  %9:float = access %8, 0i\n"
              "  %10:float = access %8, 1i\n"
              "  %11:float = access %8, 2i\n"
              "  %12:ptr<function, float> = access %a, 3i\n"
              "  store %12, %9\n"
              "  %13:ptr<function, float> = access %a, 4i\n"
              "  store %13, %10\n"
              "  %14:ptr<function, float> = access %a, 5i\n"
              "  store %14, %11\n"
              "  %15:int = mul %7, 3i\n"
              "  %16:int = add %15, 2i\n"
              "  %17:ptr<function, float> = access %a, %16\n"
              "  %18:float = load %17\n"
              "  %19:float4 = splat %18\n"
              "  store %out_COLOR0, %19\n"
              "  return\n"
              "}\n"
              "\n"
              "entry main\n");
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->first, f.grid);
    const Instruction* now = replaced.begin()->second;
    EXPECT_EQ(now->type()->element()->str(), "float[6]");
    EXPECT_EQ(now->uniform().cgName, "grid");
    EXPECT_EQ(now->uniform().defaultValue, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    // Nothing left to flatten.
    EXPECT_FALSE(passes::FlattenArrays(f.m));
}

} // namespace
} // namespace cgc::ir
