// imageStats (core/image_stats.h): counts and ranges computed by hand for small images.
#include "core/image_stats.h"

#include <gtest/gtest.h>

#include <limits>

namespace cgrender {
namespace {

Image image(std::vector<float> pixels, int width) {
    Image i;
    i.width = width;
    i.height = int(pixels.size() / 4) / width;
    i.pixels = std::move(pixels);
    return i;
}

TEST(ImageStats, RangesCoverFiniteValuesOnly) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    Image im = image({0.5f, -1.0f, 2.0f, 1.0f, //
                      nan, 0.25f, inf, 1.0f,   //
                      1.5f, 0.75f, -inf, 1.0f},
                     3);
    ImageStats s = imageStats(im);
    EXPECT_EQ(s.nonFinitePixels, 2);
    EXPECT_EQ(s.channels[0].nan, 1);
    EXPECT_EQ(s.channels[0].finite, 2);
    EXPECT_DOUBLE_EQ(s.channels[0].min, 0.5);
    EXPECT_DOUBLE_EQ(s.channels[0].max, 1.5);
    EXPECT_DOUBLE_EQ(s.channels[0].mean, 1.0);
    EXPECT_EQ(s.channels[1].negative, 1);
    EXPECT_DOUBLE_EQ(s.channels[1].mean, 0.0);
    EXPECT_EQ(s.channels[2].positiveInfinity, 1);
    EXPECT_EQ(s.channels[2].negativeInfinity, 1);
    EXPECT_DOUBLE_EQ(s.channels[2].min, 2.0);
    EXPECT_EQ(s.channels[3].finite, 3);
    EXPECT_EQ(nonFiniteSummary(s), "2 pixels hold NaN or infinite values (R: 1 NaN; B: 1 +inf, "
                                   "1 -inf)");
    std::string text = formatImageStats(s, im);
    EXPECT_NE(text.find("R: min 0.5 max 1.5 mean 1 nan 1 +inf 0 -inf 0 negative 0\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("non-finite pixels: 2 of 3 x 1\n"), std::string::npos) << text;
}

TEST(ImageStats, AFiniteImageHasNoSummary) {
    ImageStats s = imageStats(image({0, 0, 0, 1, -0.0f, 1, 1, 1}, 2));
    EXPECT_EQ(s.nonFinitePixels, 0);
    EXPECT_EQ(s.channels[0].negative, 0); // -0 is not below zero
    EXPECT_EQ(nonFiniteSummary(s), "");
}

} // namespace
} // namespace cgrender
