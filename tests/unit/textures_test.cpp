// The texture library through the whole compiler (docs/textures.md): shadow-compare lookups,
// their diagnostics (code, line, column), and both backends' spelling of them.
#include "cgc/compiler.h"

#include "glslang_check.h"

#include <gtest/gtest.h>

#include <string>

namespace {

cgc::CompileResult compile(const std::string& src, const std::string& profile,
                           const std::string& version = "") {
    cgc::CompileOptions o;
    o.profile = profile;
    o.entry = "main_f";
    if (!version.empty()) o.profileOptions = {"version=" + version};
    return cgc::compileSource(src, "shadow.cg", o);
}

const cgc::Diagnostic* findCode(const cgc::CompileResult& r, const std::string& code) {
    for (const cgc::Diagnostic& d : r.diagnostics)
        if (d.code == code) return &d;
    return nullptr;
}

// One sampler read with and without a compare: C3509 (GLSL) / C3613 (SPIR-V) at the plain
// lookup, naming the compare lookup's line.
const char* kMixed = "float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D sm) : COLOR {\n"
                     "    float4 a = tex2D(sm, float3(uv, 0.5));\n"
                     "    float4 b = tex2D(sm, uv);\n"
                     "    return a + b;\n"
                     "}\n";

TEST(Textures, SamplerReadWithAndWithoutCompareIsAnError) {
    for (const char* version : {"110", "330", "300es"}) {
        cgc::CompileResult r = compile(kMixed, "glslf", version);
        EXPECT_FALSE(r.success) << version;
        const cgc::Diagnostic* d = findCode(r, "C3509");
        ASSERT_TRUE(d) << r.diagnosticText;
        EXPECT_EQ(d->loc.line, 3u);
        EXPECT_GE(d->loc.column, 16u); // within `tex2D(sm, uv)`
        EXPECT_LE(d->loc.column, 27u);
        EXPECT_NE(d->message.find("sampler 'sm'"), std::string::npos) << d->message;
        EXPECT_NE(d->message.find("line 2"), std::string::npos) << d->message;
    }
    cgc::CompileResult s = compile(kMixed, "spirvf");
    EXPECT_FALSE(s.success);
    const cgc::Diagnostic* d = findCode(s, "C3613");
    ASSERT_TRUE(d) << s.diagnosticText;
    EXPECT_EQ(d->loc.line, 3u);
    EXPECT_NE(d->message.find("line 2"), std::string::npos) << d->message;
}

TEST(Textures, CompareThroughAFunctionParameterRetypesTheParameter) {
    // The sampler reaches the lookup through a parameter: both become shadow samplers.
    const char* src = "float lit(sampler2D s, float3 c) { return tex2D(s, c).x; }\n"
                      "float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D sm) : COLOR {\n"
                      "    return lit(sm, float3(uv, 0.5)).xxxx;\n"
                      "}\n";
    cgc::CompileResult r = compile(src, "glslf", "330");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("uniform sampler2DShadow sm;"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(sampler2DShadow s, vec3 c)"), std::string::npos) << r.output;
    auto v = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(v.ok) << v.log << r.output;
    EXPECT_TRUE(compile(src, "spirvf").success);
}

TEST(Textures, Tex2DprojComparesOnlyOnShadowSamplers) {
    // tex2Dproj(s, float4) alone is a projective colour lookup (z ignored, as before) ...
    const char* plain = "float4 main_f(float4 c : TEXCOORD0, uniform sampler2D m) : COLOR {\n"
                        "    return tex2Dproj(m, c);\n"
                        "}\n";
    cgc::CompileResult r = compile(plain, "glslf", "330");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("uniform sampler2D m;"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Shadow"), std::string::npos) << r.output;
    // ... and a compare once another lookup of the sampler compares.
    const char* shadow = "float4 main_f(float4 c : TEXCOORD0, uniform sampler2D m) : COLOR {\n"
                         "    return tex2Dproj(m, c) + tex2D(m, c.xyz);\n"
                         "}\n";
    r = compile(shadow, "glslf", "330");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("vec4(textureProj(m, c))"), std::string::npos) << r.output;
}

TEST(Textures, ShadowCubeNeedsGlsl130) {
    const char* src = "float4 main_f(float4 c : TEXCOORD0, uniform samplerCUBE e) : COLOR {\n"
                      "    return texCUBE(e, c);\n"
                      "}\n";
    cgc::CompileResult r = compile(src, "glslf", "110");
    EXPECT_FALSE(r.success);
    const cgc::Diagnostic* d = findCode(r, "C3004");
    ASSERT_TRUE(d) << r.diagnosticText;
    EXPECT_EQ(d->loc.line, 2u);
    r = compile(src, "glslf", "130");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("uniform samplerCubeShadow e;"), std::string::npos) << r.output;
}

TEST(Textures, SpirvShadowLookupsUseDrefInstructions) {
    const char* src = "float4 main_f(float4 c : TEXCOORD0, uniform sampler2D m) : COLOR {\n"
                      "    return tex2Dproj(m, c) + tex2D(m, c.xyz) + tex2Dcmplod(m, c);\n"
                      "}\n";
    cgc::CompileOptions o;
    o.profile = "spirvf";
    o.entry = "main_f";
    o.profileOptions = {"text"};
    cgc::CompileResult r = cgc::compileSource(src, "shadow.cg", o);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("OpTypeImage %float 2D 1 0 0 1 Unknown"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("OpImageSampleProjDrefImplicitLod"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("OpImageSampleDrefImplicitLod"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("OpImageSampleDrefExplicitLod"), std::string::npos) << r.output;
}

} // namespace
