// isGlslReserved without a table built at start-up (glsl_names.cpp: a list sorted at compile
// time plus rules for the generated families). Checked here family by family, including the
// near misses a rule could wrongly accept; names_test.cpp checks the renaming built on it.
#include "backends/glsl/glsl_names.h"

#include <gtest/gtest.h>

namespace {

using cgc::glsl::isGlslReserved;

TEST(GlslReservedLookup, ListedWordsAreReserved) {
    for (const char* w : {"attribute", "uniform", "texture", "sampler2D", "main", "spirv_type",
                          "uint64_t", "rayQueryEXT", "subpassInputMS", "image2DArray"})
        EXPECT_TRUE(isGlslReserved(w)) << w;
}

TEST(GlslReservedLookup, SizedVectorAndMatrixFamilies) {
    for (const char* w : {"i8vec2", "u16vec3", "i64vec4", "f16vec2", "f64vec4", "f32mat2",
                          "f16mat4", "f64mat2x3", "f32mat4x4", "f16mat3x2"})
        EXPECT_TRUE(isGlslReserved(w)) << w;
    for (const char* w : {"i8vec1", "i8vec5", "i8vec22", "i8vec", "f64mat5", "f64mat2x5",
                          "f64mat2y3", "f64mat2x", "f8mat2", "i8mat2", "f32mat2x3x4"})
        EXPECT_FALSE(isGlslReserved(w)) << w;
}

TEST(GlslReservedLookup, HalfPrecisionOpaqueFamilies) {
    for (const char* w :
         {"f16sampler2D", "f16sampler2DShadow", "f16image2D", "f16texture3D", "f16subpassInput"})
        EXPECT_TRUE(isGlslReserved(w)) << w;
    for (const char* w : {"f16uniform", "f16main", "f16sampler9D", "f16", "f16f16sampler2D"})
        EXPECT_FALSE(isGlslReserved(w)) << w;
}

TEST(GlslReservedLookup, OrdinaryNamesAreNot) {
    for (const char* w : {"", "color", "position_", "Texture", "mainv", "light0"})
        EXPECT_FALSE(isGlslReserved(w)) << w;
}

} // namespace
