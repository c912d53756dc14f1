// UnrollLoops end to end (ir/passes/unroll_loops.h): loops over an array of samplers compile
// for GLSL 1.10 / 3.30 / ES 1.00 / ES 3.00 (glslang accepts the output: every sampler index is
// a literal) and for SPIR-V without the dynamic-indexing warning, and stay loops at GLSL 4.00.
// The IR before/after cases are in passes/unroll_loops_test.cpp; the rendered colours in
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

// The indices into layers in the output, in order (the declaration's 4 first).
std::string layerIndices(const std::string& code) {
    std::string indices;
    static const std::regex index(R"(layers\[([^\]]*)\])");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), index);
         it != std::sregex_iterator(); ++it)
        indices += (*it)[1].str() + " ";
    return indices;
}

// A local of the loop body set from the counter (unroll_loops.h: tracked locals).
const char* const kLocal = R"(uniform sampler2D layers[4];
float4 main_f(float2 uv : TEXCOORD0) : COLOR {
    float4 c = 0;
    for (int i = 0; i < 4; i++) {
        int layer = 3 - i;          // a local of the body, set from the counter
        c += tex2D(layers[layer], uv) * 0.25;
    }
    return c;
}
)";

TEST(UnrollLoops, LocalsSetFromTheCounterFold) {
    for (const char* v : {"330", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(kLocal, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        EXPECT_EQ(layerIndices(r.output), "4 3 2 1 0 ") << r.output;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(g.ok) << g.log << r.output;
    }
    CompileResult s = compileHelpers(kLocal, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_EQ(s.diagnosticText, ""); // no C3614
}

// A local stored again (from its own value), a bool local deciding a `continue` (folds: the
// copy for 1 ends there, no run-once loop), and an inner loop's local set from the outer
// body's float local. Copy 0: k = 0, 1, then m = 3, 2; copy 1: k = 2, 3.
const char* const kLocals = R"(uniform sampler2D layers[4];
float4 main_f(float2 uv : TEXCOORD0) : COLOR {
    float4 c = 0;
    for (int i = 0; i < 2; i++) {
        int k = i * 2;
        c += tex2D(layers[k], uv);
        k = k + 1;
        c += tex2D(layers[k], uv) * 0.5;
        bool odd = i == 1;
        if (odd)
            continue;
        float f = 3.0 - i;
        for (int j = 0; j < 2; j++) {
            int m = (int)f - j;
            c += tex2D(layers[m], uv) * 0.25;
        }
    }
    return c;
}
)";

TEST(UnrollLoops, LocalsStoredAgainAndNestedFold) {
    for (const char* v : {"110", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(kLocals, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        EXPECT_EQ(layerIndices(r.output), "4 0 1 3 2 2 3 ") << r.output;
        EXPECT_EQ(r.output.find("for ("), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("while"), std::string::npos) << r.output;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(g.ok) << g.log << r.output;
    }
    CompileResult s = compileHelpers(kLocals, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_EQ(s.diagnosticText, "");
}

TEST(UnrollLoops, ALocalStoredInsideAnIfThatStaysIsReported) {
    // The `if` on a uniform stays, so `layer` is not known after it: layers[layer] (line 9)
    // stays dynamic. The loop itself is unrolled, and the report says so (line 5).
    const char* src = "uniform sampler2D layers[4];\nuniform float flip;\n"
                      "float4 main_f(float2 uv : TEXCOORD0) : COLOR {\n"
                      "    float4 c = 0;\n"
                      "    for (int i = 0; i < 4; i++) {\n"
                      "        int layer = 3 - i;\n"
                      "        if (flip > 0.5)\n"
                      "            layer = i;\n"
                      "        c += tex2D(layers[layer], uv) * 0.25;\n"
                      "    }\n"
                      "    return c;\n"
                      "}\n";
    CompileResult r = compileHelpers(src, "glslf", "330");
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.diagnosticText.find("helpers.cg(9) : error C3510: array of samplers 'layers' "
                                    "indexed by a non-constant expression"),
              std::string::npos)
        << r.diagnosticText;
    const char* why = "the loop at line 5 is unrolled, but the index is not a constant in its "
                      "copies (it depends on a value known only at run time)";
    EXPECT_NE(r.diagnosticText.find(why), std::string::npos) << r.diagnosticText;
    CompileResult s = compileHelpers(src, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_NE(s.diagnosticText.find("helpers.cg(9) : warning C3614"), std::string::npos)
        << s.diagnosticText;
    EXPECT_NE(s.diagnosticText.find(why), std::string::npos) << s.diagnosticText;
}

// Inlined helpers (InlineSamplerArrayCalls) that assign their int parameter, or copy it into
// a local, before indexing: for i = 0, 1, 2 bump reads t[i + 1], copy reads t[2 - i] then
// t[3 - i].
const char* const kHelperLocals = R"(uniform sampler2D layers[4];
float4 bump(sampler2D t[4], int i, float2 uv) { i = i + 1; return tex2D(t[i], uv); }
float4 copy(sampler2D t[4], int i, float2 uv)
{
    int k = 2 - i;
    float4 a = tex2D(t[k], uv);
    k = k + 1;
    return a + tex2D(t[k], uv);
}
float4 main_f(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = 0;
    for (int i = 0; i < 3; i++) {
        c += bump(layers, i, uv);
        c += copy(layers, i, uv) * 0.5;
    }
    return c;
}
)";

TEST(UnrollLoops, InlinedHelpersAssigningTheirIndexFold) {
    for (const char* v : {"110", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(kHelperLocals, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        // Per copy: bump's t[i + 1], then copy's two lookups.
        EXPECT_EQ(layerIndices(r.output), "4 1 2 3 2 1 2 3 0 1 ") << r.output;
        EXPECT_EQ(r.output.find("bump("), std::string::npos) << r.output; // inlined
        EXPECT_EQ(r.output.find("copy("), std::string::npos) << r.output;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(g.ok) << g.log << r.output;
    }
    CompileResult s = compileHelpers(kHelperLocals, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_EQ(s.diagnosticText, ""); // no C3614
}

// Locals declared in an `if` that stays, and in the run-once loop an inlined helper with an
// early return becomes (inline_sampler_array_calls.h): each is stored only in its own block.
// Copy 0: m = 2, k = 3; copy 1: m = 3, k = 2.
const char* const kBlockLocals = R"(uniform sampler2D layers[4];
uniform float u;
float4 early(sampler2D t[4], int i, float2 uv)
{
    int k = 3 - i;
    if (u > k)
        return 0;
    return tex2D(t[k], uv);
}
float4 main_f(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = 0;
    for (int i = 0; i < 2; i++) {
        if (u > 0.5) {
            int m = i + 2;
            c += tex2D(layers[m], uv);
        }
        c += early(layers, i, uv);
    }
    return c;
}
)";

TEST(UnrollLoops, LocalsOfInnerBlocksFold) {
    for (const char* v : {"110", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(kBlockLocals, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.diagnosticText, "");
        EXPECT_EQ(layerIndices(r.output), "4 2 3 3 2 ") << r.output;
        EXPECT_NE(r.output.find("early_result = vec4(0.0);"), std::string::npos) << r.output;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(g.ok) << g.log << r.output;
    }
    CompileResult s = compileHelpers(kBlockLocals, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_EQ(s.diagnosticText, "");
}

TEST(UnrollLoops, ALocalOfAnInnerLoopThatStaysFolds) {
    // The inner loop has no compile-time trip count and stays (once per copy of the outer
    // one); its local k is i + 1 in every one of its iterations: layers[1], then layers[2].
    const char* src = "uniform sampler2D layers[4];\nuniform int count;\n"
                      "float4 main_f(float2 uv : TEXCOORD0) : COLOR {\n"
                      "    float4 c = 0;\n"
                      "    for (int i = 0; i < 2; i++)\n"
                      "        for (int n = 0; n < count; n++) {\n"
                      "            int k = i + 1;\n"
                      "            c += tex2D(layers[k], uv);\n"
                      "        }\n"
                      "    return c;\n"
                      "}\n";
    CompileResult r = compileHelpers(src, "glslf", "330");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(r.diagnosticText, "");
    EXPECT_EQ(layerIndices(r.output), "4 1 2 ") << r.output;
    EXPECT_NE(r.output.find("n < count"), std::string::npos) << r.output; // the inner loops
    test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(g.ok) << g.log << r.output;
}

TEST(UnrollLoops, ALocalIsKnownAgainAfterAStoreThatFolds) {
    // k = u is not known (line 6 stays dynamic: C3614 there); k = i + 2 is (line 8 folds).
    const char* src = "uniform sampler2D layers[4];\nuniform int u;\n"
                      "float4 main_f(float2 uv : TEXCOORD0) : COLOR {\n"
                      "    float4 c = 0;\n"
                      "    for (int i = 0; i < 2; i++) { int k = u;\n"
                      "        c += tex2D(layers[k], uv);\n"
                      "        k = i + 2;\n"
                      "        c += tex2D(layers[k], uv); }\n"
                      "    return c;\n"
                      "}\n";
    CompileResult s = compileHelpers(src, "spirvf", "");
    ASSERT_TRUE(s.success) << s.diagnosticText;
    EXPECT_NE(s.diagnosticText.find("helpers.cg(6) : warning C3614"), std::string::npos)
        << s.diagnosticText;
    EXPECT_EQ(s.diagnosticText.find("helpers.cg(8)"), std::string::npos) << s.diagnosticText;
    CompileResult r = compileHelpers(src, "glslf", "330");
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.diagnosticText.find("helpers.cg(6) : error C3510"), std::string::npos)
        << r.diagnosticText;
    EXPECT_EQ(r.diagnosticText.find("helpers.cg(8)"), std::string::npos) << r.diagnosticText;
}

// The copy for i == 1 always discards, so the copy for 2 and the return after the loop
// cannot run and are dropped (ir/passes/rebuild.cpp); GLSL still wants a return statement in a
// function with a result (glslang: "function does not return a value"), and gets an unreached
// one. A fuzzer found both halves.
TEST(UnrollLoops, ACopyThatAlwaysDiscardsEndsTheFunction) {
    const char* source = R"(uniform sampler2D layers[3];
float4 main_f(float2 uv : TEXCOORD0) : COLOR
{
    float4 acc = 0;
    for (int i = 0; i < 3; i++) {
        acc += tex2D(layers[i], uv);
        if (i == 1)
            discard;
    }
    return acc;
}
)";
    for (const char* v : {"110", "120", "330", "100", "300es"}) {
        SCOPED_TRACE(v);
        CompileResult r = compileHelpers(source, "glslf", v);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        EXPECT_EQ(r.output.find("layers[2]"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("return acc;"), std::string::npos) << r.output;
        const size_t discard = r.output.find("discard;");
        ASSERT_NE(discard, std::string::npos) << r.output;
        EXPECT_NE(r.output.find("return unreached;", discard), std::string::npos) << r.output;
        test::GlslCheckResult g = test::compileGlsl(test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(g.ok) << g.log << r.output;
    }
    CompileResult spirv = compileHelpers(source, "spirvf", "");
    EXPECT_TRUE(spirv.success) << spirv.diagnosticText; // validated inside the compile
}

} // namespace
} // namespace cgc
