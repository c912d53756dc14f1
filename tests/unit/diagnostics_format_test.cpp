// -fdiagnostics-format=gcc|json, -nowarn=N, -P and the include list behind -MD, through the
// library API (tests/cli/run_cli_options_tests.sh covers the command line).
#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace cgc {
namespace {

// Line 2: an undefined variable with a hint; line 3: a narrowing warning (C7011).
const char* const kTwoProblems = "float4 main(float4 c : COLOR0) : COLOR {\n"
                                 "  float level = 1; float x = levl;\n"
                                 "  float3 v = c;\n"
                                 "  return c;\n"
                                 "}\n";

CompileResult compileWith(DiagnosticFormat format, const std::string& source = kTwoProblems) {
    CompileOptions o;
    o.profile = "glslf";
    o.diagnosticFormat = format;
    return compileSource(source, "dir/t.cg", o);
}

TEST(DiagnosticFormat, Names) {
    EXPECT_EQ(parseDiagnosticFormat("cgc"), DiagnosticFormat::Cgc);
    EXPECT_EQ(parseDiagnosticFormat("gcc"), DiagnosticFormat::Gcc);
    EXPECT_EQ(parseDiagnosticFormat("json"), DiagnosticFormat::Json);
    EXPECT_EQ(parseDiagnosticFormat("msvc"), std::nullopt);
}

TEST(DiagnosticFormat, CgcIsTheDefault) {
    CompileOptions o;
    o.profile = "glslf";
    auto r = compileSource(kTwoProblems, "dir/t.cg", o);
    EXPECT_EQ(r.diagnosticText, "dir/t.cg(2) : error C1008: undefined variable \"levl\"\n"
                                "      float level = 1; float x = levl;\n"
                                "                                 ^\n"
                                "dir/t.cg(2) : note: did you mean \"level\"?\n"
                                "dir/t.cg(3) : warning C7011: implicit cast from \"float4\" to "
                                "\"float3\"\n"
                                "      float3 v = c;\n"
                                "                 ^\n");
}

TEST(DiagnosticFormat, GccIsOneLinePerDiagnostic) {
    auto r = compileWith(DiagnosticFormat::Gcc);
    EXPECT_EQ(r.diagnosticText,
              "dir/t.cg:2:30: error: C1008: undefined variable \"levl\"\n"
              "dir/t.cg:2:30: note: did you mean \"level\"?\n"
              "dir/t.cg:3:14: warning: C7011: implicit cast from \"float4\" to \"float3\"\n");
}

TEST(DiagnosticFormat, GccWithoutALocation) {
    auto r = compileWith(DiagnosticFormat::Gcc, "float4 f() : COLOR { return 1; }\n");
    EXPECT_EQ(r.diagnosticText.substr(0, r.diagnosticText.find('\n')),
              "cgc: error: C1041: entry function \"main\" not found");
}

TEST(DiagnosticFormat, GccMacroExpansionIsANote) {
    auto r = compileWith(DiagnosticFormat::Gcc, "#define BAD 1 )\n"
                                                "float4 main() : COLOR { return BAD; }\n");
    EXPECT_EQ(r.diagnosticText, "dir/t.cg:2:32: error: C0000: syntax error, unexpected ')' at "
                                "token \")\"\n"
                                "dir/t.cg:1:15: note: in expansion of a macro defined here\n");
    auto j = nlohmann::json::parse(compileWith(DiagnosticFormat::Json,
                                               "#define BAD 1 )\n"
                                               "float4 main() : COLOR { return BAD; }\n")
                                       .diagnosticText);
    EXPECT_EQ(j[0]["line"], 2);
    EXPECT_EQ(j[0]["notes"][0]["line"], 1);
    EXPECT_EQ(j[0]["notes"][0]["column"], 15);
    EXPECT_EQ(j[0]["notes"][0]["message"], "in expansion of a macro defined here");
}

TEST(DiagnosticFormat, JsonGroupsNotesUnderTheirDiagnostic) {
    auto r = compileWith(DiagnosticFormat::Json);
    auto j = nlohmann::json::parse(r.diagnosticText);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["file"], "dir/t.cg");
    EXPECT_EQ(j[0]["line"], 2);
    EXPECT_EQ(j[0]["column"], 30);
    EXPECT_EQ(j[0]["severity"], "error");
    EXPECT_EQ(j[0]["code"], "C1008");
    EXPECT_EQ(j[0]["message"], "undefined variable \"levl\"");
    ASSERT_EQ(j[0]["notes"].size(), 1u);
    EXPECT_EQ(j[0]["notes"][0]["message"], "did you mean \"level\"?");
    EXPECT_EQ(j[0]["notes"][0]["line"], 2);
    EXPECT_EQ(j[0]["notes"][0]["column"], 30);
    EXPECT_EQ(j[1]["severity"], "warning");
    EXPECT_EQ(j[1]["code"], "C7011");
    EXPECT_EQ(j[1]["line"], 3);
    EXPECT_EQ(j[1]["column"], 14);
    EXPECT_TRUE(j[1]["notes"].empty());
}

TEST(DiagnosticFormat, JsonWithoutDiagnosticsIsAnEmptyArray) {
    auto r = compileWith(DiagnosticFormat::Json, "float4 main() : COLOR { return 1; }\n");
    ASSERT_TRUE(r.success);
    // The library writes nothing for nothing; the CLI prints "[]" (run_cli_options_tests.sh).
    if (!r.diagnosticText.empty()) {
        EXPECT_TRUE(nlohmann::json::parse(r.diagnosticText).empty());
    }
}

TEST(DiagnosticFormat, JsonLocationlessDiagnosticHasNulls) {
    auto r = compileWith(DiagnosticFormat::Json, "float4 f() : COLOR { return 1; }\n");
    auto j = nlohmann::json::parse(r.diagnosticText);
    ASSERT_FALSE(j.empty());
    EXPECT_TRUE(j[0]["file"].is_null());
    EXPECT_TRUE(j[0]["line"].is_null());
    EXPECT_EQ(j[0]["code"], "C1041");
    EXPECT_EQ(j[0]["notes"][0]["message"], "functions defined: f (choose one with -entry)");
}

TEST(NowarnNumbers, DropOnlyTheNamedWarnings) {
    const char* src = "float4 main(float4 c : COLOR0) : COLOR {\n"
                      "  float3 v = c;\n"
                      "  return float4(fract(v), 1);\n"
                      "}\n";
    auto codes = [&](std::vector<std::string> suppressed) {
        CompileOptions o;
        o.profile = "glslf";
        o.suppressedWarnings = std::move(suppressed);
        std::string out;
        for (const Diagnostic& d : compileSource(src, "t.cg", o).diagnostics) out += d.code + " ";
        return out;
    };
    EXPECT_EQ(codes({}), "C7011 C7501 ");
    EXPECT_EQ(codes({"7011"}), "C7501 ");
    EXPECT_EQ(codes({"C7501"}), "C7011 ");
    EXPECT_EQ(codes({"c7501", "7011"}), "");
    EXPECT_EQ(codes({"1008"}), "C7011 C7501 "); // an error number drops nothing
}

TEST(NowarnNumbers, CodeSpellings) {
    EXPECT_EQ(normalizeDiagnosticCode("7011"), "C7011");
    EXPECT_EQ(normalizeDiagnosticCode("C7011"), "C7011");
    EXPECT_EQ(normalizeDiagnosticCode("c7011"), "C7011");
    EXPECT_EQ(normalizeDiagnosticCode("104"), "C0104");
    EXPECT_EQ(normalizeDiagnosticCode("x7011"), std::nullopt);
    EXPECT_EQ(normalizeDiagnosticCode("70111"), std::nullopt);
    EXPECT_EQ(normalizeDiagnosticCode(""), std::nullopt);
}

TEST(NowarnNumbers, ADroppedWarningTakesItsNotesAlong) {
    // C0104 (a macro redefined differently) carries a note at the first definition.
    const char* src = "#define A 1\n#define A 2\nfloat4 main() : COLOR { return A; }\n";
    CompileOptions o;
    o.profile = "glslf";
    auto noisy = compileSource(src, "t.cg", o);
    ASSERT_GE(noisy.diagnostics.size(), 2u);
    EXPECT_EQ(noisy.diagnostics[1].severity, Severity::Note);
    o.suppressedWarnings = {"104"};
    auto quiet = compileSource(src, "t.cg", o);
    EXPECT_TRUE(quiet.success);
    EXPECT_TRUE(quiet.diagnostics.empty());
}

std::optional<std::string> virtualFiles(const std::string& path) {
    static const std::map<std::string, std::string> files = {
        {"lib/a.cgh", "#include \"b.cgh\"\nfloat fa() { return 1; }\n"},
        {"lib/b.cgh", "float fb() { return 2; }\n"},
    };
    auto it = files.find(path);
    if (it == files.end()) return std::nullopt;
    return it->second;
}

TEST(Preprocessed, WithoutLineMarkers) {
    CompileOptions o;
    o.preprocessOnly = true;
    o.loader = virtualFiles;
    const char* src = "#include \"lib/a.cgh\"\nfloat4 main() : COLOR { return fa(); }\n";
    auto marked = compileSource(src, "t.cg", o);
    EXPECT_NE(marked.output.find("#line"), std::string::npos);
    o.lineMarkers = false;
    auto plain = compileSource(src, "t.cg", o);
    EXPECT_EQ(plain.output, "float fb() { return 2; }\n"
                            "float fa() { return 1; }\n"
                            "float4 main() : COLOR { return fa(); }\n");
}

TEST(Preprocessed, IncludedFilesInTheOrderRead) {
    CompileOptions o;
    o.profile = "glslf";
    o.loader = virtualFiles;
    auto r = compileSource("#include \"lib/a.cgh\"\n#include \"lib/a.cgh\"\n"
                           "float4 main() : COLOR { return fa() + fb(); }\n",
                           "t.cg", o);
    EXPECT_EQ(r.includedFiles, (std::vector<std::string>{"lib/a.cgh", "lib/b.cgh"}));
}

} // namespace
} // namespace cgc
