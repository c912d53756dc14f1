// Sampler1DAs2D (ir/passes/sampler1d_as_2d.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/sampler1d_as_2d.h"
#include "ir/passes/shadow_samplers.h"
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
using test::interfaceVar;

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

} // namespace
} // namespace cgc::ir
