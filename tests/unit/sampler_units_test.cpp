// Texture units of samplers (`TEXUNITn`, `register(sN)`; sema/sampler_units.h): GLSL 4.20+
// layout(binding = N), nothing before 4.20 (the unit only in the reflection), SPIR-V Binding
// N + 1 (docs/spirv.md) without collisions with automatically bound samplers, the reflection
// header and JSON, and the conflicts C1044-C1046.
#include "cgc/compiler.h"
#include "cgc/reflection_output.h"
#include "compile_cg.h"
#include "glslang_check.h"
#include "spirv_check.h"
#include "test_expect.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace {

using cgc::test::CgCompile;
using cgc::test::expectContains;
using cgc::test::expectMissing;
using Json = nlohmann::json;

// Declared in an order unlike the units: `late` is on unit 3, `early` (an entry parameter) on
// unit 0, `layers` (register) on units 4-5, `free` has none.
const char* kProgram = R"(
uniform sampler2D late : TEXUNIT3;
uniform sampler2D layers[2] : register(s4);
uniform sampler2D free;
float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D early : texunit0) : COLOR
{
    return tex2D(late, uv) + tex2D(early, uv) + tex2D(layers[1], uv) + tex2D(free, uv);
}
)";

cgc::CompileResult compileGlsl(const std::string& version, bool header = false) {
    cgc::CompileOptions o;
    o.profile = "glslf";
    o.entry = "main_f";
    o.profileOptions.push_back("version=" + version);
    o.reflectionHeader = header;
    return cgc::compileSource(kProgram, "units.cg", o);
}

const cgc::ReflectedVariable* sampler(const cgc::Reflection& r, const std::string& name) {
    for (const cgc::ReflectedVariable& v : r.samplers)
        if (v.cgName == name) return &v;
    return nullptr;
}

void expectUnits(const cgc::Reflection& r) {
    ASSERT_NE(sampler(r, "late"), nullptr);
    ASSERT_NE(sampler(r, "early"), nullptr);
    ASSERT_NE(sampler(r, "layers"), nullptr);
    ASSERT_NE(sampler(r, "free"), nullptr);
    EXPECT_EQ(sampler(r, "late")->unit, 3);
    EXPECT_EQ(sampler(r, "early")->unit, 0);
    EXPECT_EQ(sampler(r, "layers")->unit, 4);
    EXPECT_EQ(sampler(r, "free")->unit, -1);
}

TEST(SamplerUnits, Glsl420And450PrintLayoutBinding) {
    for (const char* version : {"420", "450"}) {
        cgc::CompileResult r = compileGlsl(version);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        expectContains(r.output, "layout(binding = 3) uniform sampler2D late;");
        expectContains(r.output, "layout(binding = 0) uniform sampler2D early;");
        expectContains(r.output, "layout(binding = 4) uniform sampler2D layers[2];");
        expectContains(r.output, "\nuniform sampler2D free;");
        cgc::test::GlslCheckResult check =
            cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
        expectUnits(r.reflection);
    }
}

TEST(SamplerUnits, BelowGlsl420NoLayoutButReflected) {
    for (const char* version : {"110", "330", "410", "300es"}) {
        cgc::CompileResult r = compileGlsl(version);
        ASSERT_TRUE(r.success) << version << "\n" << r.diagnosticText;
        expectMissing(r.output, "binding");
        cgc::test::GlslCheckResult check =
            cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
        EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
        expectUnits(r.reflection);
    }
}

TEST(SamplerUnits, SpirvBindingIsUnitPlusOneAndAutomaticOnesAvoidThem) {
    cgc::CompileResult r = CgCompile("spirvf", "main_f").run(kProgram);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(cgc::test::validateSpirv(r.spirv), "");
    std::string dis = cgc::test::disassembleSpirv(r.spirv);
    expectContains(dis, "OpDecorate %late Binding 4");
    expectContains(dis, "OpDecorate %early Binding 1");
    expectContains(dis, "OpDecorate %layers Binding 5");
    // `free` takes the first binding no unit holds: 2 (1 is early's, unit 0).
    expectContains(dis, "OpDecorate %free Binding 2");
    expectUnits(r.reflection);
    EXPECT_EQ(sampler(r.reflection, "late")->binding, 4);
    EXPECT_EQ(sampler(r.reflection, "free")->binding, 2);
}

TEST(SamplerUnits, ReflectionHeaderAndJsonCarryTheUnit) {
    cgc::CompileResult r = compileGlsl("330", true);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    expectContains(r.output, "//var sampler2D late : TEXUNIT3 : late 3 :");
    // (the header shows a uniform's semantic as written: `texunit0`)
    expectContains(r.output, " : early 0 : ");
    // An array's element i is on unit N + i.
    expectContains(r.output, "//var sampler2D layers[0] :  : layers[0] 4 :");
    expectContains(r.output, "//var sampler2D layers[1] :  : layers[1] 5 :");
    expectContains(r.output, "//var sampler2D free :  : free :");
    cgc::test::GlslCheckResult check =
        cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(check.ok) << check.log;

    Json j =
        Json::parse(cgc::formatReflectionJson(r.reflection, {"glslf", "main_f", "units.cg", ""}));
    std::map<std::string, int> units;
    for (const Json& s : j.at("samplers")) units[s.at("name")] = s.at("unit");
    EXPECT_EQ(units["late"], 3);
    EXPECT_EQ(units["early"], 0);
    EXPECT_EQ(units["layers"], 4);
    EXPECT_EQ(units["free"], -1);
}

TEST(SamplerUnits, RegisterAndSemanticAgreeingIsOneUnit) {
    cgc::CompileResult r = CgCompile("glslf", "main_f")
                               .version("450")
                               .run("uniform sampler2D t : TEXUNIT2 : register(s2);\n"
                                    "float4 main_f(float2 uv : TEXCOORD0) : COLOR "
                                    "{ return tex2D(t, uv); }\n");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    expectContains(r.output, "layout(binding = 2) uniform sampler2D t;");
}

struct Conflict {
    const char* code;
    const char* source;
    const char* message; // a part of the message
};

TEST(SamplerUnits, ConflictsAreDiagnosed) {
    const Conflict cases[] = {
        {"C1044",
         "uniform sampler2D a : TEXUNIT1;\nuniform sampler2D b : TEXUNIT1;\n"
         "float4 main_f(float2 uv : TEXCOORD0) : COLOR { return tex2D(a, uv) + tex2D(b, uv); }\n",
         "texture unit 1 is given to sampler \"b\" and to sampler \"a\""},
        // An array of two on unit 0 also holds unit 1.
        {"C1044",
         "uniform sampler2D a[2] : register(s0);\n"
         "float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D b : TEXUNIT1) : COLOR\n"
         "{ return tex2D(a[0], uv) + tex2D(b, uv); }\n",
         "texture unit 1"},
        {"C1045",
         "uniform sampler2D a : TEXUNIT1 : register(s3);\n"
         "float4 main_f(float2 uv : TEXCOORD0) : COLOR { return tex2D(a, uv); }\n",
         "unit 1 by its semantic \"TEXUNIT1\" and unit 3 by register(s3)"},
        {"C1046",
         "uniform sampler2D a : TEXUNIT80;\n"
         "float4 main_f(float2 uv : TEXCOORD0) : COLOR { return tex2D(a, uv); }\n",
         "texture unit 80"},
    };
    for (const Conflict& c : cases) {
        for (const char* profile : {"glslf", "spirvf"}) {
            cgc::CompileResult r = CgCompile(profile, "main_f").run(c.source);
            EXPECT_FALSE(r.success) << c.source;
            expectContains(r.diagnosticText, std::string("error ") + c.code + ": ");
            expectContains(r.diagnosticText, c.message);
        }
    }
}

TEST(SamplerUnits, UnusedSamplersAndOtherSemanticsTakeNoUnit) {
    // `spare` is never read, so it is not emitted and its unit cannot clash; a semantic that
    // is not TEXUNITn (an effect's annotation-like name) and register(c0) give no unit.
    cgc::CompileResult r = CgCompile("glslf", "main_f")
                               .version("450")
                               .run("uniform sampler2D spare : TEXUNIT0;\n"
                                    "uniform sampler2D a : TEXUNIT0;\n"
                                    "uniform sampler2D b : DiffuseMap;\n"
                                    "uniform sampler2D c : register(c0);\n"
                                    "float4 main_f(float2 uv : TEXCOORD0) : COLOR\n"
                                    "{ return tex2D(a, uv) + tex2D(b, uv) + tex2D(c, uv); }\n");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    expectContains(r.output, "layout(binding = 0) uniform sampler2D a;");
    expectContains(r.output, "\nuniform sampler2D b;");
    expectContains(r.output, "\nuniform sampler2D c;");
    cgc::test::GlslCheckResult check =
        cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, r.output);
    EXPECT_TRUE(check.ok) << check.log;
}

} // namespace
