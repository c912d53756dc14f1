// GLSL 1.10 has no array `out` / `inout` parameters (1.20 and ES 1.00 added them; Mesa
// rejects them at 1.10 although glslang accepts them): the GLSL backend inlines calls to such
// functions there (InlineSamplerArrayCalls with everyArrayOutParameter), and keeps them as
// functions wherever the version has them.
#include "compile_cg.h"
#include "glslang_check.h"

#include <gtest/gtest.h>

#include <regex>

namespace {

const char* kProgram = R"(
void fill(out float x[2], float a) { x[0] = a; x[1] = a * 2; }
void twice(inout float y[2]) { y[0] = y[0] * 2; y[1] = y[1] * 2; }
float4 main_f(float2 uv : TEXCOORD0) : COLOR {
    float v[2];
    fill(v, uv.x);
    twice(v);
    return float4(v[0], v[1], 0, 1);
}
)";

// A parameter list holding `out T name[N]` or `inout T name[N]`.
bool declaresArrayOutParameter(const std::string& glsl) {
    return std::regex_search(glsl, std::regex(R"(\b(out|inout) \w+ \w+\[\d+\])"));
}

TEST(GlslArrayOutParameters, InlinedAtGlsl110) {
    cgc::CompileResult r = cgc::test::CgCompile("glslf", "main_f").version("110").run(kProgram);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_FALSE(declaresArrayOutParameter(r.output)) << r.output;
    EXPECT_EQ(r.output.find("void fill("), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("void twice("), std::string::npos) << r.output;
    auto check = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(check.ok) << check.log << r.output;
}

TEST(GlslArrayOutParameters, KeptWhereTheVersionHasThem) {
    for (const char* v : {"120", "330", "100"}) {
        cgc::CompileResult r = cgc::test::CgCompile("glslf", "main_f").version(v).run(kProgram);
        ASSERT_TRUE(r.success) << v << ": " << r.diagnosticText;
        EXPECT_TRUE(declaresArrayOutParameter(r.output)) << v << ":\n" << r.output;
        auto check = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(check.ok) << v << ": " << check.log << r.output;
    }
}

} // namespace
