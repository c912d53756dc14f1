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

// The array passed whole to helpers (ir/passes/inline_sampler_array_calls.h): `pick` indexes
// its parameter with the caller's counter, `early` returns before its lookup for i == 1 and
// counts through an inout parameter; both are inlined, the loop unrolled.
const char* const kHelpers = R"(uniform sampler2D layers[4];
float4 pick(sampler2D t[4], int i, float2 uv) { return tex2D(t[i], uv); }
float4 early(sampler2D t[4], int i, float2 uv, inout float n)
{
    if (i == 1)
        return 0;
    n += 1;
    return tex2D(t[3 - i], uv);
}
float4 main_f(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = 0;
    float n = 0;
    for (int i = 0; i < 4; i++)
        c += pick(layers, i, uv) * 0.25 + early(layers, i, uv, n);
    return c * n;
}
)";

CompileResult compileHelpers(const char* source, const char* profile, const std::string& version) {
    CompileOptions o;
    o.profile = profile;
    o.entry = "main_f";
    if (!version.empty()) o.profileOptions.push_back("version=" + version);
    return compileSource(source, "helpers.cg", o);
}

TEST(UnrollLoops, HelpersTakingTheArrayAreInlinedBefore400) {
    for (const char* v : {"110", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(kHelpers, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        std::string code = r.output;
        std::string indices;
        static const std::regex index(R"(layers\[([^\]]*)\])");
        for (auto it = std::sregex_iterator(code.begin(), code.end(), index);
             it != std::sregex_iterator(); ++it)
            indices += (*it)[1].str() + " ";
        // Per copy early's t[3 - i] (its inlined body is a statement of its own), then pick's
        // t[i] (a single-use value, printed inside the `c +=` after it); in the copy for
        // i = 1 early's `if` folds to its return, so its lookup is gone.
        EXPECT_EQ(indices, "4 3 0 1 1 2 0 3 ") << code;           // declaration first
        EXPECT_EQ(code.find("pick("), std::string::npos) << code; // inlined and removed
        EXPECT_EQ(code.find("early("), std::string::npos) << code;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, code);
        EXPECT_TRUE(g.ok) << g.log << code;
    }
    // GLSL 4.00 indexes dynamically: the helpers stay.
    CompileResult r = compileHelpers(kHelpers, "glslf", "400");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("pick(layers, i, uv)"), std::string::npos) << r.output;
}

TEST(UnrollLoops, SpirvInlinesHelpersTakingTheArray) {
    CompileResult r = compileHelpers(kHelpers, "spirvf", "");
    ASSERT_TRUE(r.success) << r.diagnosticText; // no C3604 (an array of samplers passed)
    EXPECT_EQ(r.diagnosticText, "");            // no C3614
}

TEST(UnrollLoops, AnIndexStillDynamicAfterInliningNamesTheCallersLoop) {
    // The bound is a uniform: inlining brings t[i] into main_f's loop (line 7), which cannot
    // be unrolled; the run-once loop of the inlined body is not the one named.
    const char* src = "uniform sampler2D layers[4];\nuniform int count;\n"
                      "float4 pick(sampler2D t[4], int i, float2 uv) {\n"
                      "  if (i > 2) return 0;\n  return tex2D(t[i], uv); }\n"
                      "float4 main_f(float2 uv : TEXCOORD0) : COLOR { float4 c = 0;\n"
                      "  for (int i = 0; i < count; i++) c += pick(layers, i, uv);\n"
                      "  return c; }\n";
    CompileResult r = compileHelpers(src, "glslf", "330");
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.diagnosticText.find("C3510"), std::string::npos) << r.diagnosticText;
    EXPECT_NE(r.diagnosticText.find("the enclosing loop (line 7) is not unrolled: its condition "
                                    "does not compare a local counter with a constant"),
              std::string::npos)
        << r.diagnosticText;
    CompileResult s = compileHelpers(src, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText; // valid, with the feature warning
    EXPECT_NE(s.diagnosticText.find("C3614"), std::string::npos) << s.diagnosticText;
}

} // namespace
} // namespace cgc
