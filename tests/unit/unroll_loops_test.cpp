// UnrollLoops end to end (ir/passes/unroll_loops.h): loops over an array of samplers compile
// for GLSL 1.10 / 3.30 / ES 1.00 / ES 3.00 (glslang accepts the output: every sampler index is
// a literal) and for SPIR-V without the dynamic-indexing warning, and stay loops at GLSL 4.00.
// The IR before/after cases are in ir_passes_test.cpp; the rendered colours in
// tests/semantic/textures/sampler_array_loop*.cg.
#include "cgc/compiler.h"
#include "glslang_check.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace cgc {
namespace {

// Nested loops with a computed index through a helper taking one sampler, a float counter
// stepped by -1.5 and converted, a counter declared before its loop (read after it: 6), and
// an `if (...) continue;` that folds per copy.
const char* const kLoops = R"(uniform sampler2D layers[4];
float4 sample(sampler2D s, float2 uv) { return tex2D(s, uv); }
float4 main_f(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            c += sample(layers[i * 2 + j], uv);
    for (float f = 3.0; f >= 0.0; f -= 1.5)
        c += tex2D(layers[(int)f], uv);
    int k;
    for (k = 0; k < 4; k += 3)
        c += tex2D(layers[k], uv);
    for (int n = 3; n >= 0; n--) {
        if (n == 1)
            continue;
        c += tex2D(layers[n], uv) * 0.5;
    }
    c.x += k;
    return c;
}
)";

CompileResult compile(const char* profile, const std::string& version) {
    CompileOptions o;
    o.profile = profile;
    o.entry = "main_f";
    if (!version.empty()) o.profileOptions.push_back("version=" + version);
    return compileSource(kLoops, "loops.cg", o);
}

TEST(UnrollLoops, SamplerIndicesBecomeLiteralsBefore400) {
    for (const char* v : {"110", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compile("glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        // Every index into layers is a literal; the order of the copies is the loops' order.
        std::smatch m;
        std::string code = r.output;
        std::string indices;
        static const std::regex index(R"(layers\[([^\]]*)\])");
        for (auto it = std::sregex_iterator(code.begin(), code.end(), index);
             it != std::sregex_iterator(); ++it)
            indices += (*it)[1].str() + " ";
        EXPECT_EQ(indices, "4 0 1 2 3 3 1 0 0 3 3 2 0 ") << code; // declaration first
        EXPECT_NE(code.find("k = 6;"), std::string::npos) << code;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, code);
        EXPECT_TRUE(g.ok) << g.log << code;
    }
}

TEST(UnrollLoops, Glsl400KeepsTheLoops) {
    CompileResult r = compile("glslf", "400");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("layers[i * 2 + j]"), std::string::npos) << r.output;
}

TEST(UnrollLoops, SpirvNeedsNoDynamicIndexing) {
    CompileResult r = compile("spirvf", "");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(r.diagnosticText, ""); // no C3614
}

} // namespace
} // namespace cgc
