// IR construction and the printer's text form.
//
// Each test builds a small module with ir::Builder the way lowering would and compares
// printModule/printFunction output with text written out by hand from the format
// described at the top of src/ir/printer.cpp. Every printed module is also run through
// the verifier, so the snapshots double as examples of valid IR.
#include "ir/ir.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "ir_fixtures.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace cgc::ir {
namespace {

using SK = ScalarKind;

// oPosition = mul(modelViewProj, position), split as lowering does: the Cg entry takes
// its varying input as a value and its output as a pointer; `main` moves data between
// the stage interface and the Cg entry.
TEST(IrPrinter, VertexProgram) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    const Type* f4x4 = T.matrix(SK::Float, 4, 4);

    Instruction* mvp = m.addGlobal("modelViewProj", f4x4, AddressSpace::Uniform);
    m.uniformOf(mvp).cgName = "modelViewProj";
    m.uniformOf(mvp).registerBinding = "c0";
    Instruction* inPos = m.addGlobal("in_POSITION", f4, AddressSpace::Input);
    m.interfaceOf(inPos).semantic = "POSITION";
    m.interfaceOf(inPos).location = 0;
    Instruction* outPos = m.addGlobal("out_POSITION", f4, AddressSpace::Output);
    m.interfaceOf(outPos).semantic = "POSITION";
    m.interfaceOf(outPos).builtin = BuiltinVar::Position;

    Function* mainV = m.createFunction(
        "main_v", T.voidType(),
        {{f4, ParamDirection::In}, {T.pointer(f4, AddressSpace::Function), ParamDirection::Out}},
        {"position", "oPosition"});
    Builder b(m);
    b.setInsertBlock(mainV->body());
    Value* mat = b.load(mvp);
    Value* pos = b.builtin(BuiltinFn::Mul, 0, f4, {mat, mainV->params()[0]});
    b.store(mainV->params()[1], pos);
    b.ret();

    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Instruction* oPos = b.var("oPosition", f4);
    Value* in = b.load(inPos);
    b.call(mainV, {in, oPos});
    b.store(outPos, b.load(oPos));
    b.ret();

    EXPECT_EQ(printModule(m),
              "stage vertex\n"
              "\n"
              "%modelViewProj = var uniform float4x4 @cgname(\"modelViewProj\") @register(c0)\n"
              "%in_POSITION = var in float4 @semantic(POSITION) @location(0)\n"
              "%out_POSITION = var out float4 @builtin(position) @semantic(POSITION)\n"
              "\n"
              "func main_v(%position: float4, %oPosition: ptr<function, float4> out) -> void {\n"
              "  %1:float4x4 = load %modelViewProj\n"
              "  %2:float4 = builtin mul#0 %1, %position\n"
              "  store %oPosition, %2\n"
              "  return\n"
              "}\n"
              "\n"
              "func main() -> void {\n"
              "  %oPosition = var function float4\n"
              "  %1:float4 = load %in_POSITION\n"
              "  call main_v(%1, %oPosition)\n"
              "  %2:float4 = load %oPosition\n"
              "  store %out_POSITION, %2\n"
              "  return\n"
              "}\n"
              "\n"
              "entry main\n");
    EXPECT_VALID(m);

    // Standalone, a function names the globals it uses the same way.
    EXPECT_EQ(printFunction(*mainV),
              "func main_v(%position: float4, %oPosition: ptr<function, float4> out) -> void {\n"
              "  %1:float4x4 = load %modelViewProj\n"
              "  %2:float4 = builtin mul#0 %1, %position\n"
              "  store %oPosition, %2\n"
              "  return\n"
              "}\n");
}

// if/else with a comparison, a constructor, a vector constant and discard.
TEST(IrPrinter, IfElse) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    Function* f = m.createFunction("shade", f4, {{f3, ParamDirection::In}}, {"color"});
    Value* color = f->params()[0];
    Builder b(m);
    b.setInsertBlock(f->body());
    Instruction* c = b.var("c", f4);
    Value* x = b.swizzle(color, {0});
    Value* cond = b.binary(BinaryOp::Greater, T.boolType(), x, b.constFloat(0.5));
    Instruction* iff = b.ifElse(cond);
    b.setInsertBlock(iff->block(0));
    b.store(c, b.construct(f4, {color, b.constFloat(1)}));
    b.setInsertBlock(iff->block(1));
    b.store(c, m.constant(f4, {1, 0, 0, 1}));
    b.discard();
    b.setInsertBlock(f->body());
    b.ret(b.load(c));

    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Instruction* empty = b.ifElse(b.constBool(true));
    (void)empty;

    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "func shade(%color: float3) -> float4 {\n"
                              "  %c = var function float4\n"
                              "  %1:float = swizzle %color .x\n"
                              "  %2:bool = gt %1, 0.5f\n"
                              "  if %2 {\n"
                              "    %3:float4 = construct %color, 1.0f\n"
                              "    store %c, %3\n"
                              "  } else {\n"
                              "    store %c, float4(1, 0, 0, 1)\n"
                              "    discard\n"
                              "  }\n"
                              "  %4:float4 = load %c\n"
                              "  return %4\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  if true {} else {}\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_VALID(m);
}

// for (int i = 0; i < n; i++) { if (i == 5) break; total += i; } plus a loop without
// condition that continues.
TEST(IrPrinter, LoopWithBreak) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* i32 = T.intType();
    Function* f = m.createFunction("sum", i32, {{i32, ParamDirection::In}}, {"n"});
    Builder b(m);
    b.setInsertBlock(f->body());
    Instruction* total = b.var("total", i32, b.constInt(0));
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    Instruction* i = b.var("i", i32, b.constInt(0));
    b.setInsertBlock(loop->block(1));
    Value* cond = b.binary(BinaryOp::Less, T.boolType(), b.load(i), f->params()[0]);
    b.setLoopCondition(loop, cond);
    b.setInsertBlock(loop->block(2));
    Value* iv = b.load(i);
    Instruction* iff = b.ifElse(b.binary(BinaryOp::Equal, T.boolType(), iv, b.constInt(5)));
    b.setInsertBlock(iff->block(0));
    b.breakLoop();
    b.setInsertBlock(loop->block(2));
    b.store(total, b.binary(BinaryOp::Add, i32, b.load(total), iv));
    b.setInsertBlock(loop->block(3));
    b.store(i, b.binary(BinaryOp::Add, i32, b.load(i), b.constInt(1)));
    b.setInsertBlock(f->body());
    Instruction* forever = b.loop();
    b.setInsertBlock(forever->block(2));
    b.continueLoop();
    b.setInsertBlock(f->body());
    b.ret(b.load(total));

    EXPECT_EQ(printFunction(*f), "func sum(%n: int) -> int {\n"
                                 "  %total = var function int, 0i\n"
                                 "  loop {\n"
                                 "    init {\n"
                                 "      %i = var function int, 0i\n"
                                 "    }\n"
                                 "    cond {\n"
                                 "      %1:int = load %i\n"
                                 "      %2:bool = lt %1, %n\n"
                                 "    } -> %2\n"
                                 "    body {\n"
                                 "      %3:int = load %i\n"
                                 "      %4:bool = eq %3, 5i\n"
                                 "      if %4 {\n"
                                 "        break\n"
                                 "      } else {}\n"
                                 "      %5:int = load %total\n"
                                 "      %6:int = add %5, %3\n"
                                 "      store %total, %6\n"
                                 "    }\n"
                                 "    continuing {\n"
                                 "      %7:int = load %i\n"
                                 "      %8:int = add %7, 1i\n"
                                 "      store %i, %8\n"
                                 "    }\n"
                                 "  }\n"
                                 "  loop {\n"
                                 "    init {}\n"
                                 "    cond {}\n"
                                 "    body {\n"
                                 "      continue\n"
                                 "    }\n"
                                 "    continuing {}\n"
                                 "  }\n"
                                 "  %9:int = load %total\n"
                                 "  return %9\n"
                                 "}\n");
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    EXPECT_VALID(m);
}

// Struct declarations, access through a pointer and on a value, a swizzled store, a
// sampler uniform and a texture fetch.
TEST(IrPrinter, StructAccessAndSwizzleStore) {
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f2 = T.vector(SK::Float, 2);
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* f4 = T.vector(SK::Float, 4);
    Type* vout = T.createStruct("VertexOut");
    T.setStructMembers(vout, {{"pos", f4, "POSITION"}, {"color", f3, "COLOR0"}});
    m.addStruct(vout);
    Type* light = T.createStruct("Light");
    T.setStructMembers(light, {{"dir", f3, ""}, {"weights", T.array(T.floatType(), 4), ""}});
    m.addStruct(light);

    Instruction* tex = m.addGlobal("tex", T.sampler(SamplerDim::Dim2D), AddressSpace::Uniform);
    m.uniformOf(tex).cgName = "tex";
    m.uniformOf(tex).samplerUnit = 2;
    Instruction* lights = m.addGlobal("lights", T.array(light, 2), AddressSpace::Uniform);
    m.uniformOf(lights).cgName = "lights";

    Function* f = m.createFunction("fill", f3, {{f2, ParamDirection::In}}, {"uv"});
    Builder b(m);
    b.setInsertBlock(f->body());
    Instruction* out = b.var("out", vout);
    Value* sample = b.builtin(BuiltinFn::Tex2D, 0, f4, {b.load(tex), f->params()[0]});
    b.store(b.access(out, {b.constInt(0)}, f4), sample);
    Value* color = b.access(out, {b.constInt(1)}, f3);
    b.storeSwizzle(color, {2, 0}, m.constant(f2, {0, 1}));
    Value* w = b.access(lights, {b.constInt(1), b.constInt(1), b.constInt(3)}, T.floatType());
    Value* splat = b.swizzle(b.load(w), {0, 0, 0});
    Value* outColor = b.access(b.load(out), {b.constInt(1)}, f3);
    Value* scaled = b.binary(BinaryOp::Mul, f3, splat, outColor);
    b.ret(scaled);
    m.setEntryPoint(m.createFunction("main", T.voidType(), {}, {}));

    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "struct VertexOut { float4 pos : POSITION; float3 color : COLOR0; }\n"
                              "struct Light { float3 dir; float[4] weights; }\n"
                              "\n"
                              "%tex = var uniform sampler2D @cgname(\"tex\") @sampler_unit(2)\n"
                              "%lights = var uniform Light[2] @cgname(\"lights\")\n"
                              "\n"
                              "func fill(%uv: float2) -> float3 {\n"
                              "  %out = var function VertexOut\n"
                              "  %1:sampler2D = load %tex\n"
                              "  %2:float4 = builtin tex2D#0 %1, %uv\n"
                              "  %3:ptr<function, float4> = access %out, 0i\n"
                              "  store %3, %2\n"
                              "  %4:ptr<function, float3> = access %out, 1i\n"
                              "  store_swizzle %4 .zx, float2(0, 1)\n"
                              "  %5:ptr<uniform, float> = access %lights, 1i, 1i, 3i\n"
                              "  %6:float = load %5\n"
                              "  %7:float3 = swizzle %6 .xxx\n"
                              "  %8:VertexOut = load %out\n"
                              "  %9:float3 = access %8, 1i\n"
                              "  %10:float3 = mul %7, %9\n"
                              "  return %10\n"
                              "}\n"
                              "\n"
                              "func main() -> void {}\n"
                              "\n"
                              "entry main\n");
    EXPECT_VALID(m);
}

// Every kind of constant, inline.
TEST(IrPrinter, Constants) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    Function* f = m.createFunction("k", T.voidType(), {}, {});
    Builder b(m);
    b.setInsertBlock(f->body());
    auto v = [&](const Type* t, std::vector<double> c) { b.var("", t, m.constant(t, c)); };
    v(T.floatType(), {1});
    v(T.floatType(), {-1.5});
    v(T.floatType(), {double(1.0f / 3)}); // a float widened: shortest float digits
    v(T.floatType(), {1.0 / 3});          // not a float: shortest double digits
    v(T.floatType(), {1e30});
    v(T.floatType(), {-0.0});
    v(T.scalar(SK::Half), {0.5});
    v(T.scalar(SK::Fixed), {2});
    v(T.intType(), {2});
    v(T.intType(), {-7});
    v(T.scalar(SK::UInt), {3});
    v(T.boolType(), {1});
    v(T.boolType(), {0});
    v(T.vector(SK::Float, 3), {1, 0, 0.25});
    v(T.vector(SK::Bool, 2), {1, 0});
    v(T.vector(SK::Int, 3), {1, -2, 3});
    v(T.matrix(SK::Float, 2, 2), {1, 2, 3, 4});
    b.var("inf", T.floatType(), b.constFloat(std::numeric_limits<double>::infinity()));
    b.var("u", T.vector(SK::Half, 4), m.undef(T.vector(SK::Half, 4)));

    EXPECT_EQ(printFunction(*f), "func k() -> void {\n"
                                 "  %1 = var function float, 1.0f\n"
                                 "  %2 = var function float, -1.5f\n"
                                 "  %3 = var function float, 0.33333334f\n"
                                 "  %4 = var function float, 0.3333333333333333f\n"
                                 "  %5 = var function float, 1e+30f\n"
                                 "  %6 = var function float, -0.0f\n"
                                 "  %7 = var function half, 0.5h\n"
                                 "  %8 = var function fixed, 2.0x\n"
                                 "  %9 = var function int, 2i\n"
                                 "  %10 = var function int, -7i\n"
                                 "  %11 = var function uint, 3u\n"
                                 "  %12 = var function bool, true\n"
                                 "  %13 = var function bool, false\n"
                                 "  %14 = var function float3, float3(1, 0, 0.25)\n"
                                 "  %15 = var function bool2, bool2(true, false)\n"
                                 "  %16 = var function int3, int3(1, -2, 3)\n"
                                 "  %17 = var function float2x2, float2x2(1, 2, 3, 4)\n"
                                 "  %inf = var function float, float(inf)\n"
                                 "  %u = var function half4, undef:half4\n"
                                 "}\n");
}

// Unary, convert, splat, select, calls with inout params and name disambiguation:
// a local named like a global or a param, repeated names, an unnamed global.
TEST(IrPrinter, NamesAndValueOps) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f3 = T.vector(SK::Float, 3);
    const Type* i3 = T.vector(SK::Int, 3);
    Instruction* color = m.addGlobal("color", f3, AddressSpace::Private, m.constant(f3, {1, 1, 1}));
    Instruction* anon = m.addGlobal("", T.floatType(), AddressSpace::Private);

    Function* helper = m.createFunction(
        "helper", T.floatType(),
        {{T.pointer(f3, AddressSpace::Function), ParamDirection::InOut}, {f3, ParamDirection::In}},
        {"acc", "x"});
    Builder b(m);
    b.setInsertBlock(helper->body());
    Value* x = helper->params()[1];
    Instruction* local = b.var("color", f3, b.load(color));
    Instruction* shadow = b.var("x", f3, b.unary(UnaryOp::Negate, x));
    Value* ints = b.convert(i3, b.load(shadow));
    Value* back = b.convert(f3, ints);
    Value* ones = b.splat(f3, b.load(anon));
    Value* bigger = b.binary(BinaryOp::Greater, T.vector(SK::Bool, 3), back, ones);
    Value* pick = b.select(bigger, b.load(local), ones);
    b.store(helper->params()[0], pick);
    Instruction* iff = b.ifElse(b.constBool(false));
    b.setInsertBlock(iff->block(0));
    b.var("t", T.floatType());
    b.setInsertBlock(iff->block(1));
    b.var("t", T.floatType());
    b.setInsertBlock(helper->body());
    b.ret(b.swizzle(pick, {1}));

    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Instruction* acc = b.var("acc", f3);
    Value* r = b.call(helper, {acc, m.constant(f3, {0, 1, 2})});
    b.store(anon, r);

    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%color = var private float3, float3(1, 1, 1)\n"
                              "%g1 = var private float\n"
                              "\n"
                              "func helper(%acc: ptr<function, float3> inout, %x: float3) -> "
                              "float {\n"
                              "  %1:float3 = load %color\n"
                              "  %color.1 = var function float3, %1\n"
                              "  %2:float3 = neg %x\n"
                              "  %x.1 = var function float3, %2\n"
                              "  %3:float3 = load %x.1\n"
                              "  %4:int3 = convert %3\n"
                              "  %5:float3 = convert %4\n"
                              "  %6:float = load %g1\n"
                              "  %7:float3 = splat %6\n"
                              "  %8:bool3 = gt %5, %7\n"
                              "  %9:float3 = load %color.1\n"
                              "  %10:float3 = select %8, %9, %7\n"
                              "  store %acc, %10\n"
                              "  if false {\n"
                              "    %t = var function float\n"
                              "  } else {\n"
                              "    %t.1 = var function float\n"
                              "  }\n"
                              "  %11:float = swizzle %10 .y\n"
                              "  return %11\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %acc = var function float3\n"
                              "  %1:float = call helper(%acc, float3(0, 1, 2))\n"
                              "  store %g1, %1\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_VALID(m);
}

// The printer survives IR the verifier rejects: foreign values, bad builtin ids, lanes
// beyond w.
TEST(IrPrinter, BrokenIrPrints) {
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    Function* other = m.createFunction("other", T.voidType(), {{f4, ParamDirection::In}}, {"p"});
    Function* f = m.createFunction("f", T.voidType(), {}, {});
    Builder b(m);
    b.setInsertBlock(f->body());
    b.swizzle(other->params()[0], {0, 5});
    b.builtin(static_cast<BuiltinFn>(9999), 3, T.voidType(), {});
    b.breakLoop();
    EXPECT_EQ(printFunction(*f), "func f() -> void {\n"
                                 "  %1:float2 = swizzle %!p .[0,5]\n"
                                 "  builtin <invalid 9999>#3\n"
                                 "  break\n"
                                 "}\n");
    EXPECT_FALSE(verifyModule(m).empty());
}

} // namespace
} // namespace cgc::ir
