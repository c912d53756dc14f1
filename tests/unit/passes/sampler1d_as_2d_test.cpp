// Sampler1DAs2D (ir/passes/sampler1d_as_2d.h): Cg snippets lowered to IR for GLSL ES, the pass
// run after ShadowSamplers as raise.cpp runs them (it classifies the 1D compare lookups first),
// the printed module compared before and after, and the result verified.
#include "ir/passes/sampler1d_as_2d.h"
#include "ir/passes/shadow_samplers.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace cgc::ir {
namespace {

using test::globalNamed;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, Sampler1DAs2DReadsATextureOfHeightOneAtItsRowCentre) {
    // A sampler1D uniform, one read by compare lookups (depth), one in a struct uniform and a
    // helper's parameter; every 1D lookup form.
    auto l = lowerCg(R"(struct Ramps { sampler1D warm; float k; };
uniform sampler1D ramp;
uniform sampler1D depth;
uniform Ramps rs;
float4 look(sampler1D s, float2 t) { return tex1Dproj(s, t); }
float4 main_f(float4 a : TEXCOORD0) : COLOR
{
    float x = a.x;
    float4 r = tex1D(ramp, x);
    r += look(ramp, a.xy);
    r += tex1D(rs.warm, x, a.y, a.z);
    r += tex1Dproj(depth, a.xyz);
    r += tex1Dlod(ramp, a);
    r += tex1Dcmpbias(depth, a);
    r += tex1Dfetch(ramp, int4(a));
    r += float4(tex1Dsize(ramp, 0), 1);
    return r;
})",
                     "glesf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    Instruction* ramp = globalNamed(m, "ramp");
    Instruction* depth = globalNamed(m, "depth");
    Instruction* rs = globalNamed(m, "rs");
    ASSERT_TRUE(ramp && depth && rs);
    ASSERT_EQ(m.structs().size(), 1u);
    const Type* ramps = m.structs()[0];
    const Type* s1 = ramp->type()->element();
    std::string lowered = l->text();
    EXPECT_NE(lowered.find("%ramp = var uniform sampler1D @cgname(\"ramp\")\n"
                           "%depth = var uniform sampler1D @cgname(\"depth\")\n"
                           "%rs = var uniform Ramps @cgname(\"rs\")\n"),
              std::string::npos)
        << lowered;
    EXPECT_EQ(function(lowered, "look"), R"(func look(%s: sampler1D, %t: float2) -> float4 {
  %1:float4 = builtin tex1Dproj#0 %s, %t
  return %1
}
)");
    EXPECT_EQ(function(lowered, "main_f"), R"(func main_f(%a.1: float4) -> float4 {
  %1:float = swizzle %a.1 .x
  %x = var function float, %1
  %2:sampler1D = load %ramp
  %3:float = load %x
  %4:float4 = builtin tex1D#0 %2, %3
  %r = var function float4, %4
  %5:sampler1D = load %ramp
  %6:float2 = swizzle %a.1 .xy
  %7:float4 = call look(%5, %6)
  %8:float4 = load %r
  %9:float4 = add %8, %7
  store %r, %9
  %10:ptr<uniform, sampler1D> = access %rs, 0i
  %11:sampler1D = load %10
  %12:float = load %x
  %13:float = swizzle %a.1 .y
  %14:float = swizzle %a.1 .z
  %15:float4 = builtin tex1D#2 %11, %12, %13, %14
  %16:float4 = load %r
  %17:float4 = add %16, %15
  store %r, %17
  %18:sampler1D = load %depth
  %19:float3 = swizzle %a.1 .xyz
  %20:float4 = builtin tex1Dproj#1 %18, %19
  %21:float4 = load %r
  %22:float4 = add %21, %20
  store %r, %22
  %23:sampler1D = load %ramp
  %24:float4 = builtin tex1Dlod#0 %23, %a.1
  %25:float4 = load %r
  %26:float4 = add %25, %24
  store %r, %26
  %27:sampler1D = load %depth
  %28:float4 = builtin tex1Dcmpbias#0 %27, %a.1
  %29:float4 = load %r
  %30:float4 = add %29, %28
  store %r, %30
  %31:sampler1D = load %ramp
  %32:int4 = convert %a.1
  %33:int4 = construct %32
  %34:float4 = builtin tex1Dfetch#0 %31, %33
  %35:float4 = load %r
  %36:float4 = add %35, %34
  store %r, %36
  %37:sampler1D = load %ramp
  %38:int3 = builtin tex1Dsize#0 %37, 0i
  %39:float3 = convert %38
  %40:float4 = construct %39, 1.0f
  %41:float4 = load %r
  %42:float4 = add %41, %40
  store %r, %42
  %43:float4 = load %r
  return %43
}
)");

    ASSERT_TRUE(passes::ShadowSamplers(m)); // depth: sampler1D, shadow
    std::string before = l->text();
    std::map<const Instruction*, const Type*> cgTypes;
    passes::Sampler1DAs2DConfig config;
    config.cgTypes = &cgTypes;
    EXPECT_TRUE(passes::Sampler1DAs2D(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    // The old struct stays in the module's list, unused.
    EXPECT_NE(after.find("struct Ramps { sampler1D warm; float k; }\n"
                         "struct Ramps { sampler2D warm; float k; }\n"),
              std::string::npos)
        << after;
    EXPECT_NE(after.find("%ramp = var uniform sampler2D @cgname(\"ramp\")\n"
                         "%depth = var uniform sampler2D @cgname(\"depth\")\n"
                         "%rs = var uniform Ramps @cgname(\"rs\")\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(after.find("sampler1D %"), std::string::npos) << after;
    // tex1Dproj(s, (x, q)): (x, 0.5 * q, q).
    EXPECT_EQ(function(after, "look"), R"(func look(%s: sampler2D, %t: float2) -> float4 {
  %1:float = swizzle %t .x
  %2:float = swizzle %t .y
  %3:float = mul 0.5f, %2
  %4:float3 = construct %1, %3, %2
  %5:float4 = builtin tex2Dproj#0 %s, %4
  return %5
}
)");
    // tex1D(ramp, x): tex2D(ramp, (x, 0.5)); tex1D(warm, x, dx, dy): the derivatives (d, 0);
    // tex1Dproj(depth, (x, c, q)): (x, 0.5 * q, c, q), still comparing; tex1Dlod:
    // (x, 0.5, z, w); tex1Dcmpbias: (x, 0.5, compare, bias); tex1Dfetch: row 0, level in .w;
    // tex1Dsize: .y and .z stay 0 (the 2D query's .y is the height, 1).
    EXPECT_EQ(function(after, "main_f"), R"(func main_f(%a.1: float4) -> float4 {
  %1:float = swizzle %a.1 .x
  %x = var function float, %1
  %2:sampler2D = load %ramp
  %3:float = load %x
  %4:float2 = construct %3, 0.5f
  %5:float4 = builtin tex2D#0 %2, %4
  %r = var function float4, %5
  %6:sampler2D = load %ramp
  %7:float2 = swizzle %a.1 .xy
  %8:float4 = call look(%6, %7)
  %9:float4 = load %r
  %10:float4 = add %9, %8
  store %r, %10
  %11:ptr<uniform, sampler2D> = access %rs, 0i
  %12:sampler2D = load %11
  %13:float = load %x
  %14:float = swizzle %a.1 .y
  %15:float = swizzle %a.1 .z
  %16:float2 = construct %13, 0.5f
  %17:float2 = construct %14, 0.0f
  %18:float2 = construct %15, 0.0f
  %19:float4 = builtin tex2D#2 %12, %16, %17, %18
  %20:float4 = load %r
  %21:float4 = add %20, %19
  store %r, %21
  %22:sampler2D = load %depth
  %23:float3 = swizzle %a.1 .xyz
  %24:float = swizzle %23 .x
  %25:float = swizzle %23 .z
  %26:float = mul 0.5f, %25
  %27:float = swizzle %23 .y
  %28:float4 = construct %24, %26, %27, %25
  %29:float4 = builtin tex2Dproj#1 %22, %28
  %30:float4 = load %r
  %31:float4 = add %30, %29
  store %r, %31
  %32:sampler2D = load %ramp
  %33:float = swizzle %a.1 .x
  %34:float = swizzle %a.1 .z
  %35:float = swizzle %a.1 .w
  %36:float4 = construct %33, 0.5f, %34, %35
  %37:float4 = builtin tex2Dlod#0 %32, %36
  %38:float4 = load %r
  %39:float4 = add %38, %37
  store %r, %39
  %40:sampler2D = load %depth
  %41:float = swizzle %a.1 .x
  %42:float = swizzle %a.1 .y
  %43:float = swizzle %a.1 .w
  %44:float4 = construct %41, 0.5f, %42, %43
  %45:float4 = builtin tex2Dcmpbias#0 %40, %44
  %46:float4 = load %r
  %47:float4 = add %46, %45
  store %r, %47
  %48:sampler2D = load %ramp
  %49:int4 = convert %a.1
  %50:int4 = construct %49
  %51:int = swizzle %50 .x
  %52:int = swizzle %50 .z
  %53:int = swizzle %50 .w
  %54:int4 = construct %51, 0i, %52, %53
  %55:float4 = builtin tex2Dfetch#0 %48, %54
  %56:float4 = load %r
  %57:float4 = add %56, %55
  store %r, %57
  %58:sampler2D = load %ramp
  %59:int3 = builtin tex2Dsize#0 %58, 0i
  %60:int = swizzle %59 .x
  %61:int3 = construct %60, 0i, 0i
  %62:float3 = convert %61
  %63:float4 = construct %62, 1.0f
  %64:float4 = load %r
  %65:float4 = add %64, %63
  store %r, %65
  %66:float4 = load %r
  return %66
}
)");
    EXPECT_EQ(function(after, "main"), function(before, "main"));
    EXPECT_TRUE(depth->type()->element()->isShadowSampler());
    EXPECT_FALSE(ramp->type()->element()->isShadowSampler());
    ASSERT_EQ(cgTypes.size(), 3u);
    EXPECT_EQ(cgTypes.at(ramp), s1);
    EXPECT_EQ(cgTypes.at(rs), ramps);
    EXPECT_EQ(cgTypes.at(depth)->samplerDim(), SamplerDim::Dim1D);
    EXPECT_EQ(m.globals().front(), ramp); // retyped in place: handles and order kept
    EXPECT_EQ(ramp->uniform().cgName, "ramp");
    EXPECT_FALSE(passes::Sampler1DAs2D(m)); // nothing left to rewrite
    EXPECT_EQ(l->text(), after);
}

// With `arrays` (GLSL ES 3.00) sampler1DARRAY becomes sampler2DArray, the layer after v = 0.5;
// without, 1D array samplers are left alone.
TEST(IrPasses, Sampler1DAs2DMakesOneDArraysTwoDArraysOnRequest) {
    const char* source = R"(uniform sampler1DARRAY layers;
float4 main_f(float4 a : TEXCOORD0) : COLOR
{
    return tex1DARRAYproj(layers, a) + float4(tex1DARRAYsize(layers, 0), 0);
})";
    auto plain = lowerCg(source, "glesf", "main_f");
    ASSERT_TRUE(plain->ok()) << plain->diagnostics;
    std::string lowered = plain->text();
    EXPECT_EQ(function(lowered, "main_f"), R"(func main_f(%a.1: float4) -> float4 {
  %1:sampler1DARRAY = load %layers
  %2:float4 = builtin tex1DARRAYproj#1 %1, %a.1
  %3:sampler1DARRAY = load %layers
  %4:int3 = builtin tex1DARRAYsize#0 %3, 0i
  %5:float3 = convert %4
  %6:float4 = construct %5, 0.0f
  %7:float4 = add %2, %6
  return %7
}
)");
    passes::ShadowSamplers(*plain->module);
    std::string before = plain->text();
    EXPECT_FALSE(passes::Sampler1DAs2D(*plain->module)); // ES 1.00: refused by the GLSL check
    EXPECT_EQ(plain->text(), before);

    auto l = lowerCg(source, "glesf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    passes::ShadowSamplers(*l->module);
    passes::Sampler1DAs2DConfig config;
    config.arrays = true;
    EXPECT_TRUE(passes::Sampler1DAs2D(*l->module, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%layers = var uniform sampler2DARRAY @cgname(\"layers\")\n"),
              std::string::npos)
        << after;
    // No projective compare of 2D arrays: x / q, 0.5, the layer, compare / q; the size is
    // (width, layers, 0) from (width, 1, layers).
    EXPECT_EQ(function(after, "main_f"), R"(func main_f(%a.1: float4) -> float4 {
  %1:sampler2DARRAY = load %layers
  %2:float = swizzle %a.1 .x
  %3:float = swizzle %a.1 .w
  %4:float = div %2, %3
  %5:float = swizzle %a.1 .y
  %6:float = swizzle %a.1 .z
  %7:float = div %6, %3
  %8:float4 = construct %4, 0.5f, %5, %7
  %9:float4 = builtin tex2DARRAY#1 %1, %8
  %10:sampler2DARRAY = load %layers
  %11:int3 = builtin tex2DARRAYsize#0 %10, 0i
  %12:int = swizzle %11 .x
  %13:int = swizzle %11 .z
  %14:int3 = construct %12, %13, 0i
  %15:float3 = convert %14
  %16:float4 = construct %15, 0.0f
  %17:float4 = add %9, %16
  return %17
}
)");
}

} // namespace
} // namespace cgc::ir
