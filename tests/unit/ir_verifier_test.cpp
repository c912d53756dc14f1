// The IR verifier: valid modules, the message format, operands, memory, the entry point and
// variables.
// Valid modules pass silently; each rule has a module that breaks it and a phrase its message
// must contain. The fixtures are in ir_verifier_fixtures.h.
#include "ir_verifier_fixtures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

// ---------------------------------------------------------------- valid modules

TEST_F(VerifierTest, ValidVertexProgramHasNoMessages) {
    Type* vout = T.createStruct("VOut");
    T.setStructMembers(vout, {{"pos", f4, "POSITION"}, {"color", f3, "COLOR0"}});
    m.addStruct(vout);
    Instruction* mvp = m.addGlobal("mvp", f4x4, AddressSpace::Uniform);
    m.uniformOf(mvp).cgName = "mvp";
    m.uniformOf(mvp).registerBinding = "c0";
    Instruction* tex = m.addGlobal("tex", T.sampler(SamplerDim::Dim2D), AddressSpace::Uniform);
    m.uniformOf(tex).samplerUnit = 0;
    Instruction* inPos = m.addGlobal("in_POSITION", f4, AddressSpace::Input);
    m.interfaceOf(inPos) = {"POSITION", BuiltinVar::None, 0};
    Instruction* inNormal = m.addGlobal("in_NORMAL", f3, AddressSpace::Input);
    m.interfaceOf(inNormal) = {"NORMAL", BuiltinVar::None, 1};
    Instruction* outPos = m.addGlobal("out_POSITION", f4, AddressSpace::Output);
    m.interfaceOf(outPos) = {"POSITION", BuiltinVar::Position, -1};
    Instruction* outColor = m.addGlobal("out_COLOR0", f3, AddressSpace::Output);
    m.interfaceOf(outColor) = {"COLOR0", BuiltinVar::None, 0};
    Instruction* k = m.addGlobal("k", f1, AddressSpace::Private, b.constFloat(2));

    // float light(float3 n, out float3 c): both branches of an if return.
    Function* light =
        func("light", f1, {{f3, ParamDirection::In}, {fptr(f3), ParamDirection::Out}}, {"n", "c"});
    b.setInsertBlock(light->body());
    Value* d = b.builtin(BuiltinFn::Dot, 0, f1, {light->params()[0], m.constant(f3, {0, 0, 1})});
    b.store(light->params()[1], b.splat(f3, d));
    Instruction* iff = b.ifElse(b.binary(BinaryOp::Greater, b1, d, b.constFloat(0)));
    b.setInsertBlock(iff->block(0));
    b.ret(d);
    b.setInsertBlock(iff->block(1));
    b.ret(b.load(k));

    // VOut main_v(float4 pos, float3 n)
    Function* mainV =
        func("main_v", vout, {{f4, ParamDirection::In}, {f3, ParamDirection::In}}, {"pos", "n"});
    b.setInsertBlock(mainV->body());
    Instruction* o = local("o", vout);
    Value* clip = b.builtin(BuiltinFn::Mul, 0, f4, {b.load(mvp), mainV->params()[0]});
    b.store(b.access(o, {b.constInt(0)}, f4), clip);
    Instruction* col = local("col", f3);
    Value* l = b.call(light, {mainV->params()[1], col});
    Value* oc = b.access(o, {b.constInt(1)}, f3);
    b.store(oc, b.load(col));
    b.storeSwizzle(oc, {0}, l);
    b.storeSwizzle(oc, {2, 1}, b.swizzle(clip, {3, 3}));
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    Instruction* i = local("i", i1);
    b.store(i, b.constInt(0));
    b.setInsertBlock(loop->block(1));
    Value* iv = b.load(i);
    b.setLoopCondition(loop, b.binary(BinaryOp::Less, b1, iv, b.constInt(4)));
    b.setInsertBlock(loop->block(2));
    Value* iv2 = b.load(i);
    Instruction* skip = b.ifElse(b.binary(BinaryOp::Equal, b1, iv2, b.constInt(2)));
    b.setInsertBlock(skip->block(0));
    b.continueLoop();
    b.setInsertBlock(loop->block(2));
    Value* fi = b.convert(f1, iv); // a value of the cond block, used in the body
    Value* uv = b.construct(f4, {fi, fi, m.constant(f2, {0, 0})});
    Value* texel = b.builtin(BuiltinFn::Tex2DLod, 0, f4, {b.load(tex), uv});
    b.storeSwizzle(oc, {0, 1, 2}, b.swizzle(texel, {0, 1, 2}));
    Instruction* stop = b.ifElse(b.binary(BinaryOp::Greater, b1, fi, b.constFloat(2.5)));
    b.setInsertBlock(stop->block(0));
    b.breakLoop();
    b.setInsertBlock(loop->block(3));
    b.store(i, b.binary(BinaryOp::Add, i1, b.load(i), b.constInt(1)));
    Instruction* early = b.ifElse(b.constBool(false));
    b.setInsertBlock(early->block(0));
    b.breakLoop(); // break is allowed in continuing
    b.setInsertBlock(mainV->body());
    Value* r = b.load(o);
    b.ret(b.select(b.constBool(true), r, r));

    // main: stage interface <-> Cg entry.
    b.setInsertBlock(main->body());
    Value* res = b.call(mainV, {b.load(inPos), b.load(inNormal)});
    b.store(outPos, b.access(res, {b.constInt(0)}, f4));
    b.store(outColor, b.access(res, {b.constInt(1)}, f3));
    // Value ops: matrices from rows and from scalars, vector from parts, bit ops.
    const Type* f2x2 = T.matrix(SK::Float, 2, 2);
    Value* row = m.constant(f2, {1, 2});
    Value* m1 = b.construct(f2x2, {row, row});
    Value* m2 =
        b.construct(f2x2, {b.constFloat(1), b.constFloat(2), b.constFloat(3), b.constFloat(4)});
    Value* m3 = b.binary(BinaryOp::Mul, f2x2, m1, m2);
    Value* row0 = b.access(m3, {b.constInt(1)}, f2);
    Value* elem = b.access(m3, {b.constInt(1), b.constInt(0)}, f1);
    b.construct(f3, {row0, elem});
    Value* bits = b.binary(BinaryOp::Shl, i1, b.constInt(1), b.constInt(3));
    b.unary(UnaryOp::BitNot, bits);
    b.unary(UnaryOp::LogicalNot,
            b.binary(BinaryOp::LogicalAnd, b1, b.constBool(true), b.constBool(false)));
    b.unary(UnaryOp::Negate, m3);
    Value* bv = b.binary(BinaryOp::Less, T.vector(SK::Bool, 2), row0, row);
    b.select(bv, row0, row);
    b.convert(T.vector(SK::Half, 2), row0);
    b.splat(f2x2, b.constFloat(0));
    Instruction* s = local("s", f1);
    Instruction* c = local("c", f1);
    b.builtin(BuiltinFn::Sincos, 0, voidT, {b.constFloat(1), s, c});
    b.ret();

    EXPECT_TRUE(isValid());
}

TEST_F(FragmentVerifierTest, ValidFragmentProgramHasNoMessages) {
    Instruction* wpos = m.addGlobal("in_WPOS", f4, AddressSpace::Input);
    m.interfaceOf(wpos) = {"WPOS", BuiltinVar::FragCoord, -1};
    Instruction* face = m.addGlobal("in_FACE", b1, AddressSpace::Input);
    m.interfaceOf(face).builtin = BuiltinVar::FrontFacing;
    Instruction* color = m.addGlobal("out_COLOR", f4, AddressSpace::Output);
    m.interfaceOf(color) = {"COLOR0", BuiltinVar::None, 0};
    Instruction* depth = m.addGlobal("out_DEPTH", f1, AddressSpace::Output);
    m.interfaceOf(depth) = {"DEPTH", BuiltinVar::FragDepth, -1};

    // A non-void function whose only exit is a return inside a loop without condition.
    Function* f = func("find", f1, {{f1, ParamDirection::In}}, {"x"});
    b.setInsertBlock(f->body());
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(2));
    b.ret(f->params()[0]);

    b.setInsertBlock(main->body());
    Value* p = b.load(wpos);
    Value* dx = b.builtin(BuiltinFn::Ddx, 0, f4, {p});
    b.builtin(BuiltinFn::Clip, 0, voidT, {b.swizzle(dx, {0, 1})});
    Instruction* iff = b.ifElse(b.load(face));
    b.setInsertBlock(iff->block(0));
    b.discard();
    b.setInsertBlock(main->body());
    b.store(color, dx);
    b.store(depth, b.call(f, {b.swizzle(p, {2})}));

    EXPECT_TRUE(isValid());
}

// ---------------------------------------------------------------- message format

TEST_F(VerifierTest, MessageNamesFunctionAndInstruction) {
    Instruction* x = local("x", f1);
    b.store(x, b.constInt(1));
    EXPECT_EQ(verifyModule(m),
              std::vector<std::string>{"function 'main': `store %x, 1i`: stored value type int "
                                       "does not match pointee type float"});
}

TEST_F(VerifierTest, GlobalMessageQuotesTheVar) {
    m.addGlobal("pos", f4, AddressSpace::Input);
    EXPECT_EQ(verifyModule(m),
              std::vector<std::string>{"global `%pos = var in float4`: stage input/output variable "
                                       "has neither a semantic nor a builtin"});
}

// ---------------------------------------------------------------- operands

TEST_F(VerifierTest, NullOperand) {
    Instruction* x = local("x", f1);
    b.store(x, b.constFloat(1));
    Surgery::operands(main->body()->instructions().back())[1] = nullptr;
    EXPECT_TRUE(hasError("operand 1 is null"));
}

TEST_F(VerifierTest, UseBeforeDefinition) {
    Instruction* x = local("x", f1);
    Instruction* iff = b.ifElse(b.constBool(true));
    Value* v = b.load(x); // after the if in the body...
    b.setInsertBlock(iff->block(0));
    b.store(x, v); // ...used inside it
    EXPECT_TRUE(hasError("operand 1 is used before its definition"));
}

TEST_F(VerifierTest, DefinitionMustDominateUse) {
    Instruction* x = local("x", f1);
    Instruction* iff = b.ifElse(b.constBool(true));
    b.setInsertBlock(iff->block(0));
    Value* v = b.load(x);
    b.setInsertBlock(iff->block(1));
    b.store(x, v);
    EXPECT_TRUE(hasError("operand 1 is defined in a block that does not enclose this use"));
}

TEST_F(VerifierTest, LoopBodyValuesAreNotVisibleInContinuing) {
    Instruction* x = local("x", f1);
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(2));
    Value* v = b.load(x);
    b.breakLoop();
    b.setInsertBlock(loop->block(3));
    b.store(x, v);
    EXPECT_TRUE(hasError("does not enclose this use"));
}

TEST_F(VerifierTest, LoopInitValuesEndWithTheLoop) {
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    Instruction* i = local("i", i1);
    b.setInsertBlock(main->body());
    b.store(i, b.constInt(1));
    EXPECT_TRUE(hasError("operand 0 is defined in a block that does not enclose this use"));
}

TEST_F(VerifierTest, ValueOfAnotherFunction) {
    Function* g = func("g", voidT, {{f1, ParamDirection::In}}, {"p"});
    b.setInsertBlock(g->body());
    Instruction* gx = local("gx", f1);
    Value* gv = b.load(gx);
    b.setInsertBlock(main->body());
    Instruction* x = local("x", f1);
    b.store(x, g->params()[0]);
    b.store(x, gv);
    EXPECT_TRUE(hasError("operand 1 is a parameter of another function"));
    EXPECT_TRUE(hasError("operand 1 is not defined in this function"));
}

TEST_F(VerifierTest, RemovedGlobal) {
    Instruction* g = m.addGlobal("g", f1, AddressSpace::Private);
    b.load(g);
    m.removeGlobal(g);
    EXPECT_TRUE(hasError("operand 0 refers to a global that is not in the module"));
}

TEST_F(VerifierTest, OperandWithoutResult) {
    Function* g = func("g", voidT);
    Value* call = b.call(g, {});
    Instruction* x = local("x", f1);
    b.store(x, call);
    EXPECT_TRUE(hasError("operand 1 is an instruction without a result"));
}

// ---------------------------------------------------------------- memory

TEST_F(VerifierTest, LoadFromNonPointer) {
    Value* v = b.load(b.constFloat(1));
    Surgery::setType(v, f1);
    EXPECT_TRUE(hasError("load operand of type float is not a pointer"));
}

TEST_F(VerifierTest, LoadResultType) {
    Instruction* x = local("x", f4);
    Surgery::setType(b.load(x), f3);
    EXPECT_TRUE(hasError("load result type float3 does not match pointee type float4"));
}

TEST_F(VerifierTest, StoreToNonPointer) {
    b.store(b.constFloat(1), b.constFloat(2));
    EXPECT_TRUE(hasError("store target of type float is not a pointer"));
}

TEST_F(VerifierTest, StoreIntoUniform) {
    Instruction* u = m.addGlobal("u", f1, AddressSpace::Uniform);
    b.store(u, b.constFloat(1));
    EXPECT_TRUE(hasError("store into read-only address space uniform"));
}

TEST_F(VerifierTest, StoreIntoInput) {
    Instruction* in = m.addGlobal("in_TEXCOORD0", f2, AddressSpace::Input);
    m.interfaceOf(in).semantic = "TEXCOORD0";
    b.storeSwizzle(in, {0}, b.constFloat(1));
    EXPECT_TRUE(hasError("store into read-only address space in"));
}

TEST_F(VerifierTest, StoreSwizzleDuplicateLane) {
    Instruction* x = local("x", f3);
    b.storeSwizzle(x, {0, 0}, m.constant(f2, {1, 2}));
    EXPECT_TRUE(hasError("duplicate lane 0"));
}

TEST_F(VerifierTest, StoreSwizzleLaneOutOfRange) {
    Instruction* x = local("x", f3);
    b.storeSwizzle(x, {3}, b.constFloat(1));
    EXPECT_TRUE(hasError("lane 3 out of range for float3"));
}

TEST_F(VerifierTest, StoreSwizzleLaneCount) {
    Instruction* x = local("x", f4);
    b.storeSwizzle(x, {0, 1}, m.constant(f3, {1, 2, 3}));
    EXPECT_TRUE(hasError("2 lane(s) but the value has 3 component(s)"));
}

TEST_F(VerifierTest, StoreSwizzleValueKind) {
    Instruction* x = local("x", f4);
    b.storeSwizzle(x, {0}, b.constInt(1));
    EXPECT_TRUE(hasError("stored value type int does not match the element kind of float4"));
}

TEST_F(VerifierTest, StoreSwizzleIntoStruct) {
    Type* s = T.createStruct("S");
    T.setStructMembers(s, {{"a", f1, ""}});
    Instruction* x = local("x", s);
    b.storeSwizzle(x, {0}, b.constFloat(1));
    EXPECT_TRUE(hasError("store_swizzle target must point to a vector, not S"));
}

// ---------------------------------------------------------------- entry point

TEST_F(VerifierTest, NoEntryPoint) {
    m.setEntryPoint(nullptr);
    EXPECT_TRUE(hasError("module: no entry point"));
}

TEST_F(VerifierTest, EntryPointNotInModule) {
    m.removeFunction(main);
    m.setEntryPoint(main);
    EXPECT_TRUE(hasError("module: entry point 'main' is not in the module's function list"));
}

TEST_F(VerifierTest, EntryPointSignature) {
    Function* e = func("e", f4, {{f4, ParamDirection::In}}, {"p"});
    b.setInsertBlock(e->body());
    b.ret(e->params()[0]);
    m.setEntryPoint(e);
    EXPECT_TRUE(hasError("function 'e': entry point must return void, not float4"));
    EXPECT_TRUE(hasError("function 'e': entry point must have no parameters"));
}

// ---------------------------------------------------------------- variables

TEST_F(VerifierTest, LocalVarAddressSpace) {
    Instruction* x = local("x", f1);
    Surgery::setType(x, T.pointer(f1, AddressSpace::Private));
    EXPECT_TRUE(hasError("local variable must be in the function address space, not private"));
}

TEST_F(VerifierTest, LocalVarInitializerType) {
    b.var("x", f1, b.constInt(1));
    EXPECT_TRUE(hasError("initializer type int does not match variable type float"));
}

TEST_F(VerifierTest, GlobalMustBeVar) {
    Surgery::globals(m).push_back(m.newInstruction(Op::Load, f1));
    EXPECT_TRUE(hasError("global is not a var"));
}

TEST_F(VerifierTest, GlobalInFunctionSpace) {
    m.addGlobal("g", f1, AddressSpace::Function);
    EXPECT_TRUE(hasError("global variable in the function address space"));
}

TEST_F(VerifierTest, StageOutputNeedsSemanticOrBuiltin) {
    m.addGlobal("o", f4, AddressSpace::Output);
    Instruction* ok = m.addGlobal("p", f4, AddressSpace::Output);
    m.interfaceOf(ok).builtin = BuiltinVar::Position;
    std::vector<std::string> errors = verifyModule(m);
    ASSERT_EQ(errors.size(), 1u) << printModule(m);
    EXPECT_NE(errors[0].find("`%o = var out float4`: stage input/output variable has neither a "
                             "semantic nor a builtin"),
              std::string::npos)
        << errors[0];
}

TEST_F(VerifierTest, BuiltinVarDirectionAndStage) {
    Instruction* g = m.addGlobal("fc", f4, AddressSpace::Output);
    m.interfaceOf(g).builtin = BuiltinVar::FragCoord;
    Instruction* h = m.addGlobal("pos", f4, AddressSpace::Input);
    m.interfaceOf(h).builtin = BuiltinVar::Position;
    EXPECT_TRUE(hasError("builtin frag_coord must be a fragment in variable"));
    EXPECT_TRUE(hasError("builtin position must be a vertex out variable"));
}

TEST_F(VerifierTest, DuplicateLocation) {
    for (const char* name : {"in_a", "in_b"}) {
        Instruction* g = m.addGlobal(name, f4, AddressSpace::Input);
        m.interfaceOf(g) = {"ATTR", BuiltinVar::None, 3};
    }
    EXPECT_TRUE(hasError("`%in_b = var in float4 @semantic(ATTR) @location(3)`: location 3 is "
                         "already used by another stage in variable"));
}

TEST_F(VerifierTest, GlobalInitializerMustBeConstant) {
    Value* v = b.load(local("x", f1));
    m.addGlobal("g", f1, AddressSpace::Private, v);
    EXPECT_TRUE(hasError("global initializer must be a constant"));
}

TEST_F(VerifierTest, GlobalInitializerType) {
    m.addGlobal("g", f1, AddressSpace::Private, b.constInt(2));
    EXPECT_TRUE(hasError("global `%g = var private float, 2i`: initializer type int does not "
                         "match variable type float"));
}

} // namespace
} // namespace cgc::ir
