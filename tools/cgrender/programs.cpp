// Compiles Cg through cgc (and for the GLSL path, glslang); see programs.h.
//
// GLSL path details: cgc's GLSL has loose `uniform` declarations, which Vulkan GLSL forbids;
// glslang's relaxed Vulkan rules gather them into one default uniform block, placed here at
// binding 0 of the stage's set like cgc's own cgc_Uniforms. Samplers keep cgc's binding when
// it emitted one (layout(binding = N) from register(sN)), otherwise glslang assigns free
// bindings; either way the renderer reads the bindings back from the module.
#include "programs.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace cgrender {

namespace {

const char* kBuiltinVertexProgram = R"(
void main_v(float4 position : POSITION,
            float4 texcoord : TEXCOORD0,
            out float4 oPosition : POSITION,
            out float4 oTexcoord : TEXCOORD0)
{
    oPosition = position;
    oTexcoord = texcoord;
}
)";

} // namespace

const char* builtinVertexProgram() {
    return kBuiltinVertexProgram;
}

namespace {

void initGlslang() {
    static const bool done = [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
        return true;
    }();
    (void)done;
}

// `cgcGlsl`: cgc's GLSL, compiled under glslang's relaxed Vulkan rules into `set` (see the
// top of this file); otherwise cgrender's own Vulkan GLSL, compiled as written.
std::vector<uint32_t> glslToSpirv(const std::string& glsl, EShLanguage stage, uint32_t set,
                                  const std::string& what, bool cgcGlsl = true) {
    initGlslang();
    glslang::TShader shader(stage);
    const char* src = glsl.c_str();
    shader.setStrings(&src, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    if (cgcGlsl) {
        shader.setEnvInputVulkanRulesRelaxed();
        shader.setGlobalUniformBlockName("cgc_Uniforms");
        shader.setGlobalUniformSet(set);
        shader.setGlobalUniformBinding(0);
        shader.setResourceSetBinding({std::to_string(set)});
        shader.setAutoMapBindings(true);
        // Binding 0 is the uniform block's; samplers start at 1 as in cgc's SPIR-V.
        shader.setShiftBinding(glslang::EResTexture, 1);
        shader.setShiftBinding(glslang::EResSampler, 1);
        shader.setAutoMapLocations(true);
    }
    auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 450, false, messages))
        throw std::runtime_error(std::string("glslang rejected ") + (cgcGlsl ? "cgc's " : "") +
                                 "GLSL for " + what + ":\n" + shader.getInfoLog() + "\n" + glsl);
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages) || !program.mapIO())
        throw std::runtime_error(std::string("glslang could not link ") +
                                 (cgcGlsl ? "cgc's " : "") + "GLSL for " + what + ":\n" +
                                 program.getInfoLog());
    std::vector<uint32_t> words;
    glslang::SpvOptions options;
    options.generateDebugInfo = false;
    options.disableOptimizer = true;
    glslang::GlslangToSpv(*program.getIntermediate(stage), words, &options);
    // cgc validates its own SPIR-V; glslang's output for cgc's GLSL is checked the same way.
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
    std::string problems;
    tools.SetMessageConsumer(
        [&](spv_message_level_t, const char*, const spv_position_t& pos, const char* msg) {
            problems += "word " + std::to_string(pos.index) + ": " + msg + "\n";
        });
    if (!tools.Validate(words))
        throw std::runtime_error("glslang's SPIR-V for " + what + " does not validate:\n" +
                                 problems);
    return words;
}

} // namespace

std::vector<uint32_t> compileVulkanGlsl(const std::string& glsl, bool vertex,
                                        const std::string& what) {
    return glslToSpirv(glsl, vertex ? EShLangVertex : EShLangFragment, 0, what, false);
}

namespace {

CompiledStage compileAnyStage(const std::string& file, const std::string& entry, bool vertex,
                              bool geometry, CompilePath path, bool optimize, int glslVersion) {
    cgc::CompileOptions opts;
    opts.entry = entry;
    opts.optimizationLevel = optimize ? 3 : 0; // cgrender -O is cgc -O3 (docs/optimization.md)
    if (path == CompilePath::Spirv) {
        opts.profile = geometry ? "spirvg" : vertex ? "spirvv" : "spirvf";
        opts.optimize = optimize && !geometry; // -O is for spirvv / spirvf
    } else {
        opts.profile = geometry ? "glslg" : vertex ? "glslv" : "glslf";
        opts.profileOptions.push_back("version=" + std::to_string(glslVersion));
    }
    std::string name = file.empty() ? "<builtin-vs>" : file;
    cgc::CompileResult r = file.empty() ? cgc::compileSource(kBuiltinVertexProgram, name, opts)
                                        : cgc::compileFile(file, opts);
    if (!r.diagnosticText.empty()) std::fputs(r.diagnosticText.c_str(), stderr);
    std::string what = name + " (" + opts.profile + ", entry " + entry + ")";
    if (!r.success) throw std::runtime_error("compiling " + what + " failed");

    CompiledStage out;
    out.vertex = vertex;
    out.geometry = geometry;
    out.descriptorSet = geometry ? 2 : vertex ? 0 : 1;
    out.reflection = r.reflection;
    EShLanguage stage = geometry ? EShLangGeometry : vertex ? EShLangVertex : EShLangFragment;
    out.spirv = path == CompilePath::Spirv ? r.spirv
                                           : glslToSpirv(r.output, stage, out.descriptorSet, what);
    if (out.spirv.empty()) throw std::runtime_error("compiling " + what + " produced no code");
    out.layout = readModuleLayout(out.spirv);
    for (const UniformBlock& b : out.layout.blocks)
        if (b.set != out.descriptorSet || b.binding != 0)
            throw std::runtime_error(what + ": uniform block at set " + std::to_string(b.set) +
                                     " binding " + std::to_string(b.binding) + ", expected set " +
                                     std::to_string(out.descriptorSet) + " binding 0");
    for (const SamplerBinding& s : out.layout.samplers)
        if (s.set != out.descriptorSet)
            throw std::runtime_error(what + ": sampler " + s.name + " in set " +
                                     std::to_string(s.set));
    return out;
}

} // namespace

CompiledStage compileStage(const std::string& file, const std::string& entry, bool vertex,
                           CompilePath path, bool optimize, int glslVersion) {
    return compileAnyStage(file, entry, vertex, false, path, optimize, glslVersion);
}

CompiledStage compileGeometryStage(const std::string& file, const std::string& entry,
                                   CompilePath path, bool optimize, int glslVersion) {
    if (path == CompilePath::Glsl && glslVersion < 410)
        throw std::runtime_error("a geometry program on the GLSL path needs glsl:410 or later "
                                 "(its varyings link by location; docs/geometry.md)");
    return compileAnyStage(file, entry, false, true, path, optimize, glslVersion);
}

} // namespace cgrender
