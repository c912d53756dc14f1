// Limits on types, identifiers and the call graph (src/sema/type_limits.h): every
// pathological program of issue 12 ends, on every target, with its coded diagnostic at the
// declaration and within a time bound; a program just under each limit still compiles, its
// GLSL accepted by glslang and its SPIR-V by the validator.
#include "cgc/compiler.h"
#include "glslang_check.h"
#include "sanitizer_build.h"
#include "spirv_check.h"

#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <sstream>

namespace {

using Clock = std::chrono::steady_clock;

// Before these limits the worst of these took over 10 s or gigabytes, or crashed; now each
// ends in well under a second. The bound leaves room for a loaded machine.
constexpr double kSecondsBound = cgc::test::timeBound(10.0); // sanitizer_build.h

struct Target {
    const char* profile;
    const char* option; // -po option, "" for none
};
const Target kTargets[] = {
    {"glslf", ""}, {"glslf", "version=110"}, {"glslf", "version=100"}, {"spirvf", ""}};

cgc::CompileResult compile(const std::string& src, const Target& t, double* seconds = nullptr) {
    cgc::CompileOptions o;
    o.profile = t.profile;
    if (*t.option) o.profileOptions.push_back(t.option);
    auto start = Clock::now();
    cgc::CompileResult r = cgc::compileSource(src, "t.cg", o);
    if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
}

std::string where(const Target& t) {
    return std::string(t.profile) + (*t.option ? std::string(" ") + t.option : "");
}

// Column (1-based) of `at` on 1-based `line` of `src`.
uint32_t columnOf(const std::string& src, uint32_t line, const std::string& at) {
    std::istringstream in(src);
    std::string text;
    for (uint32_t i = 0; i < line; ++i) std::getline(in, text);
    size_t c = text.find(at);
    return c == std::string::npos ? 0 : uint32_t(c + 1);
}

// The first error is `code`, at `line` and under `at` (nullptr: the line only), on every
// target, in time, and never an internal error.
void expectRefused(const std::string& src, const std::string& code, uint32_t line, const char* at) {
    for (const Target& t : kTargets) {
        double seconds = 0;
        cgc::CompileResult r = compile(src, t, &seconds);
        EXPECT_LT(seconds, kSecondsBound) << code << " on " << where(t);
        ASSERT_FALSE(r.success) << code << " on " << where(t);
        ASSERT_FALSE(r.diagnostics.empty());
        const cgc::Diagnostic& d = r.diagnostics.front();
        EXPECT_EQ(d.code, code) << where(t) << ": " << d.message;
        EXPECT_EQ(d.loc.line, line) << where(t) << ": " << d.message;
        if (at) {
            uint32_t column = columnOf(src, line, at);
            ASSERT_GT(column, 0u) << "bad case: '" << at << "' not on line " << line;
            EXPECT_EQ(d.loc.column, column) << where(t) << ": " << d.message;
        }
        EXPECT_EQ(r.diagnosticText.find("C9998"), std::string::npos) << r.diagnosticText;
        // Messages stay short however long the names or types in them are.
        EXPECT_LT(d.message.size(), 600u) << where(t);
    }
}

// Every identifier of a GLSL text is within GLSL's 1024 characters.
void expectGlslNamesFit(const std::string& glsl) {
    static const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
    for (auto it = std::sregex_iterator(glsl.begin(), glsl.end(), word);
         it != std::sregex_iterator(); ++it)
        EXPECT_LE(it->length(), 1024) << it->str().substr(0, 40) << "...";
}

// Compiles on every target in time; the GLSL passes glslang, the SPIR-V the validator.
void expectCompiles(const std::string& src, const std::string& what) {
    for (const Target& t : kTargets) {
        double seconds = 0;
        cgc::CompileResult r = compile(src, t, &seconds);
        EXPECT_LT(seconds, kSecondsBound) << what << " on " << where(t);
        ASSERT_TRUE(r.success) << what << " on " << where(t) << "\n"
                               << r.diagnosticText.substr(0, 2000);
        if (std::string(t.profile) == "spirvf") {
            EXPECT_EQ(cgc::test::validateSpirv(r.spirv), "") << what;
        } else {
            cgc::test::GlslCheckResult g =
                cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
            EXPECT_TRUE(g.ok) << what << " on " << where(t) << "\n" << g.log.substr(0, 2000);
            expectGlslNamesFit(r.output);
        }
    }
}

// struct S0 { float4 x; float3x4 m; }; struct Sk { <fields of S(k-1)> };  (Sk on line k+1)
std::string structChain(int n, const std::string& fields = "S{p} a;") {
    std::string s = "struct S0 { float4 x; float3x4 m; };\n";
    for (int i = 1; i <= n; ++i) {
        std::string f = fields;
        for (size_t at; (at = f.find("{p}")) != std::string::npos;)
            f.replace(at, 3, std::to_string(i - 1));
        s += "struct S" + std::to_string(i) + " { " + f + " };\n";
    }
    return s;
}

std::string repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

// ---------------------------------------------------------------- nesting (C1120)

TEST(TypeLimits, StructNestingIsLimited) {
    // S0 is 1 level, S63 64 levels: the limit. S64's member makes 65.
    std::string chain = structChain(64);
    expectRefused(chain + "float4 main(uniform S64 u) : COLOR { return u" + repeat(".a", 64) +
                      ".x; }\n",
                  "C1120", 65, "a;");
    // The 30,000 nested structs (SIGSEGV in the GLSL checker before), used as a
    // uniform, a local, a parameter and a static: the one diagnostic, at S64.
    std::string deep = structChain(30000);
    expectRefused(deep + "float4 main(uniform S30000 u, uniform float4 c) : COLOR { S30000 l = "
                         "u; return c; }\n",
                  "C1120", 65, "a;");
    expectRefused(deep + "float4 f(S30000 p) { return float4(1, 1, 1, 1); }\nfloat4 main(uniform "
                         "float4 c) : COLOR { S30000 l; return f(l) + c; }\n",
                  "C1120", 65, "a;");
    expectRefused(deep + "static S30000 g;\nfloat4 main(uniform float4 c) : COLOR { S30000 l = g; "
                         "return c; }\n",
                  "C1120", 65, "a;");
}

TEST(TypeLimits, StructNestingJustUnderTheLimitCompiles) {
    std::string chain = structChain(63);
    std::string path = repeat(".a", 63);
    expectCompiles(chain + "float4 main(uniform S63 u) : COLOR { return u" + path + ".x; }\n",
                   "63-level uniform");
    expectCompiles(chain + "float4 main(uniform float4 c) : COLOR { S63 l; l" + path +
                       ".x = c; return l" + path + ".x; }\n",
                   "63-level local");
    expectCompiles(chain + "float4 f(S63 p) { return p" + path +
                       ".x; }\nfloat4 main(uniform S63 u) : COLOR { return f(u); }\n",
                   "63-level parameter");
}

TEST(TypeLimits, ArraysCountTowardsNesting) {
    // Each struct adds 1 level and its member's 16 dimensions 16 more: S3 is 52 levels, S4's
    // member 68.
    std::string s = structChain(4, "S{p} a[1][1][1][1][1][1][1][1][1][1][1][1][1][1][1][1];");
    expectRefused(s + "float4 main(uniform S4 u) : COLOR { return float4(1, 1, 1, 1); }\n", "C1120",
                  5, "a[");
}

// ---------------------------------------------------------------- rank (C1121)

TEST(TypeLimits, ArrayRankIsLimited) {
    expectRefused("uniform float4 u" + repeat("[1]", 17) + ";\nfloat4 main() : COLOR { return u" +
                      repeat("[0]", 17) + "; }\n",
                  "C1121", 1, "1][1][1]");
    // The 50,000 and 30,000 dimensions (SIGSEGV / 10.7 GB in SPIR-V before).
    expectRefused("float4 main(uniform float4 c) : COLOR { float4 l" + repeat("[1]", 50000) +
                      "; return c; }\n",
                  "C1121", 1, nullptr);
    expectRefused("struct S { float4 m" + repeat("[1]", 30000) +
                      "; };\nfloat4 main(uniform S s, uniform float4 c) : COLOR { S l = s; "
                      "return c; }\n",
                  "C1121", 1, nullptr);
    // In a helper the entry does not reach, the limit is one warning (C1080) naming it.
    for (const Target& t : kTargets) {
        double seconds = 0;
        cgc::CompileResult r = compile(
            "float4 f(float4 p" + repeat("[1]", 30000) + ") { return p" + repeat("[0]", 10) +
                "; }\nfloat4 main(uniform float4 c) : COLOR { return c; }\n",
            t, &seconds);
        EXPECT_LT(seconds, kSecondsBound) << where(t);
        EXPECT_TRUE(r.success) << where(t) << r.diagnosticText;
        EXPECT_NE(r.diagnosticText.find("warning C1080"), std::string::npos) << r.diagnosticText;
        EXPECT_NE(r.diagnosticText.find("(C1121)"), std::string::npos) << r.diagnosticText;
    }
    // Typedefs count: 9 + 8 dimensions.
    expectRefused("typedef float T" + repeat("[2]", 9) + ";\nuniform T u" + repeat("[2]", 8) +
                      ";\nfloat4 main() : COLOR { return 1; }\n",
                  "C1121", 2, "2][");
}

TEST(TypeLimits, ArrayRankJustUnderTheLimitCompiles) {
    expectCompiles("uniform float4 u" + repeat("[1]", 15) +
                       "[2];\nfloat4 main() : COLOR { return u" + repeat("[0]", 15) + "[1]; }\n",
                   "16-dimension uniform");
    expectCompiles("float4 main(uniform float4 c) : COLOR { float4 l" + repeat("[1]", 15) +
                       "[3]; l" + repeat("[0]", 16) + " = c; return l" + repeat("[0]", 16) +
                       "; }\n",
                   "16-dimension local");
    expectCompiles("struct T { float4 m" + repeat("[1]", 15) +
                       "[2]; float2x3 q[2][2]; };\nfloat4 main(uniform T t) : COLOR { T l = t; "
                       "return l.m" +
                       repeat("[0]", 16) + " + l.q[1][1][0].xyxy; }\n",
                   "16-dimension struct member");
}

// ---------------------------------------------------------------- leaves (C1122)

std::string doublingStructs(int n, const std::string& a = "a", const std::string& b = "b") {
    std::string s = "struct S0 { float4 x; };\n";
    for (int k = 1; k <= n; ++k)
        s += "struct S" + std::to_string(k) + " { S" + std::to_string(k - 1) + " " + a + ", " + b +
             "; };\n";
    return s;
}

TEST(TypeLimits, DoublingStructsAreLimited) {
    // S10 has 1024 leaves; S11's second member makes 2048 (line 12). The 40
    // doublings hung the SPIR-V backend and took 5-7 GB in reflection.
    std::string s = doublingStructs(40);
    expectRefused(s + "float4 main(uniform S40 u) : COLOR { return u" + repeat(".a", 40) +
                      ".x; }\n",
                  "C1122", 12, "b;");
    expectRefused(s + "float4 main(uniform float4 c) : COLOR { S40 l; l" + repeat(".a", 40) +
                      ".x = c; return l" + repeat(".a", 40) + ".x; }\n",
                  "C1122", 12, "b;");
}

TEST(TypeLimits, UniformLeavesAreLimited) {
    // Reflection lists an array of structs element by element: 32769 x 2 leaves.
    expectRefused("struct L { float4 p, c; };\nuniform L lights[32769];\nfloat4 main() : COLOR { "
                  "return lights[7].c; }\n",
                  "C1122", 2, "lights");
    // Arrays of arrays of structs, as an entry parameter.
    expectRefused("struct L { float4 p, c; };\nfloat4 main(\n  uniform L grid[256][256]) : COLOR "
                  "{ return grid[1][2].c; }\n",
                  "C1122", 3, "grid");
    // Long member names in an array of structs: 65536 leaves, each path over 1000 characters
    // (a doubling struct with such names made GBs of strings before).
    std::string a(1000, 'a'), b(1000, 'b');
    expectRefused("struct L { float4 " + a + ", " + b +
                      "; };\nfloat4 main(\n  uniform L u[32768]) "
                      ": COLOR { return u[1]." +
                      a + "; }\n",
                  "C1122", 3, "u[");
}

TEST(TypeLimits, LeavesJustUnderTheLimitCompile) {
    std::string s = doublingStructs(10);
    expectCompiles(s + "float4 main(uniform S10 u) : COLOR { return u" + repeat(".a.b", 5) +
                       ".x; }\n",
                   "1024-leaf uniform");
    // 300 copies of a 1024-leaf local: the validator walks its type on each.
    std::string copies;
    for (int i = 0; i < 300; ++i) copies += "  l = u; r += l" + repeat(".b", 10) + ".x;\n";
    expectCompiles(s + "float4 main(uniform S10 u) : COLOR { S10 l; float4 r = 0;\n" + copies +
                       "  return r; }\n",
                   "1024-leaf local copied 300 times");
    cgc::CompileResult r =
        compile("struct L { float4 p, c; };\nuniform L lights[32768];\nfloat4 main() : COLOR { "
                "return lights[7].c; }\n",
                kTargets[0]);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    ASSERT_EQ(r.reflection.uniforms.size(), 1u);
    EXPECT_EQ(r.reflection.uniforms[0].members.size(), 65536u);
}

// ---------------------------------------------------------------- storage (C1123)

TEST(TypeLimits, StorageIsLimited) {
    // An element of 4 GiB: its array stride wrapped to 0 in SPIR-V (C9998 before).
    expectRefused("struct M { float4 x[65536]; };\nstruct G { M a[4096]; };\nuniform G u[2];\n"
                  "float4 main() : COLOR { return u[1].a[2].x[3]; }\n",
                  "C1123", 2, "a[");
    // A uniform block over 4 GiB: its offsets wrapped and the validator accepted it.
    expectRefused("struct M { float4 x[65536]; };\nuniform M u[4097];\nfloat4 main() : COLOR { "
                  "return u[4096].x[3]; }\n",
                  "C1123", 2, "u[");
    // 1 GiB of uniforms and one more.
    expectRefused("struct M { float4 x[65536]; };\nuniform M u[1024];\nuniform float4 c;\nfloat4 "
                  "main() : COLOR { return u[1023].x[65535] + c; }\n",
                  "C1123", 3, "c;");
    // A local of 64 GiB (each dimension within 65536).
    expectRefused("float4 main(uniform float4 c) : COLOR {\n  float4 l[65536][65536]; return c; "
                  "}\n",
                  "C1123", 2, "l[");
}

TEST(TypeLimits, StorageJustUnderTheLimitCompiles) {
    expectCompiles("struct M { float4 x[65536]; };\nuniform M u[1024];\nfloat4 main() : COLOR { "
                   "return u[1023].x[65535]; }\n",
                   "1 GiB uniform");
}

TEST(TypeLimits, ElementwiseCopiesBeforeGlsl120AreLimited) {
    // GLSL 1.10 and ES 1.00 cannot assign arrays: a copy is one statement per element. 4096
    // structs holding 4096 float4 are 16 M statements (a hang and a gigabyte before).
    const std::string over = "struct S { float4 a[4096]; };\nfloat4 main(uniform float4 c) : "
                             "COLOR { S arr[4096]; arr[1].a[2] = c;\n  S b[4096] = arr; return "
                             "b[1].a[2]; }\n";
    for (const Target& t : {kTargets[1], kTargets[2]}) {
        double seconds = 0;
        cgc::CompileResult r = compile(over, t, &seconds);
        EXPECT_LT(seconds, kSecondsBound);
        ASSERT_FALSE(r.success) << where(t);
        EXPECT_EQ(r.diagnostics.front().code, "C3501") << r.diagnosticText;
        EXPECT_EQ(r.diagnostics.front().loc.line, 3u) << r.diagnosticText; // at the copy
    }
    for (const Target& t : {kTargets[0], kTargets[3]}) // array assignment: one statement
        EXPECT_TRUE(compile(over, t).success) << where(t);
    // 256 x 256 = 65536 copies: the limit, still printed (and accepted by glslang).
    cgc::CompileResult r = compile("struct S { float4 a[256]; };\nfloat4 main(uniform float4 c) : "
                                   "COLOR { S arr[256]; arr[1].a[2] = c; S b[256] = arr; return "
                                   "b[1].a[2]; }\n",
                                   kTargets[1]);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    cgc::test::GlslCheckResult g = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(g.ok) << g.log.substr(0, 2000);
}

// ---------------------------------------------------------------- identifiers (C1124)

TEST(TypeLimits, LongIdentifiersAreRefused) {
    // The 1 MiB identifier (emitted as is in GLSL, C9998 in SPIR-V before).
    std::string mib(1 << 20, 'a');
    expectRefused("float4 main(uniform float4 " + mib + ") : COLOR { return " + mib + "; }\n",
                  "C1124", 1, "aaaa");
    std::string n(1025, 'u');
    expectRefused("float4 main(uniform float4 c) : COLOR {\n  float4 " + n + " = c; return " + n +
                      "; }\n",
                  "C1124", 2, "uuu");
    expectRefused("struct " + n + " { float4 m; };\nfloat4 main() : COLOR { return 1; }\n", "C1124",
                  1, nullptr);
    expectRefused("struct S { float4 " + n + "; };\nfloat4 main() : COLOR { return 1; }\n", "C1124",
                  1, "uuu");
    expectRefused("float4 " + n +
                      "(float4 x) { return x; }\nfloat4 main(uniform float4 c) : "
                      "COLOR { return " +
                      n + "(c); }\n",
                  "C1124", 1, "uuu");
}

TEST(TypeLimits, IdentifiersOf1024CharactersCompile) {
    std::string t(1024, 'T'), m(1024, 'm'), f(1024, 'f'), u(1024, 'u'), l(1024, 'l');
    expectCompiles("struct " + t + " { float4 " + m + "; };\nfloat4 " + f + "(" + t +
                       " p) { return p." + m + "; }\nfloat4 main(uniform " + t + " " + u +
                       ") : COLOR { float4 " + l + " = " + f + "(" + u + "); return " + l + "; }\n",
                   "1024-character names");
    // GLSL renames these (a 'u' before gl_, '_' runs collapsed, a suffix on a clash): the
    // result is shortened to 1024 characters, never emitted longer.
    std::string g = "gl_" + std::string(1021, 'g');
    std::string i = std::string(1022, 'i') + "__";
    expectCompiles("float4 main(uniform float4 " + g + ", uniform float4 " + i +
                       ") : COLOR {\n"
                       "  float4 " +
                       std::string(1022, 'i') + "_ = " + g + "; return " + i + " + " +
                       std::string(1022, 'i') + "_; }\n",
                   "renamed 1024-character names");
}

// ---------------------------------------------------------------- calls (C1125)

TEST(TypeLimits, CallDepthIsLimited) {
    // f1 .. f256 and main: a chain of 257 functions.
    std::string s = "float4 f1(float4 x) { return x * 0.5; }\n";
    for (int k = 2; k <= 256; ++k)
        s += "float4 f" + std::to_string(k) + "(float4 x) { return f" + std::to_string(k - 1) +
             "(x); }\n";
    expectRefused(s + "float4 main(uniform float4 c) : COLOR { return f256(c); }\n", "C1125", 1,
                  "f1");
    // 30,000 (SIGSEGV before).
    std::string deep = "float4 f0(float4 x) { return x * 0.5; }\n";
    for (int k = 1; k <= 30000; ++k)
        deep += "float4 f" + std::to_string(k) + "(float4 x) { return f" + std::to_string(k - 1) +
                "(x); }\n";
    cgc::CompileResult r = compile(
        deep + "float4 main(uniform float4 c) : COLOR { return f30000(c); }\n", kTargets[0]);
    ASSERT_FALSE(r.success);
    EXPECT_EQ(r.diagnostics.front().code, "C1125");
}

TEST(TypeLimits, CallGraphsJustUnderTheLimitCompile) {
    // 256 functions, each calling the previous one twice: every walk of the call graph is
    // per function, never per call path (2^255 paths). The 40 such functions hung
    // the GLSL backend.
    std::string s = "float4 f1(float4 x) { return x * 0.5; }\n";
    for (int k = 2; k <= 255; ++k)
        s += "float4 f" + std::to_string(k) + "(float4 x) { return f" + std::to_string(k - 1) +
             "(x) + f" + std::to_string(k - 1) + "(x * 0.25); }\n";
    expectCompiles(s + "float4 main(uniform float4 c) : COLOR { return f255(c); }\n",
                   "256-deep doubling calls");
    // Many functions beside one another (a quadratic copy of the GLSL name scope, and
    // SPIRV-Tools' naming of repeated parameter names, before).
    std::string wide;
    for (int k = 0; k < 1500; ++k)
        wide += "float4 g" + std::to_string(k) + "(float4 x) { return x * " + std::to_string(k) +
                ".0; }\n";
    wide += "float4 main(uniform float4 c) : COLOR { float4 r = c;\n";
    for (int k = 0; k < 1500; ++k) wide += "  r = g" + std::to_string(k) + "(r);\n";
    expectCompiles(wide + "  return r; }\n", "1500 functions");
}

TEST(TypeLimits, InliningSamplerArrayHelpersIsBounded) {
    // SPIR-V cannot pass an array of samplers, so every such call is inlined. Helpers that
    // each call the one before twice double the inlined code per level: 15 levels were
    // 250 MB and 2 s (16, the depth limit, twice that). Past 65536 instructions in a function
    // nothing is inlined and the call is refused (C3604).
    auto helpers = [](int n) {
        std::string s = "float4 f0(sampler2D s[2], float2 uv) { return tex2D(s[1], uv); }\n";
        for (int k = 1; k <= n; ++k)
            s += "float4 f" + std::to_string(k) + "(sampler2D s[2], float2 uv) { return f" +
                 std::to_string(k - 1) + "(s, uv) + f" + std::to_string(k - 1) +
                 "(s, uv * 0.5); }\n";
        return s + "float4 main(uniform sampler2D t[2], float2 uv : TEXCOORD0) : COLOR { return f" +
               std::to_string(n) + "(t, uv); }\n";
    };
    double seconds = 0;
    cgc::CompileResult r = compile(helpers(15), kTargets[3], &seconds);
    EXPECT_LT(seconds, kSecondsBound);
    ASSERT_FALSE(r.success);
    EXPECT_EQ(r.diagnostics.front().code, "C3604") << r.diagnosticText;
    expectCompiles(helpers(11), "11 levels of doubling sampler-array helpers");
}

TEST(TypeLimits, OptimizerInliningIsBounded) {
    // -O inlines every call; 40 helpers each calling the previous one twice never finished.
    auto helpers = [](int n) {
        std::string s = "float4 f0(float4 x) { return x * 0.5; }\n";
        for (int k = 1; k <= n; ++k)
            s += "float4 f" + std::to_string(k) + "(float4 x) { return f" + std::to_string(k - 1) +
                 "(x) + f" + std::to_string(k - 1) + "(x * 0.5); }\n";
        return s + "float4 main(uniform float4 c) : COLOR { return f" + std::to_string(n) +
               "(c); }\n";
    };
    cgc::CompileOptions o;
    o.profile = "spirvf";
    o.optimize = true;
    auto start = Clock::now();
    cgc::CompileResult r = cgc::compileSource(helpers(40), "t.cg", o);
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kSecondsBound);
    ASSERT_TRUE(r.success) << r.diagnosticText; // emitted unoptimised, with the warning
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(r.diagnostics.front().code, "C3615");
    EXPECT_EQ(cgc::test::validateSpirv(r.spirv), "");
    // 9 levels (512 calls) are optimised.
    r = cgc::compileSource(helpers(9), "t.cg", o);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_TRUE(r.diagnostics.empty()) << r.diagnosticText;
    EXPECT_EQ(cgc::test::validateSpirv(r.spirv), "");
}

// ---------------------------------------------------------------- self-containing (C1126)

TEST(TypeLimits, StructContainingItselfIsRefused) {
    // Crashed every backend before (an infinite type).
    expectRefused("struct S { float4 x;\n  S a; };\nfloat4 main(uniform float4 c) : COLOR { S l; "
                  "return c; }\n",
                  "C1126", 2, "a;");
    expectRefused("struct S { float4 x; S a[2]; };\nfloat4 main(uniform S u) : COLOR { return "
                  "u.x; }\n",
                  "C1126", 1, "a[2]");
    expectRefused("struct A { float4 x; struct B { float4 y; A a; } b; };\nfloat4 main() : COLOR "
                  "{ return 1; }\n",
                  "C1126", 1, "a; }");
}

// ---------------------------------------------------------------- constant array sizes

TEST(TypeLimits, ConstantArraySizesAreEvaluatedOnce) {
    // Each constant doubles the work of evaluating the next when it is re-evaluated per use:
    // 40 of them hung before.
    std::string s = "const int c0 = 1;\n";
    for (int k = 1; k <= 40; ++k)
        s += "const int c" + std::to_string(k) + " = c" + std::to_string(k - 1) + " + c" +
             std::to_string(k - 1) + " - c" + std::to_string(k - 1) + ";\n";
    expectCompiles(s + "float4 main(uniform float4 c) : COLOR { float4 a[c40 + 1]; a[1] = c; "
                       "return a[1]; }\n",
                   "40 doubling constants");
    // A long chain of constants is not one deep recursion.
    std::string chain = "const int d0 = 2;\n";
    for (int k = 1; k <= 20000; ++k)
        chain += "const int d" + std::to_string(k) + " = d" + std::to_string(k - 1) + ";\n";
    expectCompiles(chain + "float4 main(uniform float4 c) : COLOR { float4 a[d20000]; a[1] = c; "
                           "return a[1]; }\n",
                   "20000 chained constants");
    // A block's constant named like an outer one reads the outer one in its initializer
    // (this recursed forever before): a has 3 elements, so a[2] is in range.
    expectCompiles("const int a = 2;\nfloat4 main(uniform float4 c) : COLOR { const int a = a + "
                   "1; float4 v[a]; v[2] = c; return v[2]; }\n",
                   "shadowing constant");
}

// ---------------------------------------------------------------- array length (C1060)

TEST(TypeLimits, ArrayLengthMessageStatesTheLimit) {
    expectRefused("uniform float4 u[65537];\nfloat4 main() : COLOR { return u[3]; }\n", "C1060", 1,
                  "65537");
    cgc::CompileResult r =
        compile("uniform float4 u[65537];\nfloat4 main() : COLOR { return u[3]; }\n", kTargets[0]);
    EXPECT_NE(r.diagnostics.front().message.find("65536"), std::string::npos)
        << r.diagnostics.front().message;
    expectCompiles("uniform float4 u[65536];\nfloat4 main() : COLOR { return u[65535]; }\n",
                   "65536 elements");
}

} // namespace
