// -po precision=cg (docs/precision.md): half -> mediump, fixed -> lowp on GLSL ES,
// RelaxedPrecision on half/fixed in SPIR-V, desktop GLSL and the default unchanged.
#include "cgc/compiler.h"
#include "glslang_check.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc {
namespace {

const char* kVertex = R"(
struct V2F { float4 pos : POSITION; half4 col : COLOR0; fixed2 uv : TEXCOORD0; float2 uv2 : TEXCOORD1; };
uniform float4x4 mvp;
uniform half4 tint;
uniform fixed3 bias;
half3 shade(half3 c, fixed s) { half3 r = c * s; return r; }
V2F main(float4 p : POSITION, half4 c : COLOR0, float2 t : TEXCOORD0) {
    V2F o;
    o.pos = mul(mvp, p);
    half k = c.w * 0.5;
    o.col = half4(shade(c.rgb * tint.rgb, bias.x), k);
    o.uv = t + bias.yz;
    o.uv2 = t;
    return o;
}
)";

const char* kFragment = R"(
uniform sampler2D tex;
uniform half4 tint;
uniform fixed level;
half4 main(half4 col : COLOR0, fixed2 uv : TEXCOORD0, float2 uv2 : TEXCOORD1) : COLOR {
    half4 t = tex2D(tex, uv2);
    fixed q = level * 0.5;
    return (col * t + half4(uv, uv2)) * tint * q;
}
)";

CompileResult compile(const char* src, const std::string& profile,
                      std::vector<std::string> options) {
    CompileOptions o;
    o.profile = profile;
    o.profileOptions = std::move(options);
    return compileSource(src, "test.cg", o);
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

class EsPrecision : public ::testing::TestWithParam<const char*> {};

TEST_P(EsPrecision, HalfIsMediumpFixedIsLowpAndThePairLinks) {
    std::vector<std::string> opts{std::string("version=") + GetParam(), "precision=cg"};
    CompileResult v = compile(kVertex, "glslv", opts);
    CompileResult f = compile(kFragment, "glslf", opts);
    ASSERT_TRUE(v.success) << v.diagnosticText;
    ASSERT_TRUE(f.success) << f.diagnosticText;
    // Uniforms, parameters, locals, struct members, return values.
    EXPECT_TRUE(contains(v.output, "uniform mediump vec4 tint;")) << v.output;
    EXPECT_TRUE(contains(v.output, "uniform lowp vec3 bias;")) << v.output;
    EXPECT_TRUE(contains(v.output, "uniform mat4 mvp;")) << v.output;
    EXPECT_TRUE(contains(v.output, "mediump vec3 shade(mediump vec3 c, lowp float s)")) << v.output;
    EXPECT_TRUE(contains(v.output, "mediump vec3 r = ")) << v.output;
    EXPECT_TRUE(contains(v.output, "mediump float k = ")) << v.output;
    EXPECT_TRUE(contains(v.output, "    mediump vec4 col;\n")) << v.output;
    EXPECT_TRUE(contains(v.output, "    lowp vec2 uv;\n")) << v.output;
    EXPECT_TRUE(contains(v.output, "    vec4 pos;\n")) << v.output;
    EXPECT_TRUE(contains(f.output, "uniform mediump vec4 tint;")) << f.output;
    EXPECT_TRUE(contains(f.output, "uniform lowp float level;")) << f.output;
    EXPECT_TRUE(contains(f.output, "mediump vec4 t = ")) << f.output;
    EXPECT_TRUE(contains(f.output, "lowp float q = ")) << f.output;
    // The default precision statements stay.
    EXPECT_TRUE(contains(v.output, "precision highp float;")) << v.output;
    // Varyings: the same Cg type on both sides gives the same qualifier.
    const std::string outQ = std::string(GetParam()) == "100" ? "varying " : "out ";
    const std::string inQ = std::string(GetParam()) == "100" ? "varying " : "in ";
    EXPECT_TRUE(contains(v.output, outQ + "mediump vec4 cg_v_COLOR0;")) << v.output;
    EXPECT_TRUE(contains(f.output, inQ + "mediump vec4 cg_v_COLOR0;")) << f.output;
    EXPECT_TRUE(contains(v.output, outQ + "lowp vec4 cg_v_TEXCOORD0;")) << v.output;
    EXPECT_TRUE(contains(f.output, inQ + "lowp vec4 cg_v_TEXCOORD0;")) << f.output;

    test::GlslCheckResult cv = test::compileGlsl(test::GlslStage::Vertex, v.output);
    EXPECT_TRUE(cv.ok) << cv.log << v.output;
    test::GlslCheckResult cf = test::compileGlsl(test::GlslStage::Fragment, f.output);
    EXPECT_TRUE(cf.ok) << cf.log << f.output;
    test::GlslCheckResult link = test::linkGlsl(v.output, f.output);
    EXPECT_TRUE(link.ok) << link.log << v.output << f.output;
}

TEST_P(EsPrecision, DefaultOffHasNoQualifiers) {
    std::vector<std::string> opts{std::string("version=") + GetParam()};
    CompileResult v = compile(kVertex, "glslv", opts);
    CompileResult f = compile(kFragment, "glslf", opts);
    ASSERT_TRUE(v.success) << v.diagnosticText;
    ASSERT_TRUE(f.success) << f.diagnosticText;
    for (const std::string* s : {&v.output, &f.output}) {
        EXPECT_FALSE(contains(*s, "mediump vec")) << *s;
        EXPECT_FALSE(contains(*s, "lowp")) << *s;
        EXPECT_TRUE(contains(*s, "uniform vec4 tint;")) << *s;
    }
}

INSTANTIATE_TEST_SUITE_P(Versions, EsPrecision, ::testing::Values("100", "300es"));

TEST(Precision, DesktopGlslIsUnchanged) {
    for (const char* version : {"110", "120", "330", "460"}) {
        for (const char* profile : {"glslv", "glslf"}) {
            const char* src = std::string(profile) == "glslv" ? kVertex : kFragment;
            CompileResult plain = compile(src, profile, {std::string("version=") + version});
            CompileResult cg =
                compile(src, profile, {std::string("version=") + version, "precision=cg"});
            ASSERT_TRUE(plain.success) << plain.diagnosticText;
            ASSERT_TRUE(cg.success) << cg.diagnosticText;
            EXPECT_EQ(plain.output, cg.output) << profile << " " << version;
        }
    }
}

TEST(Precision, SpirvHasRelaxedPrecision) {
    for (const char* profile : {"spirvv", "spirvf"}) {
        const char* src = std::string(profile) == "spirvv" ? kVertex : kFragment;
        for (const char* version : {"1.0", "1.6"}) {
            std::vector<std::string> base{std::string("version=") + version, "text"};
            CompileResult plain = compile(src, profile, base);
            base.push_back("precision=cg");
            CompileResult cg = compile(src, profile, base);
            ASSERT_TRUE(plain.success) << plain.diagnosticText;
            ASSERT_TRUE(cg.success) << cg.diagnosticText; // validated inside the library
            EXPECT_FALSE(contains(plain.output, "RelaxedPrecision")) << plain.output;
            EXPECT_TRUE(contains(cg.output, "RelaxedPrecision")) << cg.output;
            // Uniform block members of half/fixed type, function variables.
            EXPECT_TRUE(contains(cg.output, "OpMemberDecorate %cgc_Uniforms")) << cg.output;
            EXPECT_TRUE(contains(cg.output, "OpDecorate %t RelaxedPrecision") ||
                        contains(cg.output, "OpDecorate %k RelaxedPrecision"))
                << cg.output;
        }
        // -O keeps it valid.
        CompileOptions o;
        o.profile = profile;
        o.profileOptions = {"precision=cg"};
        o.optimize = true;
        CompileResult opt = compileSource(src, "test.cg", o);
        EXPECT_TRUE(opt.success) << opt.diagnosticText;
    }
}

TEST(Precision, SpirvFloatOnlyProgramIsUnchanged) {
    const char* src = "float4 main(float4 p : POSITION) : POSITION { return p * 2; }";
    CompileResult plain = compile(src, "spirvv", {"text"});
    CompileResult cg = compile(src, "spirvv", {"text", "precision=cg"});
    ASSERT_TRUE(plain.success && cg.success) << plain.diagnosticText << cg.diagnosticText;
    EXPECT_EQ(plain.output, cg.output);
}

TEST(Precision, UnknownValueIsTheProfileOptionError) {
    for (const char* profile : {"glslv", "glslf", "spirvv", "spirvf"}) {
        for (const char* opt : {"precision=fast", "precision", "precision=CG"}) {
            CompileResult r = compile(kFragment, profile, {opt});
            EXPECT_FALSE(r.success) << profile << " " << opt;
            EXPECT_TRUE(contains(r.diagnosticText, "C0002")) << r.diagnosticText;
            EXPECT_TRUE(contains(r.diagnosticText, opt)) << r.diagnosticText;
        }
    }
}

} // namespace
} // namespace cgc
