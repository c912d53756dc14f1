// Rules shared by the Vulkan and OpenGL renderers (scene_bindings.h).
#include "scene_bindings.h"

#include "core/mesh.h"

#include <cstddef>
#include <vector>

namespace cgrender {

std::optional<MeshAttribute> meshAttributeFor(int location) {
    switch (location) {
    case 0:
        return MeshAttribute{offsetof(Vertex, position), 4};
    case 2:
        return MeshAttribute{offsetof(Vertex, normal), 3};
    case 3:
    case 4:
        return MeshAttribute{offsetof(Vertex, color), 4};
    case 14:
        return MeshAttribute{offsetof(Vertex, tangent), 3};
    case 15:
        return MeshAttribute{offsetof(Vertex, binormal), 3};
    default:
        if (location >= 8 && location <= 13) return MeshAttribute{offsetof(Vertex, texcoord), 4};
        return std::nullopt;
    }
}

TextureKind textureKindOf(const SamplerBinding& s) {
    if (s.multisampled && s.dim == SamplerDim::Dim2D) return TextureKind::Tex2DMS;
    switch (s.dim) {
    case SamplerDim::Dim1D:
        return TextureKind::Tex1D;
    case SamplerDim::Dim3D:
        return TextureKind::Tex3D;
    case SamplerDim::Cube:
        return TextureKind::Cube;
    case SamplerDim::Buffer:
        return TextureKind::Buffer;
    default:
        return TextureKind::Tex2D;
    }
}

const char* textureKindName(TextureKind k) {
    switch (k) {
    case TextureKind::Tex1D:
        return "1D";
    case TextureKind::Tex2D:
        return "2D";
    case TextureKind::Tex3D:
        return "3D";
    case TextureKind::Cube:
        return "cube";
    case TextureKind::Buffer:
        return "buffer";
    case TextureKind::Tex2DMS:
        return "2D multisample";
    }
    return "?";
}

std::string textureSpecFor(const Scene& scene, const Pass& pass, const cgc::Reflection& reflection,
                           const SamplerBinding& s, uint32_t element,
                           std::set<std::string>& matched,
                           const std::function<void(const std::string&)>& warn) {
    std::string cgName = s.name;
    for (const auto& r : reflection.samplers)
        if (r.glslName == s.name) cgName = r.cgName;
    std::vector<std::string> names;
    if (s.isArray) {
        std::string k = "[" + std::to_string(element) + "]";
        names = {cgName + k, s.name + k};
    }
    names.push_back(cgName);
    names.push_back(s.name);
    for (const std::string& n : names)
        for (const auto* list : {&pass.textures, &scene.textures})
            for (const TextureBinding& b : *list)
                if (b.sampler == n) {
                    matched.insert(b.sampler);
                    return b.spec;
                }
    TextureKind k = textureKindOf(s);
    std::string shown = s.isArray ? cgName + "[" + std::to_string(element) + "]" : cgName;
    warn("sampler '" + shown + "' has no texture; using " + defaultTextureSpec(k, s.arrayed));
    return defaultTextureSpec(k, s.arrayed);
}

SceneState drawState(const Scene& scene, const Pass& pass, const Draw& draw, uint32_t width,
                     uint32_t height) {
    SceneState state;
    state.eye = scene.eye;
    state.light = scene.light;
    state.aspect = float(width) / float(height);
    state.viewFromLight = pass.fromLight;
    state.world = draw.world;
    return state;
}

std::vector<UniformSetting> drawSettings(const Scene& scene, const Pass& pass, const Draw& draw) {
    std::vector<UniformSetting> settings = scene.sets;
    for (const auto* list : {&pass.sets, &draw.sets, &scene.overrides})
        settings.insert(settings.end(), list->begin(), list->end());
    return settings;
}

} // namespace cgrender
