// SplitInterfaceSlots (ir/passes/split_interface_slots.h): a Cg snippet lowered to IR, the pass
// run alone (its default config splits every splittable variable; the GLSL backend selects those
// of the fixed-function interface), the printed module compared before and after, and the
// result verified.
#include "ir/passes/split_interface_slots.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using test::globalNamed;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, SplitInterfaceSlotsGivesEachRowAndElementASemantic) {
    // A float4[2] input at TEXCOORD4 and a float3x3 output at TEXCOORD1: one variable per
    // element / row on TEXCOORD4..5 / TEXCOORD1..3, copied through a private variable of the
    // old type at the entry's start (inputs) and before its return (outputs).
    auto l = lowerCg(R"(void main_v(float4 t[2] : TEXCOORD4, float4 p : POSITION,
            out float4 oPos : POSITION, out float3x3 m : TEXCOORD1)
{
    oPos = p;
    float4 e = t[1];
    m = float3x3(e.xyz, e.yzx, e.zxy);
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find("%t = var in float4[2] @semantic(TEXCOORD4) @location(12)\n"
                          "%p = var in float4 @semantic(POSITION) @location(0)\n"
                          "%oPos = var out float4 @builtin(position) @semantic(POSITION)\n"
                          "%m = var out float3x3 @semantic(TEXCOORD1) @location(3)\n"),
              std::string::npos)
        << before;
    EXPECT_EQ(function(before, "main"), R"(func main() -> void {
  %1:float4[2] = load %t
  %2:float4 = load %p
  %oPos.1 = var function float4
  %m.1 = var function float3x3
  call main_v(%1, %2, %oPos.1, %m.1)
  %3:float4 = load %oPos.1
  store %oPos, %3
  %4:float3x3 = load %m.1
  store %m, %4
  return
}
)");
    Instruction* in = globalNamed(m, "t");
    Instruction* out = globalNamed(m, "m");
    ASSERT_TRUE(in && out);

    passes::GlobalReplacements replaced;
    passes::SplitInterfaceConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::SplitInterfaceSlots(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%p = var in float4 @semantic(POSITION) @location(0)\n"
                         "%oPos = var out float4 @builtin(position) @semantic(POSITION)\n"
                         "%t_0 = var in float4 @semantic(TEXCOORD4) @location(12)\n"
                         "%t_1 = var in float4 @semantic(TEXCOORD5) @location(13)\n"
                         "%t = var private float4[2]\n"
                         "%m_0 = var out float3 @semantic(TEXCOORD1) @location(3)\n"
                         "%m_1 = var out float3 @semantic(TEXCOORD2) @location(4)\n"
                         "%m_2 = var out float3 @semantic(TEXCOORD3) @location(5)\n"
                         "%m = var private float3x3\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float4 = load %t_0
  %2:ptr<private, float4> = access %t, 0i
  store %2, %1
  %3:float4 = load %t_1
  %4:ptr<private, float4> = access %t, 1i
  store %4, %3
  %5:float4[2] = load %t
  %6:float4 = load %p
  %oPos.1 = var function float4
  %m.1 = var function float3x3
  call main_v(%5, %6, %oPos.1, %m.1)
  %7:float4 = load %oPos.1
  store %oPos, %7
  %8:float3x3 = load %m.1
  store %m, %8
  %9:ptr<private, float3> = access %m, 0i
  %10:float3 = load %9
  store %m_0, %10
  %11:ptr<private, float3> = access %m, 1i
  %12:float3 = load %11
  store %m_1, %12
  %13:ptr<private, float3> = access %m, 2i
  %14:float3 = load %13
  store %m_2, %14
  return
}
)");
    EXPECT_EQ(function(after, "main_v"), function(before, "main_v"));
    ASSERT_EQ(replaced.size(), 2u);
    EXPECT_EQ(replaced[in]->interface().semantic, "TEXCOORD4");
    EXPECT_EQ(replaced[out]->interface().semantic, "TEXCOORD1");
    EXPECT_FALSE(passes::SplitInterfaceSlots(m)); // nothing left to split
    EXPECT_EQ(l->text(), after);
}

TEST(IrPasses, SplitInterfaceSlotsCountsSlotsAndOffsetsSemantics) {
    TypeTable T;
    EXPECT_EQ(passes::offsetSemantic("TEXCOORD1", 2), "TEXCOORD3");
    EXPECT_EQ(passes::offsetSemantic("NORMAL", 1), "");
    EXPECT_EQ(passes::interfaceSlotCount(T.array(T.matrix(ScalarKind::Float, 3, 3), 2)), 6);
}

} // namespace
} // namespace cgc::ir
