// Scene math: cameras, conventional uniforms (Cg order) and object transforms.
#include "core/scene_math.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace cgrender;

namespace {

// Cg's mul(M, v) on Cg-order floats: out[r] = sum_c M[r * columns + c] * v[c].
std::array<float, 4> mul(const std::vector<float>& m, const std::array<float, 4>& v) {
    EXPECT_EQ(m.size(), 16u);
    std::array<float, 4> out{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r] += m[r * 4 + c] * v[c];
    return out;
}
std::array<float, 4> point(glm::vec3 p) {
    return {p.x, p.y, p.z, 1.0f};
}
std::array<float, 4> direction(glm::vec3 d) {
    return {d.x, d.y, d.z, 0.0f};
}
glm::vec3 xyz(const std::array<float, 4>& v) {
    return {v[0], v[1], v[2]};
}

std::vector<float> get(const std::string& name, const SceneState& s, int rows = 4,
                       int columns = 4) {
    auto v = conventionalUniform(name, rows, columns, s);
    EXPECT_TRUE(v.has_value()) << name << " " << rows << "x" << columns;
    if (!v) return std::vector<float>(static_cast<size_t>(rows * columns), 0.0f);
    EXPECT_EQ(v->size(), static_cast<size_t>(rows * columns));
    return *v;
}

glm::mat4 transform(const std::string& spec) {
    std::string error;
    auto m = parseTransform(spec, error);
    EXPECT_TRUE(m.has_value()) << spec << ": " << error;
    return m ? *m : glm::mat4(1.0f);
}

glm::vec3 forward(const Camera& c) {
    return glm::normalize(c.target - c.position);
}

void expectNear(glm::vec3 a, glm::vec3 b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(Camera, ViewPutsTheCameraAtTheOriginLookingDownMinusZ) {
    const Camera c;
    const glm::mat4 v = c.view();
    expectNear(glm::vec3(v * glm::vec4(c.position, 1.0f)), glm::vec3(0.0f));
    const float d = glm::distance(c.position, c.target);
    expectNear(glm::vec3(v * glm::vec4(c.target, 1.0f)), glm::vec3(0.0f, 0.0f, -d));
}

TEST(Camera, ProjectionMapsNearToZeroAndFarToOneWithYUp) {
    const Camera c;
    const glm::mat4 p = c.projection(1.5f);
    glm::vec4 n = p * glm::vec4(0.0f, 0.0f, -c.nearPlane, 1.0f);
    glm::vec4 f = p * glm::vec4(0.0f, 0.0f, -c.farPlane, 1.0f);
    EXPECT_NEAR(n.z / n.w, 0.0f, 1e-6f);
    EXPECT_NEAR(f.z / f.w, 1.0f, 1e-6f);
    // The top of the frustum at distance 2 is y = 2 tan(fov / 2): clip y / w = 1 there.
    const float top = 2.0f * std::tan(glm::radians(c.fovYDegrees) / 2.0f);
    glm::vec4 t = p * glm::vec4(0.0f, top, -2.0f, 1.0f);
    EXPECT_NEAR(t.y / t.w, 1.0f, 1e-5f);
    // Aspect 1.5: the right edge is 1.5 times as far out as the top.
    glm::vec4 r = p * glm::vec4(1.5f * top, 0.0f, -2.0f, 1.0f);
    EXPECT_NEAR(r.x / r.w, 1.0f, 1e-5f);
}

TEST(ConventionalUniform, ModelViewProjCentresTheTarget) {
    SceneState s;
    s.aspect = 4.0f / 3.0f;
    const auto mvp = get("modelViewProj", s);
    const auto c = mul(mvp, point(s.eye.target));
    EXPECT_GT(c[3], 0.0f);
    EXPECT_NEAR(c[0] / c[3], 0.0f, 1e-5f);
    EXPECT_NEAR(c[1] / c[3], 0.0f, 1e-5f);
    EXPECT_GT(c[2] / c[3], 0.0f);
    EXPECT_LT(c[2] / c[3], 1.0f);
}

TEST(ConventionalUniform, ModelViewProjDepthRangeIsZeroToOne) {
    SceneState s;
    const auto mvp = get("modelViewProj", s);
    const glm::vec3 fwd = forward(s.eye);
    const auto n = mul(mvp, point(s.eye.position + s.eye.nearPlane * fwd));
    const auto f = mul(mvp, point(s.eye.position + s.eye.farPlane * fwd));
    EXPECT_NEAR(n[2] / n[3], 0.0f, 1e-5f);
    EXPECT_NEAR(f[2] / f[3], 1.0f, 1e-4f);
}

TEST(ConventionalUniform, ClipSpaceIsYUpAndXRight) {
    SceneState s;
    const auto mvp = get("modelViewProj", s);
    const auto above = mul(mvp, point({0.0f, 0.5f, 0.0f}));
    EXPECT_GT(above[1] / above[3], 0.1f);
    // The default camera looks towards -z from +z: world +x is to the right.
    const auto right = mul(mvp, point({0.5f, 0.0f, 0.0f}));
    EXPECT_GT(right[0] / right[3], 0.1f);
    EXPECT_NEAR(right[1] / right[3], 0.0f, 1e-5f);
}

TEST(ConventionalUniform, AllModelViewProjAliasesAgree) {
    SceneState s;
    s.world = transform("rotate=30,1,1,0 scale=2 translate=0.2,-0.3,0.4");
    const auto ref = get("modelViewProj", s);
    for (const char* n :
         {"ModelViewProj", "modelViewProjection", "worldViewProj", "WorldViewProj", "mvp", "MVP"})
        EXPECT_EQ(get(n, s), ref) << n;
}

TEST(ConventionalUniform, MatricesAreInCgRowMajorOrder) {
    SceneState s;
    s.world = transform("translate=1,2,3");
    const auto w = get("worldMatrix", s);
    // mul(worldMatrix, float4(p, 1)) = p + t: the translation is the last column.
    EXPECT_EQ(w[3], 1.0f);
    EXPECT_EQ(w[7], 2.0f);
    EXPECT_EQ(w[11], 3.0f);
    EXPECT_EQ(w[12], 0.0f);
    EXPECT_EQ(w[13], 0.0f);
    EXPECT_EQ(w[14], 0.0f);
    EXPECT_EQ(w[15], 1.0f);
    for (const char* n : {"world", "World", "modelToWorld", "ModelToWorld", "model", "modelMatrix"})
        EXPECT_EQ(get(n, s), w) << n;
}

TEST(ConventionalUniform, ModelViewProjIncludesTheWorldMatrix) {
    SceneState s;
    const glm::vec3 p(0.3f, -0.2f, 0.5f), t(0.5f, 0.25f, -1.0f);
    const auto withoutWorld = mul(get("modelViewProj", s), point(p + t));
    s.world = transform("translate=0.5,0.25,-1");
    const auto withWorld = mul(get("modelViewProj", s), point(p));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(withWorld[i], withoutWorld[i], 1e-5f);
    // viewProj leaves the world matrix out.
    const auto vp = mul(get("viewProj", s), point(p + t));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(vp[i], withoutWorld[i], 1e-5f);
}

TEST(ConventionalUniform, ViewAndProjComposeToViewProj) {
    SceneState s;
    s.aspect = 2.0f;
    const glm::vec3 p(0.1f, 0.7f, -0.4f);
    const auto viaParts = mul(get("proj", s), mul(get("view", s), point(p)));
    const auto vp = mul(get("viewProj", s), point(p));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(viaParts[i], vp[i], 1e-5f);
    EXPECT_EQ(get("projection", s), get("proj", s));
    EXPECT_EQ(get("projMatrix", s), get("proj", s));
    EXPECT_EQ(get("viewMatrix", s), get("view", s));
    // The view matrix takes the eye to the origin.
    expectNear(xyz(mul(get("view", s), point(s.eye.position))), glm::vec3(0.0f));
}

TEST(ConventionalUniform, WorldInverseTransposeByHand) {
    SceneState s;
    s.world = transform("scale=2,1,0.5");
    // For a diagonal scale the inverse-transpose is diag(1/2, 1, 2).
    const auto it = get("worldMatrix_IT", s);
    expectNear(xyz(mul(it, direction({1.0f, 1.0f, 1.0f}))), {0.5f, 1.0f, 2.0f});
    EXPECT_EQ(get("worldInverseTranspose", s), it);
    for (const char* n : {"world_IT", "World_IT", "modelToWorld_IT", "ModelToWorld_IT", "model_IT",
                          "modelMatrix_IT"})
        EXPECT_EQ(get(n, s), it) << n;
    // With a rotation: (R S)^-T = R S^-1 (R orthonormal), by hand.
    s.world = transform("scale=2,1,0.5 rotate=90,0,0,1");
    // R (90 deg about z) maps x -> y, y -> -x. n = (1, 1, 1): S^-1 n = (0.5, 1, 2) -> (-1, 0.5, 2).
    expectNear(xyz(mul(get("worldMatrix_IT", s), direction({1.0f, 1.0f, 1.0f}))),
               {-1.0f, 0.5f, 2.0f});
}

TEST(ConventionalUniform, InverseTransposeKeepsNormalsPerpendicular) {
    SceneState s;
    s.world = transform("rotate=35,1,2,3 scale=3,1,0.25 rotate=-20,0,1,0 translate=1,2,3");
    // A surface with normal n and tangent t (n . t = 0).
    const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 2.0f, -1.0f));
    const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0.3f, -0.5f, 0.8f)));
    const glm::vec3 wt = xyz(mul(get("worldMatrix", s), direction(t)));
    const glm::vec3 wn = xyz(mul(get("worldMatrix_IT", s), direction(n)));
    EXPECT_NEAR(glm::dot(glm::normalize(wt), glm::normalize(wn)), 0.0f, 1e-5f);
    // The plain world matrix does not (the test would be vacuous otherwise).
    const glm::vec3 wrong = xyz(mul(get("worldMatrix", s), direction(n)));
    EXPECT_GT(std::abs(glm::dot(glm::normalize(wt), glm::normalize(wrong))), 0.05f);
    // Same for modelView.
    const glm::vec3 vt = xyz(mul(get("modelView", s), direction(t)));
    const glm::vec3 vn = xyz(mul(get("modelView_IT", s), direction(n)));
    EXPECT_NEAR(glm::dot(glm::normalize(vt), glm::normalize(vn)), 0.0f, 1e-5f);
    EXPECT_EQ(get("modelViewIT", s), get("modelView_IT", s));
    EXPECT_EQ(get("modelViewMatrix", s), get("modelView", s));
}

TEST(ConventionalUniform, WorldInverseUndoesWorld) {
    SceneState s;
    s.world = transform("rotate=35,1,2,3 scale=3,1,0.25 translate=1,2,3");
    const glm::vec3 p(0.4f, -1.5f, 2.0f);
    const auto there = mul(get("worldMatrix", s), point(p));
    expectNear(xyz(mul(get("worldInverse", s), there)), p, 1e-4f);
    EXPECT_EQ(get("worldMatrixInverse", s), get("worldInverse", s));
}

TEST(ConventionalUniform, TexViewProjMapsTheLightTargetToTheTextureCentre) {
    SceneState s;
    const auto tvp = get("texViewProj", s);
    const auto c = mul(tvp, point(s.light.camera.target));
    ASSERT_GT(c[3], 0.0f);
    EXPECT_NEAR(c[0] / c[3], 0.5f, 1e-5f);
    EXPECT_NEAR(c[1] / c[3], 0.5f, 1e-5f);
    EXPECT_GT(c[2] / c[3], 0.0f);
    EXPECT_LT(c[2] / c[3], 1.0f);
    EXPECT_EQ(get("textureViewProj", s), tvp);
    EXPECT_EQ(get("lightViewProj_tex", s), tvp);
}

TEST(ConventionalUniform, TexViewProjIsBiasedLightViewProj) {
    SceneState s;
    const auto tvp = get("texViewProj", s);
    const auto lvp = get("lightViewProj", s);
    for (glm::vec3 p : {glm::vec3(0.3f, 0.1f, -0.2f), glm::vec3(-1.0f, 0.5f, 0.7f)}) {
        const auto t = mul(tvp, point(p));
        const auto l = mul(lvp, point(p));
        // x, y from -w..w to 0..w; z and w as they were.
        EXPECT_NEAR(t[0], 0.5f * l[0] + 0.5f * l[3], 1e-5f);
        EXPECT_NEAR(t[1], 0.5f * l[1] + 0.5f * l[3], 1e-5f);
        EXPECT_NEAR(t[2], l[2], 1e-5f);
        EXPECT_NEAR(t[3], l[3], 1e-5f);
    }
    // lightViewProj centres the light's target (unbiased) and is y up.
    const auto c = mul(lvp, point(s.light.camera.target));
    EXPECT_NEAR(c[0] / c[3], 0.0f, 1e-5f);
    EXPECT_NEAR(c[1] / c[3], 0.0f, 1e-5f);
    const auto up = mul(lvp, point(s.light.camera.target + glm::vec3(0.0f, 0.3f, 0.0f)));
    EXPECT_GT(up[1] / up[3], 0.0f);
}

TEST(ConventionalUniform, TexViewProjDoesNotDependOnTheWorldMatrix) {
    SceneState s;
    const auto before = get("texViewProj", s);
    s.world = transform("rotate=45,0,1,0 translate=3,0,0");
    EXPECT_EQ(get("texViewProj", s), before);
    EXPECT_EQ(get("lightViewProj", s), get("lightViewProj", SceneState{}));
}

TEST(ConventionalUniform, ViewFromLightUsesTheLightCamera) {
    SceneState s;
    s.viewFromLight = true;
    s.aspect = 1.0f;
    const auto mvp = get("modelViewProj", s);
    const auto c = mul(mvp, point(s.light.camera.target));
    EXPECT_NEAR(c[0] / c[3], 0.0f, 1e-5f);
    EXPECT_NEAR(c[1] / c[3], 0.0f, 1e-5f);
    // The shadow pass and the lookup matrix agree (same camera, same projection).
    EXPECT_EQ(get("viewProj", s), get("lightViewProj", s));
    const glm::vec3 fwd = forward(s.light.camera);
    const auto n = mul(mvp, point(s.light.camera.position + s.light.camera.nearPlane * fwd));
    EXPECT_NEAR(n[2] / n[3], 0.0f, 1e-5f);
    // And the eye camera does not give the same matrix.
    s.viewFromLight = false;
    EXPECT_NE(get("modelViewProj", s), mvp);
}

TEST(ConventionalUniform, PositionsAndColors) {
    SceneState s;
    s.light.color = {0.9f, 0.8f, 0.7f};
    s.light.globalAmbient = {0.05f, 0.1f, 0.15f};
    EXPECT_EQ(get("eyePosition", s, 1, 3), (std::vector<float>{0.0f, 1.2f, 3.6f}));
    EXPECT_EQ(get("eyePos", s, 1, 4), (std::vector<float>{0.0f, 1.2f, 3.6f, 1.0f}));
    EXPECT_EQ(get("cameraPosition", s, 1, 3), get("eyePosition", s, 1, 3));
    EXPECT_EQ(get("lightPosition", s, 1, 3), (std::vector<float>{2.5f, 4.0f, 2.5f}));
    EXPECT_EQ(get("lightPos", s, 1, 4), (std::vector<float>{2.5f, 4.0f, 2.5f, 1.0f}));
    EXPECT_EQ(get("lightColor", s, 1, 3), (std::vector<float>{0.9f, 0.8f, 0.7f}));
    for (const char* n : {"globalAmbient", "ambientColor", "ambient"})
        EXPECT_EQ(get(n, s, 1, 3), (std::vector<float>{0.05f, 0.1f, 0.15f})) << n;
}

TEST(ConventionalUniform, ObjectSpacePositionsUseTheInverseWorld) {
    SceneState s;
    s.world = transform("scale=2 translate=1,0,0");
    // world(p) = 2 p + (1, 0, 0), so object = (world - (1, 0, 0)) / 2.
    const auto eye = get("eyePositionObject", s, 1, 3);
    expectNear({eye[0], eye[1], eye[2]}, {-0.5f, 0.6f, 1.8f});
    const auto light = get("lightPositionObject", s, 1, 4);
    expectNear({light[0], light[1], light[2]}, {0.75f, 2.0f, 1.25f});
    EXPECT_EQ(light[3], 1.0f);
    // World-space positions do not move with the object.
    EXPECT_EQ(get("eyePosition", s, 1, 3), (std::vector<float>{0.0f, 1.2f, 3.6f}));
}

TEST(ConventionalUniform, SmallerMatrixShapesAreTheTopLeftBlock) {
    SceneState s;
    s.world = transform("rotate=30,1,2,3 scale=1,2,3 translate=4,5,6");
    const auto full = get("worldMatrix", s);
    const auto m33 = get("worldMatrix", s, 3, 3);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(m33[r * 3 + c], full[r * 4 + c]);
    const auto m34 = get("worldMatrix", s, 3, 4); // float3x4: rows 0..2 with the translation
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(m34[r * 4 + c], full[r * 4 + c]);
    EXPECT_EQ(m34[3], 4.0f);
    const auto m43 = get("worldMatrix", s, 4, 3);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(m43[r * 3 + c], full[r * 4 + c]);
}

TEST(ConventionalUniform, UnknownNamesAreNotConventional) {
    SceneState s;
    for (const char* n :
         {"", "foo", "modelviewproj", "ModelViewProj ", "modelViewProjX", "worldMatrix_it",
          "mvp_IT", "lightPositionWorld", "eye", "Light", "diffuse", "shininess", "decal"})
        EXPECT_FALSE(conventionalUniform(n, 4, 4, s).has_value()) << n;
    EXPECT_FALSE(conventionalUniform("color", 1, 3, s).has_value());
}

TEST(ConventionalUniform, ShapesTheNameCannotFillAreRejected) {
    SceneState s;
    EXPECT_FALSE(conventionalUniform("lightPosition", 1, 2, s).has_value());
    EXPECT_FALSE(conventionalUniform("lightPosition", 1, 1, s).has_value());
    EXPECT_FALSE(conventionalUniform("eyePosition", 4, 4, s).has_value());
    EXPECT_FALSE(conventionalUniform("eyePosition", 3, 3, s).has_value());
    EXPECT_FALSE(conventionalUniform("lightColor", 1, 5, s).has_value());
    EXPECT_FALSE(conventionalUniform("modelViewProj", 1, 16, s).has_value());
    EXPECT_FALSE(conventionalUniform("modelViewProj", 1, 4, s).has_value());
    EXPECT_FALSE(conventionalUniform("modelViewProj", 1, 1, s).has_value());
    EXPECT_FALSE(conventionalUniform("modelViewProj", 4, 1, s).has_value());
    EXPECT_FALSE(conventionalUniform("modelViewProj", 5, 4, s).has_value());
    EXPECT_FALSE(conventionalUniform("worldMatrix", 0, 0, s).has_value());
    EXPECT_FALSE(conventionalUniform("texViewProj", -4, 4, s).has_value());
}

TEST(ConventionalUniform, EveryDocumentedNameIsRecognised) {
    SceneState s;
    for (const char* n : {"modelViewProj",
                          "ModelViewProj",
                          "modelViewProjection",
                          "worldViewProj",
                          "WorldViewProj",
                          "mvp",
                          "MVP",
                          "worldMatrix",
                          "world",
                          "World",
                          "modelToWorld",
                          "ModelToWorld",
                          "model",
                          "modelMatrix",
                          "worldMatrix_IT",
                          "world_IT",
                          "World_IT",
                          "modelToWorld_IT",
                          "ModelToWorld_IT",
                          "model_IT",
                          "modelMatrix_IT",
                          "worldInverseTranspose",
                          "worldInverse",
                          "worldMatrixInverse",
                          "view",
                          "viewMatrix",
                          "proj",
                          "projection",
                          "projMatrix",
                          "viewProj",
                          "modelView",
                          "modelViewMatrix",
                          "modelView_IT",
                          "modelViewIT",
                          "texViewProj",
                          "textureViewProj",
                          "lightViewProj_tex",
                          "lightViewProj"})
        EXPECT_TRUE(conventionalUniform(n, 4, 4, s).has_value()) << n;
    for (const char* n : {"eyePosition", "eyePos", "cameraPosition", "eyePositionObject",
                          "lightPosition", "lightPos", "lightPositionObject", "lightColor",
                          "globalAmbient", "ambientColor", "ambient"}) {
        EXPECT_TRUE(conventionalUniform(n, 1, 3, s).has_value()) << n;
        EXPECT_TRUE(conventionalUniform(n, 1, 4, s).has_value()) << n;
    }
}

TEST(ParseTransform, EmptyIsIdentity) {
    EXPECT_EQ(transform(""), glm::mat4(1.0f));
    EXPECT_EQ(transform("   "), glm::mat4(1.0f));
}

TEST(ParseTransform, OperationsApplyInTheOrderWritten) {
    const glm::vec4 x(1.0f, 0.0f, 0.0f, 1.0f);
    // Rotate +90 degrees about +y (right-handed: x -> -z), then move by +x.
    expectNear(glm::vec3(transform("rotate=90,0,1,0 translate=1,0,0") * x), {1.0f, 0.0f, -1.0f});
    // Move first, then rotate the moved point.
    expectNear(glm::vec3(transform("translate=1,0,0 rotate=90,0,1,0") * x), {0.0f, 0.0f, -2.0f});
    // Scale then translate vs translate then scale.
    expectNear(glm::vec3(transform("scale=2 translate=0,1,0") * x), {2.0f, 1.0f, 0.0f});
    expectNear(glm::vec3(transform("translate=0,1,0 scale=2") * x), {2.0f, 2.0f, 0.0f});
    expectNear(glm::vec3(transform("scale=1,2,3") * glm::vec4(1.0f)), {1.0f, 2.0f, 3.0f});
    // The axis need not be normalised; extra spaces are fine.
    expectNear(glm::vec3(transform("  rotate=90,0,0,5   translate=-1,+0.5,1e-1 ") * x),
               {-1.0f, 1.5f, 0.1f});
}

TEST(ParseTransform, BadSpecsAreReported) {
    for (const char* spec : {"rotate=90,0,1", "rotate=90,0,0,0", "translate=1,2",
                             "translate=1,2,3,4", "scale=", "scale=1,2", "scale=0", "spin=10",
                             "translate", "translate=1,a,3", "translate=1,,3", "translate=1,2,3,",
                             "scale=2x", "rotate=nan,0,1,0", "=1", "translate=1,2,3 bogus"}) {
        std::string error;
        EXPECT_FALSE(parseTransform(spec, error).has_value()) << spec;
        EXPECT_FALSE(error.empty()) << spec;
    }
}
