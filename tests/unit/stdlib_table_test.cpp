// Derived from src/ir/builtins.def: every overload of every library function is
// called from a generated Cg program, compiled for each GLSL target, and the output
// is validated with glslang. A target may refuse a function only with a profile
// diagnostic (C3004 or our C35xx codes), never with a crash, an internal error or
// invalid GLSL.
#include "builtin_overloads.h"
#include "glslang_check.h"

#include "cgc/compiler.h"
#include "ir/builtins.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using cgc::ir::TypePattern;

// Turns a value of Cg type `t` into a float4 expression, so every result is used.
std::string toFloat4(const std::string& t, const std::string& v) {
    if (t == "void") return "float4(0, 0, 0, 1)";
    bool isBool = t.rfind("bool", 0) == 0;
    std::string f = isBool ? "float" + t.substr(4) + "(" + v + ")" : v;
    std::string shape = t.substr(isBool || t.rfind("uint", 0) == 0 || t.rfind("half", 0) == 0 ? 4
                                 : t.rfind("int", 0) == 0                                     ? 3
                                                                                              : 5);
    if (shape.empty()) return "float4(" + f + ")";
    if (shape.find('x') != std::string::npos) return "float4(" + f + "[0][0])";
    int n = shape[0] - '0';
    static const char* pad[] = {"", ", 0, 0, 0", ", 0, 0", ", 0", ""};
    return "float4(" + f + pad[n] + ")";
}

struct Generated {
    std::string name;
    std::string source;
    bool fragmentOnly;
};

// The same call in a vertex program: the fragment program's parameters after its first, and
// its body with the result fed to a varying instead of returned.
std::string asVertexProgram(const Generated& g) {
    const std::string& f = g.source;
    std::string src =
        "void main(float4 p : POSITION, out float4 o : POSITION, out float4 c : COLOR" +
        f.substr(f.find(','), f.find(") : COLOR") - f.find(',')) + ") {\n    o = p;\n" +
        f.substr(f.find("{\n") + 2);
    src.replace(src.rfind("return "), 7, "c = ");
    return src;
}

std::vector<Generated> generatePrograms() {
    std::vector<Generated> out;
    cgc::test::forEachBuiltinOverload([&](cgc::ir::BuiltinFn, const cgc::ir::BuiltinInfo& info,
                                          size_t oi) {
        const auto& sig = info.overloads[oi];
        // Two size bindings per overload: small and large; texture lookups returning a
        // texel also with an isampler (variant 2) and a usampler (variant 3).
        for (int variant = 0; variant < (sig.result.texel ? 4 : 2); ++variant) {
            std::map<char, int> sizes =
                variant != 1 ? std::map<char, int>{{'N', 1}, {'R', 2}, {'C', 3}, {'K', 4}}
                             : std::map<char, int>{{'N', 3}, {'R', 4}, {'C', 4}, {'K', 2}};
            std::string texel = variant == 2 ? "i" : variant == 3 ? "u" : "";
            std::string params, args, outs;
            for (size_t i = 0; i < sig.params.size(); ++i) {
                std::string t = cgc::test::spellPattern(sig.params[i], sizes, texel);
                std::string a = "a" + std::to_string(i);
                if (sig.params[i].texelOffset) {
                    // A constant: a smeared scalar, then a vector of the offset's size.
                    const char* lit = variant != 1  ? "-1"
                                      : t == "int2" ? "int2(1, -2)"
                                      : t == "int3" ? "int3(1, -2, 3)"
                                                    : "7";
                    args += std::string(i ? ", " : "") + lit;
                    continue;
                }
                if (sig.params[i].isOut)
                    outs += "    " + t + " " + a + ";\n";
                else
                    params += ", uniform " + t + " " + a;
                args += (i ? ", " : "") + a;
            }
            std::string rt = cgc::test::spellPattern(sig.result, sizes, texel);
            std::string body = outs;
            if (rt == "void")
                body +=
                    "    " + std::string(info.name) + "(" + args + ");\n    return float4(1);\n";
            else
                body += "    " + rt + " r = " + info.name + "(" + args + ");\n    return " +
                        toFloat4(rt, "r") + ";\n";
            std::string src =
                "float4 main(float4 c : COLOR" + params + ") : COLOR {\n" + body + "}\n";
            out.push_back(
                {std::string(info.name) + "#" + std::to_string(oi) + "/" + std::to_string(variant),
                 src, info.stages == cgc::ir::BuiltinStages::Fragment});
        }
    });
    return out;
}

bool isProfileLimit(const std::vector<cgc::Diagnostic>& ds) {
    bool any = false;
    for (const auto& d : ds) {
        if (d.severity < cgc::Severity::Error) continue;
        any = true;
        if (d.code != "C3004" && d.code.rfind("C35", 0) != 0) return false;
    }
    return any;
}

// The same programs for spirvv / spirvf: cgc validates its SPIR-V before returning it, so a
// success is a valid module; a refusal must be a SPIR-V profile diagnostic (C36xx).
TEST(StdlibTable, EveryOverloadCompilesToSpirvOrIsRefusedByTheProfile) {
    int compiled = 0, refused = 0;
    for (const Generated& g : generatePrograms()) {
        for (const char* profile : {"spirvf", "spirvv"}) {
            std::string src = g.source;
            bool vertex = std::string(profile) == "spirvv";
            if (vertex) {
                if (g.fragmentOnly) continue;
                src = asVertexProgram(g);
            }
            SCOPED_TRACE(g.name + " " + profile + "\n" + src);
            cgc::CompileOptions o;
            o.profile = profile;
            cgc::CompileResult r = cgc::compileSource(src, "stdlib.cg", o);
            if (!r.success) {
                bool limit = false;
                for (const auto& d : r.diagnostics) {
                    if (d.severity < cgc::Severity::Error) continue;
                    limit = d.code.rfind("C36", 0) == 0;
                    if (!limit) break;
                }
                EXPECT_TRUE(limit) << r.diagnosticText;
                ++refused;
                continue;
            }
            ++compiled;
        }
    }
    std::printf("stdlib table (SPIR-V): %d modules compiled and validated, %d refused\n", compiled,
                refused);
    EXPECT_GT(compiled, refused);
}

// Where the bit, bit-cast, pack and inverse functions are refused, explicitly: every overload
// compiles (and validates) from the listed GLSL version on and is refused with C3004 below it;
// SPIR-V takes them all. (Lower versions would need helpers without integer bit operations.)
TEST(StdlibTable, BitPackAndInverseFunctionsAreRefusedExactlyBelowTheirVersions) {
    struct Rule {
        const char* fn;
        int desktop; // lowest desktop GLSL version that compiles it
        int es;      // lowest GLSL ES version
    };
    const Rule rules[] = {
        {"bitCount", 130, 300},
        {"bitfieldExtract", 130, 300},
        {"bitfieldInsert", 130, 300},
        {"bitfieldReverse", 130, 300},
        {"findLSB", 130, 300},
        {"findMSB", 130, 300},
        {"floatToIntBits", 330, 300},
        {"floatToRawIntBits", 330, 300},
        {"intBitsToFloat", 330, 300},
        {"inverse", 110, 100},
        // pack_*: emulated below their native versions (glsl_pack_emulation.h, C7208).
        {"pack_2half", 110, 100},
        {"unpack_2half", 110, 100},
        {"pack_2ushort", 110, 100},
        {"unpack_2ushort", 110, 100},
        {"pack_4byte", 110, 100},
        {"unpack_4byte", 110, 100},
        {"pack_4ubyte", 110, 100},
        {"unpack_4ubyte", 110, 100},
    };
    const std::vector<std::pair<int, bool>> versions = {
        {110, false}, {120, false}, {130, false}, {150, false}, {330, false},
        {400, false}, {420, false}, {450, false}, {100, true},  {300, true}};
    const std::vector<Generated> programs = generatePrograms();
    for (const Rule& rule : rules) {
        int overloads = 0;
        for (const Generated& g : programs) {
            if (g.name.rfind(std::string(rule.fn) + "#", 0) != 0) continue;
            ++overloads;
            for (auto [version, es] : versions) {
                std::string v = "version=" + std::to_string(version) + (es ? "es" : "");
                SCOPED_TRACE(g.name + " glslf " + v + "\n" + g.source);
                cgc::CompileOptions o;
                o.profile = "glslf";
                o.profileOptions = {v};
                cgc::CompileResult r = cgc::compileSource(g.source, "stdlib.cg", o);
                bool expected = version >= (es ? rule.es : rule.desktop);
                if (!expected) {
                    EXPECT_FALSE(r.success);
                    bool c3004 = false;
                    for (const auto& d : r.diagnostics)
                        c3004 = c3004 ||
                                (d.code == "C3004" && d.message.find(rule.fn) != std::string::npos);
                    EXPECT_TRUE(c3004) << r.diagnosticText;
                    continue;
                }
                ASSERT_TRUE(r.success) << r.diagnosticText;
                auto check = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
                EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
            }
            cgc::CompileOptions o;
            o.profile = "spirvf";
            cgc::CompileResult r = cgc::compileSource(g.source, "stdlib.cg", o);
            EXPECT_TRUE(r.success) << g.name << "\n" << r.diagnosticText;
        }
        EXPECT_GT(overloads, 0) << rule.fn;
    }
}

TEST(StdlibTable, EveryOverloadCompilesOrIsRefusedByTheProfile) {
    const char* versions[] = {"version=110", "version=120", "version=330",
                              "version=450", "version=100", "version=300es"};
    int validated = 0, refused = 0;
    for (const Generated& g : generatePrograms()) {
        for (const char* v : versions) {
            for (const char* profile : {"glslf", "glslv"}) {
                std::string src = g.source;
                bool vertex = std::string(profile) == "glslv";
                if (vertex) {
                    if (g.fragmentOnly) continue;
                    src = asVertexProgram(g);
                }
                SCOPED_TRACE(g.name + " " + profile + " " + v + "\n" + src);
                cgc::CompileOptions o;
                o.profile = profile;
                o.profileOptions = {v};
                cgc::CompileResult r = cgc::compileSource(src, "stdlib.cg", o);
                if (!r.success) {
                    EXPECT_TRUE(isProfileLimit(r.diagnostics)) << r.diagnosticText;
                    ++refused;
                    continue;
                }
                auto check = cgc::test::compileGlsl(vertex ? cgc::test::GlslStage::Vertex
                                                           : cgc::test::GlslStage::Fragment,
                                                    r.output);
                EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
                ++validated;
            }
        }
    }
    std::printf("stdlib table: %d outputs validated, %d refused by a profile limit\n", validated,
                refused);
    EXPECT_GT(validated, refused);
}

} // namespace

namespace {

// The prefixed texture functions (h4tex2D & co) are aliases of the texture functions.
TEST(StdlibTable, PrefixedTextureFunctionsAreAliases) {
    using cgc::ir::findBuiltinAlias;
    auto h4 = findBuiltinAlias("h4tex2D");
    ASSERT_NE(h4.base, nullptr);
    EXPECT_STREQ(h4.base->name, "tex2D");
    EXPECT_EQ(h4.kind, 'h');
    EXPECT_EQ(h4.lanes, 4);
    auto f2 = findBuiltinAlias("f2texRECT");
    ASSERT_NE(f2.base, nullptr);
    EXPECT_STREQ(f2.base->name, "texRECT");
    EXPECT_EQ(f2.lanes, 2);
    EXPECT_EQ(findBuiltinAlias("x1texCUBEproj").kind, 'x');
    EXPECT_NE(findBuiltinAlias("h4tex2Dfetch").base, nullptr);
    // Not texture lookups returning float4, or not a prefix.
    for (const char* n : {"h4tex2Dsize", "h4abs", "h5tex2D", "h0tex2D", "d4tex2D", "h4", "tex2D",
                          "h4tex2Dfoo", "f4texRECTbilerp"})
        EXPECT_EQ(findBuiltinAlias(n).base, nullptr) << n;
}

TEST(StdlibTable, PrefixedTextureFunctionsCompileAndReportBadArguments) {
    const std::string good = "float4 main(float2 uv : TEXCOORD0, uniform sampler2D s) : COLOR {\n"
                             "    half4 h = h4tex2D(s, uv);\n"
                             "    fixed2 x = x2tex2D(s, uv);\n"
                             "    float f = f1tex2Dproj(s, float3(uv, 1));\n"
                             "    return h + float4(x, f, 0);\n"
                             "}\n";
    for (const char* profile : {"glslf", "spirvf"}) {
        cgc::CompileOptions o;
        o.profile = profile;
        cgc::CompileResult r = cgc::compileSource(good, "alias.cg", o);
        ASSERT_TRUE(r.success) << profile << "\n" << r.diagnosticText;
        if (std::string(profile) == "glslf") {
            EXPECT_NE(r.output.find("texture(s, uv).xy"), std::string::npos) << r.output;
            auto check = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
            EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
        }
    }
    // Wrong arguments (five scalars would smear into tex2D(s, float2, dx, dy, int2 offset); a
    // float offset matches nothing): the base function's overload diagnostic, with a line; a
    // user function of an alias's name is called instead of the alias.
    cgc::CompileOptions o;
    o.profile = "glslf";
    cgc::CompileResult bad = cgc::compileSource(
        "float4 main(uniform sampler2D s) : COLOR {\n    return h4tex2D(s, 1, 2, 3, 4.5);\n}\n",
        "bad.cg", o);
    EXPECT_FALSE(bad.success);
    ASSERT_FALSE(bad.diagnostics.empty());
    EXPECT_EQ(bad.diagnostics[0].code, "C1013") << bad.diagnosticText;
    EXPECT_EQ(bad.diagnostics[0].loc.line, 2u) << bad.diagnosticText;
    cgc::CompileResult user =
        cgc::compileSource("float4 h4tex2D(sampler2D s, float2 t) { return float4(0.25); }\n"
                           "float4 main(float2 uv : TEXCOORD0, uniform sampler2D s) : COLOR {\n"
                           "    return h4tex2D(s, uv);\n}\n",
                           "user.cg", o);
    ASSERT_TRUE(user.success) << user.diagnosticText;
    EXPECT_NE(user.output.find("0.25"), std::string::npos) << user.output;
}

} // namespace
