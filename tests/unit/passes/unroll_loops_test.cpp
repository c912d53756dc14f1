// IR passes: each test builds a module the way lowering does, runs one pass and compares
// the printed module (src/ir/printer.cpp's text form) before and after. Every result is
// also run through the verifier.
#include "ir/ir.h"
#include "ir/passes/flatten_arrays.h"
#include "ir/passes/matrix_rows.h"
#include "ir/passes/rebuild.h"
#include "ir/passes/return_out_param.h"
#include "ir/passes/retype_interface.h"
#include "ir/passes/sampler1d_as_2d.h"
#include "ir/passes/shadow_samplers.h"
#include "ir/passes/split_interface.h"
#include "ir/passes/unroll_loops.h"
#include "ir/passes/widen_varyings.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "ir_fixtures.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace cgc::ir {
namespace {

using SK = ScalarKind;

Instruction* interfaceVar(Module& m, const std::string& name, const Type* t, AddressSpace s,
                          const std::string& semantic, int location = -1,
                          BuiltinVar builtin = BuiltinVar::None) {
    Instruction* v = m.addGlobal(name, t, s);
    m.interfaceOf(v).semantic = semantic;
    m.interfaceOf(v).location = location;
    m.interfaceOf(v).builtin = builtin;
    return v;
}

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

TEST(IrPasses, RetypeInterfaceVarsFrontFacingAndAttributes) {
    // A float FACE input read from a bool builtin is +1 / -1; a float4 NORMAL read from
    // a float3 attribute is padded with 1 (as GL fills attributes).
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    Instruction* face = interfaceVar(m, "in_FACE", T.floatType(), AddressSpace::Input, "FACE", -1,
                                     BuiltinVar::FrontFacing);
    Instruction* out =
        interfaceVar(m, "out_COLOR0", T.vector(SK::Float, 2), AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.store(out, b.splat(T.vector(SK::Float, 2), b.load(face)));
    b.ret();
    passes::RetypeInterfaceConfig config;
    config.vars = {{face, T.boolType()}, {out, T.vector(SK::Float, 4)}};
    passes::GlobalReplacements replaced;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "%in_FACE = var in bool @builtin(front_facing) @semantic(FACE)\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:bool = load %in_FACE\n"
                              "  %2:float = select %1, 1.0f, -1.0f\n"
                              "  %3:float2 = splat %2\n"
                              "  %4:float4 = construct %3, 0.0f, 1.0f\n"
                              "  store %out_COLOR0, %4\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_EQ(replaced.size(), 2u);
    EXPECT_EQ(replaced.count(face), 1u);
    EXPECT_EQ(replaced.count(out), 1u);
}

TEST(IrPasses, RetypeInterfaceVarsShadowsOutputsPassedToCalls) {
    // The Cg entry writes its out parameter straight into the stage output: the call
    // gets the private shadow, which main copies out (narrowed to a float) at its end.
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f2 = T.vector(SK::Float, 2);
    Instruction* psize =
        interfaceVar(m, "out_PSIZE", f2, AddressSpace::Output, "PSIZE", -1, BuiltinVar::PointSize);
    Instruction* in =
        interfaceVar(m, "in_ATTR3", T.vector(SK::Int, 2), AddressSpace::Input, "ATTR3", 3);
    Function* f =
        m.createFunction("main_v", T.voidType(),
                         {{T.pointer(f2, AddressSpace::Function), ParamDirection::Out}}, {"size"});
    Builder b(m);
    b.setInsertBlock(f->body());
    b.store(f->params()[0], m.splatConstant(f2, 2));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* v = b.load(in);
    (void)v;
    b.call(f, {psize});
    passes::RetypeInterfaceConfig config;
    config.vars = {{psize, T.floatType()}, {in, T.vector(SK::Float, 2)}};
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%out_PSIZE = var out float @builtin(point_size) @semantic(PSIZE)\n"
                              "%out_PSIZE.1 = var private float2\n"
                              "%in_ATTR3 = var in float2 @semantic(ATTR3) @location(3)\n"
                              "\n"
                              "func main_v(%size: ptr<function, float2> out) -> void {\n"
                              "  store %size, float2(2, 2)\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:float2 = load %in_ATTR3\n"
                              "  %2:int2 = convert %1\n"
                              "  call main_v(%out_PSIZE.1)\n"
                              "  %3:float2 = load %out_PSIZE.1\n"
                              "  %4:float = swizzle %3 .x\n"
                              "  store %out_PSIZE, %4\n"
                              "}\n"
                              "\n"
                              "entry main\n");
}

TEST(IrPasses, ModuleRebuilderCopiesControlFlow) {
    // A loop with a condition, a break in an if, and a call: the copy prints the same.
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    Instruction* out =
        interfaceVar(m, "out_COLOR0", T.vector(SK::Float, 4), AddressSpace::Output, "COLOR0", 0);
    Function* g =
        m.createFunction("g", T.floatType(), {{T.floatType(), ParamDirection::In}}, {"x"});
    Builder b(m);
    b.setInsertBlock(g->body());
    b.ret(b.builtin(BuiltinFn::Sqrt, 0, T.floatType(), {g->params()[0]}));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Instruction* sum = b.var("sum", T.floatType(), b.constFloat(0));
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    Instruction* i = b.var("i", T.intType(), b.constInt(0));
    b.setInsertBlock(loop->block(1));
    b.setLoopCondition(loop, b.binary(BinaryOp::Less, T.boolType(), b.load(i), b.constInt(4)));
    b.setInsertBlock(loop->block(2));
    Value* fi = b.convert(T.floatType(), b.load(i));
    b.store(sum, b.binary(BinaryOp::Add, T.floatType(), b.load(sum), b.call(g, {fi})));
    Instruction* br =
        b.ifElse(b.binary(BinaryOp::Greater, T.boolType(), b.load(sum), b.constFloat(3)));
    b.setInsertBlock(br->block(0));
    b.breakLoop();
    b.setInsertBlock(loop->block(3));
    b.store(i, b.binary(BinaryOp::Add, T.intType(), b.load(i), b.constInt(1)));
    b.setInsertBlock(main->body());
    b.store(out, b.splat(T.vector(SK::Float, 4), b.load(sum)));
    b.ret();
    EXPECT_VALID(m);
    std::string before = printModule(m);
    passes::ModuleRebuilder rb(m);
    rb.run();
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), before);
    EXPECT_NE(m.entryPoint(), main);
    EXPECT_EQ(m.functions().size(), 2u);
}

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
TEST(IrPasses, ShadowSamplersRetypeEveryValueOfACompareGroup) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* s2 = T.sampler(SamplerDim::Dim2D);
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    Instruction* shadowMap = m.addGlobal("shadowMap", s2, AddressSpace::Uniform);
    Instruction* colorMap = m.addGlobal("colorMap", s2, AddressSpace::Uniform);
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* lit = m.createFunction(
        "lit", f4, {{s2, ParamDirection::In}, {f3, ParamDirection::In}}, {"s", "c"});
    Builder b(m);
    b.setInsertBlock(lit->body());
    Instruction* local = b.var("alias", s2, lit->params()[0]);
    b.ret(b.builtin(BuiltinFn::Tex2D, 1, f4, {b.load(local), lit->params()[1]}));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* c = b.construct(f3, {b.constFloat(0.5), b.constFloat(0.5), b.constFloat(0.5)});
    Value* shadowed = b.call(lit, {b.load(shadowMap), c});
    Value* colour = b.builtin(BuiltinFn::Tex2D, 0, f4, {b.load(colorMap), b.swizzle(c, {0, 1})});
    b.store(out, b.binary(BinaryOp::Mul, f4, shadowed, colour));
    b.ret();
    EXPECT_VALID(m);

    auto reports = passes::analyzeShadowSamplers(m);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].plain, nullptr);
    EXPECT_FALSE(reports[0].aggregate);

    EXPECT_TRUE(passes::ShadowSamplers(m));
    EXPECT_VALID(m);
    EXPECT_TRUE(shadowMap->type()->element()->isShadowSampler());
    EXPECT_TRUE(lit->params()[0]->type()->isShadowSampler());
    EXPECT_TRUE(local->type()->element()->isShadowSampler());
    EXPECT_FALSE(colorMap->type()->element()->isShadowSampler());
    EXPECT_EQ(shadowMap->type()->element()->samplerDim(), SamplerDim::Dim2D);
    EXPECT_EQ(shadowMap->type()->element()->str(), "sampler2D"); // Cg spelling kept
}

TEST(IrPasses, ShadowSamplersReportAMixedGroupAndLeaveItAlone) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* s2 = T.sampler(SamplerDim::Dim2D);
    const Type* f4 = T.vector(SK::Float, 4);
    Instruction* sm = m.addGlobal("sm", s2, AddressSpace::Uniform);
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    Value* c = b.construct(T.vector(SK::Float, 3),
                           {b.constFloat(0.5), b.constFloat(0.5), b.constFloat(0.5)});
    Value* cmp = b.builtin(BuiltinFn::Tex2D, 1, f4, {b.load(sm), c});
    Value* size =
        b.builtin(BuiltinFn::Tex2DSize, 0, T.vector(SK::Int, 3), {b.load(sm), b.constInt(0)});
    (void)size;
    Value* plain = b.builtin(BuiltinFn::Tex2D, 0, f4, {b.load(sm), b.swizzle(c, {0, 1})});
    b.store(out, b.binary(BinaryOp::Add, f4, cmp, plain));
    b.ret();
    auto reports = passes::analyzeShadowSamplers(m);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].compare, cmp);
    EXPECT_EQ(reports[0].plain, plain);
    EXPECT_EQ(reports[0].name, "sm");
    EXPECT_EQ(reports[0].lookups.size(), 3u);
    EXPECT_FALSE(passes::ShadowSamplers(m));
    EXPECT_FALSE(sm->type()->element()->isShadowSampler());
    // Size queries fit both kinds; tex2Dproj(s, float4) compares only on shadow samplers.
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DSize, 0), passes::SamplerUse::Size);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DProj, 1), passes::SamplerUse::Either);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DFetch, 0), passes::SamplerUse::Plain);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Dot, 0), passes::SamplerUse::None);
}

// Sampler1DAs2D: a sampler1D uniform, a struct uniform holding one and a helper's parameter
// become sampler2D (the depth-compare flag kept), each 1D lookup the 2D one at (x, 0.5).
TEST(IrPasses, Sampler1DAs2DReadsATextureOfHeightOneAtItsRowCentre) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* s1 = T.sampler(SamplerDim::Dim1D);
    const Type* f = T.floatType();
    const Type* f2 = T.vector(SK::Float, 2);
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    const Type* i3 = T.vector(SK::Int, 3);
    const Type* i4 = T.vector(SK::Int, 4);
    Type* ramps = T.createStruct("Ramps");
    T.setStructMembers(ramps, {{"warm", s1, ""}, {"k", f, ""}});
    m.addStruct(ramps);
    Instruction* ramp = m.addGlobal("ramp", s1, AddressSpace::Uniform);
    m.uniformOf(ramp).cgName = "ramp";
    Instruction* depth = m.addGlobal("depth", s1, AddressSpace::Uniform);
    m.uniformOf(depth).cgName = "depth";
    Instruction* rs = m.addGlobal("rs", ramps, AddressSpace::Uniform);
    m.uniformOf(rs).cgName = "rs";
    Instruction* in = interfaceVar(m, "in_TEXCOORD0", f4, AddressSpace::Input, "TEXCOORD0", 0);
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* look = m.createFunction(
        "look", f4, {{s1, ParamDirection::In}, {f2, ParamDirection::In}}, {"s", "t"});
    Builder b(m);
    b.setInsertBlock(look->body());
    b.ret(b.builtin(BuiltinFn::Tex1DProj, 0, f4, {look->params()[0], look->params()[1]}));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* a = b.load(in);
    Value* x = b.swizzle(a, {0});
    Value* r = b.builtin(BuiltinFn::Tex1D, 0, f4, {b.load(ramp), x});
    auto add = [&](Value* v) { r = b.binary(BinaryOp::Add, f4, r, v); };
    add(b.call(look, {b.load(ramp), b.swizzle(a, {0, 1})}));
    Value* warm = b.load(b.access(rs, {b.constInt(0)}, s1));
    add(b.builtin(BuiltinFn::Tex1D, 2, f4, {warm, x, b.swizzle(a, {1}), b.swizzle(a, {2})}));
    add(b.builtin(BuiltinFn::Tex1DProj, 1, f4, {b.load(depth), b.swizzle(a, {0, 1, 2})}));
    add(b.builtin(BuiltinFn::Tex1DLod, 0, f4, {b.load(ramp), a}));
    add(b.builtin(BuiltinFn::Tex1DCmpBias, 0, f4, {b.load(depth), a}));
    add(b.builtin(BuiltinFn::Tex1DFetch, 0, f4, {b.load(ramp), b.convert(i4, a)}));
    Value* size = b.builtin(BuiltinFn::Tex1DSize, 0, i3, {b.load(ramp), b.constInt(0)});
    add(b.construct(f4, {b.convert(f3, size), b.constFloat(1)}));
    b.store(out, r);
    b.ret();
    EXPECT_VALID(m);
    ASSERT_TRUE(passes::ShadowSamplers(m)); // depth: sampler1D, shadow
    std::map<const Instruction*, const Type*> cgTypes;
    passes::Sampler1DAs2DConfig config;
    config.cgTypes = &cgTypes;
    EXPECT_TRUE(passes::Sampler1DAs2D(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              // The old struct stays in the module's list, unused.
                              "struct Ramps { sampler1D warm; float k; }\n"
                              "struct Ramps { sampler2D warm; float k; }\n"
                              "\n"
                              "%ramp = var uniform sampler2D @cgname(\"ramp\")\n"
                              "%depth = var uniform sampler2D @cgname(\"depth\")\n"
                              "%rs = var uniform Ramps @cgname(\"rs\")\n"
                              "%in_TEXCOORD0 = var in float4 @semantic(TEXCOORD0) @location(0)\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "\n"
                              // tex1Dproj(s, (x, q)): (x, 0.5 * q, q).
                              "func look(%s: sampler2D, %t: float2) -> float4 {\n"
                              "  %1:float = swizzle %t .x\n"
                              "  %2:float = swizzle %t .y\n"
                              "  %3:float = mul 0.5f, %2\n"
                              "  %4:float3 = construct %1, %3, %2\n"
                              "  %5:float4 = builtin tex2Dproj#0 %s, %4\n"
                              "  return %5\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:float4 = load %in_TEXCOORD0\n"
                              "  %2:float = swizzle %1 .x\n"
                              "  %3:sampler2D = load %ramp\n"
                              // tex1D(ramp, x): tex2D(ramp, (x, 0.5)).
                              "  %4:float2 = construct %2, 0.5f\n"
                              "  %5:float4 = builtin tex2D#0 %3, %4\n"
                              "  %6:sampler2D = load %ramp\n"
                              "  %7:float2 = swizzle %1 .xy\n"
                              "  %8:float4 = call look(%6, %7)\n"
                              "  %9:float4 = add %5, %8\n"
                              "  %10:ptr<uniform, sampler2D> = access %rs, 0i\n"
                              "  %11:sampler2D = load %10\n"
                              "  %12:float = swizzle %1 .y\n"
                              "  %13:float = swizzle %1 .z\n"
                              // tex1D(warm, x, dx, dy): the derivatives (d, 0).
                              "  %14:float2 = construct %2, 0.5f\n"
                              "  %15:float2 = construct %12, 0.0f\n"
                              "  %16:float2 = construct %13, 0.0f\n"
                              "  %17:float4 = builtin tex2D#2 %11, %14, %15, %16\n"
                              "  %18:float4 = add %9, %17\n"
                              "  %19:sampler2D = load %depth\n"
                              "  %20:float3 = swizzle %1 .xyz\n"
                              // tex1Dproj(depth, (x, c, q)): (x, 0.5 * q, c, q), still comparing.
                              "  %21:float = swizzle %20 .x\n"
                              "  %22:float = swizzle %20 .z\n"
                              "  %23:float = mul 0.5f, %22\n"
                              "  %24:float = swizzle %20 .y\n"
                              "  %25:float4 = construct %21, %23, %24, %22\n"
                              "  %26:float4 = builtin tex2Dproj#1 %19, %25\n"
                              "  %27:float4 = add %18, %26\n"
                              "  %28:sampler2D = load %ramp\n"
                              // tex1Dlod: (x, 0.5, z, w).
                              "  %29:float = swizzle %1 .x\n"
                              "  %30:float = swizzle %1 .z\n"
                              "  %31:float = swizzle %1 .w\n"
                              "  %32:float4 = construct %29, 0.5f, %30, %31\n"
                              "  %33:float4 = builtin tex2Dlod#0 %28, %32\n"
                              "  %34:float4 = add %27, %33\n"
                              "  %35:sampler2D = load %depth\n"
                              // tex1Dcmpbias: (x, 0.5, compare, bias).
                              "  %36:float = swizzle %1 .x\n"
                              "  %37:float = swizzle %1 .y\n"
                              "  %38:float = swizzle %1 .w\n"
                              "  %39:float4 = construct %36, 0.5f, %37, %38\n"
                              "  %40:float4 = builtin tex2Dcmpbias#0 %35, %39\n"
                              "  %41:float4 = add %34, %40\n"
                              "  %42:sampler2D = load %ramp\n"
                              "  %43:int4 = convert %1\n"
                              // tex1Dfetch: row 0, level in .w.
                              "  %44:int = swizzle %43 .x\n"
                              "  %45:int = swizzle %43 .z\n"
                              "  %46:int = swizzle %43 .w\n"
                              "  %47:int4 = construct %44, 0i, %45, %46\n"
                              "  %48:float4 = builtin tex2Dfetch#0 %42, %47\n"
                              "  %49:float4 = add %41, %48\n"
                              "  %50:sampler2D = load %ramp\n"
                              // tex1Dsize: .y and .z stay 0 (the 2D query's .y is the height, 1).
                              "  %51:int3 = builtin tex2Dsize#0 %50, 0i\n"
                              "  %52:int = swizzle %51 .x\n"
                              "  %53:int3 = construct %52, 0i, 0i\n"
                              "  %54:float3 = convert %53\n"
                              "  %55:float4 = construct %54, 1.0f\n"
                              "  %56:float4 = add %49, %55\n"
                              "  store %out_COLOR0, %56\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_TRUE(depth->type()->element()->isShadowSampler());
    EXPECT_FALSE(ramp->type()->element()->isShadowSampler());
    ASSERT_EQ(cgTypes.size(), 3u);
    EXPECT_EQ(cgTypes.at(ramp), s1);
    EXPECT_EQ(cgTypes.at(rs), ramps);
    EXPECT_EQ(cgTypes.at(depth)->samplerDim(), SamplerDim::Dim1D);
    EXPECT_EQ(m.globals().front(), ramp); // retyped in place: handles and order kept
    EXPECT_EQ(ramp->uniform().cgName, "ramp");
    EXPECT_FALSE(passes::Sampler1DAs2D(m)); // nothing left to rewrite
}

// With `arrays` (GLSL ES 3.00) sampler1DARRAY becomes sampler2DArray, the layer after v = 0.5;
// without, 1D array samplers are left alone.
TEST(IrPasses, Sampler1DAs2DMakesOneDArraysTwoDArraysOnRequest) {
    auto build = [](Module& m) {
        TypeTable& T = m.types();
        const Type* s1a = T.sampler(SamplerDim::Dim1DArray);
        const Type* f4 = T.vector(SK::Float, 4);
        Instruction* layers = m.addGlobal("layers", s1a, AddressSpace::Uniform);
        m.uniformOf(layers).cgName = "layers";
        Instruction* in = interfaceVar(m, "in_TEXCOORD0", f4, AddressSpace::Input, "TEXCOORD0", 0);
        Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
        Function* main = m.createFunction("main", T.voidType(), {}, {});
        m.setEntryPoint(main);
        Builder b(m);
        b.setInsertBlock(main->body());
        Value* a = b.load(in);
        // tex1DARRAYproj(s, (x, layer, compare, q)) and tex1DARRAYsize(s, 0).
        Value* p = b.builtin(BuiltinFn::Tex1DArrayProj, 1, f4, {b.load(layers), a});
        Value* size = b.builtin(BuiltinFn::Tex1DArraySize, 0, T.vector(SK::Int, 3),
                                {b.load(layers), b.constInt(0)});
        b.store(out, b.binary(BinaryOp::Add, f4, p,
                              b.construct(
                                  f4, {b.convert(T.vector(SK::Float, 3), size), b.constFloat(0)})));
        b.ret();
    };
    Module plain(Stage::Fragment);
    build(plain);
    EXPECT_FALSE(passes::Sampler1DAs2D(plain)); // ES 1.00: refused by the GLSL check instead

    Module m(Stage::Fragment);
    build(m);
    passes::Sampler1DAs2DConfig config;
    config.arrays = true;
    EXPECT_TRUE(passes::Sampler1DAs2D(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m),
              "stage fragment\n"
              "\n"
              "%layers = var uniform sampler2DARRAY @cgname(\"layers\")\n"
              "%in_TEXCOORD0 = var in float4 @semantic(TEXCOORD0) @location(0)\n"
              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
              "\n"
              "func main() -> void {\n"
              "  %1:float4 = load %in_TEXCOORD0\n"
              "  %2:sampler2DARRAY = load %layers\n"
              // No projective compare of 2D arrays: x / q, 0.5, the layer, compare / q.
              "  %3:float = swizzle %1 .x\n"
              "  %4:float = swizzle %1 .w\n"
              "  %5:float = div %3, %4\n"
              "  %6:float = swizzle %1 .y\n"
              "  %7:float = swizzle %1 .z\n"
              "  %8:float = div %7, %4\n"
              "  %9:float4 = construct %5, 0.5f, %6, %8\n"
              "  %10:float4 = builtin tex2DARRAY#1 %2, %9\n"
              "  %11:sampler2DARRAY = load %layers\n"
              // (width, layers, 0) from (width, 1, layers).
              "  %12:int3 = builtin tex2DARRAYsize#0 %11, 0i\n"
              "  %13:int = swizzle %12 .x\n"
              "  %14:int = swizzle %12 .z\n"
              "  %15:int3 = construct %13, %14, 0i\n"
              "  %16:float3 = convert %15\n"
              "  %17:float4 = construct %16, 0.0f\n"
              "  %18:float4 = add %10, %17\n"
              "  store %out_COLOR0, %18\n"
              "  return\n"
              "}\n"
              "\n"
              "entry main\n");
}

// `uniform sampler2D layers[N]`, a float4 local `c`, and loops over the layers in main:
// open() starts `for (int i = start; i op bound; i += step)` and leaves the builder in its
// body, lookup(index) adds tex2D(layers[index], 0.5), finish() writes c to COLOR0.
struct SamplerLoopFixture {
    Module m{Stage::Fragment};
    Builder b{m};
    Instruction* layers = nullptr;
    Instruction* out = nullptr;
    Instruction* c = nullptr;
    Function* main = nullptr;
    explicit SamplerLoopFixture(int n = 4) {
        TypeTable& T = m.types();
        layers =
            m.addGlobal("layers", T.array(T.sampler(SamplerDim::Dim2D), n), AddressSpace::Uniform);
        out = interfaceVar(m, "out_COLOR0", f4(), AddressSpace::Output, "COLOR0", 0);
        main = m.createFunction("main", T.voidType(), {}, {});
        m.setEntryPoint(main);
        b.setInsertBlock(main->body());
        c = b.var("c", f4(), m.splatConstant(f4(), 0));
    }
    const Type* f4() { return m.types().vector(SK::Float, 4); }
    Instruction* open(int start, BinaryOp op, Value* bound, int step, Instruction*& i) {
        TypeTable& T = m.types();
        Instruction* loop = b.loop();
        b.setInsertBlock(loop->block(0));
        i = b.var("i", T.intType(), b.constInt(start));
        b.setInsertBlock(loop->block(1));
        b.setLoopCondition(loop, b.binary(op, T.boolType(), b.load(i), bound));
        b.setInsertBlock(loop->block(3));
        b.store(i, b.binary(BinaryOp::Add, T.intType(), b.load(i), b.constInt(step)));
        b.setInsertBlock(loop->block(2));
        return loop;
    }
    void lookup(Value* index) {
        const Type* s2 = m.types().sampler(SamplerDim::Dim2D);
        Value* uv = m.splatConstant(m.types().vector(SK::Float, 2), 0.5);
        Value* t =
            b.builtin(BuiltinFn::Tex2D, 0, f4(), {b.load(b.access(layers, {index}, s2)), uv});
        b.store(c, b.binary(BinaryOp::Add, f4(), b.load(c), t));
    }
    void finish() {
        b.setInsertBlock(main->body());
        b.store(out, b.load(c));
        b.ret();
    }
};

TEST(IrPasses, UnrollLoopsGivesEachCopyItsCounter) {
    // for (int i = 0; i < 3; i++) c += tex2D(layers[i], 0.5): three copies reading layers[0],
    // layers[1], layers[2]; the loop, its counter and its step are gone.
    SamplerLoopFixture f;
    Instruction* i = nullptr;
    Instruction* loop = f.open(0, BinaryOp::Less, f.b.constInt(3), 1, i);
    f.lookup(f.b.load(i));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::indexesSamplerArray(loop));
    EXPECT_TRUE(passes::analyzeDynamicSamplerIndices(f.m, passes::samplerIndexUnrolling()).empty());
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  %1:ptr<uniform, sampler2D> = access %layers, 0i
  %2:sampler2D = load %1
  %3:float4 = builtin tex2D#0 %2, float2(0.5, 0.5)
  %4:float4 = load %c
  %5:float4 = add %4, %3
  store %c, %5
  %6:ptr<uniform, sampler2D> = access %layers, 1i
  %7:sampler2D = load %6
  %8:float4 = builtin tex2D#0 %7, float2(0.5, 0.5)
  %9:float4 = load %c
  %10:float4 = add %9, %8
  store %c, %10
  %11:ptr<uniform, sampler2D> = access %layers, 2i
  %12:sampler2D = load %11
  %13:float4 = builtin tex2D#0 %12, float2(0.5, 0.5)
  %14:float4 = load %c
  %15:float4 = add %14, %13
  store %c, %15
  %16:float4 = load %c
  store %out_COLOR0, %16
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsContinueLeavesARunOnceLoop) {
    // for (int i = 0; i < 2; i++) { if (i == 0) continue; if (u > 0.5) continue;
    // c += tex2D(layers[i + 3]); }: in the first copy `i == 0` folds to true, so the continue
    // ends the copy and nothing is left of it; in the second the `if` folds away, and the
    // continue that depends on u makes the copy a loop that runs once (continue is its break).
    // The index i + 3 folds to 4, clamped to 3 (the array has 4 elements).
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(0, BinaryOp::Less, f.b.constInt(2), 1, i);
    Block* body = f.b.insertBlock();
    Instruction* skip =
        f.b.ifElse(f.b.binary(BinaryOp::Equal, T.boolType(), f.b.load(i), f.b.constInt(0)));
    f.b.setInsertBlock(skip->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    Instruction* maybe =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(maybe->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.binary(BinaryOp::Add, T.intType(), f.b.load(i), f.b.constInt(3)));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        break
      } else {}
      %3:ptr<uniform, sampler2D> = access %layers, 3i
      %4:sampler2D = load %3
      %5:float4 = builtin tex2D#0 %4, float2(0.5, 0.5)
      %6:float4 = load %c
      %7:float4 = add %6, %5
      store %c, %7
      break
    }
    continuing {}
  }
  %8:float4 = load %c
  store %out_COLOR0, %8
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsBreakAndContinueUseAFlag) {
    // for (int i = 3; i > 0; i += -1) { if (i == 2) continue; if (u > 0.5) break;
    // if (u < 0.25) continue; c += tex2D(layers[3 - i]); }: a flag set by the break guards the
    // copies after the first; the copy for i = 2 is empty.
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(3, BinaryOp::Greater, f.b.constInt(0), -1, i);
    Block* body = f.b.insertBlock();
    Instruction* skip =
        f.b.ifElse(f.b.binary(BinaryOp::Equal, T.boolType(), f.b.load(i), f.b.constInt(2)));
    f.b.setInsertBlock(skip->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    Instruction* stop =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(stop->block(0));
    f.b.breakLoop();
    f.b.setInsertBlock(body);
    Instruction* next =
        f.b.ifElse(f.b.binary(BinaryOp::Less, T.boolType(), f.b.load(u), f.b.constFloat(0.25)));
    f.b.setInsertBlock(next->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.binary(BinaryOp::Sub, T.intType(), f.b.constInt(3), f.b.load(i)));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  %unroll_break = var function bool, false
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        store %unroll_break, true
        break
      } else {}
      %3:float = load %u
      %4:bool = lt %3, 0.25f
      if %4 {
        break
      } else {}
      %5:ptr<uniform, sampler2D> = access %layers, 0i
      %6:sampler2D = load %5
      %7:float4 = builtin tex2D#0 %6, float2(0.5, 0.5)
      %8:float4 = load %c
      %9:float4 = add %8, %7
      store %c, %9
      break
    }
    continuing {}
  }
  %10:bool = load %unroll_break
  %11:bool = not %10
  if %11 {
    loop {
      init {}
      cond {}
      body {
        %12:float = load %u
        %13:bool = gt %12, 0.5f
        if %13 {
          store %unroll_break, true
          break
        } else {}
        %14:float = load %u
        %15:bool = lt %14, 0.25f
        if %15 {
          break
        } else {}
        %16:ptr<uniform, sampler2D> = access %layers, 2i
        %17:sampler2D = load %16
        %18:float4 = builtin tex2D#0 %17, float2(0.5, 0.5)
        %19:float4 = load %c
        %20:float4 = add %19, %18
        store %c, %20
        break
      }
      continuing {}
    }
  } else {}
  %21:float4 = load %c
  store %out_COLOR0, %21
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsBreakLeavesOneRunOnceLoop) {
    // for (int i = 0; i < 3; i++) { if (u > 0.5) break; c += tex2D(layers[i]); }: one loop
    // that runs once holds the three copies, and the break leaves it.
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(0, BinaryOp::Less, f.b.constInt(3), 1, i);
    Block* body = f.b.insertBlock();
    Instruction* stop =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(stop->block(0));
    f.b.breakLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.load(i));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        break
      } else {}
      %3:ptr<uniform, sampler2D> = access %layers, 0i
      %4:sampler2D = load %3
      %5:float4 = builtin tex2D#0 %4, float2(0.5, 0.5)
      %6:float4 = load %c
      %7:float4 = add %6, %5
      store %c, %7
      %8:float = load %u
      %9:bool = gt %8, 0.5f
      if %9 {
        break
      } else {}
      %10:ptr<uniform, sampler2D> = access %layers, 1i
      %11:sampler2D = load %10
      %12:float4 = builtin tex2D#0 %11, float2(0.5, 0.5)
      %13:float4 = load %c
      %14:float4 = add %13, %12
      store %c, %14
      %15:float = load %u
      %16:bool = gt %15, 0.5f
      if %16 {
        break
      } else {}
      %17:ptr<uniform, sampler2D> = access %layers, 2i
      %18:sampler2D = load %17
      %19:float4 = builtin tex2D#0 %18, float2(0.5, 0.5)
      %20:float4 = load %c
      %21:float4 = add %20, %19
      store %c, %21
      break
    }
    continuing {}
  }
  %22:float4 = load %c
  store %out_COLOR0, %22
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsLeavesLoopsWithoutATripCountAlone) {
    // Each loop indexes layers[i] but is kept, and the index is reported with the reason:
    // a uniform bound, a counter written in the body, 2000 iterations, and 4 iterations over
    // a budget of 8 instructions.
    struct Case {
        const char* why;
        int iterations;
        bool uniformBound, writesCounter;
        long long budget;
    };
    for (const Case& k :
         {Case{"its condition does not compare a local counter with a constant", 4, true, false,
               16384},
          Case{"its counter is written in the loop body", 4, false, true, 16384},
          Case{"it runs more than 1024 iterations", 2000, false, false, 16384},
          Case{"its 4 iterations of 7 instructions exceed the unrolling budget of 8", 4, false,
               false, 8}}) {
        SCOPED_TRACE(k.why);
        SamplerLoopFixture f;
        TypeTable& T = f.m.types();
        Instruction* n = f.m.addGlobal("n", T.intType(), AddressSpace::Uniform);
        f.b.setInsertBlock(f.main->body());
        Instruction* i = nullptr;
        Instruction* loop = nullptr;
        if (k.uniformBound) {
            loop = f.b.loop();
            f.b.setInsertBlock(loop->block(0));
            i = f.b.var("i", T.intType(), f.b.constInt(0));
            f.b.setInsertBlock(loop->block(1));
            f.b.setLoopCondition(
                loop, f.b.binary(BinaryOp::Less, T.boolType(), f.b.load(i), f.b.load(n)));
            f.b.setInsertBlock(loop->block(3));
            f.b.store(i, f.b.binary(BinaryOp::Add, T.intType(), f.b.load(i), f.b.constInt(1)));
            f.b.setInsertBlock(loop->block(2));
        } else {
            loop = f.open(0, BinaryOp::Less, f.b.constInt(k.iterations), 1, i);
        }
        f.lookup(f.b.load(i));
        if (k.writesCounter) f.b.store(i, f.b.constInt(3));
        f.finish();
        EXPECT_VALID(f.m);
        passes::UnrollLoopsConfig cfg = passes::samplerIndexUnrolling();
        cfg.maxInstructions = k.budget;
        auto dyn = passes::analyzeDynamicSamplerIndices(f.m, cfg);
        ASSERT_EQ(dyn.size(), 1u);
        EXPECT_EQ(dyn[0].loop, loop);
        EXPECT_EQ(dyn[0].why, k.why);
        EXPECT_EQ(dyn[0].name, "layers");
        std::string before = printModule(f.m);
        EXPECT_FALSE(passes::UnrollLoops(f.m, cfg));
        EXPECT_EQ(printModule(f.m), before);
    }
}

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

TEST(IrPasses, ReturnThroughOutParamRewritesStructsHoldingArrays) {
    // struct S { float4 a[2]; } f(float4 v) { S s; s.a[0] = v; s.a[1] = v; return s; }
    // main: S r = f(1); -> void f(float4 v, out S result) and a local f_result at the call.
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    Type* st = T.createStruct("S");
    T.setStructMembers(st, {{"a", T.array(f4, 2), ""}});
    m.addStruct(st);
    const Type* s = st;
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* f = m.createFunction("f", s, {{f4, ParamDirection::In}}, {"v"});
    Builder b(m);
    b.setInsertBlock(f->body());
    Instruction* local = b.var("s", s);
    Value* arr = b.access(local, {b.constInt(0)}, T.array(f4, 2));
    b.store(b.access(arr, {b.constInt(0)}, f4), f->params()[0]);
    b.store(b.access(arr, {b.constInt(1)}, f4), f->params()[0]);
    b.ret(b.load(local));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* r = b.call(f, {m.splatConstant(f4, 1.0)});
    Value* a = b.access(r, {b.constInt(0)}, T.array(f4, 2));
    b.store(out, b.access(a, {b.constInt(1)}, f4));
    b.ret();
    EXPECT_VALID(m);

    EXPECT_TRUE(passes::ReturnThroughOutParam(m));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "struct S { float4[2] a; }\n"
                              "\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "\n"
                              "func f(%v: float4, %result: ptr<function, S> out) -> void {\n"
                              "  %s = var function S\n"
                              "  %1:ptr<function, float4[2]> = access %s, 0i\n"
                              "  %2:ptr<function, float4> = access %1, 0i\n"
                              "  store %2, %v\n"
                              "  %3:ptr<function, float4> = access %1, 1i\n"
                              "  store %3, %v\n"
                              "  %4:S = load %s\n"
                              "  store %result, %4\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %f_result = var function S\n"
                              "  call f(float4(1, 1, 1, 1), %f_result)\n"
                              "  %1:S = load %f_result\n"
                              "  %2:float4[2] = access %1, 0i\n"
                              "  %3:float4 = access %2, 1i\n"
                              "  store %out_COLOR0, %3\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_FALSE(passes::ReturnThroughOutParam(m));
    EXPECT_TRUE(passes::holdsArray(s));
    EXPECT_FALSE(passes::holdsArray(f4));
}

} // namespace
} // namespace cgc::ir
