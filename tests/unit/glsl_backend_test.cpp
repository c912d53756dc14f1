// GLSL backend: whole programs (Lambert, Bank BRDF, environment map, loops), names,
// reflection and program order.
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

std::unique_ptr<Module> bankBrdfVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Instruction* mvp = uniform(*m, "modelViewProj", t.f4x4);
    Instruction* world = uniform(*m, "worldMatrix", t.f4x4);
    Instruction* worldIT = uniform(*m, "worldMatrix_IT", t.f4x4);
    Shell s = vertexShell(*m, {{"position", t.f4, "POSITION"}, {"normal", t.f4, "NORMAL"}},
                          {{"oPosition", t.f4, "POSITION"},
                           {"worldPos", t.f3, "TEXCOORD0"},
                           {"worldNormal", t.f3, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(s.out[0], b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(mvp), s.in[0]}));
    b.store(s.out[1],
            b.swizzle(b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(world), s.in[0]}), {0, 1, 2}));
    b.store(s.out[2],
            b.swizzle(b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(worldIT), s.in[1]}), {0, 1, 2}));
    b.ret();
    return m;
}

// Listing 11 (corrected): Bank BRDF fragment program, float4 TEXCOORD0 input.
std::unique_ptr<Module> bankBrdfFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Instruction* globalAmbient = uniform(*m, "globalAmbient", t.f3);
    Instruction* lightColor = uniform(*m, "lightColor", t.f3);
    Instruction* lightPosition = uniform(*m, "lightPosition", t.f3);
    Instruction* eyePosition = uniform(*m, "eyePosition", t.f3);
    Instruction* ka = uniform(*m, "Ka", t.f3);
    Instruction* kd = uniform(*m, "Kd", t.f3);
    Instruction* ks = uniform(*m, "Ks", t.f3);
    Instruction* shininess = uniform(*m, "shininess", t.f);
    Shell s = fragmentShell(*m, {{"position", t.f4, "TEXCOORD0"}, {"normal", t.f3, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    auto norm = [&](Value* v) { return b.builtin(BuiltinFn::Normalize, 0, v->type(), {v}); };
    auto dot = [&](Value* x, Value* y) { return b.builtin(BuiltinFn::Dot, 0, t.f, {x, y}); };
    Instruction* P = b.var("P", t.f3, b.swizzle(s.in[0], {0, 1, 2}));
    Instruction* N = b.var("N", t.f3, norm(s.in[1]));
    Instruction* ambient =
        b.var("ambient", t.f3, b.binary(BinaryOp::Mul, t.f3, b.load(ka), b.load(globalAmbient)));
    Instruction* L =
        b.var("L", t.f3, norm(b.binary(BinaryOp::Sub, t.f3, b.load(lightPosition), b.load(P))));
    Instruction* ln = b.var(
        "ln", t.f, b.builtin(BuiltinFn::Max, 0, t.f, {dot(b.load(L), b.load(N)), b.constFloat(0)}));
    Instruction* diffuse = b.var(
        "diffuse", t.f3,
        b.binary(BinaryOp::Mul, t.f3, b.binary(BinaryOp::Mul, t.f3, b.load(kd), b.load(lightColor)),
                 b.splat(t.f3, b.load(ln))));
    Instruction* V =
        b.var("V", t.f3, norm(b.binary(BinaryOp::Sub, t.f3, b.load(eyePosition), b.load(P))));
    b.var("H", t.f3, norm(b.binary(BinaryOp::Add, t.f3, b.load(L), b.load(V))));
    Instruction* specular = b.var("specular", t.f3, m->splatConstant(t.f3, 0));
    Value* c1 = b.binary(BinaryOp::Greater, t.b, dot(b.load(V), b.load(N)), b.constFloat(0));
    Value* c2 = b.convert(t.b, dot(b.load(L), b.load(N)));
    Instruction* back = b.var("back", t.b, b.binary(BinaryOp::LogicalAnd, t.b, c1, c2));
    Instruction* branch = b.ifElse(b.load(back));
    b.setInsertBlock(branch->block(0));
    {
        Instruction* T =
            b.var("T", t.f3, norm(b.builtin(BuiltinFn::Cross, 0, t.f3, {b.load(N), b.load(V)})));
        Instruction* a = b.var("a", t.f, dot(b.load(L), b.load(T)));
        Instruction* bb = b.var("b", t.f, dot(b.load(V), b.load(T)));
        auto one_minus_sq = [&](Instruction* x) {
            return b.builtin(
                BuiltinFn::Sqrt, 0, t.f,
                {b.binary(BinaryOp::Sub, t.f, b.constFloat(1),
                          b.builtin(BuiltinFn::Pow, 0, t.f, {b.load(x), b.constFloat(2)}))});
        };
        Value* prod = b.binary(BinaryOp::Mul, t.f, one_minus_sq(a), one_minus_sq(bb));
        Instruction* c = b.var("c", t.f,
                               b.binary(BinaryOp::Sub, t.f, prod,
                                        b.binary(BinaryOp::Mul, t.f, b.load(a), b.load(bb))));
        Value* ksx = b.swizzle(b.load(ks), {0});
        Instruction* brdf =
            b.var("brdf", t.f,
                  b.binary(BinaryOp::Mul, t.f, ksx,
                           b.builtin(BuiltinFn::Pow, 0, t.f, {b.load(c), b.load(shininess)})));
        b.store(specular, b.binary(BinaryOp::Mul, t.f3,
                                   b.binary(BinaryOp::Mul, t.f3, b.splat(t.f3, b.load(brdf)),
                                            b.load(lightColor)),
                                   b.splat(t.f3, b.load(ln))));
    }
    b.setInsertBlock(s.cg->body());
    Instruction* color = b.var("color", t.f4);
    b.storeSwizzle(color, {0, 1, 2},
                   b.binary(BinaryOp::Add, t.f3,
                            b.binary(BinaryOp::Add, t.f3, b.load(ambient), b.load(diffuse)),
                            b.load(specular)));
    b.store(b.access(color, {b.constInt(3)}, t.f), b.constFloat(1));
    b.ret(b.load(color));
    return m;
}

TEST(GlslBackend, LambertVertexProgram) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(lambertVertex, Stage::Vertex, v);
        const std::string& c = g.code;
        // Readable: Cg names, one statement per line, inlined single-use values.
        expectContains(
            c, "void main_v(vec4 position, vec4 normal, out vec4 oPosition, out vec4 color) {\n");
        expectContains(c, "    oPosition = position * modelViewProj;\n");
        expectContains(c, "    vec3 worldPos = (position * worldMatrix).xyz;\n");
        expectContains(c, "    N = normalize(N);\n");
        expectContains(c, "    vec3 L = lightPosition - worldPos;\n");
        expectContains(c, "    vec3 diffuseColor = Kd * lightColor * max(dot(N, L), 0.0);\n");
        expectContains(c, "    color.xyz = diffuseColor + ambientColor;\n");
        expectContains(c, "    color.w = 1.0;\n");
        expectContains(c, "\nvoid main() {\n");
        expectContains(c, "    gl_Position = oPosition;\n");
        expectContains(c, "uniform mat4 modelViewProj;\n");
        if (v.es) {
            expectContains(c, "precision highp float;\n");
            expectContains(c, v.number == 100 ? "#version 100\n" : "#version 300 es\n");
        }
        if (!v.es && v.number <= 120) {
            expectContains(c, "main_v(gl_Vertex, vec4(gl_Normal, 1.0), oPosition, color);\n");
            expectContains(c, "    gl_FrontColor = color;\n");
            expectMissing(c, "attribute");
        } else if (v.es && v.number == 100) {
            expectContains(c, "attribute vec4 cg_in_POSITION;\n");
            expectContains(c, "varying vec4 cg_v_COLOR0;\n");
        } else {
            expectContains(c, "    cg_v_COLOR0 = color;\n");
            bool loc = v.number >= 330 || v.es;
            expectContains(c, loc ? "layout(location = 0) in vec4 cg_in_POSITION;\n"
                                  : "\nin vec4 cg_in_POSITION;\n");
            expectContains(c, loc ? "layout(location = 2) in vec4 cg_in_NORMAL;\n"
                                  : "\nin vec4 cg_in_NORMAL;\n");
            expectContains(c, !v.es && v.number >= 410
                                  ? "layout(location = 0) out vec4 cg_v_COLOR0;\n"
                                  : "\nout vec4 cg_v_COLOR0;\n");
        }
    }
}

TEST(GlslBackend, LambertUserTexCoordAvoidsFixedFunctionBuiltins) {
    Generated g = generateFor(lambertVertex, Stage::Vertex, {120, false}, /*userTexCoord=*/true);
    expectContains(g.code, "attribute vec4 cg_in_POSITION;\n");
    expectContains(g.code, "varying vec4 cg_v_COLOR0;\n");
    expectContains(g.code, "gl_Position = oPosition;\n");
    expectMissing(g.code, "gl_Vertex");
    expectMissing(g.code, "gl_FrontColor");
}

TEST(GlslBackend, BankBrdfPairLinksDespiteDifferentWidths) {
    // The vertex program writes float3 TEXCOORD0, the fragment program reads float4
    // TEXCOORD0: both sides see a vec4 varying.
    for (Version v : kAllVersions) {
        Generated vs = generateFor(bankBrdfVertex, Stage::Vertex, v);
        Generated fs = generateFor(bankBrdfFragment, Stage::Fragment, v);
        auto r = test::linkGlsl(vs.code, fs.code);
        EXPECT_TRUE(r.ok) << v.name() << "\n" << r.log << "\n" << vs.code << "\n" << fs.code;
        if (!v.es && v.number <= 120) {
            expectContains(vs.code, "    gl_TexCoord[0] = vec4(worldPos, 1.0);\n");
            expectContains(fs.code, "main_f(gl_TexCoord[0], gl_TexCoord[1].xyz)");
            expectContains(fs.code, "gl_FragColor = main_f(");
        } else {
            expectContains(vs.code, "    cg_v_TEXCOORD0 = vec4(worldPos, 1.0);\n");
            expectContains(vs.code, "    cg_v_TEXCOORD1 = vec4(worldNormal, 1.0);\n");
            expectContains(fs.code, "main_f(cg_v_TEXCOORD0, cg_v_TEXCOORD1.xyz)");
            expectContains(vs.code, "vec4 cg_v_TEXCOORD0;\n");
            expectContains(fs.code, "vec4 cg_v_TEXCOORD0;\n");
        }
        if (!v.es && v.number >= 410) {
            expectContains(vs.code, "layout(location = 2) out vec4 cg_v_TEXCOORD0;\n");
            expectContains(fs.code, "layout(location = 2) in vec4 cg_v_TEXCOORD0;\n");
        }
        expectContains(fs.code, "    if (back) {\n");
        expectContains(fs.code, "    bool back = dot(V, N) > 0.0 && bool(dot(L, N));\n");
        expectContains(
            fs.code,
            "        float c = sqrt(1.0 - pow(a, 2.0)) * sqrt(1.0 - pow(b, 2.0)) - a * b;\n");
        expectContains(fs.code, "        specular = brdf * lightColor * ln;\n");
        expectContains(fs.code, "    vec3 specular = vec3(0.0);\n");
        if (v.es && v.number == 100) expectContains(fs.code, "#ifdef GL_FRAGMENT_PRECISION_HIGH\n");
        if (v.es && v.number == 300)
            expectContains(fs.code, "layout(location = 0) out vec4 cg_out_COLOR0;\n");
        if (!v.es && v.number >= 130 && v.number < 330)
            expectContains(fs.code, "\nout vec4 cg_out_COLOR0;\n");
    }
}

// Listing-12 style: decal texture and a reflection cube map.
std::unique_ptr<Module> envMapFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Instruction* decal = uniform(*m, "decalMap", t.T.sampler(SamplerDim::Dim2D), 0);
    Instruction* env = uniform(*m, "environmentMap", t.T.sampler(SamplerDim::Cube), 1);
    Instruction* reflectivity = uniform(*m, "reflectivity", t.f);
    Shell s = fragmentShell(*m, {{"texCoord", t.f2, "TEXCOORD0"}, {"R", t.f3, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    Instruction* reflected = b.var("reflectedColor", t.f4,
                                   b.builtin(BuiltinFn::TexCUBE, 0, t.f4, {b.load(env), s.in[1]}));
    Instruction* decalColor =
        b.var("decalColor", t.f4, b.builtin(BuiltinFn::Tex2D, 0, t.f4, {b.load(decal), s.in[0]}));
    b.ret(b.builtin(BuiltinFn::Lerp, 1, t.f4,
                    {b.load(decalColor), b.load(reflected), b.load(reflectivity)}));
    return m;
}

std::unique_ptr<Module> envMapVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Instruction* mvp = uniform(*m, "modelViewProj", t.f4x4);
    Shell s = vertexShell(*m, {{"position", t.f4, "POSITION"}, {"texCoord", t.f2, "TEXCOORD0"}},
                          {{"oPosition", t.f4, "POSITION"},
                           {"oTexCoord", t.f2, "TEXCOORD0"},
                           {"R", t.f3, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(s.out[0], b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(mvp), s.in[0]}));
    b.store(s.out[1], s.in[1]);
    b.store(s.out[2], b.builtin(BuiltinFn::Normalize, 0, t.f3, {b.swizzle(s.in[0], {0, 1, 2})}));
    b.ret();
    return m;
}

TEST(GlslBackend, TextureLookupsAndSamplers) {
    for (Version v : kAllVersions) {
        Generated fs = generateFor(envMapFragment, Stage::Fragment, v);
        Generated vs = generateFor(envMapVertex, Stage::Vertex, v);
        auto r = test::linkGlsl(vs.code, fs.code);
        EXPECT_TRUE(r.ok) << v.name() << "\n" << r.log << "\n" << vs.code << "\n" << fs.code;
        const std::string& c = fs.code;
        bool modern = v.es ? v.number >= 300 : v.number >= 130;
        expectContains(c, modern ? "vec4 reflectedColor = texture(environmentMap, R);\n"
                                 : "vec4 reflectedColor = textureCube(environmentMap, R);\n");
        expectContains(c, modern ? "vec4 decalColor = texture(decalMap, texCoord);\n"
                                 : "vec4 decalColor = texture2D(decalMap, texCoord);\n");
        expectContains(c, "return mix(decalColor, reflectedColor, reflectivity);\n");
        if (!v.es && v.number >= 420) {
            expectContains(c, "layout(binding = 0) uniform sampler2D decalMap;\n");
            expectContains(c, "layout(binding = 1) uniform samplerCube environmentMap;\n");
        } else {
            expectContains(c, "\nuniform sampler2D decalMap;\n");
            expectContains(c, "\nuniform samplerCube environmentMap;\n");
        }
        if (v.es) expectContains(c, "precision highp samplerCube;\n");
        // float2 varyings are vec4 on both sides.
        expectContains(vs.code, !v.es && v.number <= 120
                                    ? "gl_TexCoord[0] = vec4(oTexCoord, 0.0, 1.0);\n"
                                    : "cg_v_TEXCOORD0 = vec4(oTexCoord, 0.0, 1.0);\n");
    }
}

// Loops, if, break, continue, discard; a Cg entry returning its color.
//   float sum = 0;
//   for (int i = 0; i < 200; i++) {
//       sum += tex2D(tex, uv + float2(i * 0.01, 0)).x;
//       if (sum > limit) break;
//   }
//   for (int j = 0; (v = g(sum)) > 0.1 && v < 0.9; j++) { if (j == 3) continue; sum *= 0.5; }
//   while (sum > 2) sum -= 1;
//   if (sum < 0.1) discard;
//   return float4(sum);
std::unique_ptr<Module> loopsFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Instruction* tex = uniform(*m, "tex", t.T.sampler(SamplerDim::Dim2D));
    Instruction* limit = uniform(*m, "limit", t.f);
    Builder b(*m);
    Function* g = m->createFunction("g", t.f, {{t.f, ParamDirection::In}}, {"x"});
    b.setInsertBlock(g->body());
    b.ret(b.binary(BinaryOp::Mul, t.f, g->params()[0], b.constFloat(0.5)));
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    b.setInsertBlock(s.cg->body());
    Instruction* sum = b.var("sum", t.f, b.constFloat(0));
    {
        Instruction* loop = b.loop();
        b.setInsertBlock(loop->block(0));
        Instruction* i = b.var("i", t.i, b.constInt(0));
        b.setInsertBlock(loop->block(1));
        b.setLoopCondition(loop, b.binary(BinaryOp::Less, t.b, b.load(i), b.constInt(200)));
        b.setInsertBlock(loop->block(2));
        Value* fi = b.binary(BinaryOp::Mul, t.f, b.convert(t.f, b.load(i)), b.constFloat(0.01));
        Value* off = b.construct(t.f2, {fi, b.constFloat(0)});
        Value* sample = b.builtin(BuiltinFn::Tex2D, 0, t.f4,
                                  {b.load(tex), b.binary(BinaryOp::Add, t.f2, s.in[0], off)});
        b.store(sum, b.binary(BinaryOp::Add, t.f, b.load(sum), b.swizzle(sample, {0})));
        Instruction* br = b.ifElse(b.binary(BinaryOp::Greater, t.b, b.load(sum), b.load(limit)));
        b.setInsertBlock(br->block(0));
        b.breakLoop();
        b.setInsertBlock(loop->block(3));
        b.store(i, b.binary(BinaryOp::Add, t.i, b.load(i), b.constInt(1)));
        b.setInsertBlock(s.cg->body());
    }
    {
        Instruction* loop = b.loop();
        b.setInsertBlock(loop->block(0));
        Instruction* j = b.var("j", t.i, b.constInt(0));
        b.setInsertBlock(loop->block(1));
        Value* v = b.call(g, {b.load(sum)});
        Value* c = b.binary(BinaryOp::LogicalAnd, t.b,
                            b.binary(BinaryOp::Greater, t.b, v, b.constFloat(0.1)),
                            b.binary(BinaryOp::Less, t.b, v, b.constFloat(0.9)));
        b.setLoopCondition(loop, c);
        b.setInsertBlock(loop->block(2));
        Instruction* br = b.ifElse(b.binary(BinaryOp::Equal, t.b, b.load(j), b.constInt(3)));
        b.setInsertBlock(br->block(0));
        b.continueLoop();
        b.setInsertBlock(loop->block(2));
        b.store(sum, b.binary(BinaryOp::Mul, t.f, b.load(sum), b.constFloat(0.5)));
        b.setInsertBlock(loop->block(3));
        b.store(j, b.binary(BinaryOp::Add, t.i, b.load(j), b.constInt(1)));
        b.setInsertBlock(s.cg->body());
    }
    {
        Instruction* loop = b.loop();
        b.setInsertBlock(loop->block(1));
        b.setLoopCondition(loop, b.binary(BinaryOp::Greater, t.b, b.load(sum), b.constFloat(2)));
        b.setInsertBlock(loop->block(2));
        b.store(sum, b.binary(BinaryOp::Sub, t.f, b.load(sum), b.constFloat(1)));
        b.setInsertBlock(s.cg->body());
    }
    Instruction* kill = b.ifElse(b.binary(BinaryOp::Less, t.b, b.load(sum), b.constFloat(0.1)));
    b.setInsertBlock(kill->block(0));
    b.discard();
    b.setInsertBlock(s.cg->body());
    b.ret(b.splat(t.f4, b.load(sum)));
    return m;
}

TEST(GlslBackend, LoopsIfBreakContinueDiscard) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(loopsFragment, Stage::Fragment, v);
        const std::string& c = g.code;
        // The counted loop is a for loop, valid in GLSL ES 1.00 (Appendix A form).
        expectContains(c, "    for (int i = 0; i < 200; i++) {\n");
        expectContains(c, "        sum += ");
        expectContains(c, "(tex, uv + vec2(float(i) * 0.01, 0.0)).x;\n");
        expectContains(c, "        if (sum > limit) {\n            break;\n        }\n");
        // The condition needs a statement (the call is used twice): while (true) form,
        // with the continuing code copied before the continue.
        expectContains(c, "        int j = 0;\n"
                          "        while (true) {\n"
                          "            float _t1 = g(sum);\n"
                          "            if (!(_t1 > 0.1 && _t1 < 0.9)) break;\n"
                          "            if (j == 3) {\n"
                          "                j++;\n"
                          "                continue;\n"
                          "            }\n"
                          "            sum *= 0.5;\n"
                          "            j++;\n"
                          "        }\n");
        expectContains(c, "    while (sum > 2.0) {\n        sum -= 1.0;\n    }\n");
        expectContains(c, "    if (sum < 0.1) {\n        discard;\n    }\n");
        expectContains(c, "    return vec4(sum);\n");
        expectContains(c, "float g(float x) {\n    return x * 0.5;\n}\n");
        // g is printed before its caller.
        EXPECT_LT(c.find("float g(float x)"), c.find("vec4 main_f(vec2 uv)"));
    }
}

// ---------------------------------------------------------------- names

// Names GLSL reserves: a struct `output` with members `filter` and `sample`, uniforms
// `input`, `texture` and `gl_Custom`, a Cg entry called `main` (cgc's default entry
// name), a user function `fract(float half)`, two overloads `f`, locals `mix`, `a__b`,
// `fract` and two different locals both called `x`.
std::unique_ptr<Module> keywordFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Type* out = t.T.createStruct("output");
    t.T.setStructMembers(out, {{"filter", t.f3, ""}, {"sample", t.f4, ""}});
    m->addStruct(out);
    Type* material = t.T.createStruct("Material");
    t.T.setStructMembers(material,
                         {{"map", t.T.sampler(SamplerDim::Dim2D), ""}, {"tint", t.f4, ""}});
    m->addStruct(material);
    Instruction* input = uniform(*m, "input", out);
    Instruction* texture = uniform(*m, "texture", t.f);
    Instruction* custom = uniform(*m, "gl_Custom", t.f4);
    Instruction* mat = uniform(*m, "mat", material);
    Builder b(*m);
    Function* fract = m->createFunction("fract", t.f, {{t.f, ParamDirection::In}}, {"half"});
    b.setInsertBlock(fract->body());
    b.ret(b.binary(BinaryOp::Mul, t.f, fract->params()[0], b.constFloat(2)));
    Function* f1 = m->createFunction("f", t.f, {{t.f, ParamDirection::In}}, {"v"});
    b.setInsertBlock(f1->body());
    b.ret(f1->params()[0]);
    Function* f2 = m->createFunction("f", t.f, {{t.f2, ParamDirection::In}}, {"v"});
    b.setInsertBlock(f2->body());
    b.ret(b.swizzle(f2->params()[0], {1}));

    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}}, "main");
    b.setInsertBlock(s.cg->body());
    Instruction* mix = b.var("mix", t.f, b.load(texture));
    Value* filterPtr = b.access(input, {b.constInt(0)}, t.f3);
    Instruction* x = b.var("x", t.f, b.load(b.access(filterPtr, {b.constInt(0)}, t.f)));
    Instruction* branch =
        b.ifElse(b.binary(BinaryOp::Greater, t.b, b.swizzle(s.in[0], {0}), b.constFloat(0)));
    b.setInsertBlock(branch->block(0));
    Instruction* x2 = b.var("x", t.f, b.binary(BinaryOp::Mul, t.f, b.load(mix), b.constFloat(2)));
    b.store(x, b.binary(BinaryOp::Add, t.f, b.load(x), b.load(x2)));
    b.setInsertBlock(s.cg->body());
    Instruction* ab = b.var("a__b", t.f, b.load(x));
    Instruction* fr = b.var("fract", t.f, b.call(fract, {b.load(ab)}));
    Value* call1 = b.call(f1, {b.load(fr)});
    Value* call2 = b.call(f2, {s.in[0]});
    Value* sum = b.binary(BinaryOp::Add, t.f, call1, call2);
    Value* sample = b.load(b.access(input, {b.constInt(1)}, t.f4));
    Value* tex = b.builtin(
        BuiltinFn::Tex2D, 0, t.f4,
        {b.load(b.access(mat, {b.constInt(0)}, t.T.sampler(SamplerDim::Dim2D))), s.in[0]});
    Value* rgb =
        b.binary(BinaryOp::Mul, t.f3, b.swizzle(sample, {0, 1, 2}), b.splat(t.f3, b.load(x)));
    Value* color = b.construct(t.f4, {rgb, sum});
    Value* tinted = b.binary(BinaryOp::Mul, t.f4, b.binary(BinaryOp::Mul, t.f4, color, tex),
                             b.load(b.access(mat, {b.constInt(1)}, t.f4)));
    b.ret(b.binary(BinaryOp::Add, t.f4, tinted, b.load(custom)));
    return m;
}

TEST(GlslBackend, ReservedNamesAreRenamedConsistently) {
    for (Version v : kAllVersions) {
        auto m = keywordFragment();
        const Instruction* input = m->globals()[0];
        Generated g = generateChecked(*m, profileFor(Stage::Fragment, v));
        ASSERT_TRUE(g.ok) << g.diagnostics;
        const std::string& c = g.code;
        expectContains(c, "struct output_ {\n    vec3 filter_;\n    vec4 sample_;\n};\n");
        expectContains(c, "struct Material {\n    sampler2D map;\n    vec4 tint;\n};\n");
        expectContains(c, "uniform output_ input_;\n");
        expectContains(c, "uniform float texture_;\n");
        expectContains(c, "uniform vec4 ugl_Custom;\n");
        expectContains(c, "float fract_(float half_) {\n    return half_ * 2.0;\n}\n");
        expectContains(c, "float f(float v) {\n");
        expectContains(c, "float f_1(vec2 v) {\n");
        expectContains(c, "vec4 main_(vec2 uv) {\n");
        expectContains(c, "    float mix_ = texture_;\n");
        expectContains(c, "    float x = input_.filter_.x;\n");
        expectContains(c, "        float x_1 = mix_ * 2.0;\n        x += x_1;\n");
        expectContains(c, "    float a_b = x;\n");
        expectContains(c, "    float fract_1 = fract_(a_b);\n");
        expectContains(c, "f(fract_1) + f_1(uv)");
        expectContains(c, "(mat.map, uv)");
        expectContains(c, "input_.sample_.xyz * x");
        expectContains(c, "\nvoid main() {\n");
        expectMissing(c, "__");
        EXPECT_EQ(g.output.globalNames.at(input), "input_");
    }
}

TEST(GlslBackend, NameTable) {
    for (const char* kw :
         {"input",     "output",    "texture", "sample",   "filter",    "mix",
          "fract",     "mod",       "half",    "fixed",    "main",      "dFdx",
          "texture2D", "sampler2D", "mat4x3",  "precise",  "buffer",    "subroutine",
          "packed",    "superp",    "noise1",  "shadow2D", "atomicAdd", "sampler"})
        EXPECT_TRUE(glsl::isGlslReserved(kw)) << kw;
    for (const char* ok :
         {"position", "color", "tex", "vec", "lerp", "frac", "float4", "saturate", "Kd"})
        EXPECT_FALSE(glsl::isGlslReserved(ok)) << ok;
    EXPECT_EQ(glsl::legalIdentifier("gl_Thing", "v"), "ugl_Thing");
    EXPECT_EQ(glsl::legalIdentifier("cg_v_X", "v"), "ucg_v_X");
    EXPECT_EQ(glsl::legalIdentifier("webgl_a", "v"), "uwebgl_a");
    EXPECT_EQ(glsl::legalIdentifier("__x__y", "v"), "_x_y");
    EXPECT_EQ(glsl::legalIdentifier("IN.pos", "v"), "IN_pos");
    EXPECT_EQ(glsl::legalIdentifier("2d", "v"), "_2d");
    EXPECT_EQ(glsl::legalIdentifier("", "v"), "v");
    glsl::NameSet names;
    EXPECT_EQ(names.claim("input"), "input_");
    EXPECT_EQ(names.claim("input"), "input_1");
    EXPECT_EQ(names.claim("a"), "a");
    EXPECT_EQ(names.claim("a"), "a_1");
    EXPECT_EQ(names.claim("a_1"), "a_1_1");
}

// ---------------------------------------------------------------- reflection

TEST(GlslBackend, GlobalNamesForReflection) {
    for (Version v : {Version{110, false}, Version{330, false}, Version{100, true}}) {
        auto vs = bankBrdfVertex();
        std::vector<const Instruction*> before(vs->globals().begin(), vs->globals().end());
        Generated g = generateChecked(*vs, profileFor(Stage::Vertex, v));
        ASSERT_TRUE(g.ok);
        const auto& names = g.output.globalNames;
        // Every global the module had before generate (some were replaced) is named.
        for (const Instruction* gl : before) EXPECT_EQ(names.count(gl), 1u) << gl->name();
        for (const Instruction* gl : vs->globals()) EXPECT_EQ(names.count(gl), 1u) << gl->name();
        auto nameOf = [&](const std::string& irName) {
            for (const Instruction* gl : before)
                if (gl->name() == irName) return names.at(gl);
            return std::string("?");
        };
        EXPECT_EQ(nameOf("modelViewProj"), "modelViewProj");
        EXPECT_EQ(nameOf("out_POSITION"), "gl_Position");
        bool fixed = !v.es && v.number <= 120;
        EXPECT_EQ(nameOf("in_POSITION"), fixed ? "gl_Vertex" : "cg_in_POSITION");
        EXPECT_EQ(nameOf("out_TEXCOORD0"), fixed ? "gl_TexCoord[0]" : "cg_v_TEXCOORD0");
        EXPECT_EQ(nameOf("in_NORMAL"), fixed ? "gl_Normal" : "cg_in_NORMAL");
    }
}

// ---------------------------------------------------------------- program order

// Loads are not moved past stores to what they read; calls that write globals keep
// their order; pure calls and loads of other variables are inlined freely.
//   static float g = 1;
//   float bump() { g = g + 1; return g; }       // writes g
//   float twice(float v) { return v * 2; }      // pure
//   float4 main_f(float2 uv) {
//       float x = uv.x;
//       float old = x;  x = 5;  float y = old + x;      (load x before the store)
//       float b = bump(); float h = g;                  (call before reading g)
//       float t = twice(y) + twice(b);                  (pure: inline)
//       float4 r; r.x = y; r.y = b + h; r.z = t; r.w = x;
//       if (uv.y > 0) r.x = 1; else if (uv.y < -1) r.x = 2; else r.x = 3;
//       return r;
//   }
std::unique_ptr<Module> orderingFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Instruction* g = m->addGlobal("g", t.f, AddressSpace::Private, m->constant(t.f, {1}));
    Builder b(*m);
    Function* bump = m->createFunction("bump", t.f, {}, {});
    b.setInsertBlock(bump->body());
    b.store(g, b.binary(BinaryOp::Add, t.f, b.load(g), b.constFloat(1)));
    b.ret(b.load(g));
    Function* twice = m->createFunction("twice", t.f, {{t.f, ParamDirection::In}}, {"v"});
    b.setInsertBlock(twice->body());
    b.ret(b.binary(BinaryOp::Mul, t.f, twice->params()[0], b.constFloat(2)));
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    b.setInsertBlock(s.cg->body());
    Instruction* x = b.var("x", t.f, b.swizzle(s.in[0], {0}));
    Value* old = b.load(x);
    b.store(x, b.constFloat(5));
    Instruction* y = b.var("y", t.f, b.binary(BinaryOp::Add, t.f, old, b.load(x)));
    Value* bumped = b.call(bump, {});
    Value* h = b.load(g);
    Instruction* bv = b.var("b", t.f, bumped);
    Instruction* hv = b.var("h", t.f, h);
    Value* t1 = b.call(twice, {b.load(y)});
    Value* t2 = b.call(twice, {b.load(bv)});
    Instruction* tv = b.var("t", t.f, b.binary(BinaryOp::Add, t.f, t1, t2));
    Instruction* r = b.var("r", t.f4);
    b.store(b.access(r, {b.constInt(0)}, t.f), b.load(y));
    b.store(b.access(r, {b.constInt(1)}, t.f),
            b.binary(BinaryOp::Add, t.f, b.load(bv), b.load(hv)));
    b.store(b.access(r, {b.constInt(2)}, t.f), b.load(tv));
    b.store(b.access(r, {b.constInt(3)}, t.f), b.load(x));
    Value* uvy = b.swizzle(s.in[0], {1});
    Instruction* i1 = b.ifElse(b.binary(BinaryOp::Greater, t.b, uvy, b.constFloat(0)));
    b.setInsertBlock(i1->block(0));
    b.store(b.access(r, {b.constInt(0)}, t.f), b.constFloat(1));
    b.setInsertBlock(i1->block(1));
    Instruction* i2 = b.ifElse(b.binary(BinaryOp::Less, t.b, uvy, b.constFloat(-1)));
    b.setInsertBlock(i2->block(0));
    b.store(b.access(r, {b.constInt(0)}, t.f), b.constFloat(2));
    b.setInsertBlock(i2->block(1));
    b.store(b.access(r, {b.constInt(0)}, t.f), b.constFloat(3));
    b.setInsertBlock(s.cg->body());
    b.ret(b.load(r));
    return m;
}

TEST(GlslBackend, SideEffectsKeepProgramOrder) {
    for (Version v : kVersions) {
        Generated g = generateFor(orderingFragment, Stage::Fragment, v);
        const std::string& c = g.code;
        expectContains(c, "float g = 1.0;\n");
        expectContains(c, "float bump() {\n    g += 1.0;\n    return g;\n}\n");
        expectContains(c, "    float x = uv.x;\n"
                          "    float _t1 = x;\n"
                          "    x = 5.0;\n"
                          "    float y = _t1 + x;\n");
        // bump() writes g, and g is read before b's declaration: the call runs first.
        expectContains(c, "    float _t2 = bump();\n    float b = _t2;\n    float h = g;\n");
        expectContains(c, "    float t = twice(y) + twice(b);\n");
        expectContains(c, "    r.y = b + h;\n");
        expectContains(c, "    if (uv.y > 0.0) {\n"
                          "        r.x = 1.0;\n"
                          "    } else if (uv.y < -1.0) {\n"
                          "        r.x = 2.0;\n"
                          "    } else {\n"
                          "        r.x = 3.0;\n"
                          "    }\n");
    }
}

// A call whose result is read after a load of the global it writes must run first.
std::unique_ptr<Module> callBeforeLoadFragment() {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    Instruction* g = m->addGlobal("counter", t.f, AddressSpace::Private, m->constant(t.f, {0}));
    Builder b(*m);
    Function* bump = m->createFunction("bump", t.f, {}, {});
    b.setInsertBlock(bump->body());
    b.store(g, b.binary(BinaryOp::Add, t.f, b.load(g), b.constFloat(1)));
    b.ret(b.constFloat(10));
    Shell s = fragmentShell(*m, {{"uv", t.f2, "TEXCOORD0"}});
    b.setInsertBlock(s.cg->body());
    Value* call = b.call(bump, {});
    Value* after = b.load(g);
    b.ret(b.splat(t.f4, b.binary(BinaryOp::Add, t.f, call, after)));
    return m;
}

TEST(GlslBackend, CallIsNotMovedPastALoadOfWhatItWrites) {
    Generated g = generateFor(callBeforeLoadFragment, Stage::Fragment, {330, false});
    expectContains(g.code, "    float _t1 = bump();\n    return vec4(_t1 + counter);\n");
}

// Functions with inout/out params, a sampler param, scalar swizzles, Undef, uniform
// arrays and initializers, statics, and a for loop whose init is an assignment.

} // namespace
} // namespace cgc
