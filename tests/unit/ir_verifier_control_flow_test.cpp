// The IR verifier: block structure, break / continue, return, if and loop.
// Valid modules pass silently; each rule has a module that breaks it and a phrase its message
// must contain. The fixtures are in ir_verifier_fixtures.h.
#include "ir_verifier_fixtures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

// ---------------------------------------------------------------- structure

TEST_F(VerifierTest, InstructionParentMismatch) {
    Instruction* x = local("x", f1);
    Instruction* iff = b.ifElse(b.constBool(true));
    Surgery::setParent(x, iff->block(0));
    EXPECT_TRUE(hasError("instruction's parent is not the block containing it"));
}

TEST_F(VerifierTest, BlockParentMismatch) {
    Instruction* a = b.ifElse(b.constBool(true));
    Instruction* c = b.ifElse(b.constBool(true));
    Surgery::setParentInstruction(a->block(1), c);
    EXPECT_TRUE(hasError("block's parent instruction is not the instruction owning it"));
}

TEST_F(VerifierTest, BlockOfAnotherFunction) {
    Function* g = func("g", voidT);
    Instruction* iff = b.ifElse(b.constBool(true));
    Surgery::blocks(iff)[0] = m.newBlock(g, iff);
    EXPECT_TRUE(hasError("block belongs to another function"));
}

TEST_F(VerifierTest, BlockReachedTwice) {
    Instruction* iff = b.ifElse(b.constBool(true));
    Surgery::blocks(iff)[1] = iff->block(0);
    EXPECT_TRUE(hasError("block is reachable more than once"));
}

TEST_F(VerifierTest, BlockNestedInItself) {
    Instruction* iff = b.ifElse(b.constBool(true));
    Surgery::blocks(iff)[1] = main->body();
    EXPECT_TRUE(hasError("block is reachable more than once"));
    EXPECT_EQ(printFunction(*main), "func main() -> void {\n"
                                    "  if true {} else {<cycle>}\n"
                                    "}\n");
}

TEST_F(VerifierTest, NullBlock) {
    Instruction* loop = b.loop();
    Surgery::blocks(loop)[2] = nullptr;
    EXPECT_TRUE(hasError("`loop {...}`: null block"));
}

TEST_F(VerifierTest, InstructionReachedTwice) {
    Instruction* x = local("x", f1);
    Surgery::insts(main->body()).push_back(x);
    EXPECT_TRUE(hasError("instruction appears more than once"));
}

TEST_F(VerifierTest, TerminatorNotAtEndOfBlock) {
    b.ret();
    local("dead", f1);
    EXPECT_TRUE(hasError("terminator is not at the end of its block"));
}

// ---------------------------------------------------------------- break / continue

TEST_F(VerifierTest, BreakOutsideLoop) {
    Instruction* iff = b.ifElse(b.constBool(true));
    b.setInsertBlock(iff->block(0));
    b.breakLoop();
    EXPECT_TRUE(hasError("break outside of a loop"));
}

TEST_F(VerifierTest, BreakInLoopInit) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    b.breakLoop();
    EXPECT_TRUE(hasError("break in the init or cond block of a loop"));
}

TEST_F(VerifierTest, BreakInNestedLoopCondInsideBody) {
    Instruction* outer = b.loop();
    b.setInsertBlock(outer->block(2));
    Instruction* inner = b.loop();
    b.setInsertBlock(inner->block(1));
    b.breakLoop();
    EXPECT_TRUE(hasError("break in the init or cond block of a loop"));
}

TEST_F(VerifierTest, ContinueOutsideLoop) {
    b.continueLoop();
    EXPECT_TRUE(hasError("continue outside of a loop"));
}

TEST_F(VerifierTest, ContinueInLoopCond) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(1));
    b.continueLoop();
    EXPECT_TRUE(hasError("continue in the init or cond block of a loop"));
}

TEST_F(VerifierTest, ContinueInContinuing) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(3));
    Instruction* iff = b.ifElse(b.constBool(true));
    b.setInsertBlock(iff->block(1));
    b.continueLoop();
    EXPECT_TRUE(hasError("continue in the continuing block of a loop"));
}

// ---------------------------------------------------------------- return

TEST_F(VerifierTest, ReturnValueInVoidFunction) {
    b.ret(b.constFloat(1));
    EXPECT_TRUE(hasError("return with a value in a void function"));
}

TEST_F(VerifierTest, ReturnWithoutValue) {
    Function* f = func("f", f4);
    b.setInsertBlock(f->body());
    b.ret();
    EXPECT_TRUE(hasError("return without a value in a function returning float4"));
}

TEST_F(VerifierTest, ReturnTypeMismatch) {
    Function* f = func("f", f4);
    b.setInsertBlock(f->body());
    b.ret(m.constant(f3, {1, 2, 3}));
    EXPECT_TRUE(
        hasError("return value type float3 does not match the function's return type float4"));
}

TEST_F(VerifierTest, NonVoidFunctionFallsOffTheEnd) {
    Function* f = func("f", f1, {{b1, ParamDirection::In}}, {"c"});
    b.setInsertBlock(f->body());
    Instruction* iff = b.ifElse(f->params()[0]);
    b.setInsertBlock(iff->block(0));
    b.ret(b.constFloat(1));
    EXPECT_TRUE(
        hasError("function 'f': non-void function can reach the end of its body without a return"));
}

TEST_F(VerifierTest, NonVoidFunctionLoopThatBreaks) {
    Function* f = func("f", f1);
    b.setInsertBlock(f->body());
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(2));
    Instruction* iff = b.ifElse(b.constBool(true));
    b.setInsertBlock(iff->block(0));
    b.breakLoop();
    b.setInsertBlock(loop->block(2));
    b.ret(b.constFloat(1));
    EXPECT_TRUE(hasError("can reach the end of its body without a return"));
}

TEST_F(VerifierTest, NonVoidFunctionEndingInIfBothReturning) {
    Function* f = func("f", f1, {{b1, ParamDirection::In}}, {"c"});
    b.setInsertBlock(f->body());
    Instruction* iff = b.ifElse(f->params()[0]);
    b.setInsertBlock(iff->block(0));
    b.ret(b.constFloat(1));
    b.setInsertBlock(iff->block(1));
    b.ret(b.constFloat(2));
    EXPECT_TRUE(isValid());
}

// ---------------------------------------------------------------- if / loop

TEST_F(VerifierTest, IfConditionMustBeBoolScalar) {
    b.ifElse(b.constFloat(1));
    b.ifElse(m.constant(T.vector(SK::Bool, 2), {1, 1}));
    EXPECT_TRUE(hasError("if condition of type float must be a bool scalar"));
    EXPECT_TRUE(hasError("if condition of type bool2 must be a bool scalar"));
}

TEST_F(VerifierTest, IfBlockCount) {
    Instruction* iff = b.ifElse(b.constBool(true));
    Surgery::blocks(iff).pop_back();
    EXPECT_TRUE(hasError("if must have exactly 2 blocks, has 1"));
}

TEST_F(VerifierTest, LoopBlockCount) {
    Instruction* loop = b.loop();
    Surgery::blocks(loop).pop_back();
    EXPECT_TRUE(hasError("loop must have exactly 4 blocks (init, cond, body, continuing), has 3"));
}

TEST_F(VerifierTest, LoopConditionMustBeBoolScalar) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(1));
    b.setLoopCondition(loop, b.load(local("x", f1)));
    EXPECT_TRUE(hasError("loop condition of type float must be a bool scalar"));
}

TEST_F(VerifierTest, LoopConditionDefinedInCondBlock) {
    Instruction* c = local("c", b1);
    Value* before = b.load(c);
    Instruction* loop = b.loop();
    b.setLoopCondition(loop, before);
    EXPECT_TRUE(hasError("loop condition must be defined in the loop's cond block"));
}

TEST_F(VerifierTest, LoopConditionInNestedBlockOfCond) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(1));
    Instruction* iff = b.ifElse(b.constBool(true));
    b.setInsertBlock(iff->block(0));
    b.setLoopCondition(loop, b.load(local("c", b1)));
    EXPECT_TRUE(hasError("loop condition must be defined in the loop's cond block"));
}

TEST_F(VerifierTest, ConstantLoopConditionIsAllowed) {
    Instruction* loop = b.loop();
    b.setLoopCondition(loop, b.constBool(false));
    EXPECT_TRUE(isValid());
}

TEST_F(VerifierTest, DiscardInVertexProgram) {
    b.discard();
    EXPECT_TRUE(hasError("discard in a vertex program"));
}

} // namespace
} // namespace cgc::ir
