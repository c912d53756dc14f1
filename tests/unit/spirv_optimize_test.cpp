// `-O` (CompileOptions::optimize) for the SPIR-V profiles: SPIRV-Tools' performance passes
// run on the emitted module; the result validates, is no larger, and keeps the names hosts
// bind by (the cgc_Uniforms members and the samplers). GLSL profiles ignore the option.
#include "cgc/compiler.h"
#include "spirv_check.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// A fragment program with work for the optimizer: locals, a loop with a constant trip count,
// a helper function, a sampler and a uniform read only in a branch that folds away.
const char* kShader = R"(
struct Material { float3 diffuse; float shininess; };
uniform Material material;
uniform float4x4 colorMatrix;
uniform float weights[4];
uniform float3 unusedAfterFolding;

float3 shade(float3 n, float3 l) {
    float d = max(dot(n, l), 0);
    return material.diffuse * d + pow(d, material.shininess);
}

float4 main(float2 uv : TEXCOORD0, float3 normal : TEXCOORD1,
            uniform sampler2D baseMap, uniform sampler2D deadMap : register(s5),
            uniform float3 lightDir) : COLOR {
    float3 c = shade(normalize(normal), lightDir);
    float sum = 0;
    for (int i = 0; i < 4; i++) sum += weights[i];
    float4 color = tex2D(baseMap, uv) * float4(c * sum, 1);
    const bool never = false;
    if (never) color += tex2D(deadMap, uv) + float4(unusedAfterFolding, 0);
    return mul(colorMatrix, color);
}
)";

cgc::CompileResult compile(const char* source, bool optimize, const std::string& profile,
                           std::vector<std::string> profileOptions = {}) {
    cgc::CompileOptions o;
    o.profile = profile;
    o.profileOptions = std::move(profileOptions);
    o.optimize = optimize;
    return cgc::compileSource(source, "optimize.cg", o);
}

TEST(SpirvOptimize, ValidatesAndIsNotLarger) {
    auto plain = compile(kShader, false, "spirvf");
    auto optimized = compile(kShader, true, "spirvf");
    ASSERT_TRUE(plain.success) << plain.diagnosticText;
    ASSERT_TRUE(optimized.success) << optimized.diagnosticText;
    ASSERT_FALSE(optimized.spirv.empty());
    EXPECT_EQ(optimized.spirv[0], 0x07230203u);
    EXPECT_EQ(cgc::test::validateSpirv(optimized.spirv), "");
    EXPECT_LE(optimized.spirv.size(), plain.spirv.size());
    EXPECT_NE(optimized.spirv, plain.spirv); // the passes did something
}

TEST(SpirvOptimize, KeepsUniformBlockMemberAndSamplerNames) {
    auto r = compile(kShader, true, "spirvf", {"text"});
    ASSERT_TRUE(r.success) << r.diagnosticText;
    const std::string& text = r.output;
    EXPECT_NE(text.find("OpName %cgc_Uniforms \"cgc_Uniforms\""), std::string::npos) << text;
    EXPECT_NE(text.find("OpName %cgc_uniforms \"cgc_uniforms\""), std::string::npos) << text;
    int member = 0;
    for (const char* name :
         {"material", "colorMatrix", "weights", "unusedAfterFolding", "lightDir"}) {
        std::string line =
            "OpMemberName %cgc_Uniforms " + std::to_string(member++) + " \"" + name + "\"";
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
    }
    EXPECT_NE(text.find("OpMemberName %Material 1 \"shininess\""), std::string::npos) << text;
    // Both samplers keep their variables, names and bindings, the one only dead code read too.
    EXPECT_NE(text.find("OpName %baseMap \"baseMap\""), std::string::npos) << text;
    EXPECT_NE(text.find("OpName %deadMap \"deadMap\""), std::string::npos) << text;
    EXPECT_NE(text.find("OpDecorate %deadMap Binding 6"), std::string::npos) << text;
    // The dead branch itself is gone.
    EXPECT_EQ(text.find("OpImageSampleImplicitLod %v4float %"), text.rfind("OpImageSample"))
        << text;
}

TEST(SpirvOptimize, ReflectionIsTheSame) {
    auto plain = compile(kShader, false, "spirvf");
    auto optimized = compile(kShader, true, "spirvf");
    ASSERT_TRUE(plain.success && optimized.success);
    ASSERT_EQ(plain.reflection.uniforms.size(), optimized.reflection.uniforms.size());
    for (size_t i = 0; i < plain.reflection.uniforms.size(); ++i)
        EXPECT_EQ(plain.reflection.uniforms[i].glslName, optimized.reflection.uniforms[i].glslName);
    ASSERT_EQ(plain.reflection.samplers.size(), 2u);
    EXPECT_EQ(optimized.reflection.samplers.size(), 2u);
}

TEST(SpirvOptimize, EverySpirvVersionAndStage) {
    const char* vertex = R"(
void main(float4 p : POSITION, float3 n : NORMAL, uniform float4x4 mvp, uniform float scale,
          out float4 o : POSITION, out float3 c : COLOR0) {
    float3 acc = 0;
    for (int i = 0; i < 3; i++) acc += n * scale;
    o = mul(mvp, p);
    c = acc;
}
)";
    for (const char* v : {"1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "1.6"}) {
        auto r = compile(vertex, true, "spirvv", {std::string("version=") + v});
        ASSERT_TRUE(r.success) << v << ": " << r.diagnosticText;
        auto plain = compile(vertex, false, "spirvv", {std::string("version=") + v});
        ASSERT_TRUE(plain.success) << plain.diagnosticText;
        EXPECT_EQ(r.spirv[1], plain.spirv[1]) << v; // header version kept
        EXPECT_LE(r.spirv.size(), plain.spirv.size()) << v;
        auto f = compile(kShader, true, "spirvf", {std::string("version=") + v});
        ASSERT_TRUE(f.success) << v << ": " << f.diagnosticText;
    }
}

TEST(SpirvOptimize, GlslIgnoresTheOption) {
    for (const char* profile : {"glslf"}) {
        auto plain = compile(kShader, false, profile, {"version=330"});
        auto optimized = compile(kShader, true, profile, {"version=330"});
        ASSERT_TRUE(plain.success) << plain.diagnosticText;
        ASSERT_TRUE(optimized.success) << optimized.diagnosticText;
        EXPECT_EQ(plain.output, optimized.output);
        EXPECT_TRUE(optimized.spirv.empty());
    }
}

} // namespace
