// Layouts read back from SPIR-V (core/spirv_layout.h), checked against cgc's documented
// std140 placement (docs/spirv.md) and against glslang's output for cgc's GLSL.
#include "core/spirv_layout.h"

#include "cgc/compiler.h"

#include <gtest/gtest.h>
#include <spirv/unified1/spirv.hpp>

#include <set>
#include <stdexcept>

namespace cgrender {
namespace {

std::vector<uint32_t> compileSpirv(const std::string& src, const std::string& profile,
                                   const std::string& entry) {
    cgc::CompileOptions o;
    o.profile = profile;
    o.entry = entry;
    cgc::CompileResult r = cgc::compileSource(src, "test.cg", o);
    EXPECT_TRUE(r.success) << r.diagnosticText;
    return r.spirv;
}

const UniformLeaf* find(const UniformBlock& b, const std::string& path) {
    for (const UniformLeaf& l : b.leaves)
        if (l.path == path) return &l;
    return nullptr;
}

const char* kProgram = R"(
struct Light { float3 pos; float4 col[2]; };
float4 main_f(float2 uv : TEXCOORD0, uniform float3 a, uniform float3x4 m, uniform float2x3 n,
              uniform float arr[3], uniform float4x4 mats[2], uniform float2 tail,
              uniform Light light, uniform int count,
              uniform sampler2D tex : register(s2), uniform samplerCUBE env,
              uniform sampler3D vol) : COLOR
{
    return tex2D(tex, uv) + texCUBE(env, a) + tex3D(vol, a) + m[0] + n[1].xyzz + arr[2]
         + mats[1][3] + tail.xyxy + light.col[1] + float4(light.pos, count);
}
)";

TEST(SpirvLayout, CgcBlockOffsetsMatchTheDocumentedStd140) {
    ModuleLayout l = readModuleLayout(compileSpirv(kProgram, "spirvf", "main_f"));
    ASSERT_EQ(l.blocks.size(), 1u);
    const UniformBlock& b = l.blocks[0];
    EXPECT_EQ(b.set, 1u); // fragment programs: set 1
    EXPECT_EQ(b.binding, 0u);
    // docs/spirv.md: a, m, n, arr, mats, tail at 0, 16, 64, 96, 144, 272.
    ASSERT_TRUE(find(b, "a"));
    EXPECT_EQ(find(b, "a")->offset, 0u);
    EXPECT_EQ(find(b, "a")->columns, 3);
    const UniformLeaf* m = find(b, "m");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->offset, 16u);
    EXPECT_EQ(m->rows, 3);
    EXPECT_EQ(m->columns, 4);
    EXPECT_EQ(m->elementOffset(1, 2), 16u + 16u + 8u); // Cg row 1 is the second column
    const UniformLeaf* n = find(b, "n");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->offset, 64u);
    EXPECT_EQ(n->rows, 2);
    EXPECT_EQ(n->columns, 3);
    ASSERT_TRUE(find(b, "arr[0]") && find(b, "arr[2]"));
    EXPECT_EQ(find(b, "arr[0]")->offset, 96u);
    EXPECT_EQ(find(b, "arr[2]")->offset, 128u);
    ASSERT_TRUE(find(b, "mats[1]"));
    EXPECT_EQ(find(b, "mats[0]")->offset, 144u);
    EXPECT_EQ(find(b, "mats[1]")->offset, 208u);
    EXPECT_EQ(find(b, "tail")->offset, 272u);
    ASSERT_TRUE(find(b, "light.pos") && find(b, "light.col[1]"));
    EXPECT_EQ(find(b, "light.col[1]")->offset - find(b, "light.pos")->offset, 32u);
    ASSERT_TRUE(find(b, "count"));
    EXPECT_EQ(find(b, "count")->kind, ScalarKind::Int);
    EXPECT_GE(b.size, find(b, "count")->offset + 4);
    EXPECT_EQ(b.size % 16, 0u);

    ASSERT_EQ(l.samplers.size(), 3u);
    for (const SamplerBinding& s : l.samplers) {
        EXPECT_EQ(s.set, 1u);
        if (s.name == "tex") {
            EXPECT_EQ(s.binding, 3u);
            EXPECT_EQ(s.dim, SamplerDim::Dim2D);
        } else if (s.name == "env") {
            EXPECT_EQ(s.dim, SamplerDim::Cube);
        } else if (s.name == "vol") {
            EXPECT_EQ(s.dim, SamplerDim::Dim3D);
        } else {
            ADD_FAILURE() << "unexpected sampler " << s.name;
        }
    }
}

TEST(SpirvLayout, VertexProgramsUseSetZero) {
    ModuleLayout l = readModuleLayout(
        compileSpirv("float4 main_v(float4 p : POSITION, uniform float4x4 modelViewProj) : POSITION"
                     " { return mul(modelViewProj, p); }",
                     "spirvv", "main_v"));
    ASSERT_EQ(l.blocks.size(), 1u);
    EXPECT_EQ(l.blocks[0].set, 0u);
    ASSERT_EQ(l.blocks[0].leaves.size(), 1u);
    EXPECT_EQ(l.blocks[0].leaves[0].path, "modelViewProj");
    EXPECT_EQ(l.blocks[0].size, 64u);
}

TEST(SpirvLayout, ModulesWithoutResourcesHaveNone) {
    ModuleLayout l = readModuleLayout(
        compileSpirv("float4 main_f(float4 c : COLOR) : COLOR { return c; }", "spirvf", "main_f"));
    EXPECT_TRUE(l.blocks.empty());
    EXPECT_TRUE(l.samplers.empty());
}

TEST(SpirvLayout, RejectsMalformedModules) {
    EXPECT_THROW(readModuleLayout({}), std::runtime_error);
    EXPECT_THROW(readModuleLayout({1, 2, 3, 4, 5}), std::runtime_error);
    std::vector<uint32_t> truncated = {0x07230203, 0x10000, 0, 10, 0, (9u << 16) | 5u, 1};
    EXPECT_THROW(readModuleLayout(truncated), std::runtime_error);
}

TEST(SpirvLayout, RowMajorMatricesSwapTheStrides) {
    UniformLeaf l;
    l.offset = 32;
    l.rows = 2;
    l.columns = 3;
    l.matrixStride = 16;
    EXPECT_EQ(l.elementOffset(1, 2), 32u + 16u + 8u);
    l.rowMajor = true;
    EXPECT_EQ(l.elementOffset(1, 2), 32u + 32u + 4u);
}

TEST(SpirvLayout, ShadowSamplersAreDepthImages) {
    // tex2D(s, float3) compares: the sampler's image has Depth = 1; a plain sampler has not.
    ModuleLayout l = readModuleLayout(
        compileSpirv("float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D shadowMap,"
                     " uniform sampler2D colorMap) : COLOR"
                     " { return tex2D(shadowMap, float3(uv, 0.5)) * tex2D(colorMap, uv); }",
                     "spirvf", "main_f"));
    ASSERT_EQ(l.samplers.size(), 2u);
    for (const SamplerBinding& s : l.samplers) {
        EXPECT_EQ(s.dim, SamplerDim::Dim2D);
        EXPECT_EQ(s.depth, s.name == "shadowMap") << s.name;
        EXPECT_FALSE(s.arrayed);
    }
}

TEST(SpirvLayout, ArrayAndRectSamplers) {
    // Arrayed = 1 for array samplers; a samplerRECT is a 2D image in cgc's SPIR-V.
    ModuleLayout l = readModuleLayout(
        compileSpirv("float4 main_f(float2 uv : TEXCOORD0, uniform sampler2DARRAY layers,"
                     " uniform samplerRECT rect) : COLOR"
                     " { return tex2DARRAY(layers, float3(uv, 1)) + texRECT(rect, uv * 64); }",
                     "spirvf", "main_f"));
    ASSERT_EQ(l.samplers.size(), 2u);
    for (const SamplerBinding& s : l.samplers) {
        EXPECT_EQ(s.dim, SamplerDim::Dim2D) << s.name;
        EXPECT_EQ(s.arrayed, s.name == "layers") << s.name;
        EXPECT_FALSE(s.depth);
    }
}

TEST(SpirvLayout, SamplerArraysAreOneBindingWithACount) {
    // `sampler2D layers[3]` is one combined-image-sampler binding of 3 descriptors.
    ModuleLayout l = readModuleLayout(
        compileSpirv("float4 main_f(float2 uv : TEXCOORD0, uniform sampler2D layers[3],"
                     " uniform sampler2D one) : COLOR"
                     " { return tex2D(layers[0], uv) + tex2D(layers[2], uv) + tex2D(one, uv); }",
                     "spirvf", "main_f"));
    ASSERT_EQ(l.samplers.size(), 2u);
    for (const SamplerBinding& s : l.samplers) {
        EXPECT_EQ(s.dim, SamplerDim::Dim2D) << s.name;
        EXPECT_EQ(s.count, s.name == "layers" ? 3u : 1u) << s.name;
        EXPECT_EQ(s.isArray, s.name == "layers") << s.name;
    }
}

TEST(SpirvLayout, CubeArrayAndBufferSamplers) {
    // cgc's SPIR-V: a samplerCUBEARRAY is a combined image sampler of a Cube, Arrayed = 1
    // image; a samplerBUF is the bare Dim Buffer image (Sampled = 1): a uniform texel buffer.
    ModuleLayout l = readModuleLayout(compileSpirv(
        "float4 main_f(float2 uv : TEXCOORD0, uniform samplerCUBEARRAY cubes,"
        " uniform samplerBUF buf, uniform sampler2D plain) : COLOR"
        " { return texCUBEARRAY(cubes, float4(1, 0, 0, 1)) + texBUF(buf, int(uv.x * 4))"
        " + tex2D(plain, uv); }",
        "spirvf", "main_f"));
    ASSERT_EQ(l.samplers.size(), 3u);
    std::set<uint32_t> bindings;
    for (const SamplerBinding& s : l.samplers) {
        bindings.insert(s.binding);
        EXPECT_EQ(s.set, 1u) << s.name;
        EXPECT_FALSE(s.depth) << s.name;
        EXPECT_FALSE(s.multisampled) << s.name;
        EXPECT_EQ(s.count, 1u) << s.name;
        if (s.name == "cubes") {
            EXPECT_EQ(s.dim, SamplerDim::Cube);
            EXPECT_TRUE(s.arrayed);
            EXPECT_FALSE(s.texelBuffer());
        } else if (s.name == "buf") {
            EXPECT_EQ(s.dim, SamplerDim::Buffer);
            EXPECT_FALSE(s.arrayed);
            EXPECT_TRUE(s.texelBuffer());
        } else {
            EXPECT_EQ(s.name, "plain");
            EXPECT_EQ(s.dim, SamplerDim::Dim2D);
            EXPECT_FALSE(s.texelBuffer());
        }
    }
    EXPECT_EQ(bindings.size(), 3u); // distinct bindings
}

// A hand-assembled module: `glslang -V` spells GLSL's samplerBuffer as an OpTypeSampledImage of
// a Dim Buffer image (SPIR-V 1.0), which is a uniform texel buffer too; a storage texel buffer
// (imageBuffer: Sampled = 2) is not a sampler and is not reported.
std::vector<uint32_t> bufferModule(bool wrapInSampledImage, uint32_t sampled) {
    std::vector<uint32_t> w = {spv::MagicNumber, 0x00010000, 0, 100, 0};
    auto op = [&w](spv::Op o, std::initializer_list<uint32_t> operands) {
        w.push_back(uint32_t(operands.size() + 1) << 16 | uint32_t(o));
        w.insert(w.end(), operands);
    };
    const uint32_t kFloat = 1, kImage = 2, kSampled = 3, kPtr = 4, kVar = 5, kLoaded = 6;
    // OpName %5 "buf" ("buf\0" is one word).
    op(spv::OpName, {kVar, uint32_t('b') | uint32_t('u') << 8 | uint32_t('f') << 16});
    op(spv::OpDecorate, {kVar, uint32_t(spv::DecorationDescriptorSet), 1});
    op(spv::OpDecorate, {kVar, uint32_t(spv::DecorationBinding), 3});
    op(spv::OpTypeFloat, {kFloat, 32});
    op(spv::OpTypeImage,
       {kImage, kFloat, uint32_t(spv::DimBuffer), 0, 0, 0, sampled,
        uint32_t(sampled == 2 ? spv::ImageFormatRgba32f : spv::ImageFormatUnknown)});
    uint32_t varType = kImage;
    if (wrapInSampledImage) {
        op(spv::OpTypeSampledImage, {kSampled, kImage});
        varType = kSampled;
    }
    op(spv::OpTypePointer, {kPtr, uint32_t(spv::StorageClassUniformConstant), varType});
    op(spv::OpVariable, {kPtr, kVar, uint32_t(spv::StorageClassUniformConstant)});
    op(spv::OpLoad, {varType, kLoaded, kVar});
    return w;
}

TEST(SpirvLayout, GlslangSamplerBufferIsATexelBuffer) {
    for (bool wrapped : {true, false}) {
        ModuleLayout l = readModuleLayout(bufferModule(wrapped, 1));
        ASSERT_EQ(l.samplers.size(), 1u) << wrapped;
        const SamplerBinding& s = l.samplers[0];
        EXPECT_EQ(s.name, "buf");
        EXPECT_EQ(s.set, 1u);
        EXPECT_EQ(s.binding, 3u);
        EXPECT_EQ(s.dim, SamplerDim::Buffer);
        EXPECT_TRUE(s.texelBuffer());
    }
    EXPECT_TRUE(readModuleLayout(bufferModule(false, 2)).samplers.empty());
}

} // namespace
} // namespace cgrender
