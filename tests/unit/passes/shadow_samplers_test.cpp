// ShadowSamplers (ir/passes/shadow_samplers.h): Cg snippets lowered to IR, the pass run alone
// (it needs no earlier raise pass), the result verified. The printer spells a sampler the Cg way,
// shadow or not, so the printed module stays the same and the tests check the retyped values'
// types.
#include "ir/passes/shadow_samplers.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using test::functionNamed;
using test::globalNamed;
using test::instructionsOf;
using test::localNamed;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, ShadowSamplersRetypeEveryValueOfACompareGroup) {
    // shadowMap reaches a compare lookup (tex2D with a float3) through a helper's parameter and
    // a local sampler variable; colorMap only plain lookups.
    auto l = lowerCg(R"(uniform sampler2D shadowMap;
uniform sampler2D colorMap;
float4 lit(sampler2D s, float3 c) { sampler2D alias = s; return tex2D(alias, c); }
float4 main_f() : COLOR
{
    float3 c = float3(0.5, 0.5, 0.5);
    return lit(shadowMap, c) * tex2D(colorMap, c.xy);
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_EQ(function(before, "lit"), R"(func lit(%s: sampler2D, %c: float3) -> float4 {
  %alias = var function sampler2D, %s
  %1:sampler2D = load %alias
  %2:float4 = builtin tex2D#1 %1, %c
  return %2
}
)");

    auto reports = passes::analyzeShadowSamplers(m);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].name, "shadowMap");
    EXPECT_EQ(reports[0].plain, nullptr);
    EXPECT_FALSE(reports[0].aggregate);

    EXPECT_TRUE(passes::ShadowSamplers(m));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(l->text(), before); // Cg spelling kept
    Instruction* shadowMap = globalNamed(m, "shadowMap");
    Instruction* colorMap = globalNamed(m, "colorMap");
    Function* lit = functionNamed(m, "lit");
    ASSERT_TRUE(shadowMap && colorMap && lit);
    Instruction* alias = localNamed(*lit, "alias");
    ASSERT_NE(alias, nullptr);
    EXPECT_TRUE(shadowMap->type()->element()->isShadowSampler());
    EXPECT_TRUE(lit->params()[0]->type()->isShadowSampler());
    EXPECT_TRUE(alias->type()->element()->isShadowSampler());
    for (const Instruction* lookup : instructionsOf(*lit, Op::Builtin)) // the value loaded too
        EXPECT_TRUE(lookup->operand(0)->type()->isShadowSampler());
    EXPECT_FALSE(colorMap->type()->element()->isShadowSampler());
    EXPECT_EQ(shadowMap->type()->element()->samplerDim(), SamplerDim::Dim2D);
    EXPECT_EQ(shadowMap->type()->element()->str(), "sampler2D");
}

TEST(IrPasses, ShadowSamplersReportAMixedGroupAndLeaveItAlone) {
    // sm is read by a compare lookup, a size query (fits both) and a plain lookup.
    auto l = lowerCg(R"(uniform sampler2D sm;
float4 main_f() : COLOR
{
    float3 c = float3(0.5, 0.5, 0.5);
    float4 cmp = tex2D(sm, c);
    int3 size = tex2Dsize(sm, 0);
    return cmp + tex2D(sm, c.xy);
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    Function* mainF = functionNamed(m, "main_f");
    ASSERT_NE(mainF, nullptr);
    auto lookups = instructionsOf(*mainF, Op::Builtin);
    ASSERT_EQ(lookups.size(), 3u);
    EXPECT_EQ(lookups[0]->builtin(), BuiltinFn::Tex2D);
    EXPECT_EQ(lookups[1]->builtin(), BuiltinFn::Tex2DSize);
    EXPECT_EQ(lookups[2]->builtin(), BuiltinFn::Tex2D);

    auto reports = passes::analyzeShadowSamplers(m);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].compare, lookups[0]);
    EXPECT_EQ(reports[0].plain, lookups[2]);
    EXPECT_EQ(reports[0].name, "sm");
    EXPECT_EQ(reports[0].lookups.size(), 3u);
    EXPECT_FALSE(passes::ShadowSamplers(m));
    EXPECT_EQ(l->text(), before);
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_FALSE(globalNamed(m, "sm")->type()->element()->isShadowSampler());
}

// How each library function uses its sampler: a table, no IR involved.
TEST(IrPasses, ShadowSamplersClassifyLibraryLookups) {
    // Size queries fit both kinds; tex2Dproj(s, float4) compares only on shadow samplers.
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DSize, 0), passes::SamplerUse::Size);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DProj, 1), passes::SamplerUse::Either);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Tex2DFetch, 0), passes::SamplerUse::Plain);
    EXPECT_EQ(passes::builtinSamplerUse(BuiltinFn::Dot, 0), passes::SamplerUse::None);
}

} // namespace
} // namespace cgc::ir
