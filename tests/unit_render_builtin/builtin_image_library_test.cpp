// image_io built with the builtin image library (CGC_IMAGE_IO=builtin, docs/gpu.md), linked
// here on its own beside the normal OpenImageIO build: EXR and PFM work, PNG is refused with a
// reason, and the files it writes read back bit for bit.
#include "core/image_io.h"
#include "core/image_library/image_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace {

std::string tempPath(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                ("cgrender_builtin_image_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

cgrender::Image gradient() {
    cgrender::Image image;
    image.width = 4;
    image.height = 3;
    for (int i = 0; i < 12; ++i)
        for (float v : {i / 11.0f, 1.0f - i / 11.0f, -float(i), 0.5f + i})
            image.pixels.push_back(v);
    return image;
}

TEST(BuiltinImageLibrary, IsTheOneLinked) {
    EXPECT_STREQ(cgrender::imageLibraryName(), "builtin");
}

TEST(BuiltinImageLibrary, ExrRoundTripsEveryChannel) {
    std::string error;
    const std::string path = tempPath("g.exr");
    ASSERT_TRUE(cgrender::writeImage(path, gradient(), error)) << error;
    std::optional<cgrender::Image> back = cgrender::readImage(path, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->width, 4);
    EXPECT_EQ(back->height, 3);
    EXPECT_EQ(back->pixels, gradient().pixels);
}

TEST(BuiltinImageLibrary, PfmStillWorks) {
    std::string error;
    const std::string path = tempPath("g.pfm");
    ASSERT_TRUE(cgrender::writeImage(path, gradient(), error)) << error;
    std::optional<cgrender::Image> back = cgrender::readImage(path, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->pixels[4], gradient().pixels[4]); // red of pixel 1
    EXPECT_EQ(back->pixels[7], 1.0f);                 // PFM has no alpha
}

TEST(BuiltinImageLibrary, PngIsRefusedWithTheReasonAndNoFile) {
    std::string error;
    const std::string path = tempPath("g.png");
    std::filesystem::remove(path);
    EXPECT_FALSE(cgrender::writeImage(path, gradient(), error));
    EXPECT_NE(error.find("OpenImageIO"), std::string::npos) << error;
    EXPECT_NE(error.find(".exr or .pfm"), std::string::npos) << error;
    EXPECT_FALSE(std::filesystem::exists(path));
    error.clear();
    EXPECT_FALSE(cgrender::readImage(tempPath("G.PNG"), error));
    EXPECT_NE(error.find("OpenImageIO"), std::string::npos) << error;
}

} // namespace
