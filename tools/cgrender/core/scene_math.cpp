#include "core/scene_math.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include <charconv>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace cgrender {

glm::mat4 Camera::view() const {
    return glm::lookAtRH(position, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

namespace {

// The light is a square projector: its projection uses aspect 1 whether it serves
// texViewProj / lightViewProj or is the camera of a pass (a shadow map rendered from the
// light must agree with the matrix that later reads it).
constexpr float kLightAspect = 1.0f;

glm::mat4 lightView(const SceneState& s) {
    return s.light.camera.view();
}
glm::mat4 lightProj(const SceneState& s) {
    return s.light.camera.projection(kLightAspect);
}

const Camera& passCamera(const SceneState& s) {
    return s.viewFromLight ? s.light.camera : s.eye;
}
glm::mat4 passView(const SceneState& s) {
    return passCamera(s).view();
}
glm::mat4 passProj(const SceneState& s) {
    return s.viewFromLight ? lightProj(s) : s.eye.projection(s.aspect);
}

// Clip x, y from -w..w to 0..w; z (already 0..w) and w unchanged.
glm::mat4 textureBias() {
    glm::mat4 b(1.0f);
    b[0][0] = 0.5f;
    b[1][1] = 0.5f;
    b[3][0] = 0.5f;
    b[3][1] = 0.5f;
    return b;
}

glm::vec3 toObject(const SceneState& s, const glm::vec3& worldPos) {
    const glm::vec4 p = glm::inverse(s.world) * glm::vec4(worldPos, 1.0f);
    return glm::vec3(p) / p.w;
}

enum class Kind { Matrix, Vector };

struct Entry {
    Kind kind;
    glm::mat4 (*matrix)(const SceneState&) = nullptr;
    glm::vec3 (*vector)(const SceneState&) = nullptr;
};

const std::unordered_map<std::string, Entry>& table() {
    static const std::unordered_map<std::string, Entry> t = [] {
        std::unordered_map<std::string, Entry> m;
        const auto mat = [&](std::initializer_list<const char*> names,
                             glm::mat4 (*f)(const SceneState&)) {
            for (const char* n : names) m[n] = Entry{Kind::Matrix, f, nullptr};
        };
        const auto vec = [&](std::initializer_list<const char*> names,
                             glm::vec3 (*f)(const SceneState&)) {
            for (const char* n : names) m[n] = Entry{Kind::Vector, nullptr, f};
        };
        mat({"modelViewProj", "ModelViewProj", "modelViewProjection", "worldViewProj",
             "WorldViewProj", "mvp", "MVP"},
            [](const SceneState& s) { return passProj(s) * passView(s) * s.world; });
        static const char* const worldNames[] = {"worldMatrix",  "world",        "World",
                                                 "modelToWorld", "ModelToWorld", "model",
                                                 "modelMatrix"};
        for (const char* n : worldNames) {
            mat({n}, [](const SceneState& s) { return s.world; });
            m[std::string(n) + "_IT"] = Entry{
                Kind::Matrix,
                [](const SceneState& s) { return glm::transpose(glm::inverse(s.world)); }, nullptr};
        }
        mat({"worldInverseTranspose"},
            [](const SceneState& s) { return glm::transpose(glm::inverse(s.world)); });
        mat({"worldInverse", "worldMatrixInverse"},
            [](const SceneState& s) { return glm::inverse(s.world); });
        mat({"view", "viewMatrix"}, [](const SceneState& s) { return passView(s); });
        mat({"proj", "projection", "projMatrix"}, [](const SceneState& s) { return passProj(s); });
        mat({"viewProj"}, [](const SceneState& s) { return passProj(s) * passView(s); });
        mat({"modelView", "modelViewMatrix"},
            [](const SceneState& s) { return passView(s) * s.world; });
        mat({"modelView_IT", "modelViewIT"}, [](const SceneState& s) {
            return glm::transpose(glm::inverse(passView(s) * s.world));
        });
        mat({"texViewProj", "textureViewProj", "lightViewProj_tex"},
            [](const SceneState& s) { return textureBias() * lightProj(s) * lightView(s); });
        mat({"lightViewProj"}, [](const SceneState& s) { return lightProj(s) * lightView(s); });
        mat({"screenTexViewProj"},
            [](const SceneState& s) { return textureBias() * passProj(s) * passView(s); });

        vec({"eyePosition", "eyePos", "cameraPosition"},
            [](const SceneState& s) { return passCamera(s).position; });
        vec({"eyePositionObject"},
            [](const SceneState& s) { return toObject(s, passCamera(s).position); });
        vec({"lightPosition", "lightPos"},
            [](const SceneState& s) { return s.light.camera.position; });
        vec({"lightPositionObject"},
            [](const SceneState& s) { return toObject(s, s.light.camera.position); });
        vec({"lightColor"}, [](const SceneState& s) { return s.light.color; });
        vec({"globalAmbient", "ambientColor", "ambient"},
            [](const SceneState& s) { return s.light.globalAmbient; });
        return m;
    }();
    return t;
}

bool parseFloat(const std::string& text, float& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first; // from_chars takes no leading '+'
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last && first != last && std::isfinite(out);
}

bool parseFloats(const std::string& text, std::vector<float>& out) {
    out.clear();
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        float f = 0.0f;
        if (!parseFloat(
                text.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                f))
            return false;
        out.push_back(f);
        if (comma == std::string::npos) return true;
        start = comma + 1;
    }
}

} // namespace

std::optional<std::vector<float>> conventionalUniform(const std::string& name, int rows,
                                                      int columns, const SceneState& scene) {
    const auto& t = table();
    const auto it = t.find(name);
    if (it == t.end()) return std::nullopt;
    const Entry& e = it->second;
    if (e.kind == Kind::Matrix) {
        if (rows < 3 || rows > 4 || columns < 3 || columns > 4) return std::nullopt;
        const glm::mat4 m = e.matrix(scene);
        std::vector<float> out(static_cast<size_t>(rows * columns));
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) out[static_cast<size_t>(r * columns + c)] = m[c][r];
        return out;
    }
    if (rows != 1 || columns < 3 || columns > 4) return std::nullopt;
    const glm::vec3 v = e.vector(scene);
    std::vector<float> out{v.x, v.y, v.z};
    if (columns == 4) out.push_back(1.0f);
    return out;
}

std::optional<glm::mat4> parseTransform(const std::string& spec, std::string& error) {
    std::istringstream in(spec);
    std::string token;
    glm::mat4 result(1.0f);
    std::vector<float> values;
    while (in >> token) {
        const size_t eq = token.find('=');
        if (eq == std::string::npos) {
            error = "transform: expected name=values, got '" + token + "'";
            return std::nullopt;
        }
        const std::string op = token.substr(0, eq);
        const std::string args = token.substr(eq + 1);
        if (op != "rotate" && op != "translate" && op != "scale") {
            error = "transform: unknown operation '" + op + "' (rotate, translate, scale)";
            return std::nullopt;
        }
        if (!parseFloats(args, values)) {
            error = "transform: '" + token + "': values must be comma-separated numbers";
            return std::nullopt;
        }
        glm::mat4 step(1.0f);
        if (op == "rotate") {
            if (values.size() != 4) {
                error = "transform: '" + token + "': rotate takes degrees,x,y,z";
                return std::nullopt;
            }
            const glm::vec3 axis(values[1], values[2], values[3]);
            if (glm::length(axis) < 1e-12f) {
                error = "transform: '" + token + "': rotation axis is zero";
                return std::nullopt;
            }
            step = glm::rotate(glm::mat4(1.0f), glm::radians(values[0]), glm::normalize(axis));
        } else if (op == "translate") {
            if (values.size() != 3) {
                error = "transform: '" + token + "': translate takes x,y,z";
                return std::nullopt;
            }
            step = glm::translate(glm::mat4(1.0f), glm::vec3(values[0], values[1], values[2]));
        } else {
            for (float f : values) {
                if (f == 0.0f) {
                    error = "transform: '" + token + "': scale factors must be nonzero";
                    return std::nullopt;
                }
            }
            if (values.size() == 1) {
                step = glm::scale(glm::mat4(1.0f), glm::vec3(values[0]));
            } else if (values.size() == 3) {
                step = glm::scale(glm::mat4(1.0f), glm::vec3(values[0], values[1], values[2]));
            } else {
                error = "transform: '" + token + "': scale takes s or x,y,z";
                return std::nullopt;
            }
        }
        result = step * result;
    }
    return result;
}

} // namespace cgrender
