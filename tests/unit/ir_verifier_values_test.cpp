// The IR verifier: access chains, values (swizzle, construct, convert, splat, operators,
// select), calls and builtins.
// Valid modules pass silently; each rule has a module that breaks it and a phrase its message
// must contain. The fixtures are in ir_verifier_fixtures.h.
#include "ir_verifier_fixtures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

// ---------------------------------------------------------------- access

class AccessTest : public VerifierTest {
protected:
    AccessTest() {
        s = T.createStruct("S");
        T.setStructMembers(s, {{"a", f4, ""}, {"b", T.array(f1, 3), ""}});
        x = local("x", s);
    }
    Type* s;
    Instruction* x;
};

TEST_F(AccessTest, ValidChains) {
    b.access(x, {b.constInt(1), b.constInt(2)}, f1);
    b.access(x, {b.constInt(0), b.load(local("i", i1))}, f1);
    b.access(b.load(x), {b.constInt(0)}, f4);
    EXPECT_TRUE(isValid());
}

TEST_F(AccessTest, StructIndexMustBeConstant) {
    Instruction* i = local("i", i1);
    b.access(x, {b.load(i)}, f4);
    EXPECT_TRUE(hasError("index 0: struct member index must be a constant"));
}

TEST_F(AccessTest, StructIndexOutOfRange) {
    b.access(x, {b.constInt(2)}, f4);
    EXPECT_TRUE(hasError("index 0: struct member index 2 out of range for S (2 members)"));
}

TEST_F(AccessTest, ArrayIndexOutOfRange) {
    b.access(x, {b.constInt(1), b.constInt(3)}, f1);
    EXPECT_TRUE(hasError("index 1: array index 3 out of range for float[3]"));
}

TEST_F(AccessTest, IndexMustBeInteger) {
    b.access(x, {b.constInt(1), b.constFloat(0)}, f1);
    EXPECT_TRUE(hasError("index 1 of type float is not an integer scalar"));
}

TEST_F(AccessTest, CannotIndexScalar) {
    b.access(x, {b.constInt(0), b.constInt(1), b.constInt(0)}, f1);
    EXPECT_TRUE(hasError("index 2: cannot index into float"));
}

TEST_F(AccessTest, ResultElementType) {
    b.access(x, {b.constInt(0)}, f3);
    EXPECT_TRUE(
        hasError("access result type ptr<function, float3> does not match ptr<function, float4>"));
}

TEST_F(AccessTest, ResultAddressSpace) {
    Value* a = b.access(x, {b.constInt(0)}, f4);
    Surgery::setType(a, T.pointer(f4, AddressSpace::Private));
    EXPECT_TRUE(
        hasError("access result type ptr<private, float4> does not match ptr<function, float4>"));
}

TEST_F(AccessTest, ValueBaseGivesValue) {
    Value* a = b.access(b.load(x), {b.constInt(0)}, f4);
    Surgery::setType(a, fptr(f4));
    EXPECT_TRUE(hasError("access result type ptr<function, float4> does not match float4"));
}

TEST_F(AccessTest, NoIndex) {
    b.access(x, {}, s);
    EXPECT_TRUE(hasError("access needs a base and at least one index"));
}

// ---------------------------------------------------------------- values

TEST_F(VerifierTest, SwizzleLaneOutOfRange) {
    b.swizzle(m.constant(f2, {1, 2}), {0, 2});
    EXPECT_TRUE(hasError("lane 2 out of range for float2"));
}

TEST_F(VerifierTest, SwizzleOfScalarOnlyLaneZero) {
    b.swizzle(b.constFloat(1), {0, 0, 0});
    EXPECT_TRUE(isValid());
    b.swizzle(b.constFloat(1), {1});
    EXPECT_TRUE(hasError("lane 1 out of range for float"));
}

TEST_F(VerifierTest, SwizzleLaneCount) {
    b.swizzle(m.constant(f4, {1, 2, 3, 4}), {0, 1, 2, 3, 0});
    EXPECT_TRUE(hasError("swizzle must select 1 to 4 lanes, not 5"));
}

TEST_F(VerifierTest, SwizzleResultType) {
    Value* s = b.swizzle(m.constant(f4, {1, 2, 3, 4}), {0, 1});
    Surgery::setType(s, f3);
    EXPECT_TRUE(hasError("swizzle result type float3 does not match float2"));
}

TEST_F(VerifierTest, SwizzleOfMatrix) {
    b.swizzle(b.splat(f4x4, b.constFloat(1)), {0});
    EXPECT_TRUE(hasError("swizzle source must be a scalar or vector, not float4x4"));
}

TEST_F(VerifierTest, ConstructVectorComponentCount) {
    b.construct(f4, {m.constant(f2, {1, 2}), b.constFloat(3)});
    EXPECT_TRUE(hasError("construct of float4 from 3 component(s)"));
}

TEST_F(VerifierTest, ConstructVectorPartKind) {
    b.construct(f2, {b.constFloat(1), b.constInt(2)});
    EXPECT_TRUE(hasError("construct part 1 of type int is not a float scalar or vector"));
}

TEST_F(VerifierTest, ConstructMatrixShape) {
    b.construct(T.matrix(SK::Float, 2, 3), {m.constant(f2, {1, 2}), m.constant(f2, {3, 4})});
    EXPECT_TRUE(hasError("construct of float2x3 needs 2 row vectors of float3 or 6 scalars"));
}

TEST_F(VerifierTest, ConstructStructMembers) {
    Type* s = T.createStruct("S");
    T.setStructMembers(s, {{"pos", f4, ""}, {"color", f3, ""}});
    b.construct(s, {m.constant(f4, {0, 0, 0, 1})});
    b.construct(s, {m.constant(f4, {0, 0, 0, 1}), m.constant(f4, {1, 1, 1, 1})});
    EXPECT_TRUE(hasError("construct of S needs 2 member value(s), got 1"));
    EXPECT_TRUE(hasError("construct member 1 (color) has type float4, expected float3"));
}

TEST_F(VerifierTest, ConstructArrayElements) {
    const Type* arr = T.array(f1, 3);
    b.construct(arr, {b.constFloat(1), b.constFloat(2)});
    b.construct(arr, {b.constFloat(1), b.constFloat(2), b.constInt(3)});
    EXPECT_TRUE(hasError("construct of float[3] needs 3 element(s), got 2"));
    EXPECT_TRUE(hasError("construct element 2 has type int, expected float"));
}

TEST_F(VerifierTest, ConstructScalar) {
    b.construct(f1, {b.constFloat(1)});
    EXPECT_TRUE(hasError("cannot construct a value of type float"));
}

TEST_F(VerifierTest, ConvertChangesShape) {
    b.convert(T.vector(SK::Int, 3), m.constant(f4, {1, 2, 3, 4}));
    EXPECT_TRUE(hasError("convert must keep the shape: float4 to int3"));
}

TEST_F(VerifierTest, SplatOfVector) {
    b.splat(f4, m.constant(f2, {1, 2}));
    EXPECT_TRUE(hasError("splat operand must be a scalar, not float2"));
}

TEST_F(VerifierTest, SplatChangesKind) {
    b.splat(f4, b.constInt(1));
    EXPECT_TRUE(hasError("splat result float4 has another scalar kind than int"));
}

TEST_F(VerifierTest, SplatToScalar) {
    b.splat(f1, b.constFloat(1));
    EXPECT_TRUE(hasError("splat result must be a vector or matrix, not float"));
}

TEST_F(VerifierTest, UnaryOperandKind) {
    b.unary(UnaryOp::LogicalNot, b.constFloat(1));
    b.unary(UnaryOp::BitNot, b.constFloat(1));
    b.unary(UnaryOp::Negate, b.constBool(true));
    EXPECT_TRUE(hasError("not of operand type float"));
    EXPECT_TRUE(hasError("bitnot of operand type float"));
    EXPECT_TRUE(hasError("neg of operand type bool"));
}

TEST_F(VerifierTest, BinaryOperandTypesDiffer) {
    b.binary(BinaryOp::Add, f4, m.constant(f4, {1, 2, 3, 4}), b.constFloat(1));
    EXPECT_TRUE(hasError("binary operands have different types float4 and float"));
}

TEST_F(VerifierTest, ComparisonResultMustBeBool) {
    b.binary(BinaryOp::Less, f1, b.constFloat(1), b.constFloat(2));
    b.binary(BinaryOp::Equal, b1, m.constant(f2, {1, 2}), m.constant(f2, {1, 2}));
    EXPECT_TRUE(hasError("comparison result float must be a bool of the shape of float"));
    EXPECT_TRUE(hasError("comparison result bool must be a bool of the shape of float2"));
}

TEST_F(VerifierTest, LogicalOpsNeedBools) {
    b.binary(BinaryOp::LogicalOr, f1, b.constFloat(1), b.constFloat(2));
    EXPECT_TRUE(hasError("logical or of non-bool operands float"));
}

TEST_F(VerifierTest, BitOpsNeedIntegers) {
    b.binary(BinaryOp::Shl, f1, b.constFloat(1), b.constFloat(2));
    EXPECT_TRUE(hasError("shl of non-integer operands float"));
}

TEST_F(VerifierTest, ArithmeticOnBools) {
    b.binary(BinaryOp::Add, b1, b.constBool(true), b.constBool(true));
    EXPECT_TRUE(hasError("arithmetic add of bool operands bool"));
}

TEST_F(VerifierTest, BinaryResultType) {
    b.binary(BinaryOp::Mul, f2, b.constFloat(1), b.constFloat(2));
    EXPECT_TRUE(hasError("binary result type float2 differs from operand type float"));
}

TEST_F(VerifierTest, SelectCondition) {
    b.select(b.constFloat(1), b.constFloat(1), b.constFloat(2));
    b.select(m.constant(T.vector(SK::Bool, 2), {1, 0}), m.constant(f3, {1, 2, 3}),
             m.constant(f3, {1, 2, 3}));
    EXPECT_TRUE(hasError("select condition float must be a bool scalar or a bool vector"));
    EXPECT_TRUE(hasError("select condition bool2 must be a bool scalar or a bool vector"));
}

TEST_F(VerifierTest, SelectOperandTypes) {
    b.select(b.constBool(true), b.constFloat(1), b.constInt(2));
    EXPECT_TRUE(hasError("select operands have different types float and int"));
}

// ---------------------------------------------------------------- calls

class CallTest : public VerifierTest {
protected:
    CallTest() {
        callee = func("shade", f1, {{f4, ParamDirection::In}, {fptr(f4), ParamDirection::Out}},
                      {"x", "o"});
        b.setInsertBlock(callee->body());
        b.ret(b.constFloat(0));
        b.setInsertBlock(main->body());
        out = local("out", f4);
    }
    Function* callee;
    Instruction* out;
    Value* v4() { return m.constant(f4, {1, 2, 3, 4}); }
};

TEST_F(CallTest, Valid) {
    b.call(callee, {v4(), out});
    EXPECT_TRUE(isValid());
}

TEST_F(CallTest, ArgumentCount) {
    b.call(callee, {v4()});
    EXPECT_TRUE(hasError("call to 'shade' passes 1 argument(s), expected 2"));
}

TEST_F(CallTest, InArgumentType) {
    b.call(callee, {b.constFloat(1), out});
    EXPECT_TRUE(hasError("argument 0 type float does not match parameter type float4"));
}

TEST_F(CallTest, OutArgumentMustBePointer) {
    b.call(callee, {v4(), v4()});
    EXPECT_TRUE(
        hasError("argument 1 for an out/inout parameter must be a pointer to float4, not float4"));
}

TEST_F(CallTest, OutArgumentPointee) {
    b.call(callee, {v4(), local("o3", f3)});
    EXPECT_TRUE(hasError("must be a pointer to float4, not ptr<function, float3>"));
}

TEST_F(CallTest, OutArgumentIntoUniform) {
    Instruction* u = m.addGlobal("u", f4, AddressSpace::Uniform);
    b.call(callee, {v4(), u});
    EXPECT_TRUE(hasError(
        "argument 1 for an out/inout parameter points into read-only address space uniform"));
}

TEST_F(CallTest, ResultType) {
    Surgery::setType(b.call(callee, {v4(), out}), f4);
    EXPECT_TRUE(
        hasError("call result type float4 does not match the return type float of 'shade'"));
}

TEST_F(CallTest, CalleeNotInModule) {
    b.call(callee, {v4(), out});
    m.removeFunction(callee);
    EXPECT_TRUE(hasError("callee 'shade' is not in the module"));
}

TEST_F(VerifierTest, OutParamMustBePointer) {
    Function* f =
        func("f", voidT, {{f4, ParamDirection::Out}, {fptr(f4), ParamDirection::In}}, {"a", "b"});
    (void)f;
    EXPECT_TRUE(
        hasError("function 'f': parameter 0 is out/inout but its type float4 is not a pointer"));
    EXPECT_TRUE(hasError("function 'f': parameter 1 is an in parameter of pointer type"));
}

TEST_F(VerifierTest, Recursion) {
    Function* f = func("f", voidT);
    Function* g = func("g", voidT);
    b.setInsertBlock(f->body());
    b.call(g, {});
    b.setInsertBlock(g->body());
    b.call(f, {});
    EXPECT_TRUE(hasError("module: recursive call cycle f -> g -> f"));
}

// ---------------------------------------------------------------- builtins

TEST_F(VerifierTest, BuiltinInvalidId) {
    b.builtin(BuiltinFn::Count, 0, f1, {});
    EXPECT_TRUE(hasError("invalid builtin id"));
}

TEST_F(VerifierTest, BuiltinOverloadOutOfRange) {
    b.builtin(BuiltinFn::Mul, 3, f4, {});
    EXPECT_TRUE(hasError("overload index 3 out of range for 'mul' (3 overload(s))"));
}

TEST_F(VerifierTest, BuiltinArgumentCount) {
    b.builtin(BuiltinFn::Mul, 0, f4, {m.constant(f4, {1, 2, 3, 4})});
    EXPECT_TRUE(hasError("builtin mul#0 expects 2 argument(s), got 1"));
}

TEST_F(VerifierTest, BuiltinArgumentShape) {
    Value* mat = b.splat(f4x4, b.constFloat(1));
    b.builtin(BuiltinFn::Mul, 0, f4, {mat, m.constant(f3, {1, 2, 3})}); // C bound to 4, then 3
    EXPECT_TRUE(hasError("argument 1 type float3 does not match parameter 'fC' of builtin mul#0"));
}

TEST_F(VerifierTest, BuiltinArgumentBase) {
    b.builtin(BuiltinFn::Normalize, 0, f3, {m.constant(T.vector(SK::Int, 3), {1, 2, 3})});
    EXPECT_TRUE(
        hasError("argument 0 type int3 does not match parameter 'fN' of builtin normalize#0"));
}

TEST_F(VerifierTest, BuiltinResultType) {
    b.builtin(BuiltinFn::Dot, 0, f3, {m.constant(f3, {1, 2, 3}), m.constant(f3, {1, 2, 3})});
    EXPECT_TRUE(hasError("result type float3 does not match 'f' of builtin dot#0"));
}

TEST_F(VerifierTest, BuiltinSampler) {
    Instruction* t = m.addGlobal("t", T.sampler(SamplerDim::Cube), AddressSpace::Uniform);
    b.builtin(BuiltinFn::Tex2D, 0, f4, {b.load(t), m.constant(f2, {0, 0})});
    EXPECT_TRUE(
        hasError("argument 0 type samplerCUBE does not match parameter 's2D' of builtin tex2D#0"));
}

TEST_F(VerifierTest, BuiltinOutParameter) {
    b.builtin(BuiltinFn::Modf, 0, f1, {b.constFloat(1.5), b.constFloat(0)});
    EXPECT_TRUE(hasError("argument 1 type float does not match out parameter 'ofN' of builtin "
                         "modf#0 (needs a pointer)"));
}

TEST_F(VerifierTest, FragmentOnlyBuiltinInVertexProgram) {
    b.builtin(BuiltinFn::Ddx, 0, f1, {b.constFloat(1)});
    EXPECT_TRUE(hasError("builtin 'ddx' is only available in fragment programs"));
}

} // namespace
} // namespace cgc::ir
