// Uniform default values in the reflection (ReflectedVariable::defaultValue): global
// initializers and entry-parameter defaults, evaluated at compile time and flattened in Cg
// element order, the same for the GLSL and SPIR-V profile families.
#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using Values = std::vector<double>;

// Every test runs once per profile family.
class UniformDefaults : public ::testing::TestWithParam<bool> {
protected:
    bool spirv() const { return GetParam(); }

    cgc::CompileResult compile(const std::string& source, bool fragment = false) {
        cgc::CompileOptions o;
        o.profile = spirv() ? (fragment ? "spirvf" : "spirvv") : (fragment ? "glslf" : "glslv");
        if (!spirv()) o.profileOptions = {"version=330"};
        o.dumpIr = true;
        return cgc::compileSource(source, "defaults.cg", o);
    }

    static const cgc::ReflectedVariable* find(const cgc::CompileResult& r,
                                              const std::string& cgName) {
        for (const auto& v : r.reflection.uniforms)
            if (v.cgName == cgName) return &v;
        for (const auto& v : r.reflection.samplers)
            if (v.cgName == cgName) return &v;
        return nullptr;
    }

    // The default of uniform `cgName`; fails the test if it is not reflected.
    static Values defaultOf(const cgc::CompileResult& r, const std::string& cgName) {
        const cgc::ReflectedVariable* v = find(r, cgName);
        EXPECT_NE(v, nullptr) << "no uniform " << cgName;
        return v ? v->defaultValue : Values{};
    }
};

// A vertex program that reads each named float-valued uniform (so none is dropped).
std::string vertexReading(const std::string& decls, const std::string& sum,
                          const std::string& params = "") {
    return decls + "\nfloat4 main(float4 p : POSITION" + params +
           ") : POSITION {\n    return p * (" + sum + ");\n}\n";
}

TEST_P(UniformDefaults, ScalarsAndVectors) {
    auto r = compile(vertexReading(R"(
uniform float3 Kd = {0.8, 0.3, 0.2};
uniform float3 Ks = float3(1, 0, 0);
uniform float shininess = 32.5;
uniform float4 tint = float4(Kd.xy * 0 + 1, 0.25, -2);
uniform float2 uv = float2(-1, +3);
)",
                                   "Kd.x + Ks.y + shininess + uv.y + tint.z"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "Kd"), (Values{0.8, 0.3, 0.2}));
    EXPECT_EQ(defaultOf(r, "Ks"), (Values{1, 0, 0}));
    EXPECT_EQ(defaultOf(r, "shininess"), (Values{32.5}));
    EXPECT_EQ(defaultOf(r, "uv"), (Values{-1, 3}));
    // Reads another uniform: not a compile-time constant, so no default (and no error).
    EXPECT_TRUE(defaultOf(r, "tint").empty());
}

TEST_P(UniformDefaults, SmearingAndConversions) {
    auto r = compile(vertexReading(R"(
uniform float3 grey = 0.5;
uniform float4 ones = float4(1);
uniform float fromInt = 2;
uniform float3 fromInts = {1, 2, 3};
uniform int3 counts = int3(4, 5, 6);
uniform int truncated = int(7.9);
const float kScale = 4;
uniform float derived = kScale * 0.5 + 1;
uniform float2 halves = float2(1, 3) / 2;
)",
                                   "grey.x + ones.w + fromInt + fromInts.z + counts.x + truncated "
                                   "+ derived + halves.y"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "grey"), (Values{0.5, 0.5, 0.5}));
    EXPECT_EQ(defaultOf(r, "ones"), (Values{1, 1, 1, 1}));
    EXPECT_EQ(defaultOf(r, "fromInt"), (Values{2}));
    EXPECT_EQ(defaultOf(r, "fromInts"), (Values{1, 2, 3}));
    EXPECT_EQ(defaultOf(r, "counts"), (Values{4, 5, 6}));
    EXPECT_EQ(defaultOf(r, "truncated"), (Values{7}));
    EXPECT_EQ(defaultOf(r, "derived"), (Values{3}));
    EXPECT_EQ(defaultOf(r, "halves"), (Values{0.5, 1.5}));
}

TEST_P(UniformDefaults, MatricesRowByRow) {
    auto r = compile(vertexReading(R"(
uniform float2x3 braces = {1, 2, 3, 4, 5, 6};
uniform float3x3 rows = float3x3(float3(1, 2, 3), float3(4, 5, 6), float3(7, 8, 9));
uniform float2x2 scalars = float2x2(1, 2, 3, 4);
uniform float2x2 corner = (float2x2)float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
uniform float4x4 identity = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  10, 20, 30, 1};
)",
                                   "braces[1].x + rows[2].y + scalars[0].y + corner[1].y + "
                                   "identity[3].z"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "braces"), (Values{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(defaultOf(r, "rows"), (Values{1, 2, 3, 4, 5, 6, 7, 8, 9}));
    EXPECT_EQ(defaultOf(r, "scalars"), (Values{1, 2, 3, 4}));
    // Matrix demotion keeps the upper-left corner.
    EXPECT_EQ(defaultOf(r, "corner"), (Values{1, 2, 4, 5}));
    EXPECT_EQ(defaultOf(r, "identity"),
              (Values{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1}));
    const cgc::ReflectedVariable* braces = find(r, "braces");
    ASSERT_NE(braces, nullptr);
    EXPECT_EQ(braces->type, "float2x3");
}

TEST_P(UniformDefaults, ArraysElementByElement) {
    auto r = compile(vertexReading(R"(
uniform float weights[3] = {0.25, 0.5, 0.25};
uniform float4 colors[2] = {{1, 0, 0, 1}, float4(0, 1, 0, 1)};
uniform float2x2 mats[2] = {{1, 2, 3, 4}, float2x2(5, 6, 7, 8)};
)",
                                   "weights[1] + colors[1].y + mats[1][0].x"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "weights"), (Values{0.25, 0.5, 0.25}));
    EXPECT_EQ(defaultOf(r, "colors"), (Values{1, 0, 0, 1, 0, 1, 0, 1}));
    EXPECT_EQ(defaultOf(r, "mats"), (Values{1, 2, 3, 4, 5, 6, 7, 8}));
    const cgc::ReflectedVariable* colors = find(r, "colors");
    ASSERT_NE(colors, nullptr);
    EXPECT_EQ(colors->arraySize, 2);
}

TEST_P(UniformDefaults, StructMembersInOrder) {
    auto r = compile(vertexReading(R"(
struct Light {
    float3 position;
    float power;
    float2 falloff[2];
};
uniform Light light = { {1, 2, 3}, 4, { {5, 6}, float2(7, 8) } };
uniform Light unset;
)",
                                   "light.power + light.falloff[1].x + unset.power"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    // A struct uniform is one entry; its default holds every member in declaration order.
    EXPECT_EQ(defaultOf(r, "light"), (Values{1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_TRUE(defaultOf(r, "unset").empty());
}

TEST_P(UniformDefaults, EntryParameterDefaults) {
    auto r = compile(vertexReading("struct Params { float2 size; float frame; };",
                                   "shininess + tint.y + scale + params.frame",
                                   ", uniform float shininess = 32, uniform float3 tint = "
                                   "float3(1, 0.5, 0.25), uniform float scale, "
                                   "uniform Params params = {{640, 480}, 7}"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "shininess"), (Values{32}));
    EXPECT_EQ(defaultOf(r, "tint"), (Values{1, 0.5, 0.25}));
    EXPECT_TRUE(defaultOf(r, "scale").empty());
    EXPECT_EQ(defaultOf(r, "params"), (Values{640, 480, 7}));
}

TEST_P(UniformDefaults, NoDefaultIsEmpty) {
    auto r = compile(R"(
uniform float4x4 modelViewProj;
float4 main(float4 p : POSITION, uniform float3 offset) : POSITION {
    return mul(modelViewProj, p + float4(offset, 0));
}
)");
    ASSERT_TRUE(r.success) << r.diagnosticText;
    ASSERT_FALSE(r.reflection.uniforms.empty());
    for (const auto& u : r.reflection.uniforms) EXPECT_TRUE(u.defaultValue.empty()) << u.cgName;
    EXPECT_EQ(r.ir.find("@default("), std::string::npos);
}

TEST_P(UniformDefaults, FragmentProgramAndSamplers) {
    auto r = compile(R"(
uniform float4 fogColor = {0.5, 0.6, 0.7, 1};
float4 main(float2 uv : TEXCOORD0, uniform sampler2D tex, uniform float gain = 2) : COLOR {
    return tex2D(tex, uv) * gain + fogColor;
}
)",
                     /*fragment=*/true);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_EQ(defaultOf(r, "fogColor"), (Values{0.5, 0.6, 0.7, 1}));
    EXPECT_EQ(defaultOf(r, "gain"), (Values{2}));
    EXPECT_TRUE(defaultOf(r, "tex").empty());
}

TEST_P(UniformDefaults, NonConstantInitializerCompilesWithoutDefault) {
    auto r = compile(vertexReading(R"(
uniform float base;
uniform float computed = sin(base) * 2;
)",
                                   "base + computed"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_TRUE(defaultOf(r, "computed").empty());
    EXPECT_TRUE(defaultOf(r, "base").empty());
}

TEST_P(UniformDefaults, IrPrintsTheDefault) {
    auto r = compile(vertexReading("uniform float3 Kd = {0.8, 0.3, 0.2};", "Kd.x"));
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.ir.find("@cgname(\"Kd\") @default(0.8, 0.3, 0.2)"), std::string::npos) << r.ir;
}

INSTANTIATE_TEST_SUITE_P(Profiles, UniformDefaults, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                             return info.param ? std::string("Spirv") : std::string("Glsl");
                         });

// GLSL output is unchanged by defaults: constructor-form initializers are emitted where
// GLSL allows uniform initializers (desktop 1.20+), brace lists and 1.10 get none.
TEST(UniformDefaultsGlsl, InitializerTextAsBefore) {
    const char* src = R"(
uniform float3 Kd = {0.8, 0.3, 0.2};
uniform float3 Ks = float3(1, 0, 0);
float4 main(float4 p : POSITION) : POSITION { return p * Kd.x * Ks.x; }
)";
    cgc::CompileOptions o;
    o.profile = "glslv";
    o.profileOptions = {"version=120"};
    auto r120 = cgc::compileSource(src, "defaults.cg", o);
    ASSERT_TRUE(r120.success) << r120.diagnosticText;
    EXPECT_NE(r120.output.find("uniform vec3 Kd;"), std::string::npos) << r120.output;
    EXPECT_NE(r120.output.find("uniform vec3 Ks = vec3(1.0, 0.0, 0.0);"), std::string::npos)
        << r120.output;
    o.profileOptions = {"version=110"};
    auto r110 = cgc::compileSource(src, "defaults.cg", o);
    ASSERT_TRUE(r110.success) << r110.diagnosticText;
    EXPECT_NE(r110.output.find("uniform vec3 Ks;"), std::string::npos) << r110.output;
    for (const auto* r : {&r110, &r120}) {
        ASSERT_EQ(r->reflection.uniforms.size(), 2u);
        EXPECT_EQ(r->reflection.uniforms[0].defaultValue, (Values{0.8, 0.3, 0.2}));
        EXPECT_EQ(r->reflection.uniforms[1].defaultValue, (Values{1, 0, 0}));
    }
}

// A constant matrix demotion in a global initializer folds to the upper-left corner (it
// used to keep the first components in row order: mat2(1, 2, 3, 4)).
TEST(UniformDefaultsGlsl, MatrixDemotionInitializer) {
    const char* src = R"(
uniform float2x2 corner = (float2x2)float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
static const float2x2 fixedCorner = (float2x2)float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
float4 main(float4 p : POSITION) : POSITION { return p * corner[1].y * fixedCorner[1].x; }
)";
    cgc::CompileOptions o;
    o.profile = "glslv";
    o.profileOptions = {"version=120"};
    auto r = cgc::compileSource(src, "defaults.cg", o);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    EXPECT_NE(r.output.find("uniform mat2 corner = mat2(1.0, 2.0, 4.0, 5.0);"), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("3.0, 4.0)"), std::string::npos) << r.output;
}

// An entry parameter's default reaches a GL host exactly as a global's does: as the GLSL
// initialiser where the version has them (1.20+ desktop; not 1.10 or ES), in reflection always.
TEST(UniformDefaultInitializers, EntryParametersAsGlobals) {
    const char* src = R"(
uniform float2 g = float2(0.25, 1);
float4 main_f(uniform float2 j = float2(0.5, 0), uniform float3 c = 0.5) : COLOR {
    return float4(j, g) + c.xyzz;
}
)";
    for (const char* version : {"110", "120", "330", "450", "100", "300es"}) {
        cgc::CompileOptions o;
        o.profile = "glslf";
        o.entry = "main_f";
        o.profileOptions = {std::string("version=") + version};
        auto r = cgc::compileSource(src, "defaults.cg", o);
        ASSERT_TRUE(r.success) << version << ": " << r.diagnosticText;
        bool initializers = std::string(version) != "110" && std::string(version) != "100" &&
                            std::string(version) != "300es";
        for (const char* decl :
             {"uniform vec2 g = vec2(0.25, 1.0);", "uniform vec2 j = vec2(0.5, 0.0);",
              "uniform vec3 c = vec3(0.5);"}) {
            bool found = r.output.find(decl) != std::string::npos;
            EXPECT_EQ(found, initializers) << version << ": " << decl << "\n" << r.output;
        }
        for (const auto& u : r.reflection.uniforms)
            EXPECT_FALSE(u.defaultValue.empty()) << version << ": " << u.cgName;
    }
}

} // namespace
