// ShadowSamplers (ir/passes/shadow_samplers.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/shadow_samplers.h"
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

} // namespace
} // namespace cgc::ir
