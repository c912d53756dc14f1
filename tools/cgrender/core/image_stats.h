// Per-channel statistics of an image: what `cgimgdiff --stats` prints and what cgrender checks
// before it writes a picture.
//
// Design note: an 8-bit file stores a NaN as 0 and an infinity as 255, so a render that went
// non-finite looks merely dark or bright in a PNG. The counts are taken on the float pixels
// the renderer read back, before any file format has a say; min, max and mean cover the finite
// values only, so one NaN does not hide the range of the rest.
#pragma once

#include "core/image_io.h"

#include <array>
#include <string>

namespace cgrender {

struct ChannelStats {
    double min = 0, max = 0, mean = 0; // over the finite values (0 when there are none)
    long finite = 0, nan = 0, positiveInfinity = 0, negativeInfinity = 0;
    long negative = 0; // finite values below zero (and -0 is not negative)
};

struct ImageStats {
    std::array<ChannelStats, 4> channels; // R, G, B, A
    long nonFinitePixels = 0;             // pixels with any channel NaN or infinite
};

ImageStats imageStats(const Image& image);

// One line per channel ("R: min 0 max 1 mean 0.5 nan 0 +inf 0 -inf 0 negative 0"), then
// "non-finite pixels: N of W x H".
std::string formatImageStats(const ImageStats& stats, const Image& image);

// "3 pixels hold NaN or infinite values (R: 2 NaN; G: 1 +inf)"; empty when every value is
// finite.
std::string nonFiniteSummary(const ImageStats& stats);

} // namespace cgrender
