// WidenVaryings (ir/passes/widen_varyings.h): Cg snippets lowered to IR, the pass run alone
// (scalarFog as the GLSL backend sets it for the fixed-function interface), the printed module
// compared before and after, and the result verified. One test builds its IR by hand (see its
// comment): lowering never writes a stage output piecewise.
#include "ir/ir.h"
#include "ir/passes/widen_varyings.h"
#include "ir/printer.h"
#include "ir_fixtures.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using SK = ScalarKind;
using test::globalNamed;
using test::interfaceVar;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, WidenVaryingsPadsVertexOutputs) {
    // The Bank BRDF vertex program's interface: float4 POSITION in, float4 POSITION and float3
    // TEXCOORD0 out, written through the Cg entry's out parameters.
    auto l = lowerCg(R"(void main_v(float4 position : POSITION, out float4 oPosition : POSITION,
            out float3 worldPos : TEXCOORD0)
{
    oPosition = position;
    worldPos = position.xyz;
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find("%position = var in float4 @semantic(POSITION) @location(0)\n"
                          "%oPosition = var out float4 @builtin(position) @semantic(POSITION)\n"
                          "%worldPos = var out float3 @semantic(TEXCOORD0) @location(2)\n"),
              std::string::npos)
        << before;
    EXPECT_EQ(function(before, "main"), R"(func main() -> void {
  %1:float4 = load %position
  %oPosition.1 = var function float4
  %worldPos.1 = var function float3
  call main_v(%1, %oPosition.1, %worldPos.1)
  %2:float4 = load %oPosition.1
  store %oPosition, %2
  %3:float3 = load %worldPos.1
  store %worldPos, %3
  return
}
)");
    Instruction* worldPos = globalNamed(m, "worldPos");
    ASSERT_NE(worldPos, nullptr);

    passes::GlobalReplacements replaced;
    passes::WidenVaryingsConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::WidenVaryings(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    // The float3 varying is now a float4 written as float4(v, 1); the builtin POSITION output
    // and the float4 input are untouched; the Cg entry is copied unchanged.
    EXPECT_NE(after.find("%position = var in float4 @semantic(POSITION) @location(0)\n"
                         "%oPosition = var out float4 @builtin(position) @semantic(POSITION)\n"
                         "%worldPos = var out float4 @semantic(TEXCOORD0) @location(2)\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float4 = load %position
  %oPosition.1 = var function float4
  %worldPos.1 = var function float3
  call main_v(%1, %oPosition.1, %worldPos.1)
  %2:float4 = load %oPosition.1
  store %oPosition, %2
  %3:float3 = load %worldPos.1
  %4:float4 = construct %3, 1.0f
  store %worldPos, %4
  return
}
)");
    EXPECT_EQ(function(after, "main_v"), function(before, "main_v"));
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->first, worldPos);
    EXPECT_EQ(replaced.begin()->second->interface().semantic, "TEXCOORD0");
    EXPECT_EQ(replaced.begin()->second->interface().location, 2);
    EXPECT_TRUE(m.entryPoint() != nullptr);
    EXPECT_EQ(m.functions().size(), 2u);

    // Running it again changes nothing.
    EXPECT_FALSE(passes::WidenVaryings(m));
    EXPECT_EQ(l->text(), after);
}

TEST(IrPasses, WidenVaryingsPadsWithZeroZeroOne) {
    // float and half2 varyings get (0, 0, 1) and (0, 1) as the missing components.
    auto l = lowerCg(R"(void main_v(float4 p : POSITION, out float4 oPos : POSITION,
            out float c : COLOR0, out half2 t : TEXCOORD1)
{
    oPos = p;
    c = 0.5;
    t = half2(0.25, 0.75);
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::WidenVaryings(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%c = var out float4 @semantic(COLOR0) @location(0)\n"
                         "%t = var out half4 @semantic(TEXCOORD1) @location(3)\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float4 = load %p
  %oPos.1 = var function float4
  %c.1 = var function float
  %t.1 = var function half2
  call main_v(%1, %oPos.1, %c.1, %t.1)
  %2:float4 = load %oPos.1
  store %oPos, %2
  %3:float = load %c.1
  %4:float4 = construct %3, 0.0f, 0.0f, 1.0f
  store %c, %4
  %5:half2 = load %t.1
  %6:half4 = construct %5, 0.0h, 1.0h
  store %t, %6
  return
}
)");
}

TEST(IrPasses, WidenVaryingsReadsFirstComponentsInFragmentPrograms) {
    // float4 position : TEXCOORD0 is left alone; float3 normal : TEXCOORD1 reads .xyz of a
    // float4; WPOS (a builtin) and the COLOR output (not a varying) are left alone.
    auto l = lowerCg(R"(float3 main_f(float4 position : TEXCOORD0, float3 normal : TEXCOORD1,
              float2 wpos : WPOS) : COLOR
{
    return position.xyz + normal + wpos.xxy;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_EQ(function(before, "main"), R"(func main() -> void {
  %1:float4 = load %position
  %2:float3 = load %normal
  %3:float4 = load %wpos
  %4:float2 = swizzle %3 .xy
  %5:float3 = call main_f(%1, %2, %4)
  store %main_f_result, %5
  return
}
)");
    Instruction* normal = globalNamed(m, "normal");
    ASSERT_NE(normal, nullptr);
    passes::GlobalReplacements replaced;
    passes::WidenVaryingsConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::WidenVaryings(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float4 = load %position
  %2:float4 = load %normal
  %3:float3 = swizzle %2 .xyz
  %4:float4 = load %wpos
  %5:float2 = swizzle %4 .xy
  %6:float3 = call main_f(%1, %3, %5)
  store %main_f_result, %6
  return
}
)");
    EXPECT_EQ(function(after, "main_f"), function(before, "main_f"));
    for (const char* kept : {"%position = var in float4 @semantic(TEXCOORD0) @location(2)\n",
                             "%wpos = var in float4 @builtin(frag_coord) @semantic(WPOS)\n",
                             "%main_f_result = var out float3 @semantic(COLOR0) @location(0)\n"})
        EXPECT_NE(after.find(kept), std::string::npos) << kept << after;
    EXPECT_NE(after.find("%normal = var in float4 @semantic(TEXCOORD1) @location(3)\n"),
              std::string::npos)
        << after;
    // Only TEXCOORD1 was replaced.
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->first, normal);
}

TEST(IrPasses, WidenVaryingsLeavesIntegerAndWideVaryingsAlone) {
    // An int2 varying (no padding value GL would agree on), a float4 one, and a float3 vertex
    // attribute (not a varying).
    auto l = lowerCg(R"(void main_v(float4 p : POSITION, float3 n : NORMAL,
            out float4 oPos : POSITION, out int2 i : TEXCOORD0, out float4 wide : TEXCOORD1)
{
    oPos = p;
    i = int2(1, 2);
    wide = n.xyzz;
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_NE(before.find("%n = var in float3 @semantic(NORMAL)"), std::string::npos) << before;
    EXPECT_NE(before.find("%i = var out int2 @semantic(TEXCOORD0)"), std::string::npos) << before;
    EXPECT_FALSE(passes::WidenVaryings(*l->module));
    EXPECT_EQ(l->text(), before);
}

TEST(IrPasses, WidenVaryingsScalarFog) {
    // For gl_FogFragCoord targets FOG becomes a float: a float3 write keeps .x.
    auto l = lowerCg(R"(void main_v(float4 p : POSITION, out float4 oPos : POSITION,
            out float3 fog : FOG)
{
    oPos = p;
    fog = float3(0.5, 1, 2);
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_NE(before.find("%fog = var out float3 @semantic(FOG) @location(10)\n"),
              std::string::npos)
        << before;
    passes::WidenVaryingsConfig config;
    config.scalarFog = true;
    EXPECT_TRUE(passes::WidenVaryings(*l->module, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%fog = var out float @semantic(FOG) @location(10)\n"), std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float4 = load %p
  %oPos.1 = var function float4
  %fog.1 = var function float3
  call main_v(%1, %oPos.1, %fog.1)
  %2:float4 = load %oPos.1
  store %oPos, %2
  %3:float3 = load %fog.1
  %4:float = swizzle %3 .x
  store %fog, %4
  return
}
)");
}

// Builder-based: lowering hands the Cg entry a function local for each out parameter and copies
// it to the stage output once, at the end of main (and Cg has no global `out` variables, C5057),
// so only hand-built IR writes a stage output piecewise and returns in between.
TEST(IrPasses, WidenVaryingsUsesAShadowForPartialWrites) {
    // color.xyz = ...; color.w = 1 written straight into the output, then a return in a
    // branch: the float3 storage stays (as a private shadow) and is copied out, padded,
    // before every return of the entry point.
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f3 = T.vector(SK::Float, 3);
    Instruction* col = interfaceVar(m, "out_COLOR0", f3, AddressSpace::Output, "COLOR0", 0);
    Instruction* k = m.addGlobal("k", T.floatType(), AddressSpace::Uniform);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.storeSwizzle(col, {0, 1}, m.splatConstant(T.vector(SK::Float, 2), 0.5));
    Value* comp = b.access(col, {b.constInt(2)}, T.floatType());
    b.store(comp, b.load(k));
    Instruction* branch =
        b.ifElse(b.binary(BinaryOp::Greater, T.boolType(), b.load(k), b.constFloat(1)));
    b.setInsertBlock(branch->block(0));
    b.ret();
    b.setInsertBlock(main->body());
    b.store(comp, b.constFloat(0));
    EXPECT_TRUE(passes::WidenVaryings(m));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%k = var uniform float\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "%out_COLOR0.1 = var private float3\n"
                              "\n"
                              "func main() -> void {\n"
                              "  store_swizzle %out_COLOR0.1 .xy, float2(0.5, 0.5)\n"
                              "  %1:ptr<private, float> = access %out_COLOR0.1, 2i\n"
                              "  %2:float = load %k\n"
                              "  store %1, %2\n"
                              "  %3:float = load %k\n"
                              "  %4:bool = gt %3, 1.0f\n"
                              "  if %4 {\n"
                              "    %5:float3 = load %out_COLOR0.1\n"
                              "    %6:float4 = construct %5, 1.0f\n"
                              "    store %out_COLOR0, %6\n"
                              "    return\n"
                              "  } else {}\n"
                              "  store %1, 0.0f\n"
                              "  %7:float3 = load %out_COLOR0.1\n"
                              "  %8:float4 = construct %7, 1.0f\n"
                              "  store %out_COLOR0, %8\n"
                              "}\n"
                              "\n"
                              "entry main\n");
}

} // namespace
} // namespace cgc::ir
