// What both renderers (Vulkan, renderer.cpp; OpenGL, gl_renderer.cpp) decide the same way:
// which mesh field feeds a vertex input, which texture a sampler gets, and what kind of
// texture a sampler reads.
//
// Design note: the two renderers must draw the same picture from the same scene, so every
// rule that does not depend on the graphics API lives here once; a renderer only translates
// the answer into its API's objects.
#pragma once

#include "cgc/compiler.h"
#include "core/scene_file.h"
#include "core/spirv_layout.h"
#include "core/textures.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>

namespace cgrender {

// Where a vertex input at `location` (cgc's location of its semantic, docs/semantics.md)
// reads from the mesh's Vertex: a byte offset and a float count. POSITION 0, NORMAL 2,
// COLOR0/1 3/4, TEXCOORD0-5 8-13 (all the mesh's texcoord), TANGENT 14, BINORMAL 15;
// nullopt for anything else.
struct MeshAttribute {
    uint32_t offset = 0;
    int components = 4;
};
std::optional<MeshAttribute> meshAttributeFor(int location);

// The texture kind a sampler reads: its Dim, and for a 2D image with MS = 1 (sampler2DMS,
// sampler2DMSARRAY, samplerRBUF) a multisample texture.
TextureKind textureKindOf(const SamplerBinding& s);
const char* textureKindName(TextureKind k);

// The texture spec bound to element `element` of sampler `s` of a stage with `reflection`:
// the pass's binding, else the scene's, else the default for its type (reported through
// `warn`). Element k of an array of samplers takes the texture named `NAME[k]`, else the one
// named `NAME`. Bindings that matched are added to `matched`.
std::string textureSpecFor(const Scene& scene, const Pass& pass, const cgc::Reflection& reflection,
                           const SamplerBinding& s, uint32_t element,
                           std::set<std::string>& matched,
                           const std::function<void(const std::string&)>& warn);

// The scene state a draw of `pass` sees (camera, light, its world matrix) on a target of
// `width` x `height`.
SceneState drawState(const Scene& scene, const Pass& pass, const Draw& draw, uint32_t width,
                     uint32_t height);

// The settings of a draw in the order they apply, later ones winning: the scene's, the pass's,
// the draw's, then the command line's (Scene::overrides).
std::vector<UniformSetting> drawSettings(const Scene& scene, const Pass& pass, const Draw& draw);

} // namespace cgrender
