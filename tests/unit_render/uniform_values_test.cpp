// Filling uniform blocks (core/uniform_values.h): settings, scene names, defaults, warnings.
#include "core/uniform_values.h"

#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <cstring>

namespace cgrender {
namespace {

struct Compiled {
    cgc::CompileResult result;
    ModuleLayout layout;
};

Compiled compile(const std::string& src, const std::string& entry = "main_f") {
    cgc::CompileOptions o;
    o.profile = "spirvf";
    o.entry = entry;
    Compiled c{cgc::compileSource(src, "test.cg", o), {}};
    EXPECT_TRUE(c.result.success) << c.result.diagnosticText;
    if (c.result.success) c.layout = readModuleLayout(c.result.spirv);
    return c;
}

float floatAt(const std::vector<uint8_t>& b, uint32_t off) {
    float f;
    std::memcpy(&f, b.data() + off, 4);
    return f;
}

const UniformLeaf& leaf(const Compiled& c, const std::string& path) {
    for (const UniformLeaf& l : c.layout.blocks.at(0).leaves)
        if (l.path == path) return l;
    throw std::runtime_error("no leaf " + path);
}

UniformSetting setting(const std::string& text) {
    UniformSetting s;
    std::string err;
    EXPECT_TRUE(parseSetting(text, s, err)) << err;
    return s;
}

const char* kProgram = R"(
struct Light { float3 pos; float4 col[2]; };
float4 main_f(uniform float3x4 m, uniform Light light, uniform float w[3], uniform int n,
              uniform float3 Kd, uniform float4x4 modelViewProj, uniform float3 eyePosition,
              uniform float unset) : COLOR
{
    return m[1] + light.col[1] + float4(light.pos, w[2]) + float4(Kd, n) + modelViewProj[0]
         + eyePosition.xyzx + unset;
}
)";

TEST(UniformValues, SettingsGoInCgOrder) {
    Compiled c = compile(kProgram);
    ASSERT_EQ(c.layout.blocks.size(), 1u);
    std::vector<UniformSetting> sets = {setting("m=1,2,3,4,5,6,7,8,9,10,11,12"),
                                        setting("light.col[1]=0.1,0.2,0.3,0.4"), setting("w=7,8,9"),
                                        setting("w[1]=80"), setting("n=5")};
    SceneState scene;
    std::vector<uint8_t> buf;
    UniformFillReport rep;
    fillUniformBlock(c.result.reflection, c.layout.blocks[0], sets, scene, buf, rep);
    EXPECT_TRUE(rep.errors.empty());
    const UniformLeaf& m = leaf(c, "m");
    // Row by row: element (1, 2) is the 7th value.
    EXPECT_EQ(floatAt(buf, m.elementOffset(1, 2)), 7.0f);
    EXPECT_EQ(floatAt(buf, m.elementOffset(2, 3)), 12.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "light.col[1]").offset + 12), 0.4f);
    EXPECT_EQ(floatAt(buf, leaf(c, "w[0]").offset), 7.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "w[1]").offset), 80.0f); // later setting wins
    int32_t n;
    std::memcpy(&n, buf.data() + leaf(c, "n").offset, 4);
    EXPECT_EQ(n, 5);
    EXPECT_TRUE(rep.usedSettings.count("light.col[1]"));
    // Kd and unset have neither a setting, a scene value nor a default.
    ASSERT_EQ(rep.warnings.size(), 2u);
    EXPECT_NE(rep.warnings[0].find("Kd"), std::string::npos);
    EXPECT_NE(rep.warnings[1].find("unset"), std::string::npos);
    // modelViewProj and eyePosition come from the scene.
    EXPECT_TRUE(rep.sceneBound.count("modelViewProj"));
    EXPECT_TRUE(rep.sceneBound.count("eyePosition"));
    EXPECT_FLOAT_EQ(floatAt(buf, leaf(c, "eyePosition").offset + 4), scene.eye.position.y);
}

TEST(UniformValues, WrongCountsAndMissingMembersAreErrors) {
    Compiled c = compile(kProgram);
    std::vector<uint8_t> buf;
    UniformFillReport rep;
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0),
                     {setting("Kd=1,2"), setting("light.nothing=1")}, SceneState{}, buf, rep);
    ASSERT_EQ(rep.errors.size(), 2u);
    std::string all = rep.errors[0] + "\n" + rep.errors[1];
    EXPECT_NE(all.find("--set Kd: expected 3 values (float3), got 2"), std::string::npos) << all;
    EXPECT_NE(all.find("'light' has no member '.nothing'"), std::string::npos) << all;
}

TEST(UniformValues, DefaultsApplyWhenNothingIsSet) {
    Compiled c =
        compile("uniform float3 Kd = {0.25, 0.5, 0.75};\n"
                "float4 main_f(uniform float s = 2) : COLOR { return float4(Kd * s, 1); }");
    std::vector<uint8_t> buf;
    UniformFillReport rep;
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0), {}, SceneState{}, buf, rep);
    EXPECT_TRUE(rep.warnings.empty()) << rep.warnings[0];
    EXPECT_EQ(floatAt(buf, leaf(c, "Kd").offset + 8), 0.75f);
    EXPECT_EQ(floatAt(buf, leaf(c, "s").offset), 2.0f);
    // A setting overrides the default.
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0), {setting("s=3")}, SceneState{},
                     buf, rep);
    EXPECT_EQ(floatAt(buf, leaf(c, "s").offset), 3.0f);
}

TEST(UniformValues, AliasesTakeSceneValues) {
    Compiled c = compile("float4 main_f(float4 p : TEXCOORD0, uniform float4x4 texViewProj) : COLOR"
                         " { return mul(texViewProj, p); }");
    SceneState scene;
    std::vector<uint8_t> viaAlias, direct;
    UniformFillReport rep;
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0),
                     {setting("texViewProj=@lightViewProj")}, scene, viaAlias, rep);
    EXPECT_TRUE(rep.errors.empty());
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0), {}, scene, direct, rep);
    EXPECT_NE(viaAlias, direct); // texViewProj has the bias, lightViewProj not
    auto expected = conventionalUniform("lightViewProj", 4, 4, scene);
    ASSERT_TRUE(expected);
    const UniformLeaf& l = leaf(c, "texViewProj");
    for (int r = 0; r < 4; ++r)
        for (int col = 0; col < 4; ++col)
            EXPECT_FLOAT_EQ(floatAt(viaAlias, l.elementOffset(r, col)),
                            (*expected)[size_t(r * 4 + col)]);
    fillUniformBlock(c.result.reflection, c.layout.blocks.at(0), {setting("texViewProj=@nonsense")},
                     scene, viaAlias, rep);
    EXPECT_FALSE(rep.errors.empty());
}

// An emulator-style `uniform input IN` entry parameter (the struct's name and some member
// names are GLSL reserved words, so the GLSL profiles rename them) addressed by dotted Cg
// paths on both compile paths.
const char* kStructProgram = R"(
struct input { float2 video_size; float2 texture_size; float2 output_size; float frame_count; };
struct sample { float4 texture; float filter; };
float4 main_fragment(float2 uv : TEXCOORD0, uniform input IN, uniform sample common,
                     uniform sample lights[2]) : COLOR
{
    return float4(IN.video_size / IN.texture_size, IN.output_size.x, IN.frame_count)
         + common.texture * common.filter + lights[1].texture * lights[0].filter + uv.xyxy;
}
)";

const std::vector<std::string> kStructSettings = {
    "IN.video_size=256,224",  "IN.texture_size=512,256", "IN.frame_count=42",
    "common.texture=1,2,3,4", "common.filter=0.5",       "lights[1]=5,6,7,8,9",
    "lights[0].filter=3"};

TEST(UniformValues, StructMembersByDottedCgPathSpirvPath) {
    Compiled c = compile(kStructProgram, "main_fragment");
    ASSERT_EQ(c.layout.blocks.size(), 1u);
    std::vector<UniformSetting> sets;
    for (const std::string& t : kStructSettings) sets.push_back(setting(t));
    SceneState scene;
    std::vector<uint8_t> buf;
    UniformFillReport rep;
    fillUniformBlock(c.result.reflection, c.layout.blocks[0], sets, scene, buf, rep);
    EXPECT_TRUE(rep.errors.empty()) << rep.errors.front();
    EXPECT_EQ(floatAt(buf, leaf(c, "IN.video_size").offset), 256.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "IN.video_size").offset + 4), 224.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "IN.texture_size").offset + 4), 256.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "IN.frame_count").offset), 42.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "common.texture").offset + 12), 4.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "common.filter").offset), 0.5f);
    EXPECT_EQ(floatAt(buf, leaf(c, "lights[1].texture").offset), 5.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "lights[1].filter").offset), 9.0f);
    EXPECT_EQ(floatAt(buf, leaf(c, "lights[0].filter").offset), 3.0f);
}

// The GLSL path: glslang gathers cgc's GLSL uniforms into one block whose member paths are
// the emitted names (`common_.texture_`). This test links no glslang, so it builds that block
// from cgc's own reflection of the GLSL compile (the emitted paths glslang would report),
// with made-up offsets, and checks the Cg paths reach the renamed leaves.
TEST(UniformValues, StructMembersByDottedCgPathGlslPath) {
    cgc::CompileOptions o;
    o.profile = "glslf";
    o.entry = "main_fragment";
    o.profileOptions = {"version=330"};
    cgc::CompileResult r = cgc::compileSource(kStructProgram, "test.cg", o);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    UniformBlock block;
    uint32_t offset = 0;
    for (const cgc::ReflectedVariable& u : r.reflection.uniforms)
        for (const cgc::ReflectedMember& m : u.members) {
            UniformLeaf l;
            l.path = m.glslName;
            l.offset = offset;
            l.columns = m.type == "float4" ? 4 : m.type == "float2" ? 2 : 1;
            offset += 16;
            block.leaves.push_back(l);
        }
    block.size = offset;
    auto at = [&](const std::string& path) -> const UniformLeaf& {
        for (const UniformLeaf& l : block.leaves)
            if (l.path == path) return l;
        throw std::runtime_error("no leaf " + path);
    };
    // The renamed struct members are what glslang would see.
    at("common_.texture_");
    at("lights[1].filter_");
    std::vector<UniformSetting> sets;
    for (const std::string& t : kStructSettings) sets.push_back(setting(t));
    SceneState scene;
    std::vector<uint8_t> buf;
    UniformFillReport rep;
    fillUniformBlock(r.reflection, block, sets, scene, buf, rep);
    EXPECT_TRUE(rep.errors.empty()) << rep.errors.front();
    EXPECT_EQ(floatAt(buf, at("IN.video_size").offset + 4), 224.0f);
    EXPECT_EQ(floatAt(buf, at("IN.frame_count").offset), 42.0f);
    EXPECT_EQ(floatAt(buf, at("common_.texture_").offset + 8), 3.0f);
    EXPECT_EQ(floatAt(buf, at("common_.filter_").offset), 0.5f);
    EXPECT_EQ(floatAt(buf, at("lights[1].texture_").offset + 12), 8.0f);
    EXPECT_EQ(floatAt(buf, at("lights[1].filter_").offset), 9.0f);
    EXPECT_EQ(floatAt(buf, at("lights[0].filter_").offset), 3.0f);
    for (const std::string& t : kStructSettings)
        EXPECT_TRUE(rep.usedSettings.count(t.substr(0, t.find('=')))) << t;
}

TEST(UniformValues, ParseSettingRejectsMalformedText) {
    UniformSetting s;
    std::string err;
    EXPECT_FALSE(parseSetting("novalue", s, err));
    EXPECT_FALSE(parseSetting("=1", s, err));
    EXPECT_FALSE(parseSetting("a=1,,2", s, err));
    EXPECT_FALSE(parseSetting("a=1,x", s, err));
    EXPECT_FALSE(parseSetting("a=@", s, err));
    ASSERT_TRUE(parseSetting("a.b[2]=1,-2.5e1", s, err));
    EXPECT_EQ(s.name, "a.b[2]");
    EXPECT_EQ(s.values, (std::vector<float>{1.0f, -25.0f}));
}

} // namespace
} // namespace cgrender
