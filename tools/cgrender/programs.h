// Compiling a Cg program for cgrender, by either path:
//   spirv -- cgc's SPIR-V backend (profiles spirvv/spirvf), the words used as they are;
//   glsl  -- cgc's GLSL backend (glslv/glslf, version=450), then glslang to SPIR-V for Vulkan.
// The second path checks the GLSL backend on a real driver: both must render the same image.
#pragma once

#include "cgc/compiler.h"
#include "core/spirv_layout.h"

#include <string>
#include <vector>

namespace cgrender {

// Gl: cgc's GLSL run by an OpenGL driver (gl_renderer.h), not through this file.
enum class CompilePath { Spirv, Glsl, Gl };

struct CompiledStage {
    bool vertex = true;
    bool geometry = false;
    std::vector<uint32_t> spirv;
    cgc::Reflection reflection; // cgc's (Cg names, semantics, locations, defaults)
    ModuleLayout layout;        // from the final SPIR-V (block offsets, sampler bindings)
    uint32_t descriptorSet = 0; // the set this stage's resources live in (0 vertex, 1 fragment)
};

// The Cg source of cgrender's built-in pass-through vertex program (entry main_v): POSITION
// and TEXCOORD0 copied through, so a fragment program can be drawn on the clip-space quad.
const char* builtinVertexProgram();

// Compiles FILE:ENTRY (an empty file: the built-in pass-through vertex program). Prints cgc's
// diagnostics to stderr; throws std::runtime_error when the compile fails. `glslVersion`: the
// desktop GLSL version of the GLSL path (glslang compiles it under relaxed Vulkan rules).
CompiledStage compileStage(const std::string& file, const std::string& entry, bool vertex,
                           CompilePath path, bool optimize, int glslVersion = 450);

// A geometry program (spirvg, or glslg + glslang at version >= 410 so that its varyings carry
// locations); its resources live in set 2 (docs/geometry.md).
CompiledStage compileGeometryStage(const std::string& file, const std::string& entry,
                                   CompilePath path, bool optimize, int glslVersion = 450);

// cgrender's own helper shaders (Vulkan GLSL 4.50, e.g. the multisample texture fill): glslang
// to SPIR-V 1.0, validated; throws std::runtime_error naming `what` on an error.
std::vector<uint32_t> compileVulkanGlsl(const std::string& glsl, bool vertex,
                                        const std::string& what);

} // namespace cgrender
