// GLSL backend: the stage interface (render targets, depth, point size, fog, integer
// varyings, generic attributes) and parameters.
// Modules built by hand with ir::Builder (the way lowering builds them), generated for every
// version the tests care about, checked for key substrings, and compiled -- and vertex/fragment
// pairs linked -- with glslang in-process (glsl_backend_fixtures.h).
//
// Set CGC_DUMP_GLSL=1 to print every generated shader.
#include "glsl_backend_fixtures.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace cgc {
namespace {

// ---------------------------------------------------------------- interface specials

// Two render targets, FACE and WPOS.
std::unique_ptr<Module> mrtFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Shell s = fragmentShell(
        *m, {{"uv", t.f2, "TEXCOORD0"}, {"face", t.f, "FACE"}, {"wpos", t.f2, "WPOS"}}, "main_f",
        2);
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    Value* v = b.binary(BinaryOp::Mul, t.f2, s.in[0], b.splat(t.f2, s.in[1]));
    b.store(s.out[0], b.construct(t.f4, {s.in[2], v}));
    b.ret(b.construct(t.f4, {v, b.constFloat(0), b.constFloat(1)}));
    return m;
}

TEST(GlslBackend, RenderTargetsFaceAndFragCoord) {
    for (Version v : kAllVersions) {
        if (v.es && v.number == 100) {
            auto m = mrtFragment();
            DiagnosticEngine d;
            EXPECT_FALSE(glsl::canGenerate(*m, profileFor(Stage::Fragment, v), d));
            expectContains(
                diagText(d),
                "C3506: fragment output COLOR1: multiple render targets need GLSL ES 3.00");
            continue;
        }
        Generated g = generateFor(mrtFragment, Stage::Fragment, v);
        const std::string& c = g.code;
        expectContains(c, "main_f(");
        expectContains(c, "gl_FrontFacing ? 1.0 : -1.0");
        expectContains(c, "gl_FragCoord.xy");
        if (!v.es && v.number < 150) {
            expectContains(c, "    gl_FragData[0] = main_f(");
            expectContains(c, "    gl_FragData[1] = color1;\n");
        } else {
            expectContains(c, "layout(location = 0) out vec4 cg_out_COLOR0;\n");
            expectContains(c, "layout(location = 1) out vec4 cg_out_COLOR1;\n");
            expectContains(c, "    cg_out_COLOR1 = color1;\n");
            if (!v.es && v.number == 150)
                expectContains(c, "#extension GL_ARB_explicit_attrib_location : require\n");
        }
    }
}

// A fragment program writing DEPTH directly from main.
std::unique_ptr<Module> depthFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    Instruction* depth = interfaceVar(*m, "out_DEPTH", t.f, AddressSpace::Output, "DEPTH", -1,
                                      BuiltinVar::FragDepth);
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(depth, b.swizzle(s.in[0], {1}));
    b.ret(b.construct(t.f4, {s.in[0], b.constFloat(0), b.constFloat(1)}));
    return m;
}

TEST(GlslBackend, DepthOutput) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(depthFragment, Stage::Fragment, v);
        if (v.es && v.number == 100) {
            expectContains(g.code, "#extension GL_EXT_frag_depth : require\n");
            expectContains(g.code, "gl_FragDepthEXT = uv.y;\n");
        } else {
            expectContains(g.code, "gl_FragDepth = uv.y;\n");
        }
    }
}

// Point size and a varying that the Cg entry writes piecewise into the output itself.
std::unique_ptr<Module> pointSpriteVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Instruction* inPos = interfaceVar(*m, "in_POSITION", t.f3, AddressSpace::Input, "POSITION", 0);
    Instruction* outPos = interfaceVar(*m, "out_POSITION", t.f4, AddressSpace::Output, "POSITION",
                                       -1, BuiltinVar::Position);
    Instruction* psize = interfaceVar(*m, "out_PSIZE", t.f, AddressSpace::Output, "PSIZE", -1,
                                      BuiltinVar::PointSize);
    Instruction* col = interfaceVar(*m, "out_COLOR0", t.f3, AddressSpace::Output, "COLOR0", 0);
    Instruction* fog = interfaceVar(*m, "out_FOG", t.f, AddressSpace::Output, "FOG", 10);
    Function* main = m->createFunction("main", t.T.voidType(), {}, {});
    m->setEntryPoint(main);
    Builder b(*m);
    b.setInsertBlock(main->body());
    Value* p = b.load(inPos);
    b.store(outPos, b.construct(t.f4, {p, b.constFloat(1)}));
    b.store(psize, b.constFloat(4));
    b.storeSwizzle(col, {0, 1}, b.swizzle(p, {0, 1}));
    b.store(b.access(col, {b.constInt(2)}, t.f), b.constFloat(1));
    b.store(fog, b.swizzle(p, {2}));
    b.ret();
    return m;
}

TEST(GlslBackend, PointSizeFogAndPartialVaryingWrites) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(pointSpriteVertex, Stage::Vertex, v);
        const std::string& c = g.code;
        expectContains(c, "gl_PointSize = 4.0;\n");
        bool fixed = !v.es && v.number <= 120;
        // COLOR0 is written piecewise: a float3 shadow copied out padded with 1.
        expectContains(c, "vec3 out_COLOR0;\n");
        expectContains(c, "out_COLOR0.xy = ");
        expectContains(c, "out_COLOR0.z = 1.0;\n");
        expectContains(c, fixed ? "gl_FrontColor = vec4(out_COLOR0, 1.0);\n"
                                : "cg_v_COLOR0 = vec4(out_COLOR0, 1.0);\n");
        expectContains(c, fixed ? "gl_FogFragCoord = " : "cg_v_FOG = vec4(");
        expectContains(c, fixed ? "gl_Position = vec4(gl_Vertex.xyz, 1.0);\n"
                                : "gl_Position = vec4(cg_in_POSITION, 1.0);\n");
    }
}

std::unique_ptr<Module> paramsFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    const Type* s2 = t.T.sampler(SamplerDim::Dim2D);
    Instruction* tex = uniform(*m, "tex", s2, 3);
    Instruction* weights = uniform(*m, "weights", t.T.array(t.f4, 4));
    Instruction* scale = m->addGlobal("scale", t.f, AddressSpace::Uniform, m->constant(t.f, {2}));
    m->uniformOf(scale).cgName = "scale";
    Builder b(*m);
    Function* accum = m->createFunction("accumulate", t.T.voidType(),
                                        {{s2, ParamDirection::In},
                                         {t.f2, ParamDirection::In},
                                         {t.ptr(t.f4), ParamDirection::InOut},
                                         {t.ptr(t.f), ParamDirection::Out}},
                                        {"s", "uv", "sum", "count"});
    b.setInsertBlock(accum->body());
    Value* sample = b.builtin(BuiltinFn::Tex2D, 0, t.f4, {accum->params()[0], accum->params()[1]});
    b.store(accum->params()[2], b.binary(BinaryOp::Add, t.f4, b.load(accum->params()[2]), sample));
    b.store(accum->params()[3], b.constFloat(1));
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    b.setInsertBlock(s.cg->body());
    Instruction* sum = b.var("sum", t.f4, m->undef(t.f4));
    Instruction* n = b.var("n", t.f);
    Instruction* i = b.var("i", t.i);
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(0));
    b.store(i, b.constInt(0));
    b.setInsertBlock(loop->block(1));
    b.setLoopCondition(loop, b.binary(BinaryOp::Less, t.b, b.load(i), b.constInt(4)));
    b.setInsertBlock(loop->block(2));
    Value* w = b.load(b.access(weights, {b.load(i)}, t.f4));
    Value* uv = b.binary(BinaryOp::Add, t.f2, s.in[0], b.swizzle(w, {0, 1}));
    b.call(accum, {b.load(tex), uv, sum, n});
    Instruction* skip = b.ifElse(b.binary(BinaryOp::Greater, t.b, b.load(n), b.constFloat(2)));
    b.setInsertBlock(skip->block(0));
    b.continueLoop();
    b.setInsertBlock(loop->block(3));
    b.store(i, b.binary(BinaryOp::Add, t.i, b.load(i), b.constInt(1)));
    b.setInsertBlock(s.cg->body());
    Value* spread = b.swizzle(b.load(n), {0, 0, 0, 0});
    b.ret(b.binary(BinaryOp::Mul, t.f4, b.binary(BinaryOp::Add, t.f4, b.load(sum), spread),
                   b.splat(t.f4, b.load(scale))));
    return m;
}

TEST(GlslBackend, ParamsSamplersUniformArraysAndForInit) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(paramsFragment, Stage::Fragment, v);
        const std::string& c = g.code;
        bool modern = v.es ? v.number >= 300 : v.number >= 130;
        expectContains(
            c, "void accumulate(sampler2D s, vec2 uv, inout vec4 sum, out float count) {\n");
        expectContains(c,
                       modern ? "    sum += texture(s, uv);\n" : "    sum += texture2D(s, uv);\n");
        expectContains(c, "uniform vec4 weights[4];\n");
        expectContains(c, !v.es && v.number >= 120 ? "uniform float scale = 2.0;\n"
                                                   : "uniform float scale;\n");
        expectContains(c, !v.es && v.number >= 420 ? "layout(binding = 3) uniform sampler2D tex;\n"
                                                   : "uniform sampler2D tex;\n");
        expectContains(c, "    vec4 sum = vec4(0.0);\n");
        expectContains(c, "    for (i = 0; i < 4; i++) {\n");
        expectContains(c, "        accumulate(tex, uv + weights[i].xy, sum, n);\n");
        expectContains(c, "        if (n > 2.0) {\n            continue;\n        }\n");
        expectContains(c, "    return (sum + n) * scale;\n"); // n.xxxx: the scalar
    }
}

// Integer and bool varyings: flat ints at 1.30+ / ES 3.00, floats before; bools as floats.
std::unique_ptr<Module> intVaryingVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    const Type* i2 = t.T.vector(SK::Int, 2);
    Shell s = vertexShell(
        *m, {{"position", t.f4, "POSITION"}, {"id", t.f, "TEXCOORD1"}},
        {{"oPosition", t.f4, "POSITION"}, {"cell", i2, "TEXCOORD0"}, {"lit", t.b, "TEXCOORD2"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(s.out[0], s.in[0]);
    b.store(s.out[1], b.convert(i2, b.swizzle(s.in[0], {0, 1})));
    b.store(s.out[2], b.binary(BinaryOp::Greater, t.b, s.in[1], b.constFloat(0)));
    b.ret();
    return m;
}

std::unique_ptr<Module> intVaryingFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    const Type* i2 = t.T.vector(SK::Int, 2);
    Shell s = fragmentShell(*m, {{"cell", i2, "TEXCOORD0"}, {"lit", t.b, "TEXCOORD2"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    Value* f = b.convert(t.f2, s.in[0]);
    Value* l = b.convert(t.f, s.in[1]);
    b.ret(b.construct(t.f4, {f, l, b.constFloat(1)}));
    return m;
}

TEST(GlslBackend, IntegerAndBoolVaryings) {
    for (Version v : kAllVersions) {
        Generated vs = generateFor(intVaryingVertex, Stage::Vertex, v);
        Generated fs = generateFor(intVaryingFragment, Stage::Fragment, v);
        auto r = test::linkGlsl(vs.code, fs.code);
        EXPECT_TRUE(r.ok) << v.name() << "\n" << r.log << "\n" << vs.code << "\n" << fs.code;
        bool modern = v.es ? v.number >= 300 : v.number >= 130;
        if (modern) {
            expectContains(vs.code, "flat out ivec2 cg_v_TEXCOORD0;\n");
            expectContains(fs.code, "flat in ivec2 cg_v_TEXCOORD0;\n");
        } else if (!v.es) { // gl_TexCoord[] carries them as floats
            expectContains(vs.code, "gl_TexCoord[0] = vec4(vec2(cell), 0.0, 1.0);\n");
            expectContains(vs.code, "gl_TexCoord[2] = vec4(float(lit), 0.0, 0.0, 1.0);\n");
            expectContains(fs.code, "main_f(ivec2(gl_TexCoord[0].xy), bool(gl_TexCoord[2].x))");
        } else {
            expectContains(vs.code, "varying vec2 cg_v_TEXCOORD0;\n");
            expectContains(vs.code, "cg_v_TEXCOORD0 = vec2(cell);\n");
            expectContains(fs.code, "main_f(ivec2(cg_v_TEXCOORD0), ");
        }
        if (v.es || v.number >= 130) {
            expectContains(vs.code, "cg_v_TEXCOORD2 = float(lit);\n");
            expectContains(fs.code, "bool(cg_v_TEXCOORD2)");
        }
    }
}

// Other vertex attributes in the fixed-function mapping (GLSL 1.10/1.20).
std::unique_ptr<Module> tangentVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Shell s = vertexShell(*m,
                          {{"position", t.f4, "POSITION"},
                           {"tangent", t.f3, "TANGENT"},
                           {"uv", t.f2, "TEXCOORD0"},
                           {"c", t.f3, "COLOR0"}},
                          {{"oPosition", t.f4, "POSITION"}, {"oT", t.f3, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(s.out[0], s.in[0]);
    b.store(s.out[1], b.binary(BinaryOp::Add, t.f3, s.in[1],
                               b.binary(BinaryOp::Add, t.f3, s.in[3],
                                        b.construct(t.f3, {s.in[2], b.constFloat(0)}))));
    b.ret();
    return m;
}

TEST(GlslBackend, GenericAttributesNextToFixedFunctionOnes) {
    Generated g = generateFor(tangentVertex, Stage::Vertex, {110, false});
    expectContains(g.code, "attribute vec3 cg_in_TANGENT;\n");
    expectContains(
        g.code,
        "main_v(gl_Vertex, cg_in_TANGENT, gl_MultiTexCoord0.xy, gl_Color.xyz, oPosition, oT);\n");
    expectContains(g.code, "gl_TexCoord[1] = vec4(oT, 1.0);\n");
    Generated g330 = generateFor(tangentVertex, Stage::Vertex, {330, false});
    expectContains(g330.code, "layout(location = 3) in vec3 cg_in_COLOR0;\n");
    expectContains(g330.code, "layout(location = 8) in vec2 cg_in_TEXCOORD0;\n");
    expectContains(g330.code, "in vec3 cg_in_TANGENT;\n");
    // Inputs are declared in location order.
    EXPECT_LT(g330.code.find("cg_in_COLOR0;"), g330.code.find("cg_in_TEXCOORD0;"));
}

std::unique_ptr<Module> paramCopyFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Builder b(*m);
    Function* f = m->createFunction(
        "shade", t.f, {{t.f, ParamDirection::In}, {t.f, ParamDirection::In}}, {"x", "k"});
    b.setInsertBlock(f->body());
    Instruction* x = b.var("x", t.f, f->params()[0]);
    b.store(x, b.binary(BinaryOp::Mul, t.f, b.load(x), b.constFloat(2)));
    Instruction* loop = b.loop();
    b.setInsertBlock(loop->block(1));
    b.setLoopCondition(loop, b.binary(BinaryOp::Less, t.b, b.load(x), b.constFloat(10)));
    b.setInsertBlock(loop->block(2));
    Instruction* k = b.var("k", t.f, f->params()[1]);
    b.store(k, b.binary(BinaryOp::Add, t.f, b.load(k), b.constFloat(1)));
    b.store(x, b.binary(BinaryOp::Add, t.f, b.load(x), b.load(k)));
    b.setInsertBlock(f->body());
    b.ret(b.load(x));
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    b.setInsertBlock(s.cg->body());
    b.ret(b.splat(t.f4, b.call(f, {b.swizzle(s.in[0], {0}), b.swizzle(s.in[0], {1})})));
    return m;
}

TEST(GlslBackend, InParameterCopiesAreTheParameters) {
    for (Version v : kVersions) {
        Generated g = generateFor(paramCopyFragment, Stage::Fragment, v);
        expectContains(g.code, "float shade(float x, float k) {\n"
                               "    x *= 2.0;\n"
                               "    while (x < 10.0) {\n"
                               "        float k_1 = k;\n"
                               "        k_1 += 1.0;\n"
                               "        x += k_1;\n"
                               "    }\n"
                               "    return x;\n"
                               "}\n");
    }
}

} // namespace
} // namespace cgc
