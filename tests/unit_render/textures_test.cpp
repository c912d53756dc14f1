// Procedural and file textures (tools/cgrender/core/textures.h).
#include "core/image_io.h"
#include "core/textures.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace {

using cgrender::TextureData;
using cgrender::TextureKind;

TextureData make(const std::string& spec) {
    std::string error;
    std::optional<TextureData> t = cgrender::makeTexture(spec, error);
    EXPECT_TRUE(t.has_value()) << spec << ": " << error;
    return t ? *t : TextureData{};
}

const float* texel(const TextureData& t, int x, int y, int z = 0) {
    return &t.texels[((size_t(z) * size_t(t.height) + size_t(y)) * size_t(t.width) + size_t(x)) *
                     4];
}

void expectRgba(const float* p, float r, float g, float b, float a, float eps = 1e-6f) {
    EXPECT_NEAR(p[0], r, eps);
    EXPECT_NEAR(p[1], g, eps);
    EXPECT_NEAR(p[2], b, eps);
    EXPECT_NEAR(p[3], a, eps);
}

void expectConsistent(const TextureData& t) {
    EXPECT_EQ(t.texels.size(),
              size_t(t.width) * size_t(t.height) * size_t(t.depth) * size_t(t.samples) * 4);
}

// Sample s of texel (x, y) of layer z of a multisample texture (sample index fastest).
const float* sampleAt(const TextureData& t, int x, int y, int z, int s) {
    size_t texel = (size_t(z) * size_t(t.height) + size_t(y)) * size_t(t.width) + size_t(x);
    return &t.texels[(texel * size_t(t.samples) + size_t(s)) * 4];
}

std::filesystem::path tempDir() {
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                ("cgrender_textures_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(Textures, CheckerDefault) {
    TextureData t = make("checker");
    EXPECT_EQ(t.kind, TextureKind::Tex2D);
    EXPECT_EQ(t.width, 256);
    EXPECT_EQ(t.height, 256);
    EXPECT_EQ(t.depth, 1);
    EXPECT_FALSE(t.linearFilter);
    expectConsistent(t);
    // 8 x 8 squares of 32 texels; square (0, 0) at the lower left (memory row 0) is colour 1
    // (black), its neighbours colour 2 (white).
    expectRgba(texel(t, 0, 0), 0, 0, 0, 1);
    expectRgba(texel(t, 31, 31), 0, 0, 0, 1);
    expectRgba(texel(t, 32, 0), 1, 1, 1, 1);
    expectRgba(texel(t, 0, 32), 1, 1, 1, 1);
    expectRgba(texel(t, 32, 32), 0, 0, 0, 1);
    expectRgba(texel(t, 255, 0), 1, 1, 1, 1);
    expectRgba(texel(t, 255, 255), 0, 0, 0, 1);
}

TEST(Textures, CheckerCustom) {
    TextureData t = make("checker:2:1,0,0,1:0,0,1,0.5");
    expectConsistent(t);
    expectRgba(texel(t, 0, 0), 1, 0, 0, 1);
    expectRgba(texel(t, 127, 127), 1, 0, 0, 1);
    expectRgba(texel(t, 128, 0), 0, 0, 1, 0.5f);
    expectRgba(texel(t, 0, 128), 0, 0, 1, 0.5f);
    expectRgba(texel(t, 200, 200), 1, 0, 0, 1);

    TextureData four = make("checker:4");
    expectRgba(texel(four, 63, 0), 0, 0, 0, 1);
    expectRgba(texel(four, 64, 0), 1, 1, 1, 1);
}

TEST(Textures, Gradient) {
    TextureData t = make("gradient");
    EXPECT_EQ(t.kind, TextureKind::Tex2D);
    EXPECT_EQ(t.width, 256);
    EXPECT_EQ(t.height, 256);
    EXPECT_TRUE(t.linearFilter);
    expectConsistent(t);
    // Texel centres: u = (x + 0.5) / 256, v = (y + 0.5) / 256 (row 0 is v near 0).
    expectRgba(texel(t, 0, 0), 0.5f / 256, 0.5f / 256, 0.5f, 1);
    expectRgba(texel(t, 255, 0), 255.5f / 256, 0.5f / 256, 0.5f, 1);
    expectRgba(texel(t, 0, 255), 0.5f / 256, 255.5f / 256, 0.5f, 1);
    expectRgba(texel(t, 128, 64), 128.5f / 256, 64.5f / 256, 0.5f, 1);
}

TEST(Textures, Gradient1D) {
    TextureData t = make("1d-gradient");
    EXPECT_EQ(t.kind, TextureKind::Tex1D);
    EXPECT_EQ(t.width, 256);
    EXPECT_EQ(t.height, 1);
    EXPECT_EQ(t.depth, 1);
    expectConsistent(t);
    expectRgba(texel(t, 0, 0), 0.5f / 256, 0.5f / 256, 0.5f / 256, 1);
    expectRgba(texel(t, 255, 0), 255.5f / 256, 255.5f / 256, 255.5f / 256, 1);
    for (int x = 1; x < t.width; ++x) EXPECT_GT(texel(t, x, 0)[0], texel(t, x - 1, 0)[0]);
}

TEST(Textures, Solid) {
    TextureData t = make("solid:0.25,0.5,0.75,0.125");
    EXPECT_EQ(t.kind, TextureKind::Tex2D);
    EXPECT_EQ(t.width, 1);
    EXPECT_EQ(t.height, 1);
    expectConsistent(t);
    expectRgba(texel(t, 0, 0), 0.25f, 0.5f, 0.75f, 0.125f);
}

// faces: a cube of 1x1 faces in layer order; layers / layers1d: array textures of 1x1 layers.
TEST(Textures, FacesAndLayers) {
    TextureData c = make("faces:0.1,0,0,1:0.2,0,0,1:0.3,0,0,1:0.4,0,0,1:0.5,0,0,1:0.6,0,0,1");
    EXPECT_EQ(c.kind, TextureKind::Cube);
    EXPECT_FALSE(c.arrayed);
    EXPECT_EQ(c.width, 1);
    EXPECT_EQ(c.depth, 6);
    EXPECT_FALSE(c.linearFilter);
    expectConsistent(c);
    expectRgba(texel(c, 0, 0, 3), 0.4f, 0, 0, 1); // -Y
    TextureData l = make("layers:1,0,0,1:0,1,0,1:0,0,1,1");
    EXPECT_EQ(l.kind, TextureKind::Tex2D);
    EXPECT_TRUE(l.arrayed);
    EXPECT_EQ(l.depth, 3);
    EXPECT_TRUE(l.clampToEdge);
    expectConsistent(l);
    expectRgba(texel(l, 0, 0, 1), 0, 1, 0, 1);
    TextureData d = make("layers1d:0.25,0,0,1:0.75,0,0,1");
    EXPECT_EQ(d.kind, TextureKind::Tex1D);
    EXPECT_TRUE(d.arrayed);
    EXPECT_EQ(d.depth, 2);
    expectRgba(texel(d, 0, 0, 1), 0.75f, 0, 0, 1);
}

// cubearray: k cubes of 1x1 faces, colour 6c + f at layer 6c + f; buffer: a row of texels.
TEST(Textures, CubeArray) {
    std::string spec = "cubearray";
    for (int c = 0; c < 2; ++c)
        for (int f = 0; f < 6; ++f)
            spec +=
                ":" + std::to_string(0.1 * (f + 1)) + "," + std::to_string(0.25 + 0.5 * c) + ",0,1";
    TextureData t = make(spec);
    EXPECT_EQ(t.kind, TextureKind::Cube);
    EXPECT_TRUE(t.arrayed);
    EXPECT_EQ(t.width, 1);
    EXPECT_EQ(t.height, 1);
    EXPECT_EQ(t.depth, 12);
    EXPECT_FALSE(t.linearFilter);
    EXPECT_TRUE(t.clampToEdge);
    expectConsistent(t);
    expectRgba(texel(t, 0, 0, 0), 0.1f, 0.25f, 0, 1);  // cube 0 +X
    expectRgba(texel(t, 0, 0, 3), 0.4f, 0.25f, 0, 1);  // cube 0 -Y
    expectRgba(texel(t, 0, 0, 6), 0.1f, 0.75f, 0, 1);  // cube 1 +X
    expectRgba(texel(t, 0, 0, 11), 0.6f, 0.75f, 0, 1); // cube 1 -Z
    // One cube is the smallest cube array; faces: stays a plain (non-arrayed) cube.
    TextureData one = make("cubearray:1,0,0,1:0,1,0,1:0,0,1,1:1,1,0,1:1,0,1,1:0,1,1,1");
    EXPECT_TRUE(one.arrayed);
    EXPECT_EQ(one.depth, 6);
    expectRgba(texel(one, 0, 0, 5), 0, 1, 1, 1);
}

TEST(Textures, Buffer) {
    TextureData t = make("buffer:0.1,0,0,1:0.2,0.6,0,1:0.3,0,0.25,1:0.4,0,0,0.3");
    EXPECT_EQ(t.kind, TextureKind::Buffer);
    EXPECT_FALSE(t.arrayed);
    EXPECT_EQ(t.width, 4);
    EXPECT_EQ(t.height, 1);
    EXPECT_EQ(t.depth, 1);
    expectConsistent(t);
    expectRgba(texel(t, 0, 0), 0.1f, 0, 0, 1);
    expectRgba(texel(t, 1, 0), 0.2f, 0.6f, 0, 1);
    expectRgba(texel(t, 3, 0), 0.4f, 0, 0, 0.3f);
    TextureData single = make("buffer:-2,0.5,3,1");
    EXPECT_EQ(single.width, 1);
    expectRgba(texel(single, 0, 0), -2, 0.5f, 3, 1); // values pass through unclamped
    // The largest buffer the spec allows (Vulkan's guaranteed maxTexelBufferElements).
    std::string big = "buffer";
    for (int i = 0; i < 65536; ++i) big += ":0,0,0,1";
    EXPECT_EQ(make(big).width, 65536);
    std::string error;
    EXPECT_FALSE(cgrender::makeTexture(big + ":0,0,0,1", error).has_value());
    EXPECT_NE(error.find("65536"), std::string::npos) << error;
}

// ms: / msarray: -- multisample textures, one colour per sample (every texel alike) or one
// per sample per texel.
TEST(Textures, Multisample) {
    TextureData t = make("ms:4:1,0,0,1:0,1,0,1:0,0,1,1:0.25,0.5,0.75,0.125");
    EXPECT_EQ(t.kind, TextureKind::Tex2DMS);
    EXPECT_FALSE(t.arrayed);
    EXPECT_EQ(t.samples, 4);
    EXPECT_EQ(t.width, 1);
    EXPECT_EQ(t.height, 1);
    EXPECT_EQ(t.depth, 1);
    EXPECT_FALSE(t.linearFilter);
    expectConsistent(t);
    expectRgba(sampleAt(t, 0, 0, 0, 0), 1, 0, 0, 1);
    expectRgba(sampleAt(t, 0, 0, 0, 2), 0, 0, 1, 1);
    expectRgba(sampleAt(t, 0, 0, 0, 3), 0.25f, 0.5f, 0.75f, 0.125f);

    // 3x2, two colours: every one of the 6 texels has sample 0 = c0, sample 1 = c1.
    TextureData sized = make("ms:2:3x2:0.1,0.2,0.3,0.4:0.5,0.6,0.7,0.8");
    EXPECT_EQ(sized.width, 3);
    EXPECT_EQ(sized.height, 2);
    EXPECT_EQ(sized.samples, 2);
    expectConsistent(sized); // 3 * 2 * 1 * 2 * 4 = 48 floats
    EXPECT_EQ(sized.texels.size(), 48u);
    expectRgba(sampleAt(sized, 0, 0, 0, 0), 0.1f, 0.2f, 0.3f, 0.4f);
    expectRgba(sampleAt(sized, 2, 1, 0, 0), 0.1f, 0.2f, 0.3f, 0.4f);
    expectRgba(sampleAt(sized, 2, 1, 0, 1), 0.5f, 0.6f, 0.7f, 0.8f);
    expectRgba(sampleAt(sized, 1, 0, 0, 1), 0.5f, 0.6f, 0.7f, 0.8f);

    // 2x1, 2 samples, one colour per sample per texel: colour (y * 2 + x) * 2 + s.
    TextureData per = make("ms:2:2x1:1,0,0,1:2,0,0,1:3,0,0,1:4,0,0,1");
    expectRgba(sampleAt(per, 0, 0, 0, 0), 1, 0, 0, 1);
    expectRgba(sampleAt(per, 0, 0, 0, 1), 2, 0, 0, 1);
    expectRgba(sampleAt(per, 1, 0, 0, 0), 3, 0, 0, 1);
    expectRgba(sampleAt(per, 1, 0, 0, 1), 4, 0, 0, 1);

    // Eight samples.
    std::string eight = "ms:8";
    for (int s = 0; s < 8; ++s) eight += ":" + std::to_string(s) + ",0,0,1";
    TextureData e = make(eight);
    EXPECT_EQ(e.samples, 8);
    expectRgba(sampleAt(e, 0, 0, 0, 7), 7, 0, 0, 1);
}

TEST(Textures, MultisampleArray) {
    // Two 1x1 layers of 2 samples: colour l * 2 + s.
    TextureData t = make("msarray:2:2:1,0,0,1:0,1,0,1:0,0,1,1:1,1,0,1");
    EXPECT_EQ(t.kind, TextureKind::Tex2DMS);
    EXPECT_TRUE(t.arrayed);
    EXPECT_EQ(t.samples, 2);
    EXPECT_EQ(t.depth, 2);
    expectConsistent(t);
    expectRgba(sampleAt(t, 0, 0, 0, 0), 1, 0, 0, 1);
    expectRgba(sampleAt(t, 0, 0, 0, 1), 0, 1, 0, 1);
    expectRgba(sampleAt(t, 0, 0, 1, 0), 0, 0, 1, 1);
    expectRgba(sampleAt(t, 0, 0, 1, 1), 1, 1, 0, 1);
    // 2x2 layers, every texel alike per layer; one layer is still an array.
    TextureData sized = make("msarray:4:1:2x2:1,0,0,1:0,1,0,1:0,0,1,1:1,1,1,1");
    EXPECT_TRUE(sized.arrayed);
    EXPECT_EQ(sized.depth, 1);
    EXPECT_EQ(sized.width, 2);
    EXPECT_EQ(sized.height, 2);
    expectConsistent(sized);
    expectRgba(sampleAt(sized, 1, 1, 0, 2), 0, 0, 1, 1);
    // Per texel: 2 layers of 2x1 texels of 2 samples = 8 colours, ((l * 1 + y) * 2 + x) * 2 + s.
    TextureData per = make("msarray:2:2:2x1:0,0,0,1:1,0,0,1:2,0,0,1:3,0,0,1:4,0,0,1:5,0,0,1:"
                           "6,0,0,1:7,0,0,1");
    expectRgba(sampleAt(per, 1, 0, 0, 1), 3, 0, 0, 1);
    expectRgba(sampleAt(per, 0, 0, 1, 0), 4, 0, 0, 1);
    expectRgba(sampleAt(per, 1, 0, 1, 1), 7, 0, 0, 1);
}

// Bad multisample specs fail with a message saying what was wrong.
TEST(Textures, MultisampleErrors) {
    struct Case {
        const char* spec;
        const char* says;
    } cases[] = {
        {"ms", "sample count must be 2, 4 or 8"},
        {"ms:3:1,0,0,1:1,0,0,1:1,0,0,1", "sample count must be 2, 4 or 8, got '3'"},
        {"ms:1:1,0,0,1", "sample count must be 2, 4 or 8, got '1'"},
        {"ms:16:1,0,0,1", "got '16'"},
        {"ms:x:1,0,0,1", "got 'x'"},
        {"ms:4", "expected 4 colours"},
        {"ms:4:1,0,0,1:0,1,0,1:0,0,1,1", "expected 4 colours"},
        {"ms:4:1,0,0,1:0,1,0,1:0,0,1,1:1,1,1,1:1,1,1,1", "got 5"},
        {"ms:2:2x2:1,0,0,1:0,1,0,1:0,0,1,1", "expected 2 or 8 colours"},
        {"ms:2:1,0,0,1:0,1,0", "colours must be r,g,b,a, got '0,1,0'"},
        {"ms:2:0x1:1,0,0,1:0,1,0,1", "size must be WxH"},
        {"ms:2:17x1:1,0,0,1:0,1,0,1", "size must be WxH"},
        {"ms:2:2xa:1,0,0,1:0,1,0,1", "size must be WxH"},
        {"msarray:2", "layer count must be an integer"},
        {"msarray:2:0:1,0,0,1:0,1,0,1", "layer count must be an integer in 1..16, got '0'"},
        {"msarray:2:17:1,0,0,1:0,1,0,1", "got '17'"},
        {"msarray:2:2:1,0,0,1:0,1,0,1", "expected 4 colours"},
        {"msarray:5:1:1,0,0,1", "sample count must be 2, 4 or 8"},
    };
    for (const Case& c : cases) {
        std::string error;
        std::optional<TextureData> t = cgrender::makeTexture(c.spec, error);
        EXPECT_FALSE(t.has_value()) << "'" << c.spec << "' was accepted";
        EXPECT_NE(error.find(c.says), std::string::npos)
            << "'" << c.spec << "': " << error << " (want '" << c.says << "')";
        EXPECT_NE(error.find(c.spec), std::string::npos) << error; // names the spec
    }
}

// --- envcube -------------------------------------------------------------------------------

bool isSky(const float* p) {
    return p[2] > p[0] + 0.15f;
} // clearly blue
bool isGround(const float* p) {
    return p[0] > p[2] + 0.05f;
} // brown/green: red over blue

// Looks a direction up the way Vulkan does ("Cube Map Face Selection"), nearest texel.
const float* cubeLookup(const TextureData& t, float x, float y, float z) {
    float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
    int face;
    float sc, tc, rc;
    if (ax >= ay && ax >= az) {
        face = x > 0 ? 0 : 1;
        sc = x > 0 ? -z : z;
        tc = -y;
        rc = ax;
    } else if (ay >= az) {
        face = y > 0 ? 2 : 3;
        sc = x;
        tc = y > 0 ? z : -z;
        rc = ay;
    } else {
        face = z > 0 ? 4 : 5;
        sc = z > 0 ? x : -x;
        tc = -y;
        rc = az;
    }
    float s = 0.5f * (sc / rc + 1), tt = 0.5f * (tc / rc + 1);
    int i = std::clamp(int(s * float(t.width)), 0, t.width - 1);
    int j = std::clamp(int(tt * float(t.height)), 0, t.height - 1);
    return texel(t, i, j, face);
}

TEST(Textures, EnvCubeLayout) {
    TextureData t = make("envcube");
    EXPECT_EQ(t.kind, TextureKind::Cube);
    EXPECT_EQ(t.width, 128);
    EXPECT_EQ(t.height, 128);
    EXPECT_EQ(t.depth, 6);
    EXPECT_EQ(t.texels.size(), size_t(128) * 128 * 6 * 4);
    TextureData small = make("envcube:16");
    EXPECT_EQ(small.width, 16);
    EXPECT_EQ(small.height, 16);
    EXPECT_EQ(small.texels.size(), size_t(16) * 16 * 6 * 4);
    for (float v : t.texels) {
        EXPECT_GE(v, 0.0f);
        EXPECT_LE(v, 1.0f);
    }
}

TEST(Textures, EnvCubeFaceCentres) {
    TextureData t = make("envcube:64");
    // +Y (layer 2) looks up: sky, and a deeper blue than the horizon; -Y (layer 3): ground.
    const float* up = texel(t, 32, 32, 2);
    const float* down = texel(t, 32, 32, 3);
    EXPECT_TRUE(isSky(up)) << up[0] << "," << up[1] << "," << up[2];
    EXPECT_TRUE(isGround(down)) << down[0] << "," << down[1] << "," << down[2];
    // The side faces' centres look at the horizon: the bright band (all channels high).
    for (int face : {0, 1, 4, 5}) {
        const float* h = texel(t, 31, 31, face);
        EXPECT_GT(h[0], 0.8f) << "face " << face;
        EXPECT_GT(h[1], 0.8f) << "face " << face;
        EXPECT_GT(h[2], 0.8f) << "face " << face;
    }
    // Faces are tinted differently.
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b) {
            const float* pa = texel(t, 32, 32, a);
            const float* pb = texel(t, 32, 32, b);
            bool same = pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2];
            EXPECT_FALSE(same) << "faces " << a << " and " << b;
        }
}

TEST(Textures, EnvCubeOrientationMatchesVulkanFaceSelection) {
    // Through the spec's face-selection table: every direction clearly above the horizon must
    // find sky and every one clearly below must find ground, on every face -- this fails if a
    // face is stored upside down or mirrored in t.
    TextureData t = make("envcube:64");
    const float dirs[][3] = {{1, 0, 0},       {-1, 0, 0},       {0, 0, 1},       {0, 0, -1},
                             {0.7f, 0, 0.7f}, {-0.7f, 0, 0.3f}, {0.2f, 0, -0.9f}};
    for (const auto& d : dirs) {
        for (float y : {0.5f, 0.8f, 2.0f}) {
            const float* above = cubeLookup(t, d[0], y, d[2]);
            const float* below = cubeLookup(t, d[0], -y, d[2]);
            EXPECT_TRUE(isSky(above)) << d[0] << "," << y << "," << d[2];
            EXPECT_TRUE(isGround(below)) << d[0] << "," << -y << "," << d[2];
        }
    }
    // Sky gets deeper towards the zenith.
    EXPECT_LT(cubeLookup(t, 0.05f, 1, 0.02f)[0], cubeLookup(t, 1, 0.3f, 0)[0]);
}

TEST(Textures, EnvCubeIsContinuousAcrossFaceEdges) {
    // Directions just either side of a cube edge (on different faces) see nearly the same
    // colour away from grid lines -- the faces are oriented consistently with each other.
    TextureData t = make("envcube:128");
    const float eps = 0.02f;
    struct Pair {
        float a[3], b[3];
    } pairs[] = {
        {{1, 0.45f + 0.01f, 1 - eps}, {1 - eps, 0.45f + 0.01f, 1}}, // +X | +Z
        {{-1, 0.6f, 1 - eps}, {-1 + eps, 0.6f, 1}},                 // -X | +Z
        {{0.3f, 1 - eps, 1}, {0.3f, 1, 1 - eps}},                   // +Z | +Y
        {{0.3f, -1 + eps, -1}, {0.3f, -1, -1 + eps}},               // -Z | -Y
        {{1, -0.5f, -1 + eps}, {1 - eps, -0.5f, -1}},               // +X | -Z
    };
    for (const Pair& p : pairs) {
        const float* ca = cubeLookup(t, p.a[0], p.a[1], p.a[2]);
        const float* cb = cubeLookup(t, p.b[0], p.b[1], p.b[2]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(ca[c], cb[c], 0.2f) << "channel " << c;
        EXPECT_EQ(isSky(ca), isSky(cb));
        EXPECT_EQ(isGround(ca), isGround(cb));
    }
}

TEST(Textures, EnvCubeSunIsWhereDocumented) {
    // The sun, normalize(0.6, 0.55, 0.58), is white; its mirror images are not.
    TextureData t = make("envcube:128");
    const float* sun = cubeLookup(t, 0.6f, 0.55f, 0.58f);
    EXPECT_GT(sun[0], 0.95f);
    EXPECT_GT(sun[1], 0.95f);
    EXPECT_GT(sun[2], 0.95f);
    for (const auto& m :
         {std::array<float, 3>{-0.6f, 0.55f, 0.58f}, std::array<float, 3>{0.6f, 0.55f, -0.58f},
          std::array<float, 3>{-0.6f, 0.55f, -0.58f}}) {
        const float* p = cubeLookup(t, m[0], m[1], m[2]);
        EXPECT_LT(std::min({p[0], p[1], p[2]}), 0.9f) << m[0] << "," << m[1] << "," << m[2];
    }
}

TEST(Textures, EnvCubeCloudsAreWhereDocumented) {
    // Clouds are whitish (low saturation) at their documented directions, and their mirror
    // images are plain sky: this pins the orientation of the +Y face too.
    TextureData t = make("envcube:128");
    auto saturation = [](const float* p) { return p[2] - p[0]; };
    const std::array<float, 3> clouds[] = {{0.35f, 0.85f, -0.4f}, {-0.55f, 0.7f, 0.2f}};
    for (const auto& c : clouds) {
        float on = saturation(cubeLookup(t, c[0], c[1], c[2]));
        EXPECT_LT(on, 0.15f) << c[0] << "," << c[1] << "," << c[2];
        for (const auto& m :
             {std::array<float, 3>{-c[0], c[1], c[2]}, std::array<float, 3>{c[0], c[1], -c[2]}}) {
            float off = saturation(cubeLookup(t, m[0], m[1], m[2]));
            EXPECT_GT(off, on + 0.2f) << m[0] << "," << m[1] << "," << m[2];
        }
    }
}

TEST(Textures, EnvCubeGroundCheckerFollowsDirection) {
    // Below the horizon the ground plane y = -1 carries squares of 0.5 whose parity
    // floor(2x/-y) + floor(2z/-y) is documented (odd: darker). Looked up the Vulkan way, every
    // face showing ground must agree -- a face mirrored in s or t scrambles the parity.
    TextureData t = make("envcube:128");
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    double light[6] = {}, dark[6] = {};
    int nLight[6] = {}, nDark[6] = {};
    for (int n = 0; n < 200000; ++n) {
        float x = u(rng), y = -std::fabs(u(rng)), z = u(rng);
        float len = std::sqrt(x * x + y * y + z * z);
        if (len < 0.2f || len > 1.0f || -y / len < 0.3f) continue;
        double px = 2.0 * x / -y, pz = 2.0 * z / -y;
        // Stay clear of square borders (and so of bilinear/nearest ambiguity).
        if (std::fabs(px - std::round(px)) < 0.1 || std::fabs(pz - std::round(pz)) < 0.1) continue;
        bool odd = (long(std::floor(px)) + long(std::floor(pz))) % 2 != 0;
        float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
        int face = (ax >= ay && ax >= az) ? (x > 0 ? 0 : 1) : (ay >= az ? 3 : (z > 0 ? 4 : 5));
        const float* p = cubeLookup(t, x, y, z);
        float lum = p[0] + p[1] + p[2];
        (odd ? dark : light)[face] += lum;
        ++(odd ? nDark : nLight)[face];
    }
    for (int face : {0, 1, 3, 4, 5}) {
        ASSERT_GT(nLight[face], 200) << "face " << face;
        ASSERT_GT(nDark[face], 200) << "face " << face;
        double ratio = (dark[face] / nDark[face]) / (light[face] / nLight[face]);
        EXPECT_LT(ratio, 0.85) << "face " << face << ": dark squares are not darker";
    }
}

// --- phantom -------------------------------------------------------------------------------

TEST(Textures, Phantom) {
    auto start = std::chrono::steady_clock::now();
    TextureData t = make("phantom");
    double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(ms, 1000.0) << "phantom:64 took " << ms << " ms";
    EXPECT_EQ(t.kind, TextureKind::Tex3D);
    EXPECT_EQ(t.width, 64);
    EXPECT_EQ(t.height, 64);
    EXPECT_EQ(t.depth, 64);
    expectConsistent(t);
    // Centre: faint soft tissue. Corners: nothing.
    float centre = texel(t, 32, 32, 32)[3];
    EXPECT_GT(centre, 0.0f);
    EXPECT_LT(centre, 0.2f);
    expectRgba(texel(t, 0, 0, 0), 0, 0, 0, 0);
    expectRgba(texel(t, 63, 63, 63), 0, 0, 0, 0);
    expectRgba(texel(t, 63, 32, 32), 0, 0, 0, 0);
    // Along +y from the centre we cross the skull shell: a dense, warm-white layer.
    float densest = 0;
    for (int y = 32; y < 64; ++y) densest = std::max(densest, texel(t, 32, y, 32)[3]);
    EXPECT_NEAR(densest, 0.6f, 1e-6f);
    // Some voxels belong to the inner spheres (alpha 0.4).
    int inner = 0;
    for (size_t i = 3; i < t.texels.size(); i += 4) {
        float a = t.texels[i];
        EXPECT_GE(a, 0.0f);
        EXPECT_LE(a, 1.0f);
        if (std::fabs(a - 0.4f) < 1e-6f) ++inner;
    }
    EXPECT_GT(inner, 100);
}

TEST(Textures, PhantomSmallSizes) {
    TextureData t = make("phantom:8");
    EXPECT_EQ(t.width, 8);
    EXPECT_EQ(t.depth, 8);
    expectConsistent(t);
    TextureData one = make("phantom:1");
    expectConsistent(one);
    EXPECT_EQ(one.texels.size(), 4u);
}

// --- image:PATH ----------------------------------------------------------------------------

TEST(Textures, ImageFileIsFlippedBottomRowFirst) {
    std::filesystem::path path = tempDir() / "texture_src.png";
    cgrender::Image image;
    image.width = 3;
    image.height = 2;
    image.pixels.assign(3 * 2 * 4, 1.0f);
    float* topLeft = const_cast<float*>(image.at(0, 0));
    topLeft[0] = 1, topLeft[1] = 0, topLeft[2] = 0;
    float* bottomRight = const_cast<float*>(image.at(2, 1));
    bottomRight[0] = 0, bottomRight[1] = 0, bottomRight[2] = 1;
    std::string error;
    ASSERT_TRUE(cgrender::writeImage(path.string(), image, error)) << error;

    TextureData t = make("image:" + path.string());
    EXPECT_EQ(t.kind, TextureKind::Tex2D);
    EXPECT_EQ(t.width, 3);
    EXPECT_EQ(t.height, 2);
    expectConsistent(t);
    // Memory row 0 is the bottom of the picture: the top-left pixel is in the last row.
    expectRgba(texel(t, 0, 1), 1, 0, 0, 1);
    expectRgba(texel(t, 2, 0), 0, 0, 1, 1);
    expectRgba(texel(t, 0, 0), 1, 1, 1, 1);
}

TEST(Textures, ImageFileGreyExpandsToRgb) {
    std::filesystem::path path = tempDir() / "grey.png";
    const unsigned char grey[2 * 2] = {0, 255, 51, 102}; // top row first
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 2, 1, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, grey));
    ASSERT_TRUE(out->close());

    TextureData t = make("image:" + path.string());
    ASSERT_EQ(t.width, 2);
    ASSERT_EQ(t.height, 2);
    expectRgba(texel(t, 0, 1), 0, 0, 0, 1);
    expectRgba(texel(t, 1, 1), 1, 1, 1, 1);
    expectRgba(texel(t, 0, 0), 0.2f, 0.2f, 0.2f, 1);
    expectRgba(texel(t, 1, 0), 0.4f, 0.4f, 0.4f, 1);
}

// --- data:PATH -----------------------------------------------------------------------------

// Bit patterns the conformance suite feeds through data: textures: they must survive exactly.
uint32_t bitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

float fromBits(uint32_t u) {
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

TEST(Textures, DataFileIsExactNearestClampedBottomRowFirst) {
    // Written with OIIO directly (file row 0 = top), so the row mapping is checked
    // independently of writeImage: texel (i, memory row j) = pixel i of file row j counted
    // from the bottom.
    std::filesystem::path path = tempDir() / "data_src.exr";
    const uint32_t special[] = {0x00000001u, 0x807fffffu, 0x7f800000u, 0xff800000u,
                                0x7fc00000u, 0x80000000u, 0x7f7fffffu, 0x3f800001u};
    const int w = 2, h = 3;
    std::vector<float> file(size_t(w * h * 4));
    for (int row = 0; row < h; ++row) // top row first
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c)
                file[size_t(((row * w) + x) * 4 + c)] = float(row * 100 + x * 10 + c);
    for (int i = 0; i < 8; ++i) file[size_t(i)] = fromBits(special[i]); // top row
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = 3;
    ASSERT_TRUE(out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, file.data()));
    ASSERT_TRUE(out->close());

    TextureData t = make("data:" + path.string());
    EXPECT_EQ(t.kind, TextureKind::Tex2D);
    EXPECT_EQ(t.width, w);
    EXPECT_EQ(t.height, h);
    EXPECT_FALSE(t.linearFilter);
    EXPECT_TRUE(t.clampToEdge);
    expectConsistent(t);
    // File row 2 (the bottom) is memory row 0; file row 0 (the top) is memory row 2.
    for (int j = 0; j < h; ++j)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) {
                const int fileRow = h - 1 - j;
                if (fileRow == 0) continue;
                EXPECT_EQ(texel(t, x, j)[c], float(fileRow * 100 + x * 10 + c))
                    << "texel " << x << "," << j << " channel " << c;
            }
    // Denormals, infinities, NaN, -0 and FLT_MAX keep their bits (alpha included).
    for (int i = 0; i < 8; ++i)
        EXPECT_EQ(bitsOf(texel(t, i / 4, 2)[i % 4]), special[i]) << "value " << i;
}

TEST(Textures, DataFileRoundTripsThroughWriteImage) {
    // What cgrender writes (.exr, 32-bit float) reads back as data: texel for pixel.
    std::filesystem::path path = tempDir() / "data_roundtrip.exr";
    cgrender::Image image;
    image.width = 4;
    image.height = 2;
    image.pixels.resize(4 * 2 * 4);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = fromBits(0x3f800000u + uint32_t(i) * 7919u) * (i % 2 ? -1.f : 1.f);
    std::string error;
    ASSERT_TRUE(cgrender::writeImage(path.string(), image, error)) << error;
    TextureData t = make("data:" + path.string());
    ASSERT_EQ(t.texels.size(), image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_EQ(bitsOf(t.texels[i]), bitsOf(image.pixels[i])) << i;
}

TEST(Textures, DataSpecErrors) {
    std::string error;
    EXPECT_FALSE(cgrender::makeTexture("data:", error).has_value());
    EXPECT_NE(error.find("missing path"), std::string::npos) << error;
    EXPECT_FALSE(cgrender::makeTexture("data:/nonexistent/dir/no_such_data.exr", error));
    EXPECT_NE(error.find("no_such_data.exr"), std::string::npos) << error;
}

// --- errors and defaults -------------------------------------------------------------------

TEST(Textures, BadSpecs) {
    const char* bad[] = {"",
                         "nonsense",
                         "checker:0",
                         "checker:x",
                         "checker:8:1,0,0,1",
                         "checker:8:1,0,0:0,0,0,1",
                         "checker:8:1,0,0,1:0,0,0,1:extra",
                         "gradient:3",
                         "1d-gradient:2",
                         "solid",
                         "solid:1,2,3",
                         "solid:1,2,3,4,5",
                         "solid:a,b,c,d",
                         "envcube:0",
                         "envcube:-4",
                         "envcube:12x",
                         "envcube:8:9",
                         "faces:1,0,0,1",
                         "faces:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0",
                         "layers",
                         "layers:1,0,0",
                         "layers1d:x,0,0,1",
                         "cubearray",
                         "cubearray:1,0,0,1",
                         "cubearray:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1",
                         "cubearray:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1",
                         "cubearray:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0,1:1,0,0",
                         "buffer",
                         "buffer:",
                         "buffer:1,0,0",
                         "buffer:1,0,0,1:x,0,0,1",
                         "phantom:0",
                         "phantom:100000",
                         "image:",
                         "image:/nonexistent/dir/no_such_texture.png"};
    for (const char* spec : bad) {
        std::string error;
        std::optional<TextureData> t = cgrender::makeTexture(spec, error);
        EXPECT_FALSE(t.has_value()) << "'" << spec << "' was accepted";
        EXPECT_FALSE(error.empty()) << "'" << spec << "' gave no message";
    }
    std::string error;
    cgrender::makeTexture("image:/nonexistent/dir/no_such_texture.png", error);
    EXPECT_NE(error.find("no_such_texture.png"), std::string::npos) << error;
}

TEST(Textures, Defaults) {
    EXPECT_STREQ(cgrender::defaultTextureSpec(TextureKind::Tex1D), "1d-gradient");
    EXPECT_STREQ(cgrender::defaultTextureSpec(TextureKind::Tex2D), "checker");
    EXPECT_STREQ(cgrender::defaultTextureSpec(TextureKind::Tex3D), "phantom");
    EXPECT_STREQ(cgrender::defaultTextureSpec(TextureKind::Cube), "envcube");
    for (TextureKind k : {TextureKind::Tex1D, TextureKind::Tex2D, TextureKind::Tex3D,
                          TextureKind::Cube, TextureKind::Buffer})
        for (bool arrayed : {false, true}) {
            TextureData t = cgrender::defaultTexture(k, arrayed);
            EXPECT_EQ(t.kind, k);
            // Arrayed defaults exist for the kinds that have arrays (1D, 2D, cube).
            bool hasArrays = k != TextureKind::Tex3D && k != TextureKind::Buffer;
            EXPECT_EQ(t.arrayed, arrayed && hasArrays) << int(k);
            expectConsistent(t);
            EXPECT_FALSE(t.texels.empty());
            TextureData bySpec = make(cgrender::defaultTextureSpec(k, arrayed));
            EXPECT_EQ(t.texels, bySpec.texels);
        }
    EXPECT_STREQ(cgrender::defaultTextureSpec(TextureKind::Cube, false), "envcube");
    // The cube array default: two cubes, the second the first at half intensity.
    TextureData ca = cgrender::defaultTexture(TextureKind::Cube, true);
    EXPECT_EQ(ca.depth, 12);
    expectRgba(texel(ca, 0, 0, 0), 1, 0, 0, 1);        // cube 0 +X red
    expectRgba(texel(ca, 0, 0, 2), 0, 1, 0, 1);        // cube 0 +Y green
    expectRgba(texel(ca, 0, 0, 11), 0.5f, 0.5f, 0, 1); // cube 1 -Z half yellow
    for (int f = 0; f < 6; ++f)
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_FLOAT_EQ(texel(ca, 0, 0, 6 + f)[ch], 0.5f * texel(ca, 0, 0, f)[ch]);
    TextureData buf = cgrender::defaultTexture(TextureKind::Buffer);
    EXPECT_EQ(buf.width, 4);
    expectRgba(texel(buf, 2, 0), 0, 0, 1, 1);
    expectRgba(texel(buf, 3, 0), 1, 1, 1, 1);
    TextureData l2 = cgrender::defaultTexture(TextureKind::Tex2D, true);
    EXPECT_EQ(l2.depth, 3);
    expectRgba(texel(l2, 0, 0, 1), 0, 1, 0, 1);
    // Multisample defaults: 4 samples red, green, blue, white; the array adds a second layer
    // at half intensity.
    for (bool arrayed : {false, true}) {
        TextureData ms = cgrender::defaultTexture(TextureKind::Tex2DMS, arrayed);
        EXPECT_EQ(ms.kind, TextureKind::Tex2DMS);
        EXPECT_EQ(ms.arrayed, arrayed);
        EXPECT_EQ(ms.samples, 4);
        EXPECT_EQ(ms.depth, arrayed ? 2 : 1);
        expectConsistent(ms);
        EXPECT_EQ(ms.texels,
                  make(cgrender::defaultTextureSpec(TextureKind::Tex2DMS, arrayed)).texels);
        expectRgba(sampleAt(ms, 0, 0, 0, 0), 1, 0, 0, 1);
        expectRgba(sampleAt(ms, 0, 0, 0, 1), 0, 1, 0, 1);
        expectRgba(sampleAt(ms, 0, 0, 0, 3), 1, 1, 1, 1);
        if (arrayed) {
            expectRgba(sampleAt(ms, 0, 0, 1, 2), 0, 0, 0.5f, 1);
            expectRgba(sampleAt(ms, 0, 0, 1, 3), 0.5f, 0.5f, 0.5f, 1);
        }
    }
}

} // namespace

TEST(Textures, IntegerTexelsRoundEachChannel) {
    std::string error;
    TextureData t = make("buffer:3,-7,100.4,1:2.5,0,-0.4,65536");
    auto s = cgrender::integerTexels(t, true, error);
    ASSERT_TRUE(s.has_value()) << error;
    // Round to nearest, ties to even (nearbyint): 2.5 -> 2, -0.4 -> 0 (as a word, 0).
    const std::vector<uint32_t> want{3u, uint32_t(-7), 100u, 1u, 2u, 0u, 0u, 65536u};
    EXPECT_EQ(*s, want);
    // Unsigned: a negative channel is an error naming the texel and channel.
    EXPECT_FALSE(cgrender::integerTexels(t, false, error).has_value());
    EXPECT_NE(error.find("texel 0 channel 1"), std::string::npos) << error;
    // Spec colours are floats: integers up to 2^24 are exact; 3e9 fits an unsigned int only.
    auto u = cgrender::integerTexels(make("solid:3e9,16777216,1,2"), false, error);
    ASSERT_TRUE(u.has_value()) << error;
    EXPECT_EQ((*u)[0], 3000000000u);
    EXPECT_EQ((*u)[1], 16777216u);
    EXPECT_FALSE(cgrender::integerTexels(make("solid:3e9,0,0,0"), true, error).has_value());
    EXPECT_NE(error.find("32-bit int"), std::string::npos) << error;
}
