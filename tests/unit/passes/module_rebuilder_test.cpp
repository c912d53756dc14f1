// ModuleRebuilder (ir/passes/rebuild.h), the copy every rewriting pass starts from.
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/rebuild.h"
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

} // namespace
} // namespace cgc::ir
