// Names the Cg standard library predefines: the fragment output structures (`fragout`,
// `fragout_float`) and OpenGL state (`glstate.*`, docs/cgfx.md), compiled for GLSL 1.10
// (compatibility built-ins), 3.30, ES 3.00 and SPIR-V (uniforms), and validated.
#include "cgc/compiler.h"
#include "glslang_check.h"

#include <gtest/gtest.h>

namespace {

using cgc::test::compileGlsl;
using cgc::test::GlslStage;

const char* kLit = R"(
struct V { float4 pos : POSITION; float4 col : COLOR0; float4 tc : TEXCOORD0; };
V main(float4 p : POSITION, float3 n : NORMAL) {
    V o;
    o.pos = mul(glstate.matrix.mvp, p);
    float3 en = normalize(mul((float3x3)glstate.matrix.invtrans.modelview[0], n));
    float4 eye = mul(glstate.matrix.modelview[0], p);
    o.col = glstate.light[0].diffuse * max(dot(en, glstate.light[0].position.xyz), 0)
          + glstate.material.ambient + glstate.light[1].attenuation;
    o.tc = mul(glstate.matrix.texture[1], p) + mul(glstate.matrix.inverse.projection, eye)
         + mul(glstate.matrix.transpose.mvp, p);
    return o;
}
)";

cgc::CompileResult compileAs(const char* src, const char* profile, const char* version) {
    cgc::CompileOptions o;
    o.profile = profile;
    o.entry = "main";
    if (version) o.profileOptions = {version};
    return cgc::compileSource(src, "t.cg", o);
}

bool has(const std::string& s, const std::string& sub) {
    return s.find(sub) != std::string::npos;
}

TEST(Glstate, Glsl110UsesCompatibilityBuiltins) {
    auto r = compileAs(kLit, "glslv", "version=110");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    // Cg meaning: mul(glstate.matrix.mvp, p) == gl_ModelViewProjectionMatrix * p; cgc stores
    // matrices transposed and prints mul(M, v) as v * m.
    EXPECT_TRUE(has(r.output, "p * gl_ModelViewProjectionMatrixTranspose")) << r.output;
    EXPECT_TRUE(has(r.output, "gl_ModelViewMatrixInverse[0].xyz")) << r.output;
    EXPECT_TRUE(has(r.output, "p * gl_ModelViewMatrixTranspose")) << r.output;
    EXPECT_TRUE(has(r.output, "p * gl_TextureMatrixTranspose[1]")) << r.output;
    EXPECT_TRUE(has(r.output, "eye * gl_ProjectionMatrixInverseTranspose")) << r.output;
    EXPECT_TRUE(has(r.output, "p * gl_ModelViewProjectionMatrix;")) << r.output;
    EXPECT_TRUE(has(r.output, "gl_LightSource[0].diffuse")) << r.output;
    EXPECT_TRUE(has(r.output, "gl_FrontMaterial.ambient")) << r.output;
    // No built-in: a documented uniform.
    EXPECT_TRUE(has(r.output, "uniform vec4 glstate_light_1_attenuation;")) << r.output;
    EXPECT_FALSE(has(r.output, "uniform mat4")) << r.output;
    auto check = compileGlsl(GlslStage::Vertex, r.output);
    EXPECT_TRUE(check.ok) << check.log << r.output;
}

TEST(Glstate, Glsl330AndEsUseUniforms) {
    for (const char* v : {"version=330", "version=300es", "version=100"}) {
        auto r = compileAs(kLit, "glslv", v);
        ASSERT_TRUE(r.success) << v << r.diagnosticText;
        EXPECT_TRUE(has(r.output, "uniform mat4 glstate_matrix_mvp;")) << r.output;
        EXPECT_TRUE(has(r.output, "p * glstate_matrix_mvp")) << r.output;
        EXPECT_TRUE(has(r.output, "uniform mat4 glstate_matrix_invtrans_modelview_0;")) << r.output;
        EXPECT_FALSE(has(r.output, "gl_ModelView")) << r.output;
        auto check = compileGlsl(GlslStage::Vertex, r.output);
        EXPECT_TRUE(check.ok) << v << check.log << r.output;
        bool reflected = false;
        for (const auto& u : r.reflection.uniforms)
            if (u.cgName == "glstate.matrix.mvp")
                reflected = u.glslName == "glstate_matrix_mvp" && u.type == "float4x4";
        EXPECT_TRUE(reflected) << v;
    }
}

TEST(Glstate, SpirvReflectsUniforms) {
    auto r = compileAs(kLit, "spirvv", nullptr);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_FALSE(r.spirv.empty());
    bool mvp = false, light = false;
    for (const auto& u : r.reflection.uniforms) {
        mvp = mvp || u.cgName == "glstate.matrix.mvp";
        light = light || u.cgName == "glstate.light[0].diffuse";
    }
    EXPECT_TRUE(mvp && light);
}

TEST(Glstate, FragmentStateAndErrors) {
    const char* frag = R"(
float4 main(float4 c : COLOR0) : COLOR { return c * glstate.fog.color + glstate.lightmodel.ambient; }
)";
    auto r = compileAs(frag, "glslf", "version=120");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_TRUE(has(r.output, "gl_Fog.color")) << r.output;
    EXPECT_TRUE(compileGlsl(GlslStage::Fragment, r.output).ok) << r.output;

    auto bad =
        compileAs("float4 main() : COLOR { return glstate.matrix.bogus[0]; }", "glslf", nullptr);
    EXPECT_FALSE(bad.success);
    EXPECT_TRUE(has(bad.diagnosticText, "C1008")) << bad.diagnosticText;
    auto dyn = compileAs("float4 main(uniform int i) : COLOR { return glstate.light[i].diffuse; }",
                         "glslf", nullptr);
    EXPECT_FALSE(dyn.success);
    EXPECT_TRUE(has(dyn.diagnosticText, "C1008")) << dyn.diagnosticText;
    // A user variable called glstate is just a variable.
    auto own = compileAs("struct S { float4 c; };\n"
                         "float4 main(uniform S glstate) : COLOR { return glstate.c; }",
                         "glslf", nullptr);
    EXPECT_TRUE(own.success) << own.diagnosticText;
}

TEST(Predefined, FragoutStructs) {
    const char* src = R"(
fragout main(float4 c : COLOR0) { fragout o; o.col = c; o.depth = 0.25; return o; }
fragout_float other(float4 c : COLOR0) { fragout_float o; o.col = c; o.depth = 0.5; return o; }
)";
    for (const char* v : {"version=110", "version=330", "version=300es"}) {
        auto r = compileAs(src, "glslf", v);
        ASSERT_TRUE(r.success) << v << r.diagnosticText;
        EXPECT_TRUE(has(r.output, "gl_FragDepth")) << r.output;
        EXPECT_TRUE(compileGlsl(GlslStage::Fragment, r.output).ok) << v << r.output;
    }
    cgc::CompileOptions o;
    o.profile = "glslf";
    o.entry = "other";
    auto r = cgc::compileSource(src, "t.cg", o);
    EXPECT_TRUE(r.success) << r.diagnosticText;
    auto s = compileAs(src, "spirvf", nullptr);
    EXPECT_TRUE(s.success) << s.diagnosticText;
    // The program's own declaration wins.
    auto own = compileAs("struct fragout { float4 c : COLOR; };\n"
                         "fragout main(float4 c : COLOR0) { fragout o; o.c = c; return o; }",
                         "glslf", nullptr);
    ASSERT_TRUE(own.success) << own.diagnosticText;
    EXPECT_FALSE(has(own.output, "gl_FragDepth")) << own.output;
}

} // namespace
