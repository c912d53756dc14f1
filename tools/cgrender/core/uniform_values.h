// Fills a stage's uniform block: --set values, conventional scene names, Cg defaults.
//
// Design note: a uniform's value comes from the first of
//   1. a setting (`--set NAME=v,...` or a scene file `set`), NAME being the Cg name of the
//      uniform or a path into it (`IN.video_size`, `light.col[1]`, `weights[2]`);
//   2. the scene, when its Cg name is a conventional one (scene_math.h);
//   3. its Cg default value (`uniform float3 Kd = {...}`, from cgc's reflection);
// and otherwise stays zero, with a warning. Values are written in Cg order: matrices row by
// row, arrays element by element, structs member by member. Names are matched through cgc's
// reflection (Cg name -> emitted name) and then the module's own layout (spirv_layout.h), so
// both compile paths are filled by the same code.
#pragma once

#include "cgc/compiler.h"
#include "core/scene_math.h"
#include "core/spirv_layout.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace cgrender {

struct UniformSetting {
    std::string name;
    std::vector<float> values;
    // NAME=@SCENE_NAME: the value of a conventional scene name instead of numbers, e.g.
    // texViewProj=@lightViewProj when a program wants the projector matrix without the bias.
    std::string alias;
};

struct UniformFillReport {
    std::vector<std::string> warnings; // unset uniforms
    std::vector<std::string> errors;   // a setting with the wrong number of values ...
    std::set<std::string> usedSettings;
    std::set<std::string> sceneBound; // Cg names taken from the scene
};

// Writes every leaf of `block` into `buffer` (resized to block.size, zero-filled first).
void fillUniformBlock(const cgc::Reflection& reflection, const UniformBlock& block,
                      const std::vector<UniformSetting>& settings, const SceneState& scene,
                      std::vector<uint8_t>& buffer, UniformFillReport& report);

// Parses "NAME=v,v,..." or "NAME=@SCENE_NAME" (a --set argument); false and `error` when
// malformed.
bool parseSetting(const std::string& text, UniformSetting& out, std::string& error);

} // namespace cgrender
