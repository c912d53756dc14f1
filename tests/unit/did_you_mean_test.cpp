// "Did you mean" notes, candidate overloads, the missing-entry list and the `;` location:
// each checked at its line and column with the exact note text, as cgc prints it.
#include "cgc/compiler.h"
#include "ir/builtins.h"
#include "sanitizer_build.h"
#include "sema/did_you_mean.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

namespace cgc {
namespace {

CompileResult compileFragment(const std::string& source, const std::string& entry = "main") {
    CompileOptions o;
    o.profile = "glslf";
    o.entry = entry;
    return compileSource(source, "t.cg", o);
}

// The diagnostics as "severity code line:column message" lines, notes included.
std::vector<std::string> lines(const CompileResult& r) {
    std::vector<std::string> out;
    for (const Diagnostic& d : r.diagnostics) {
        const char* s = d.severity == Severity::Note      ? "note"
                        : d.severity == Severity::Warning ? "warning"
                                                          : "error";
        std::string code = d.code.empty() ? "" : " " + d.code;
        out.push_back(std::string(s) + code + " " + std::to_string(d.loc.line) + ":" +
                      std::to_string(d.loc.column) + " " + d.message);
    }
    return out;
}

TEST(DidYouMean, EditDistanceCountsSwapsAndCase) {
    EXPECT_EQ(editDistance("brightnes", "brightness", 3), 1u);
    EXPECT_EQ(editDistance("satruate", "saturate", 3), 1u); // one swap
    EXPECT_EQ(editDistance("tex2d", "tex2D", 3), 1u);
    EXPECT_EQ(editDistance("abc", "abc", 3), 0u);
    EXPECT_EQ(editDistance("a", "abcdefgh", 3), 4u); // over the limit: limit + 1
}

TEST(DidYouMean, ClosestNameIsStrict) {
    std::vector<std::string> names = {"color", "normal", "position"};
    EXPECT_EQ(closestName("colr", names), "color");
    EXPECT_EQ(closestName("nromal", names), "normal");
    EXPECT_EQ(closestName("zzz", names), ""); // nothing close
    // Far candidates before the close one (l12_envmap.cg, the book's own misspelling).
    EXPECT_EQ(closestName("modelToWorld_IT", {"position", "normal", "modelToWorld"}),
              "modelToWorld");
    EXPECT_EQ(closestName("color", names), "");                 // the name itself is no hint
    EXPECT_EQ(closestName("x", {"y", "xy"}), "");               // one letter from anything: no hint
    EXPECT_EQ(closestName("abcd", {"abce", "abcf"}), "");       // a tie: no guess
    EXPECT_EQ(closestName("abcd", {"abce", "abce"}), "abce");   // one name twice is no tie
    EXPECT_EQ(closestName("abcd", {"abcdef", "abce"}), "abce"); // the closer wins
}

TEST(DidYouMean, WorkIsBounded) {
    std::vector<std::string> names = {"position", "color"};
    size_t budget = 1000;
    EXPECT_EQ(closestName("colr", names, &budget), "color");
    EXPECT_EQ(budget, 1000u - 4 * 8 - 4 * 5);
    budget = 40; // enough for "position" (32), not for "color" after it
    EXPECT_EQ(closestName("colr", names, &budget), "");
    EXPECT_EQ(budget, 0u);
    EXPECT_EQ(closestName("colr", names, &budget), ""); // spent: no more hints
}

TEST(DidYouMean, ManyLongNamesAndMisspellingsStayFast) {
    // 3000 uniforms of 900 characters and 100 uses of near misses: without the work bound,
    // 300,000 comparisons of 810,000 cells each.
    std::string src, body;
    for (int i = 0; i < 3000; ++i)
        src += "uniform float v" + std::to_string(10000 + i) + std::string(900, 'x') + ";\n";
    for (int i = 0; i < 100; ++i)
        body += "s += v" + std::to_string(10000 + i) + std::string(899, 'x') + "y;\n";
    src += "float4 main() : COLOR { float s = 0;\n" + body + "return s; }\n";
    auto start = std::chrono::steady_clock::now();
    auto r = compileFragment(src);
    std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    EXPECT_FALSE(r.success);
    EXPECT_LT(took.count(), cgc::test::timeBound(10.0)); // sanitizer_build.h
}

TEST(DidYouMean, GlslTableNamesOnlyRealCgFunctions) {
    // Every "Cg spells it X" target exists in the library table, and no GLSL name in the
    // table is itself a Cg function (then no hint would be needed).
    for (const char* glsl : {"texture1D", "texture2D", "texture3D", "textureCube", "texture2DRect",
                             "texture2DProj", "texture2DLod", "textureCubeLod", "shadow2D",
                             "inversesqrt", "dFdx", "dFdy", "floatBitsToInt"}) {
        std::string note = glslFunctionNote(glsl);
        ASSERT_FALSE(note.empty()) << glsl;
        EXPECT_EQ(ir::findBuiltin(glsl), nullptr) << glsl;
        size_t open = note.find("Cg spells it \"");
        ASSERT_NE(open, std::string::npos) << note;
        std::string target = note.substr(open + 14, note.find('"', open + 14) - open - 14);
        EXPECT_NE(ir::findBuiltin(target), nullptr) << glsl << " -> " << target;
    }
    // Accepted with a warning already (C7501-C7503): no note of ours.
    EXPECT_EQ(glslFunctionNote("fract"), "");
    EXPECT_EQ(glslFunctionNote("mix"), "");
    EXPECT_EQ(glslFunctionNote("mod"), "");
}

TEST(DidYouMean, UndefinedVariable) {
    auto r = compileFragment("float4 main(float4 c : COLOR0) : COLOR {\n"
                             "  float brightness = 2;\n"
                             "  return c * brightnes;\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1008 3:14 undefined variable \"brightnes\"",
                            "note 3:14 did you mean \"brightness\"?",
                        }));
    // cgc's format: the note does not repeat the source line.
    EXPECT_NE(r.diagnosticText.find("        ^\nt.cg(3) : note: did you mean \"brightness\"?\n"),
              std::string::npos)
        << r.diagnosticText;
}

TEST(DidYouMean, UndefinedVariableSeesOnlyWhatIsInScope) {
    auto r = compileFragment("float helper() { float brightness = 2; return brightness; }\n"
                             "float4 main(float4 c : COLOR0) : COLOR { return c * brightnes; }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1008 2:53 undefined variable \"brightnes\"",
                        }));
}

TEST(DidYouMean, MisspelledLibraryAndUserFunctions) {
    auto r = compileFragment("float shade(float x) { return x; }\n"
                             "float4 main(float4 c : COLOR0) : COLOR {\n"
                             "  return satruate(c) * shdae(c.x);\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1012 3:10 undefined function \"satruate\"",
                            "note 3:10 did you mean \"saturate\"?",
                            "error C1012 3:24 undefined function \"shdae\"",
                            "note 3:24 did you mean \"shade\"?",
                        }));
}

TEST(DidYouMean, GlslSpellingsOfCgFunctions) {
    auto r = compileFragment("float4 main(float2 uv : TEXCOORD0, uniform sampler2D t) : COLOR {\n"
                             "  float4 c = texture2D(t, uv);\n"
                             "  return c * inversesqrt(c.x) + dFdx(c);\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1012 2:14 undefined function \"texture2D\"",
                            "note 2:14 \"texture2D\" is GLSL; Cg spells it \"tex2D\"",
                            "error C1012 3:14 undefined function \"inversesqrt\"",
                            "note 3:14 \"inversesqrt\" is GLSL; Cg spells it \"rsqrt\"",
                            "error C1012 3:33 undefined function \"dFdx\"",
                            "note 3:33 \"dFdx\" is GLSL; Cg spells it \"ddx\"",
                        }));
}

TEST(DidYouMean, StructMemberAndType) {
    auto r = compileFragment("struct V { float4 color; float2 uv; };\n"
                             "float4 main(float4 c : COLOR0) : COLOR {\n"
                             "  V v; v.colr = c;\n"
                             "  flaot4 q = c;\n"
                             "  return c;\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1018 3:10 \"colr\" is not a member of struct \"V\"",
                            "note 3:10 did you mean \"color\"?",
                            "error C0501 4:3 type name expected at token \"flaot4\"",
                            "note 4:3 did you mean \"float4\"?",
                        }));
}

TEST(DidYouMean, GlslSamplerTypes) {
    auto r = compileFragment("float4 main(float3 d : TEXCOORD0, uniform samplerCube env,\n"
                             "            uniform sampler2DShadow sh) : COLOR {\n"
                             "  return texCUBE(env, d);\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C0501 1:43 type name expected at token \"samplerCube\"",
                            "note 1:43 did you mean \"samplerCUBE\"?",
                            "error C0501 2:21 type name expected at token \"sampler2DShadow\"",
                            "note 2:21 \"sampler2DShadow\" is GLSL; Cg uses \"sampler2D\" (tex2D "
                            "with a float3 coordinate compares)",
                        }));
    EXPECT_EQ(glslTypeNote("sampler2DRect"), "\"sampler2DRect\" is GLSL; Cg spells it "
                                             "\"samplerRECT\"");
    EXPECT_EQ(glslTypeNote("vec4"), ""); // accepted with C7504
}

TEST(DidYouMean, MemberFunction) {
    auto r = compileFragment("struct Light { float3 dir; float3 toLight() { return -dir; } };\n"
                             "float4 main(float4 c : COLOR0, uniform Light l) : COLOR {\n"
                             "  return float4(l.tolight(), 1);\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1018 3:19 \"tolight\" is not a member function of \"Light\"",
                            "note 3:19 did you mean \"toLight\"?",
                        }));
}

TEST(CandidateNotes, AmbiguousUserCallListsTheTiedOverloads) {
    auto r = compileFragment("float pick(float3 a) { return a.x; }\n"
                             "float pick(float2 a) { return a.y; }\n"
                             "float pick(float a, float b) { return b; }\n"
                             "float4 main(float4 c : COLOR0) : COLOR { return pick(c); }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1013 4:49 call to overloaded function \"pick\" is ambiguous",
                            "note 1:7 candidate: float pick(float3 a)",
                            "note 2:7 candidate: float pick(float2 a)",
                        }));
}

TEST(CandidateNotes, WrongArgumentCountListsEveryOverload) {
    auto r = compileFragment("float pick(float3 a) { return a.x; }\n"
                             "float pick(out float2 a, float b = 1) { a = 0; return b; }\n"
                             "float4 main(float4 c : COLOR0) : COLOR { return pick(1, 2, 3); }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1016 3:49 no overload of \"pick\" takes 3 arguments",
                            "note 1:7 candidate: float pick(float3 a)",
                            "note 2:7 candidate: float pick(out float2 a, float b = ...)",
                        }));
}

TEST(CandidateNotes, LibraryCallListsItsOverloads) {
    auto r = compileFragment("float4 main(float4 c : COLOR0) : COLOR { return reflect(c); }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1013 1:49 no overload of library function \"reflect\" "
                            "matches (float4)",
                            "note 1:49 candidate: floatN reflect(floatN, floatN)",
                        }));
}

TEST(CandidateNotes, LongOverloadListsAreCapped) {
    auto r = compileFragment("float4 main(float4 c : COLOR0, uniform sampler2D s) : COLOR {\n"
                             "  return tex2D(c);\n}\n");
    ASSERT_FALSE(r.success);
    std::vector<std::string> got = lines(r);
    ASSERT_GE(got.size(), 3u);
    EXPECT_EQ(got[1], "note 2:10 candidate: float4 tex2D(sampler2D, float2)");
    EXPECT_LE(got.size(), 12u); // the error, at most 10 candidates and "... and N more"
}

TEST(MissingEntry, ListsTheDefinedFunctionsAndTheClosest) {
    auto r = compileFragment("float helper(float x) { return x; }\n"
                             "float4 main_f(float4 c : COLOR0) : COLOR { return c; }\n",
                             "mainf");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r), (std::vector<std::string>{
                            "error C1041 0:0 entry function \"mainf\" not found",
                            "note 0:0 functions defined: helper, main_f (choose one with -entry)",
                            "note 0:0 did you mean \"main_f\"?",
                        }));
}

TEST(MissingEntry, CapsTheListAtTen) {
    std::string src;
    for (int i = 0; i < 12; ++i) src += "float f" + std::to_string(i) + "() { return 0; }\n";
    auto r = compileFragment(src, "nothing_like_these");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r).at(1), "note 0:0 functions defined: f0, f1, f2, f3, f4, f5, f6, f7, f8, "
                              "f9 and 2 more (choose one with -entry)");
}

TEST(MissingSemicolon, ReportedAtTheEndOfThePreviousLine) {
    auto r = compileFragment("float4 main(float4 c : COLOR0) : COLOR {\n"
                             "  float x = 1\n"
                             "  return c * x;\n"
                             "}\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r).at(0), "error C0000 2:14 syntax error, expected ';' at the end of the "
                              "line (before \"return\")");
}

TEST(MissingSemicolon, OnTheSameLineStaysAtTheToken) {
    auto r = compileFragment("float4 main(float4 c : COLOR0) : COLOR { float x = 1 return c; }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r).at(0),
              "error C0000 1:54 syntax error, unexpected 'return' at token \"return\"");
}

TEST(MissingSemicolon, AfterAStructDefinition) {
    auto r = compileFragment("struct S { float x; }\n"
                             "float4 main(float4 c : COLOR0) : COLOR { return c; }\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r).at(0), "error C0000 1:22 syntax error, expected ';' at the end of the "
                              "line (before \"float4\")");
    // A declarator on the next line is C: `struct S { ... }\n s;` declares s.
    auto ok = compileFragment("struct S { float x; }\n s;\n"
                              "float4 main(float4 c : COLOR0) : COLOR { return c * s.x; }\n");
    EXPECT_TRUE(ok.success) << ok.diagnosticText;
}

TEST(MissingSemicolon, AtTheEndOfTheFile) {
    auto r = compileFragment("float4 main(float4 c : COLOR0) : COLOR { return c; }\n"
                             "float g = 2\n");
    ASSERT_FALSE(r.success);
    EXPECT_EQ(lines(r).at(0), "error C0000 2:12 syntax error, expected ';' at the end of the "
                              "line (before the end of the file)");
}

} // namespace
} // namespace cgc
