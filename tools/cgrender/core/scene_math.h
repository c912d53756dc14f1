// Default camera, light and object transforms, and the conventional uniform names that
// cgrender binds from them (computed with GLM).
//
// Design note: Cg programs of the book (and of most Cg samples) name their matrices and light
// parameters by convention (modelViewProj, worldMatrix_IT, lightPosition, ...). The renderer
// asks conventionalUniform() for every uniform the programs declare; a name it knows gets a
// value from the scene, anything else must come from --set or the uniform's default.
//
// Conventions, chosen to match an OpenGL application of Cg's era:
// * Matrices are returned in **Cg order**: row 0 first, each row's elements in column order, so
//   mul(M, v) with M = modelViewProj transforms an object-space column vector to clip space.
//   (The GLM matrices are column-major; the conversion transposes.)
// * Clip space: y up; depth range 0..w (Vulkan's, GLM_FORCE_DEPTH_ZERO_TO_ONE semantics), so
//   nothing in front of the near plane is clipped away by a -w..w assumption.
// * "view" below is the camera of the pass: either the eye camera or the light (a pass that
//   renders a shadow map looks from the light).
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cgrender {

struct Camera {
    glm::vec3 position{0.0f, 1.2f, 3.6f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 40.0f;
    float nearPlane = 0.5f;
    float farPlane = 20.0f;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const; // right-handed, depth 0..1, y up in clip space
};

struct Light {
    // The light doubles as a spot/projector camera for texViewProj and shadow passes.
    Camera camera{glm::vec3(2.5f, 4.0f, 2.5f),
                  glm::vec3(0.0f),
                  glm::vec3(0.0f, 1.0f, 0.0f),
                  50.0f,
                  1.0f,
                  12.0f};
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    glm::vec3 globalAmbient{0.1f, 0.1f, 0.1f};
};

struct SceneState {
    Camera eye;
    Light light;
    float aspect = 1.0f;        // width / height of the render target
    bool viewFromLight = false; // the pass renders from the light's camera
    glm::mat4 world{1.0f};      // object -> world of the draw being rendered
};

// Cg-order floats of a conventional uniform, or nullopt when `name` is not one.
// Recognised names (case-sensitive; a name is matched whole):
//   modelViewProj ModelViewProj modelViewProjection worldViewProj WorldViewProj mvp MVP
//       -> proj * view * world
//   worldMatrix world World modelToWorld ModelToWorld model modelMatrix -> world
//   <any of those world names>_IT, worldInverseTranspose -> transpose(inverse(world))
//   worldInverse, worldMatrixInverse -> inverse(world)
//   view viewMatrix, proj projection projMatrix, viewProj -> ...
//   modelView modelViewMatrix -> view * world; modelView_IT, modelViewIT -> its inverse-transpose
//   eyePosition eyePos cameraPosition -> eye position in world space (float3)
//   eyePositionObject -> eye position in object space (float3)
//   lightPosition lightPos -> light position, world space (float3)
//   lightPositionObject -> light position in object space (float3)
//   lightColor -> float3; globalAmbient ambientColor ambient -> float3
//   texViewProj textureViewProj lightViewProj_tex -> bias * lightProj * lightView, where bias
//       maps x, y from -1..1 to 0..1 (and leaves z, w): the book's projective-texture matrix
//   screenTexViewProj -> bias * proj * view of the pass camera: a world point's texcoords in
//       a target rendered by an earlier pass from the same camera (volume ray casting)
//   lightViewProj -> lightProj * lightView (no bias)
// "view"/"proj" (and the eye position) are those of the pass camera: the eye with aspect
// scene.aspect, or, when viewFromLight, the light camera. The light's projection always uses
// aspect 1 (a square projector / shadow map), so a pass rendered from the light and the
// texViewProj / lightViewProj that later read its result agree.
// `rows` x `columns` is the shape of the program's uniform: 4 x 4 for float4x4, 1 x 3 for a
// float3, 1 x 1 for a scalar. A float4 position gets w = 1, a float3x3 matrix the upper-left
// 3x3; a shape the name cannot fill (a float2 lightPosition, a float4 for a matrix) returns
// nullopt. Matrices accept 3 or 4 rows by 3 or 4 columns (the top-left block of the 4x4);
// vectors accept 1 x 3 or 1 x 4; anything else (scalars included) is nullopt. The result has
// rows * columns floats.
std::optional<std::vector<float>> conventionalUniform(const std::string& name, int rows,
                                                      int columns, const SceneState& scene);

// Parses an object transform such as "rotate=30,0,1,0 translate=0,-1,0 scale=2" (applied in
// the order written, each to the result of the previous: translate last moves the rotated
// object). Operations: rotate=degrees,ax,ay,az (right-handed, any nonzero axis),
// translate=x,y,z, scale=s or scale=x,y,z (nonzero), separated by whitespace, plain decimal
// numbers. Empty string -> identity. Returns nullopt and sets `error` on a bad spec.
std::optional<glm::mat4> parseTransform(const std::string& spec, std::string& error);

} // namespace cgrender
