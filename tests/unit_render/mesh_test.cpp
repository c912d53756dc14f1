// Procedural meshes: layout invariants, winding, shapes and texcoords.
#include "core/mesh.h"

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

using namespace cgrender;

namespace {

glm::vec3 pos(const Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}
glm::vec3 nrm(const Vertex& v) {
    return {v.normal[0], v.normal[1], v.normal[2]};
}
glm::vec3 tan3(const Vertex& v) {
    return {v.tangent[0], v.tangent[1], v.tangent[2]};
}
glm::vec3 bin(const Vertex& v) {
    return {v.binormal[0], v.binormal[1], v.binormal[2]};
}
glm::vec2 uv(const Vertex& v) {
    return {v.texcoord[0], v.texcoord[1]};
}

void expectNearVec(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

Mesh get(const std::string& name, TexcoordMode mode = TexcoordMode::Surface) {
    auto m = makeMesh(name, mode);
    EXPECT_TRUE(m.has_value()) << name;
    return m ? *m : Mesh{};
}

struct Param {
    std::string name;
    TexcoordMode mode;
};

std::string paramName(const testing::TestParamInfo<Param>& info) {
    return info.param.name + (info.param.mode == TexcoordMode::Surface ? "_surface" : "_object");
}

std::vector<Param> allMeshes() {
    std::vector<Param> out;
    for (const char* n : {"quad", "plane", "cube", "sphere", "torus"})
        for (TexcoordMode m : {TexcoordMode::Surface, TexcoordMode::Object}) out.push_back({n, m});
    return out;
}

class EveryMesh : public testing::TestWithParam<Param> {};

} // namespace

TEST(Mesh, NamesInStableOrder) {
    EXPECT_EQ(meshNames(), (std::vector<std::string>{"quad", "plane", "cube", "sphere", "torus"}));
    for (const auto& n : meshNames()) {
        auto m = makeMesh(n);
        ASSERT_TRUE(m.has_value()) << n;
        EXPECT_EQ(m->name, n);
    }
}

TEST(Mesh, UnknownNamesAreRejected) {
    EXPECT_FALSE(makeMesh("").has_value());
    EXPECT_FALSE(makeMesh("teapot").has_value());
    EXPECT_FALSE(makeMesh("Sphere").has_value());
    EXPECT_FALSE(makeMesh("sphere ").has_value());
}

TEST_P(EveryMesh, IndicesFormInRangeTriangles) {
    const Mesh m = get(GetParam().name, GetParam().mode);
    ASSERT_FALSE(m.vertices.empty());
    ASSERT_FALSE(m.indices.empty());
    EXPECT_EQ(m.indices.size() % 3, 0u);
    std::vector<bool> used(m.vertices.size(), false);
    for (uint32_t i : m.indices) {
        ASSERT_LT(i, m.vertices.size());
        used[i] = true;
    }
    // Every vertex is referenced, except that the sphere's collapsed pole triangles are left
    // out, which orphans one duplicate vertex at each pole.
    const auto unused = std::count(used.begin(), used.end(), false);
    EXPECT_EQ(unused, GetParam().name == "sphere" ? 2 : 0);
}

TEST_P(EveryMesh, VertexFrameIsOrthonormalAndRightHanded) {
    const Mesh m = get(GetParam().name, GetParam().mode);
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const Vertex& v = m.vertices[i];
        SCOPED_TRACE(i);
        EXPECT_EQ(v.position[3], 1.0f);
        EXPECT_NEAR(glm::length(nrm(v)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(tan3(v)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(bin(v)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(nrm(v), tan3(v)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(nrm(v), bin(v)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(tan3(v), bin(v)), 0.0f, 1e-5f);
        // binormal = normal x tangent, i.e. tangent x binormal = normal.
        EXPECT_NEAR(glm::dot(glm::cross(tan3(v), bin(v)), nrm(v)), 1.0f, 1e-5f);
        for (float c : v.color) EXPECT_EQ(c, 1.0f);
        EXPECT_EQ(v.texcoord[3], 1.0f);
        for (float c : v.position) EXPECT_TRUE(std::isfinite(c));
    }
}

TEST_P(EveryMesh, EveryTriangleIsCounterClockwiseFromOutside) {
    const Mesh m = get(GetParam().name, GetParam().mode);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        const glm::vec3 face = glm::cross(pos(b) - pos(a), pos(c) - pos(a));
        ASSERT_GT(glm::length(face), 1e-9f) << "degenerate triangle " << t / 3;
        const glm::vec3 avg = glm::normalize(nrm(a) + nrm(b) + nrm(c));
        // Not just the sign: the facet normal is close to the smooth normal.
        EXPECT_GT(glm::dot(glm::normalize(face), avg), 0.95f) << "triangle " << t / 3;
    }
}

TEST_P(EveryMesh, ObjectTexcoordsArePositionsMappedToUnitCube) {
    const Mesh m = get(GetParam().name, TexcoordMode::Object);
    for (const Vertex& v : m.vertices) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_FLOAT_EQ(v.texcoord[i], (v.position[i] + 1.0f) / 2.0f);
            EXPECT_GE(v.texcoord[i], 0.0f);
            EXPECT_LE(v.texcoord[i], 1.0f);
        }
        EXPECT_EQ(v.texcoord[3], 1.0f);
    }
}

INSTANTIATE_TEST_SUITE_P(All, EveryMesh, testing::ValuesIn(allMeshes()), paramName);

namespace {

using Key = std::tuple<float, float, float>;
Key key(const Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}

// Closed, consistently oriented: every directed edge (between positions, so seams and
// duplicated vertices weld) appears once, and its reverse once.
void expectClosedAndConsistent(const Mesh& m) {
    std::map<std::pair<Key, Key>, int> edges;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const Key a = key(m.vertices[m.indices[t + k]]);
            const Key b = key(m.vertices[m.indices[t + (k + 1) % 3]]);
            ++edges[{a, b}];
        }
    for (const auto& [e, count] : edges) {
        EXPECT_EQ(count, 1) << "directed edge used twice (flipped triangle?)";
        const auto rev = edges.find({e.second, e.first});
        EXPECT_TRUE(rev != edges.end()) << "open edge";
    }
}

// Divergence theorem: positive enclosed volume means the outside is outside.
double signedVolume(const Mesh& m) {
    double vol = 0.0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::dvec3 a(pos(m.vertices[m.indices[t]]));
        const glm::dvec3 b(pos(m.vertices[m.indices[t + 1]]));
        const glm::dvec3 c(pos(m.vertices[m.indices[t + 2]]));
        vol += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return vol;
}

} // namespace

// The tangent and binormal point where u and v grow: compare with the per-triangle
// derivatives dP/du, dP/dv solved from positions and texcoords.
TEST(Mesh, TangentFollowsUAndBinormalFollowsV) {
    for (const auto& name : meshNames()) {
        SCOPED_TRACE(name);
        const Mesh m = get(name);
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const Vertex& a = m.vertices[m.indices[t]];
            const Vertex& b = m.vertices[m.indices[t + 1]];
            const Vertex& c = m.vertices[m.indices[t + 2]];
            const glm::vec3 e1 = pos(b) - pos(a), e2 = pos(c) - pos(a);
            const glm::vec2 d1 = uv(b) - uv(a), d2 = uv(c) - uv(a);
            const float det = d1.x * d2.y - d2.x * d1.y;
            ASSERT_GT(std::abs(det), 1e-9f) << "texcoords degenerate in triangle " << t / 3;
            // uv winding agrees with geometric winding (front faces are not mirrored).
            EXPECT_GT(det, 0.0f) << "triangle " << t / 3;
            const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
            const glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
            for (const Vertex* v : {&a, &b, &c}) {
                EXPECT_GT(glm::dot(glm::normalize(dPdu), tan3(*v)), 0.9f) << "triangle " << t / 3;
                EXPECT_GT(glm::dot(glm::normalize(dPdv), bin(*v)), 0.9f) << "triangle " << t / 3;
            }
        }
    }
}

TEST(Mesh, QuadCoversClipSpaceExactly) {
    const Mesh m = get("quad");
    EXPECT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.indices.size(), 6u);
    float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f};
    for (const Vertex& v : m.vertices) {
        for (int i = 0; i < 2; ++i) {
            lo[i] = std::min(lo[i], v.position[i]);
            hi[i] = std::max(hi[i], v.position[i]);
            EXPECT_TRUE(v.position[i] == -1.0f || v.position[i] == 1.0f);
        }
        EXPECT_EQ(v.position[2], 0.0f);
        EXPECT_EQ(nrm(v), glm::vec3(0, 0, 1));
        EXPECT_FLOAT_EQ(v.texcoord[0], (v.position[0] + 1.0f) / 2.0f);
        EXPECT_FLOAT_EQ(v.texcoord[1], (v.position[1] + 1.0f) / 2.0f);
        EXPECT_EQ(v.texcoord[2], 0.0f);
    }
    EXPECT_EQ(lo[0], -1.0f);
    EXPECT_EQ(lo[1], -1.0f);
    EXPECT_EQ(hi[0], 1.0f);
    EXPECT_EQ(hi[1], 1.0f);
    // The two triangles cover area 4 (no overlap, no gap), counter-clockwise seen from +z.
    float area = 0.0f;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = pos(m.vertices[m.indices[t]]), b = pos(m.vertices[m.indices[t + 1]]),
                        c = pos(m.vertices[m.indices[t + 2]]);
        area += glm::cross(b - a, c - a).z / 2.0f;
    }
    EXPECT_FLOAT_EQ(area, 4.0f);
}

TEST(Mesh, PlaneIsTheXZSquare) {
    const Mesh m = get("plane");
    EXPECT_EQ(m.vertices.size(), 17u * 17u);
    EXPECT_EQ(m.indices.size(), 16u * 16u * 6u);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : m.vertices) {
        EXPECT_EQ(v.position[1], 0.0f);
        EXPECT_EQ(nrm(v), glm::vec3(0, 1, 0));
        lo = glm::min(lo, pos(v));
        hi = glm::max(hi, pos(v));
        EXPECT_GE(v.texcoord[0], 0.0f);
        EXPECT_LE(v.texcoord[0], 1.0f);
        EXPECT_GE(v.texcoord[1], 0.0f);
        EXPECT_LE(v.texcoord[1], 1.0f);
    }
    EXPECT_EQ(lo, glm::vec3(-1, 0, -1));
    EXPECT_EQ(hi, glm::vec3(1, 0, 1));
    double area = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = pos(m.vertices[m.indices[t]]), b = pos(m.vertices[m.indices[t + 1]]),
                        c = pos(m.vertices[m.indices[t + 2]]);
        area += glm::cross(b - a, c - a).y / 2.0;
    }
    EXPECT_NEAR(area, 4.0, 1e-4);
}

TEST(Mesh, CubeHasFlatFacesAndUnitTexcoords) {
    const Mesh m = get("cube");
    EXPECT_EQ(m.vertices.size(), 24u);
    EXPECT_EQ(m.indices.size(), 36u);
    std::map<Key, int> normals;
    for (const Vertex& v : m.vertices) {
        const glm::vec3 n = nrm(v);
        // Axis-aligned normal; the vertex lies on the face that normal names.
        EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
        EXPECT_FLOAT_EQ(glm::dot(pos(v), n), 1.0f);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(std::abs(v.position[i]), 1.0f);
        ++normals[{n.x, n.y, n.z}];
        EXPECT_TRUE(v.texcoord[0] == 0.0f || v.texcoord[0] == 1.0f);
        EXPECT_TRUE(v.texcoord[1] == 0.0f || v.texcoord[1] == 1.0f);
    }
    EXPECT_EQ(normals.size(), 6u);
    for (const auto& [n, count] : normals) EXPECT_EQ(count, 4);
    // Each face uses all four texcoord corners.
    std::map<Key, std::set<std::pair<float, float>>> faceUVs;
    for (const Vertex& v : m.vertices)
        faceUVs[{v.normal[0], v.normal[1], v.normal[2]}].insert({v.texcoord[0], v.texcoord[1]});
    for (const auto& [n, uvs] : faceUVs) EXPECT_EQ(uvs.size(), 4u);
    expectClosedAndConsistent(m);
    EXPECT_NEAR(signedVolume(m), 8.0, 1e-5);
}

TEST(Mesh, CubeObjectTexcoordsSpanTheUnitCube) {
    const Mesh m = get("cube", TexcoordMode::Object);
    std::map<Key, int> corners;
    for (const Vertex& v : m.vertices) {
        for (int i = 0; i < 3; ++i)
            EXPECT_TRUE(v.texcoord[i] == 0.0f || v.texcoord[i] == 1.0f) << v.texcoord[i];
        ++corners[{v.texcoord[0], v.texcoord[1], v.texcoord[2]}];
    }
    EXPECT_EQ(corners.size(), 8u); // all eight corners of 0..1^3, each shared by three faces
    for (const auto& [c, count] : corners) EXPECT_EQ(count, 3);
}

TEST(Mesh, SphereIsTheUnitSphereWithASeam) {
    const Mesh m = get("sphere");
    EXPECT_EQ(m.vertices.size(), 65u * 33u);
    float umin = 1e9f, umax = -1e9f, vmin = 1e9f, vmax = -1e9f;
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(pos(v)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::distance(pos(v), nrm(v)), 0.0f, 1e-5f); // outward normal = position
        umin = std::min(umin, v.texcoord[0]);
        umax = std::max(umax, v.texcoord[0]);
        vmin = std::min(vmin, v.texcoord[1]);
        vmax = std::max(vmax, v.texcoord[1]);
        EXPECT_EQ(v.texcoord[2], 0.0f);
        // v is latitude: 0 at the south pole, 1 at the north.
        EXPECT_NEAR(v.position[1], -std::cos(glm::pi<float>() * v.texcoord[1]), 1e-5f);
    }
    EXPECT_EQ(umin, 0.0f);
    EXPECT_EQ(umax, 1.0f);
    EXPECT_EQ(vmin, 0.0f);
    EXPECT_EQ(vmax, 1.0f);
    // Seam: the u = 0 and u = 1 columns coincide in position.
    for (size_t j = 0; j <= 32; ++j)
        EXPECT_EQ(key(m.vertices[j * 65]), key(m.vertices[j * 65 + 64])) << "row " << j;
    expectClosedAndConsistent(m);
    const double exact = 4.0 / 3.0 * glm::pi<double>();
    EXPECT_GT(signedVolume(m), 0.97 * exact);
    EXPECT_LT(signedVolume(m), exact);
}

TEST(Mesh, TorusHasTheDocumentedRadii) {
    const Mesh m = get("torus");
    EXPECT_EQ(m.vertices.size(), 65u * 33u);
    float rmin = 1e9f, rmax = -1e9f, ymax = 0.0f;
    for (const Vertex& v : m.vertices) {
        const glm::vec3 p = pos(v);
        const float ring = std::sqrt(p.x * p.x + p.z * p.z);
        // Distance from the tube's centre circle (radius 0.7 in y = 0) is the minor radius.
        EXPECT_NEAR(std::hypot(ring - 0.7f, p.y), 0.3f, 1e-5f);
        // The normal points from the centre circle to the vertex.
        const glm::vec3 centre = glm::vec3(p.x, 0.0f, p.z) * (0.7f / ring);
        EXPECT_NEAR(glm::distance(glm::normalize(p - centre), nrm(v)), 0.0f, 1e-4f);
        rmin = std::min(rmin, ring);
        rmax = std::max(rmax, ring);
        ymax = std::max(ymax, std::abs(p.y));
    }
    EXPECT_NEAR(rmin, 0.4f, 1e-5f);
    EXPECT_NEAR(rmax, 1.0f, 1e-5f);
    EXPECT_NEAR(ymax, 0.3f, 1e-3f);
    expectClosedAndConsistent(m);
    const double exact = 2.0 * glm::pi<double>() * glm::pi<double>() * 0.7 * 0.3 * 0.3;
    EXPECT_GT(signedVolume(m), 0.97 * exact);
    EXPECT_LT(signedVolume(m), exact);
}

TEST(Mesh, TessellationIsDeterministic) {
    for (const auto& n : meshNames()) {
        const Mesh a = get(n), b = get(n);
        ASSERT_EQ(a.vertices.size(), b.vertices.size());
        EXPECT_EQ(a.indices, b.indices);
        for (size_t i = 0; i < a.vertices.size(); ++i)
            EXPECT_EQ(key(a.vertices[i]), key(b.vertices[i]));
    }
}

// Texture orientation (the golden images depend on it): side faces of the cube and the sphere
// and torus have texture "up" (+v) towards +y; the plane's v runs away from the default
// camera (towards -z), its u towards +x.
TEST(Mesh, TexturesAreUpright) {
    for (const Vertex& v : get("cube").vertices) {
        if (v.normal[1] == 0.0f) {
            EXPECT_EQ(bin(v), glm::vec3(0, 1, 0));
        }
    }
    for (const Vertex& v : get("plane").vertices) {
        EXPECT_EQ(tan3(v), glm::vec3(1, 0, 0));
        EXPECT_EQ(bin(v), glm::vec3(0, 0, -1));
    }
    for (const Vertex& v : get("sphere").vertices) EXPECT_GE(v.binormal[1], -1e-6f);
    // The sphere's u = 0.5 meridian faces the default camera (+z); the seam is at the back.
    int front = 0;
    for (const Vertex& v : get("sphere").vertices) {
        if (v.texcoord[0] == 0.5f && v.texcoord[1] == 0.5f) {
            expectNearVec(pos(v), {0, 0, 1});
            ++front;
        }
    }
    EXPECT_EQ(front, 1);
}
