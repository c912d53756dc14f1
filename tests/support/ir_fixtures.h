// IR modules and helpers shared by the backend tests (GLSL and SPIR-V), built with
// ir::Builder exactly as lowering would build them.
#pragma once

#include "ir/ir.h"
#include "ir/verifier.h"

#include <memory>
#include <string>

namespace cgc::test {

// The verifier's errors for m, one per line ("" for a valid module).
inline std::string verifierErrors(const ir::Module& m) {
    std::string s;
    for (const std::string& e : ir::verifyModule(m)) s += e + "\n";
    return s;
}

#define EXPECT_VALID(m) EXPECT_EQ(::cgc::test::verifierErrors(m), "")

using ir::AddressSpace;
using ir::BinaryOp;
using ir::Builder;
using ir::BuiltinFn;
using ir::BuiltinVar;
using ir::Function;
using ir::Instruction;
using ir::Module;
using ir::ParamDirection;
using ir::Stage;
using ir::Type;
using ir::TypeTable;
using ir::Value;

inline Instruction* interfaceVar(Module& m, const std::string& name, const Type* t, AddressSpace s,
                                 const std::string& semantic, int location = -1,
                                 BuiltinVar builtin = BuiltinVar::None) {
    Instruction* v = m.addGlobal(name, t, s);
    m.interfaceOf(v).semantic = semantic;
    m.interfaceOf(v).location = location;
    m.interfaceOf(v).builtin = builtin;
    return v;
}

inline Instruction* uniform(Module& m, const std::string& name, const Type* t, int unit = -1,
                            const std::string& reg = "") {
    Instruction* v = m.addGlobal(name, t, AddressSpace::Uniform);
    m.uniformOf(v).cgName = name;
    m.uniformOf(v).samplerUnit = unit;
    m.uniformOf(v).registerBinding = reg;
    return v;
}

struct Types {
    explicit Types(Module& m)
        : T(m.types()), f(T.floatType()), i(T.intType()), b(T.boolType()),
          f2(T.vector(ir::ScalarKind::Float, 2)), f3(T.vector(ir::ScalarKind::Float, 3)),
          f4(T.vector(ir::ScalarKind::Float, 4)), f4x4(T.matrix(ir::ScalarKind::Float, 4, 4)) {}
    TypeTable& T;
    const Type *f, *i, *b, *f2, *f3, *f4, *f4x4;
    const Type* ptr(const Type* t) { return T.pointer(t, AddressSpace::Function); }
};

// Listing 1 of the book: Lambert diffuse vertex program (as lowering splits it: the Cg
// entry main_v takes the varyings, `main` moves data between the interface and it).
inline std::unique_ptr<Module> lambertVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Builder b(*m);
    Instruction* mvp = uniform(*m, "modelViewProj", t.f4x4);
    Instruction* world = uniform(*m, "worldMatrix", t.f4x4);
    Instruction* worldIT = uniform(*m, "worldMatrix_IT", t.f4x4);
    Instruction* globalAmbient = uniform(*m, "globalAmbient", t.f3);
    Instruction* lightPosition = uniform(*m, "lightPosition", t.f3);
    Instruction* lightColor = uniform(*m, "lightColor", t.f3);
    Instruction* kd = uniform(*m, "Kd", t.f3);
    Instruction* inPos = interfaceVar(*m, "in_POSITION", t.f4, AddressSpace::Input, "POSITION", 0);
    Instruction* inNormal = interfaceVar(*m, "in_NORMAL", t.f4, AddressSpace::Input, "NORMAL", 2);
    Instruction* outPos = interfaceVar(*m, "out_POSITION", t.f4, AddressSpace::Output, "POSITION",
                                       -1, BuiltinVar::Position);
    Instruction* outColor = interfaceVar(*m, "out_COLOR0", t.f4, AddressSpace::Output, "COLOR0", 0);

    Function* mainV = m->createFunction("main_v", t.T.voidType(),
                                        {{t.f4, ParamDirection::In},
                                         {t.f4, ParamDirection::In},
                                         {t.ptr(t.f4), ParamDirection::Out},
                                         {t.ptr(t.f4), ParamDirection::Out}},
                                        {"position", "normal", "oPosition", "color"});
    Value* position = mainV->params()[0];
    Value* normal = mainV->params()[1];
    b.setInsertBlock(mainV->body());
    b.store(mainV->params()[2], b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(mvp), position}));
    Instruction* worldPos =
        b.var("worldPos", t.f3,
              b.swizzle(b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(world), position}), {0, 1, 2}));
    Instruction* n =
        b.var("N", t.f3,
              b.swizzle(b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(worldIT), normal}), {0, 1, 2}));
    b.store(n, b.builtin(BuiltinFn::Normalize, 0, t.f3, {b.load(n)}));
    Instruction* l =
        b.var("L", t.f3, b.binary(BinaryOp::Sub, t.f3, b.load(lightPosition), b.load(worldPos)));
    b.store(l, b.builtin(BuiltinFn::Normalize, 0, t.f3, {b.load(l)}));
    Value* ndotl = b.builtin(BuiltinFn::Dot, 0, t.f, {b.load(n), b.load(l)});
    Value* diffuse =
        b.binary(BinaryOp::Mul, t.f3, b.binary(BinaryOp::Mul, t.f3, b.load(kd), b.load(lightColor)),
                 b.splat(t.f3, b.builtin(BuiltinFn::Max, 0, t.f, {ndotl, b.constFloat(0)})));
    Instruction* diffuseColor = b.var("diffuseColor", t.f3, diffuse);
    Instruction* ambientColor = b.var(
        "ambientColor", t.f3, b.binary(BinaryOp::Mul, t.f3, b.load(kd), b.load(globalAmbient)));
    b.storeSwizzle(mainV->params()[3], {0, 1, 2},
                   b.binary(BinaryOp::Add, t.f3, b.load(diffuseColor), b.load(ambientColor)));
    b.store(b.access(mainV->params()[3], {b.constInt(3)}, t.f), b.constFloat(1));
    b.ret();

    Function* main = m->createFunction("main", t.T.voidType(), {}, {});
    m->setEntryPoint(main);
    b.setInsertBlock(main->body());
    Instruction* oPos = b.var("oPosition", t.f4);
    Instruction* color = b.var("color", t.f4);
    b.call(mainV, {b.load(inPos), b.load(inNormal), oPos, color});
    b.store(outPos, b.load(oPos));
    b.store(outColor, b.load(color));
    b.ret();
    return m;
}

} // namespace cgc::test
