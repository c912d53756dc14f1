// Image files and comparisons (tools/cgrender/core/image_io.h).
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using cgrender::Image;

std::filesystem::path tempDir() {
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                ("cgrender_image_io_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

float* px(Image& image, int x, int yFromTop) {
    return const_cast<float*>(image.at(x, yFromTop));
}

Image blank(int w, int h, float r = 0, float g = 0, float b = 0, float a = 1) {
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.resize(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
        image.pixels[i * 4 + 0] = r;
        image.pixels[i * 4 + 1] = g;
        image.pixels[i * 4 + 2] = b;
        image.pixels[i * 4 + 3] = a;
    }
    return image;
}

// A 5x3 image whose every channel is a distinct value in 0..1 (alpha not 1 everywhere).
Image pattern() {
    Image image = blank(5, 3);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float((i * 37) % 61) / 60.0f;
    return image;
}

Image writeAndRead(const std::string& name, const Image& image) {
    std::string path = (tempDir() / name).string();
    std::string error;
    EXPECT_TRUE(cgrender::writeImage(path, image, error)) << error;
    std::optional<Image> back = cgrender::readImage(path, error);
    EXPECT_TRUE(back.has_value()) << error;
    return back ? *back : Image{};
}

TEST(ImageIo, AtIndexesFromTheTop) {
    Image image = blank(2, 3);
    // The top row is the last one in memory.
    EXPECT_EQ(image.at(0, 0), &image.pixels[2 * 2 * 4]);
    EXPECT_EQ(image.at(1, 2), &image.pixels[1 * 4]);
}

TEST(ImageIo, PngRoundTripWithin8Bits) {
    Image image = pattern();
    px(image, 0, 0)[0] = 1.5f;  // clamped to 1
    px(image, 1, 0)[1] = -0.5f; // clamped to 0
    px(image, 2, 0)[2] = 0.5f;  // 127.5 rounds to 128
    Image back = writeAndRead("round.png", image);
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.height, 3);
    ASSERT_EQ(back.pixels.size(), image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        float expected = std::clamp(image.pixels[i], 0.0f, 1.0f);
        EXPECT_NEAR(back.pixels[i], expected, 0.5f / 255.0f + 1e-6f) << "float " << i;
    }
    EXPECT_EQ(back.at(0, 0)[0], 1.0f);
    EXPECT_EQ(back.at(1, 0)[1], 0.0f);
    EXPECT_FLOAT_EQ(back.at(2, 0)[2], 128.0f / 255.0f);
}

TEST(ImageIo, PngKeepsStraightAlpha) {
    // A translucent pixel keeps its colour: no premultiplying on either side.
    Image image = blank(1, 1, 0.8f, 0.4f, 0.2f, 0.5f);
    Image back = writeAndRead("alpha.png", image);
    ASSERT_EQ(back.pixels.size(), 4u);
    EXPECT_NEAR(back.pixels[0], 0.8f, 0.5f / 255);
    EXPECT_NEAR(back.pixels[1], 0.4f, 0.5f / 255);
    EXPECT_NEAR(back.pixels[2], 0.2f, 0.5f / 255);
    EXPECT_NEAR(back.pixels[3], 0.5f, 0.5f / 255 + 1e-6f);
}

TEST(ImageIo, ExrRoundTripIsExact) {
    Image image = pattern();
    px(image, 3, 1)[0] = 7.25f; // HDR values survive
    px(image, 4, 2)[1] = -0.125f;
    Image back = writeAndRead("round.exr", image);
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST(ImageIo, PfmRoundTripIsExactRgbAlphaBecomesOne) {
    Image image = pattern();
    px(image, 3, 1)[0] = 7.25f;
    px(image, 4, 2)[1] = -0.125f;
    Image back = writeAndRead("round.pfm", image);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    ASSERT_EQ(back.pixels.size(), image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_EQ(back.pixels[i], (i % 4 == 3) ? 1.0f : image.pixels[i]) << "float " << i;
}

// A red pixel at the top-left stays there through every format, and is the last memory row.
TEST(ImageIo, OrientationPreserved) {
    for (const char* name : {"orient.png", "orient.exr", "orient.pfm"}) {
        Image image = blank(4, 3, 0, 0, 0, 1);
        px(image, 0, 0)[0] = 1;
        px(image, 3, 2)[2] = 1; // bottom-right blue
        Image back = writeAndRead(name, image);
        ASSERT_EQ(back.width, 4) << name;
        ASSERT_EQ(back.height, 3) << name;
        EXPECT_EQ(back.at(0, 0)[0], 1.0f) << name;
        EXPECT_EQ(back.at(3, 2)[2], 1.0f) << name;
        EXPECT_EQ(back.at(0, 2)[0], 0.0f) << name;
        // Memory: last row, first pixel.
        EXPECT_EQ(back.pixels[(2 * 4 + 0) * 4 + 0], 1.0f) << name;
        // Bottom-right: first row, last pixel.
        EXPECT_EQ(back.pixels[(0 * 4 + 3) * 4 + 2], 1.0f) << name;
    }
}

// Other readers see the file upright: OpenImageIO's scanline 0 is the top row.
TEST(ImageIo, FilesAreTopRowFirstForOtherReaders) {
    for (const char* name : {"other.png", "other.exr", "other.pfm"}) {
        Image image = blank(2, 2, 0, 0, 0, 1);
        px(image, 0, 0)[0] = 1; // top-left red
        std::string path = (tempDir() / name).string();
        std::string error;
        ASSERT_TRUE(cgrender::writeImage(path, image, error)) << error;
        auto in = OIIO::ImageInput::open(path);
        ASSERT_TRUE(in) << name << ": " << OIIO::geterror();
        const OIIO::ImageSpec& spec = in->spec();
        ASSERT_EQ(spec.width, 2);
        ASSERT_EQ(spec.height, 2);
        int channels = spec.nchannels;
        EXPECT_EQ(channels, std::string(name).ends_with(".pfm") ? 3 : 4) << name;
        std::vector<float> data(size_t(4 * channels));
        ASSERT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()));
        EXPECT_EQ(data[0], 1.0f) << name;                    // scanline 0, pixel 0: red
        EXPECT_EQ(data[size_t(2 * channels)], 0.0f) << name; // scanline 1, pixel 0: black
    }
}

TEST(ImageIo, ReadExpandsGreyAndRgb) {
    std::string path = (tempDir() / "rgb.png").string();
    const unsigned char rgb[2 * 1 * 3] = {255, 0, 51, 0, 102, 255};
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb));
    ASSERT_TRUE(out->close());
    std::string error;
    std::optional<Image> image = cgrender::readImage(path, error);
    ASSERT_TRUE(image) << error;
    ASSERT_EQ(image->pixels.size(), 8u);
    EXPECT_FLOAT_EQ(image->at(0, 0)[0], 1.0f);
    EXPECT_FLOAT_EQ(image->at(0, 0)[2], 0.2f);
    EXPECT_FLOAT_EQ(image->at(0, 0)[3], 1.0f);
    EXPECT_FLOAT_EQ(image->at(1, 0)[1], 0.4f);
    EXPECT_FLOAT_EQ(image->at(1, 0)[3], 1.0f);

    path = (tempDir() / "greyalpha.png").string();
    const unsigned char ga[1 * 2 * 2] = {255, 51, 102, 255}; // top: (1, 0.2), bottom: (0.4, 1)
    out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(1, 2, 2, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, ga));
    ASSERT_TRUE(out->close());
    image = cgrender::readImage(path, error);
    ASSERT_TRUE(image) << error;
    EXPECT_FLOAT_EQ(image->at(0, 0)[0], 1.0f);
    EXPECT_FLOAT_EQ(image->at(0, 0)[1], 1.0f);
    EXPECT_FLOAT_EQ(image->at(0, 0)[2], 1.0f);
    EXPECT_FLOAT_EQ(image->at(0, 0)[3], 0.2f);
    EXPECT_FLOAT_EQ(image->at(0, 1)[1], 0.4f);
    EXPECT_FLOAT_EQ(image->at(0, 1)[3], 1.0f);
}

TEST(ImageIo, Errors) {
    std::string error;
    Image image = blank(2, 2);
    EXPECT_FALSE(cgrender::writeImage((tempDir() / "x.unknownext").string(), image, error));
    EXPECT_NE(error.find("unknownext"), std::string::npos) << error;
    error.clear();
    EXPECT_FALSE(cgrender::writeImage("/nonexistent/dir/x.png", image, error));
    EXPECT_FALSE(error.empty());
    error.clear();
    EXPECT_FALSE(cgrender::writeImage("/nonexistent/dir/x.pfm", image, error));
    EXPECT_FALSE(error.empty());
    error.clear();
    Image broken = blank(2, 2);
    broken.pixels.pop_back();
    EXPECT_FALSE(cgrender::writeImage((tempDir() / "broken.png").string(), broken, error));
    EXPECT_FALSE(error.empty());
    error.clear();
    EXPECT_FALSE(cgrender::readImage("/nonexistent/dir/missing.png", error));
    EXPECT_NE(error.find("missing.png"), std::string::npos) << error;
    error.clear();
    std::string junk = (tempDir() / "junk.pfm").string();
    std::ofstream(junk) << "P6\n1 1\n255\nabc";
    EXPECT_FALSE(cgrender::readImage(junk, error));
    EXPECT_FALSE(error.empty());
    error.clear();
    std::ofstream(junk, std::ios::trunc) << "PF\n4 4\n-1.0\nshort";
    EXPECT_FALSE(cgrender::readImage(junk, error));
    EXPECT_FALSE(error.empty());
}

// --- comparisons ---------------------------------------------------------------------------

TEST(ImageIo, CompareIdentical) {
    Image a = pattern();
    cgrender::ImageComparison c = cgrender::compareImages(a, a, 0.0);
    EXPECT_TRUE(c.sameSize);
    EXPECT_EQ(c.maxError, 0.0);
    EXPECT_EQ(c.meanError, 0.0);
    EXPECT_EQ(c.pixelsOverTolerance, 0);
}

TEST(ImageIo, CompareStatistics) {
    Image a = blank(4, 4, 0.5f, 0.5f, 0.5f, 1);
    Image b = a;
    px(b, 3, 0)[1] += 0.25f;  // worst, at the top-right
    px(b, 1, 2)[0] -= 0.01f;  // under a tolerance of 0.02
    px(b, 2, 3)[2] += 0.125f; // over
    cgrender::ImageComparison c = cgrender::compareImages(a, b, 0.02);
    EXPECT_TRUE(c.sameSize);
    EXPECT_NEAR(c.maxError, 0.25, 1e-6);
    EXPECT_NEAR(c.meanError, (0.25 + 0.01 + 0.125) / (4 * 4 * 4), 1e-6);
    EXPECT_EQ(c.pixelsOverTolerance, 2);
    EXPECT_EQ(c.worstX, 3);
    EXPECT_EQ(c.worstY, 0);
    // The tolerance only changes the count.
    cgrender::ImageComparison loose = cgrender::compareImages(a, b, 0.2);
    EXPECT_EQ(loose.pixelsOverTolerance, 1);
    EXPECT_EQ(loose.maxError, c.maxError);
    // Several channels over in one pixel count once.
    px(b, 0, 3)[0] += 0.5f;
    px(b, 0, 3)[3] -= 0.5f;
    cgrender::ImageComparison twice = cgrender::compareImages(a, b, 0.02);
    EXPECT_EQ(twice.pixelsOverTolerance, 3);
    EXPECT_EQ(twice.worstX, 0);
    EXPECT_EQ(twice.worstY, 3);
}

TEST(ImageIo, CompareSizeMismatch) {
    cgrender::ImageComparison c = cgrender::compareImages(blank(4, 4), blank(4, 5), 0.02);
    EXPECT_FALSE(c.sameSize);
    c = cgrender::compareImages(blank(4, 4), blank(5, 4), 0.02);
    EXPECT_FALSE(c.sameSize);
}

TEST(ImageIo, CompareNanIsADifference) {
    Image a = blank(2, 2, 0.5f, 0.5f, 0.5f, 1);
    Image b = a;
    px(b, 1, 1)[0] = std::nanf("");
    cgrender::ImageComparison c = cgrender::compareImages(a, b, 0.02);
    EXPECT_EQ(c.pixelsOverTolerance, 1);
    EXPECT_GT(c.maxError, 1.0);
    EXPECT_EQ(c.worstX, 1);
    EXPECT_EQ(c.worstY, 1);
    EXPECT_EQ(cgrender::compareImages(b, b, 0.0).pixelsOverTolerance, 0);
}

TEST(ImageIo, DiffImage) {
    Image a = blank(3, 2, 0.5f, 0.5f, 0.5f, 1);
    Image b = a;
    px(b, 0, 0)[0] += 0.01f; // small: scaled by the gain, not magenta
    px(b, 2, 1)[1] += 0.3f;  // over: magenta
    Image d = cgrender::diffImage(a, b, 0.02, 4.0);
    ASSERT_EQ(d.width, 3);
    ASSERT_EQ(d.height, 2);
    ASSERT_EQ(d.pixels.size(), 3u * 2 * 4);
    EXPECT_NEAR(d.at(0, 0)[0], 0.04f, 1e-5f);
    EXPECT_NEAR(d.at(0, 0)[1], 0.0f, 1e-6f);
    EXPECT_EQ(d.at(0, 0)[3], 1.0f);
    EXPECT_EQ(d.at(2, 1)[0], 1.0f);
    EXPECT_EQ(d.at(2, 1)[1], 0.0f);
    EXPECT_EQ(d.at(2, 1)[2], 1.0f);
    EXPECT_EQ(d.at(2, 1)[3], 1.0f);
    // Identical pixels are black.
    EXPECT_EQ(d.at(1, 0)[0], 0.0f);
    EXPECT_EQ(d.at(1, 0)[1], 0.0f);
    EXPECT_EQ(d.at(1, 0)[2], 0.0f);
    EXPECT_EQ(d.at(1, 0)[3], 1.0f);
    // The gain clamps.
    Image big = cgrender::diffImage(a, b, 1.0, 100.0);
    EXPECT_EQ(big.at(2, 1)[1], 1.0f);
    EXPECT_EQ(big.at(2, 1)[0], 0.0f);
}

TEST(ImageIo, DiffImageOfDifferentSizes) {
    Image d = cgrender::diffImage(blank(2, 2), blank(3, 1), 0.02);
    ASSERT_EQ(d.width, 3);
    ASSERT_EQ(d.height, 2);
    // Aligned at the top-left: (0, 0) exists in both, (2, 0) and (0, 1) in one only.
    EXPECT_EQ(d.at(0, 0)[0], 0.0f);
    EXPECT_EQ(d.at(2, 0)[0], 1.0f);
    EXPECT_EQ(d.at(2, 0)[2], 1.0f);
    EXPECT_EQ(d.at(0, 1)[0], 1.0f);
}

} // namespace
