// WidenVaryings (ir/passes/widen_varyings.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/widen_varyings.h"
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

// The Bank BRDF vertex program's interface: float4 POSITION in, float4 POSITION and
// float3 TEXCOORD0 out, written through the Cg entry's out parameters.
struct VertexFixture {
    Module m{Stage::Vertex};
    Instruction* outTex = nullptr;
    VertexFixture() {
        TypeTable& T = m.types();
        const Type* f3 = T.vector(SK::Float, 3);
        const Type* f4 = T.vector(SK::Float, 4);
        Instruction* inPos = interfaceVar(m, "in_POSITION", f4, AddressSpace::Input, "POSITION", 0);
        Instruction* outPos = interfaceVar(m, "out_POSITION", f4, AddressSpace::Output, "POSITION",
                                           -1, BuiltinVar::Position);
        outTex = interfaceVar(m, "out_TEXCOORD0", f3, AddressSpace::Output, "TEXCOORD0", 2);
        Function* mainV =
            m.createFunction("main_v", T.voidType(),
                             {{f4, ParamDirection::In},
                              {T.pointer(f4, AddressSpace::Function), ParamDirection::Out},
                              {T.pointer(f3, AddressSpace::Function), ParamDirection::Out}},
                             {"position", "oPosition", "worldPos"});
        Builder b(m);
        b.setInsertBlock(mainV->body());
        b.store(mainV->params()[1], mainV->params()[0]);
        b.store(mainV->params()[2], b.swizzle(mainV->params()[0], {0, 1, 2}));
        b.ret();
        Function* main = m.createFunction("main", T.voidType(), {}, {});
        m.setEntryPoint(main);
        b.setInsertBlock(main->body());
        Instruction* oPos = b.var("oPosition", f4);
        Instruction* wp = b.var("worldPos", f3);
        b.call(mainV, {b.load(inPos), oPos, wp});
        b.store(outPos, b.load(oPos));
        b.store(outTex, b.load(wp));
        b.ret();
    }
};

const char* const kVertexCgEntry =
    "func main_v(%position: float4, %oPosition: ptr<function, float4> out, %worldPos: "
    "ptr<function, float3> out) -> void {\n"
    "  store %oPosition, %position\n"
    "  %1:float3 = swizzle %position .xyz\n"
    "  store %worldPos, %1\n"
    "  return\n"
    "}\n";

TEST(IrPasses, WidenVaryingsPadsVertexOutputs) {
    VertexFixture f;
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m),
              std::string("stage vertex\n"
                          "\n"
                          "%in_POSITION = var in float4 @semantic(POSITION) @location(0)\n"
                          "%out_POSITION = var out float4 @builtin(position) @semantic(POSITION)\n"
                          "%out_TEXCOORD0 = var out float3 @semantic(TEXCOORD0) @location(2)\n"
                          "\n") +
                  kVertexCgEntry +
                  "\n"
                  "func main() -> void {\n"
                  "  %oPosition = var function float4\n"
                  "  %worldPos = var function float3\n"
                  "  %1:float4 = load %in_POSITION\n"
                  "  call main_v(%1, %oPosition, %worldPos)\n"
                  "  %2:float4 = load %oPosition\n"
                  "  store %out_POSITION, %2\n"
                  "  %3:float3 = load %worldPos\n"
                  "  store %out_TEXCOORD0, %3\n"
                  "  return\n"
                  "}\n"
                  "\n"
                  "entry main\n");

    passes::GlobalReplacements replaced;
    passes::WidenVaryingsConfig config;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::WidenVaryings(f.m, config));
    EXPECT_VALID(f.m);
    // The float3 varying is now a float4 written as float4(v, 1); the builtin POSITION
    // output and the float4 input are untouched; the Cg entry is copied unchanged.
    EXPECT_EQ(printModule(f.m),
              std::string("stage vertex\n"
                          "\n"
                          "%in_POSITION = var in float4 @semantic(POSITION) @location(0)\n"
                          "%out_POSITION = var out float4 @builtin(position) @semantic(POSITION)\n"
                          "%out_TEXCOORD0 = var out float4 @semantic(TEXCOORD0) @location(2)\n"
                          "\n") +
                  kVertexCgEntry +
                  "\n"
                  "func main() -> void {\n"
                  "  %oPosition = var function float4\n"
                  "  %worldPos = var function float3\n"
                  "  %1:float4 = load %in_POSITION\n"
                  "  call main_v(%1, %oPosition, %worldPos)\n"
                  "  %2:float4 = load %oPosition\n"
                  "  store %out_POSITION, %2\n"
                  "  %3:float3 = load %worldPos\n"
                  "  %4:float4 = construct %3, 1.0f\n"
                  "  store %out_TEXCOORD0, %4\n"
                  "  return\n"
                  "}\n"
                  "\n"
                  "entry main\n");
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.begin()->first, f.outTex);
    EXPECT_EQ(replaced.begin()->second->interface().semantic, "TEXCOORD0");
    EXPECT_EQ(replaced.begin()->second->interface().location, 2);
    EXPECT_TRUE(f.m.entryPoint() != nullptr);
    EXPECT_EQ(f.m.functions().size(), 2u);

    // Running it again changes nothing.
    EXPECT_FALSE(passes::WidenVaryings(f.m));
}

TEST(IrPasses, WidenVaryingsPadsWithZeroZeroOne) {
    // float2 and float varyings get (0, 1) and (0, 0, 1) as the missing components.
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    Instruction* c0 =
        interfaceVar(m, "out_COLOR0", T.floatType(), AddressSpace::Output, "COLOR0", 0);
    Instruction* t1 = interfaceVar(m, "out_TEXCOORD1", T.vector(SK::Half, 2), AddressSpace::Output,
                                   "TEXCOORD1", 3);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.store(c0, b.constFloat(0.5));
    b.store(t1, m.constant(T.vector(SK::Half, 2), {0.25, 0.75}));
    b.ret();
    EXPECT_TRUE(passes::WidenVaryings(m));
    EXPECT_VALID(m);
    EXPECT_EQ(printFunction(*m.entryPoint()),
              "func main() -> void {\n"
              "  %1:float4 = construct 0.5f, 0.0f, 0.0f, 1.0f\n"
              "  store %out_COLOR0, %1\n"
              "  %2:half4 = construct half2(0.25, 0.75), 0.0h, 1.0h\n"
              "  store %out_TEXCOORD1, %2\n"
              "  return\n"
              "}\n");
}

TEST(IrPasses, WidenVaryingsReadsFirstComponentsInFragmentPrograms) {
    // float4 position : TEXCOORD0 is left alone; float3 normal : TEXCOORD1 reads .xyz of
    // a float4; WPOS (a builtin) and the COLOR output (not a varying) are left alone.
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    Instruction* t0 = interfaceVar(m, "in_TEXCOORD0", f4, AddressSpace::Input, "TEXCOORD0", 2);
    Instruction* t1 = interfaceVar(m, "in_TEXCOORD1", f3, AddressSpace::Input, "TEXCOORD1", 3);
    Instruction* wpos = interfaceVar(m, "in_WPOS", T.vector(SK::Float, 2), AddressSpace::Input,
                                     "WPOS", -1, BuiltinVar::FragCoord);
    Instruction* col = interfaceVar(m, "out_COLOR0", f3, AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    Value* p = b.swizzle(b.load(t0), {0, 1, 2});
    Value* n = b.load(t1);
    Value* w = b.swizzle(b.load(wpos), {0, 0, 1});
    Value* sum = b.binary(BinaryOp::Add, f3, b.binary(BinaryOp::Add, f3, p, n), w);
    b.store(col, sum);
    b.ret();
    std::string before = printFunction(*m.entryPoint());
    EXPECT_EQ(before, "func main() -> void {\n"
                      "  %1:float4 = load %in_TEXCOORD0\n"
                      "  %2:float3 = swizzle %1 .xyz\n"
                      "  %3:float3 = load %in_TEXCOORD1\n"
                      "  %4:float2 = load %in_WPOS\n"
                      "  %5:float3 = swizzle %4 .xxy\n"
                      "  %6:float3 = add %2, %3\n"
                      "  %7:float3 = add %6, %5\n"
                      "  store %out_COLOR0, %7\n"
                      "  return\n"
                      "}\n");
    EXPECT_TRUE(passes::WidenVaryings(m));
    EXPECT_VALID(m);
    EXPECT_EQ(printFunction(*m.entryPoint()), "func main() -> void {\n"
                                              "  %1:float4 = load %in_TEXCOORD0\n"
                                              "  %2:float3 = swizzle %1 .xyz\n"
                                              "  %3:float4 = load %in_TEXCOORD1\n"
                                              "  %4:float3 = swizzle %3 .xyz\n"
                                              "  %5:float2 = load %in_WPOS\n"
                                              "  %6:float3 = swizzle %5 .xxy\n"
                                              "  %7:float3 = add %2, %4\n"
                                              "  %8:float3 = add %7, %6\n"
                                              "  store %out_COLOR0, %8\n"
                                              "  return\n"
                                              "}\n");
    // Only TEXCOORD1 was replaced.
    int float4Inputs = 0;
    for (const Instruction* g : m.globals())
        if (g->type()->addressSpace() == AddressSpace::Input && g->type()->element() == f4)
            ++float4Inputs;
    EXPECT_EQ(float4Inputs, 2);
}

TEST(IrPasses, WidenVaryingsLeavesIntegerAndWideVaryingsAlone) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    Instruction* i = interfaceVar(m, "out_TEXCOORD0", T.vector(SK::Int, 2), AddressSpace::Output,
                                  "TEXCOORD0", 2);
    Instruction* n =
        interfaceVar(m, "out_NORMALISH", T.vector(SK::Float, 3), AddressSpace::Output, "BINORMAL");
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.store(i, m.constant(T.vector(SK::Int, 2), {1, 2}));
    b.store(n, m.splatConstant(T.vector(SK::Float, 3), 0));
    b.ret();
    std::string before = printModule(m);
    EXPECT_FALSE(passes::WidenVaryings(m));
    EXPECT_EQ(printModule(m), before);
}

TEST(IrPasses, WidenVaryingsScalarFog) {
    // For gl_FogFragCoord targets FOG becomes a float: a float3 write keeps .x.
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    Instruction* fog =
        interfaceVar(m, "out_FOG", T.vector(SK::Float, 3), AddressSpace::Output, "FOG", 10);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.store(fog, m.constant(T.vector(SK::Float, 3), {0.5, 1, 2}));
    b.ret();
    passes::WidenVaryingsConfig config;
    config.scalarFog = true;
    EXPECT_TRUE(passes::WidenVaryings(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%out_FOG = var out float @semantic(FOG) @location(10)\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:float = swizzle float3(0.5, 1, 2) .x\n"
                              "  store %out_FOG, %1\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
}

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
