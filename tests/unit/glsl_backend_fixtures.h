// Shared by the glsl_backend*_test.cpp files: the GLSL versions under test, generation checked
// by the verifier and glslang, and the shells that build a Cg entry and its stage interface the
// way lowering does. Functions are inline so a file that uses only some of them builds
// warning-free.
#pragma once

#include "backends/glsl/glsl_backend.h"
#include "backends/glsl/glsl_names.h"
#include "builtin_overloads.h"
#include "glslang_check.h"
#include "ir/ir.h"
#include "ir/passes/verify_before_pass.h"
#include "ir/verifier.h"
#include "ir_fixtures.h"
#include "test_expect.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace cgc {
namespace {

using namespace cgc::ir;
using SK = ScalarKind;
using test::GlslStage;
using test::interfaceVar;
using test::lambertVertex;
using test::Types;
using test::uniform;

struct Version {
    int number;
    bool es;
    std::string name() const { return std::to_string(number) + (es ? "es" : ""); }
};

const std::vector<Version> kVersions = {{110, false}, {120, false}, {130, false},
                                        {150, false}, {330, false}, {410, false},
                                        {460, false}, {100, true},  {300, true}};
const std::vector<Version> kAllVersions = {{110, false}, {120, false}, {130, false}, {140, false},
                                           {150, false}, {330, false}, {400, false}, {410, false},
                                           {420, false}, {430, false}, {440, false}, {450, false},
                                           {460, false}, {100, true},  {300, true}};

inline Profile profileFor(Stage stage, Version v, bool userTexCoord = false) {
    Profile p;
    p.name = stage == Stage::Vertex ? "glslv" : "glslf";
    p.stage = stage == Stage::Vertex ? TargetStage::Vertex : TargetStage::Fragment;
    p.glslVersion = v.number;
    p.es = v.es;
    p.userTexCoord = userTexCoord;
    return p;
}

inline std::string diagText(const DiagnosticEngine& d) {
    std::string s;
    for (const Diagnostic& x : d.all()) s += x.code + ": " + x.message + "\n";
    return s;
}

using ModuleFactory = std::function<std::unique_ptr<Module>()>;

struct Generated {
    std::string code;
    glsl::GlslOutput output;
    std::string diagnostics;
    bool ok = false;
};

// Verifies the module, runs canGenerate and generate; compiles the result.
inline Generated generateChecked(Module& m, const Profile& p, bool expectCompile = true) {
    Generated g;
    EXPECT_EQ(::cgc::test::verifierErrors(m), "") << "input module invalid";
    DiagnosticEngine diags;
    g.ok = glsl::canGenerate(m, p, diags);
    g.diagnostics = diagText(diags);
    if (!g.ok) return g;
    g.output = glsl::generate(m, p);
    g.code = g.output.code;
    EXPECT_EQ(::cgc::test::verifierErrors(m), "") << "module invalid after generate";
    if (std::getenv("CGC_DUMP_GLSL"))
        std::cout << "==== " << p.name << " " << p.glslVersion << (p.es ? " es" : "") << "\n"
                  << g.code << "\n";
    if (expectCompile) {
        auto r = test::compileGlsl(
            p.stage == TargetStage::Vertex ? GlslStage::Vertex : GlslStage::Fragment, g.code);
        EXPECT_TRUE(r.ok) << p.name << " " << p.glslVersion << (p.es ? " es" : "") << "\n"
                          << r.log << "\n"
                          << g.code;
    }
    return g;
}

inline Generated generateFor(const ModuleFactory& make, Stage stage, Version v,
                             bool userTexCoord = false) {
    std::unique_ptr<Module> m = make();
    Generated g = generateChecked(*m, profileFor(stage, v, userTexCoord));
    EXPECT_TRUE(g.ok) << v.name() << ": " << g.diagnostics;
    return g;
}

using cgc::test::expectContains;
using cgc::test::expectMissing;

inline int laneCountOf(const Type* t) {
    return t->isVector() ? t->vectorSize() : 1;
}

// ---------------------------------------------------------------- module building

// A Cg entry `float4 main_f(inputs...) : COLOR` (or `void main_v(inputs..., out float4
// oPosition : POSITION, out outputs...)`) and the `main` that connects it to the stage
// interface, as lowering makes them. The caller fills `cg`'s body.
struct Io {
    std::string name;
    const Type* type;
    std::string semantic;
};

struct Shell {
    Function* cg = nullptr;
    std::vector<Value*> in;  // value params
    std::vector<Value*> out; // out params (pointers), vertex programs
};

inline int varyingLocation(const std::string& sem) {
    if (sem == "COLOR0") return 0;
    if (sem == "COLOR1") return 1;
    if (sem.rfind("TEXCOORD", 0) == 0) return 2 + std::stoi(sem.substr(8));
    if (sem == "FOG") return 10;
    return -1;
}

inline Shell fragmentShell(Module& m, const std::vector<Io>& inputs,
                           const std::string& name = "main_f", int colorOutputs = 1) {
    Types t(m);
    Builder b(m);
    std::vector<Instruction*> vars;
    std::vector<std::pair<const Type*, ParamDirection>> params;
    std::vector<std::string> names;
    for (const Io& io : inputs) {
        BuiltinVar bv = io.semantic == "WPOS"   ? BuiltinVar::FragCoord
                        : io.semantic == "FACE" ? BuiltinVar::FrontFacing
                                                : BuiltinVar::None;
        vars.push_back(
            interfaceVar(m, "in_" + io.semantic, io.type, AddressSpace::Input, io.semantic,
                         bv == BuiltinVar::None ? varyingLocation(io.semantic) : -1, bv));
        params.push_back({io.type, ParamDirection::In});
        names.push_back(io.name);
    }
    std::vector<Instruction*> outs;
    for (int i = 0; i < colorOutputs; ++i) {
        std::string sem = "COLOR" + std::to_string(i);
        outs.push_back(interfaceVar(m, "out_" + sem, t.f4, AddressSpace::Output, sem, i));
    }
    for (int i = 1; i < colorOutputs; ++i) {
        params.push_back({t.ptr(t.f4), ParamDirection::Out});
        names.push_back("color" + std::to_string(i));
    }
    Shell s;
    s.cg = m.createFunction(name, t.f4, params, names);
    for (size_t i = 0; i < inputs.size(); ++i) s.in.push_back(s.cg->params()[i]);
    for (size_t i = inputs.size(); i < s.cg->params().size(); ++i)
        s.out.push_back(s.cg->params()[i]);
    Function* main = m.createFunction("main", t.T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    std::vector<Value*> args;
    for (Instruction* v : vars) args.push_back(b.load(v));
    std::vector<Instruction*> locals;
    for (int i = 1; i < colorOutputs; ++i) {
        locals.push_back(b.var("color" + std::to_string(i), t.f4));
        args.push_back(locals.back());
    }
    Value* r = b.call(s.cg, args);
    b.store(outs[0], r);
    for (int i = 1; i < colorOutputs; ++i)
        b.store(outs[static_cast<size_t>(i)], b.load(locals[static_cast<size_t>(i - 1)]));
    b.ret();
    return s;
}

// Vertex: void main_v(float4 position : POSITION, inputs..., out float4 oPosition :
// POSITION, out outputs...).
inline Shell vertexShell(Module& m, const std::vector<Io>& inputs, const std::vector<Io>& outputs) {
    Types t(m);
    Builder b(m);
    std::vector<Instruction*> ins, outs;
    std::vector<std::pair<const Type*, ParamDirection>> params;
    std::vector<std::string> names;
    for (const Io& io : inputs) {
        int loc = -1;
        if (io.semantic == "POSITION") loc = 0;
        if (io.semantic == "NORMAL") loc = 2;
        if (io.semantic == "COLOR0") loc = 3;
        if (io.semantic.rfind("TEXCOORD", 0) == 0) loc = 8 + std::stoi(io.semantic.substr(8));
        ins.push_back(
            interfaceVar(m, "in_" + io.semantic, io.type, AddressSpace::Input, io.semantic, loc));
        params.push_back({io.type, ParamDirection::In});
        names.push_back(io.name);
    }
    for (const Io& io : outputs) {
        bool pos = io.semantic == "POSITION";
        outs.push_back(interfaceVar(m, "out_" + io.semantic, io.type, AddressSpace::Output,
                                    io.semantic, pos ? -1 : varyingLocation(io.semantic),
                                    pos ? BuiltinVar::Position : BuiltinVar::None));
        params.push_back({t.ptr(io.type), ParamDirection::Out});
        names.push_back(io.name);
    }
    Shell s;
    s.cg = m.createFunction("main_v", t.T.voidType(), params, names);
    for (size_t i = 0; i < inputs.size(); ++i) s.in.push_back(s.cg->params()[i]);
    for (size_t i = 0; i < outputs.size(); ++i) s.out.push_back(s.cg->params()[inputs.size() + i]);
    Function* main = m.createFunction("main", t.T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    std::vector<Value*> args;
    for (Instruction* v : ins) args.push_back(b.load(v));
    std::vector<Instruction*> locals;
    for (const Io& io : outputs) {
        locals.push_back(b.var(io.name, io.type));
        args.push_back(locals.back());
    }
    b.call(s.cg, args);
    for (size_t i = 0; i < outs.size(); ++i) b.store(outs[i], b.load(locals[i]));
    b.ret();
    return s;
}

// Listing 10: Bank BRDF vertex program (float3 TEXCOORD0/1 outputs).

} // namespace
} // namespace cgc
