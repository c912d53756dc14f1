// Our uncompressed EXR reader/writer (tools/cgrender/core/exr_lite.h), checked against
// OpenImageIO in both directions, so a file either one writes is read the same by the other.
#include "core/exr_lite.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace {

using cgrender::Image;

std::string tempPath(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                ("cgrender_exr_lite_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

// 3x2 with distinct values in every channel, including the awkward ones.
Image awkward() {
    Image image;
    image.width = 3;
    image.height = 2;
    const float inf = std::numeric_limits<float>::infinity();
    image.pixels = {0.0f,          -0.0f,  1.0f,    0.25f, // bottom row
                    -2.5f,         1e-40f, 3.4e38f, 0.0f,  inf,   -inf,   0.5f,     1.0f,
                    std::nanf(""), 7.0f,   -8.0f,   0.75f, // top row
                    1.0f / 3.0f,   100.0f, 1e-8f,   2.0f,  -1.0f, 0.125f, 65504.0f, -0.5f};
    return image;
}

bool sameBits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(ExrLite, OpenImageIOReadsWhatWeWrite) {
    const Image image = awkward();
    const std::string path = tempPath("ours.exr");
    std::string error;
    ASSERT_TRUE(cgrender::writeUncompressedExr(path, image, error)) << error;
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.width, 3);
    ASSERT_EQ(spec.height, 2);
    ASSERT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.channelnames[0], "R");
    EXPECT_EQ(spec.channelnames[3], "A");
    std::vector<float> data(24);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, data.data()));
    for (int y = 0; y < 2; ++y) // OIIO scanline 0 = top = Image row 1
        for (int i = 0; i < 12; ++i)
            EXPECT_TRUE(sameBits(data[size_t(y * 12 + i)], image.pixels[size_t((1 - y) * 12 + i)]))
                << "scanline " << y << " float " << i;
}

TEST(ExrLite, ReadsWhatOpenImageIOWritesUncompressed) {
    const Image image = awkward();
    const std::string path = tempPath("oiio.exr");
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(3, 2, 4, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "none");
    ASSERT_TRUE(out->open(path, spec));
    std::vector<float> flipped(24);
    for (int y = 0; y < 2; ++y)
        std::copy_n(&image.pixels[size_t((1 - y) * 12)], 12, &flipped[size_t(y * 12)]);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, flipped.data()));
    ASSERT_TRUE(out->close());
    std::string error;
    std::optional<Image> back = cgrender::readUncompressedExr(path, error);
    ASSERT_TRUE(back) << error;
    ASSERT_EQ(back->width, 3);
    ASSERT_EQ(back->height, 2);
    for (size_t i = 0; i < 24; ++i) EXPECT_TRUE(sameBits(back->pixels[i], image.pixels[i])) << i;
}

TEST(ExrLite, RoundTripsAndReadsRgbWithoutAlphaAsOpaque) {
    std::string error;
    const std::string path = tempPath("round.exr");
    ASSERT_TRUE(cgrender::writeUncompressedExr(path, awkward(), error)) << error;
    std::optional<Image> back = cgrender::readUncompressedExr(path, error);
    ASSERT_TRUE(back) << error;
    for (size_t i = 0; i < 24; ++i) EXPECT_TRUE(sameBits(back->pixels[i], awkward().pixels[i]));

    const std::string rgb = tempPath("rgb.exr");
    auto out = OIIO::ImageOutput::create(rgb);
    OIIO::ImageSpec spec(1, 1, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "none");
    ASSERT_TRUE(out->open(rgb, spec));
    const float px[3] = {0.5f, 0.25f, 2.0f};
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px));
    ASSERT_TRUE(out->close());
    back = cgrender::readUncompressedExr(rgb, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->pixels, (std::vector<float>{0.5f, 0.25f, 2.0f, 1.0f}));
}

TEST(ExrLite, RefusesWhatItCannotReadWithAReason) {
    // OpenImageIO's default compression (zip) and half channels are not ours to read.
    const std::string zip = tempPath("zip.exr");
    auto out = OIIO::ImageOutput::create(zip);
    ASSERT_TRUE(out->open(zip, OIIO::ImageSpec(2, 2, 4, OIIO::TypeDesc::FLOAT)));
    std::vector<float> zeros(16, 0.0f);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, zeros.data()));
    ASSERT_TRUE(out->close());
    std::string error;
    EXPECT_FALSE(cgrender::readUncompressedExr(zip, error));
    EXPECT_NE(error.find("compressed"), std::string::npos) << error;

    const std::string half = tempPath("half.exr");
    out = OIIO::ImageOutput::create(half);
    OIIO::ImageSpec spec(2, 2, 4, OIIO::TypeDesc::HALF);
    spec.attribute("compression", "none");
    ASSERT_TRUE(out->open(half, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, zeros.data()));
    ASSERT_TRUE(out->close());
    EXPECT_FALSE(cgrender::readUncompressedExr(half, error));
    EXPECT_NE(error.find("FLOAT"), std::string::npos) << error;
}

TEST(ExrLite, TruncatedOrCorruptFilesAreErrorsNotCrashes) {
    std::string error;
    const std::string good = tempPath("good.exr");
    ASSERT_TRUE(cgrender::writeUncompressedExr(good, awkward(), error)) << error;
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string bad = tempPath("bad.exr");
    // Every prefix of the file, and the file with each header byte flipped.
    for (size_t n = 0; n < bytes.size(); n += 7) {
        std::ofstream(bad, std::ios::binary | std::ios::trunc).write(bytes.data(), long(n));
        EXPECT_FALSE(cgrender::readUncompressedExr(bad, error)) << "prefix " << n;
    }
    for (size_t i = 8; i < 340 && i < bytes.size(); ++i) {
        std::string copy = bytes;
        copy[i] = char(copy[i] ^ 0xff);
        std::ofstream(bad, std::ios::binary | std::ios::trunc)
            .write(copy.data(), long(copy.size()));
        (void)cgrender::readUncompressedExr(bad,
                                            error); // may succeed (a float flipped); never crash
    }
    EXPECT_FALSE(cgrender::readUncompressedExr(tempPath("missing.exr"), error));
    Image empty;
    EXPECT_FALSE(cgrender::writeUncompressedExr(tempPath("empty.exr"), empty, error));
}

} // namespace
