// SplitInterfaceSlots (ir/passes/split_interface_slots.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/split_interface_slots.h"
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

TEST(IrPasses, SplitInterfaceSlotsGivesEachRowAndElementASemantic) {
    // A float3x3 output at TEXCOORD1 and a float4[2] input at TEXCOORD4 (location 6): one
    // variable per row / element on TEXCOORD1..3 / TEXCOORD4..5, copied through a private
    // variable of the old type at the entry's start (inputs) and before its return (outputs).
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    const Type* m3 = T.matrix(SK::Float, 3, 3);
    Instruction* in =
        interfaceVar(m, "in_TEXCOORD4", T.array(f4, 2), AddressSpace::Input, "TEXCOORD4", 6);
    Instruction* out = interfaceVar(m, "out_TEXCOORD1", m3, AddressSpace::Output, "TEXCOORD1");
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    Value* e1 = b.load(b.access(in, {b.constInt(1)}, f4));
    b.store(out, b.construct(m3, {b.swizzle(e1, {0, 1, 2}), b.swizzle(e1, {1, 2, 0}),
                                  b.swizzle(e1, {2, 0, 1})}));
    b.ret();
    EXPECT_VALID(m);

    passes::GlobalReplacements replaced;
    passes::SplitInterfaceConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::SplitInterfaceSlots(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%in_TEXCOORD4_0 = var in float4 @semantic(TEXCOORD4) @location(6)\n"
                              "%in_TEXCOORD4_1 = var in float4 @semantic(TEXCOORD5) @location(7)\n"
                              "%in_TEXCOORD4 = var private float4[2]\n"
                              "%out_TEXCOORD1_0 = var out float3 @semantic(TEXCOORD1)\n"
                              "%out_TEXCOORD1_1 = var out float3 @semantic(TEXCOORD2)\n"
                              "%out_TEXCOORD1_2 = var out float3 @semantic(TEXCOORD3)\n"
                              "%out_TEXCOORD1 = var private float3x3\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:float4 = load %in_TEXCOORD4_0\n"
                              "  %2:ptr<private, float4> = access %in_TEXCOORD4, 0i\n"
                              "  store %2, %1\n"
                              "  %3:float4 = load %in_TEXCOORD4_1\n"
                              "  %4:ptr<private, float4> = access %in_TEXCOORD4, 1i\n"
                              "  store %4, %3\n"
                              "  %5:ptr<private, float4> = access %in_TEXCOORD4, 1i\n"
                              "  %6:float4 = load %5\n"
                              "  %7:float3 = swizzle %6 .xyz\n"
                              "  %8:float3 = swizzle %6 .yzx\n"
                              "  %9:float3 = swizzle %6 .zxy\n"
                              "  %10:float3x3 = construct %7, %8, %9\n"
                              "  store %out_TEXCOORD1, %10\n"
                              "  %11:ptr<private, float3> = access %out_TEXCOORD1, 0i\n"
                              "  %12:float3 = load %11\n"
                              "  store %out_TEXCOORD1_0, %12\n"
                              "  %13:ptr<private, float3> = access %out_TEXCOORD1, 1i\n"
                              "  %14:float3 = load %13\n"
                              "  store %out_TEXCOORD1_1, %14\n"
                              "  %15:ptr<private, float3> = access %out_TEXCOORD1, 2i\n"
                              "  %16:float3 = load %15\n"
                              "  store %out_TEXCOORD1_2, %16\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    ASSERT_EQ(replaced.size(), 2u);
    EXPECT_EQ(replaced[in]->interface().semantic, "TEXCOORD4");
    EXPECT_EQ(replaced[out]->interface().semantic, "TEXCOORD1");
    EXPECT_FALSE(passes::SplitInterfaceSlots(m)); // nothing left to split

    EXPECT_EQ(passes::offsetSemantic("TEXCOORD1", 2), "TEXCOORD3");
    EXPECT_EQ(passes::offsetSemantic("NORMAL", 1), "");
    EXPECT_EQ(passes::interfaceSlotCount(T.array(m3, 2)), 6);
}

} // namespace
} // namespace cgc::ir
