// Per-channel image statistics (image_stats.h).
#include "core/image_stats.h"

#include <cmath>
#include <cstdio>

namespace cgrender {

ImageStats imageStats(const Image& image) {
    ImageStats s;
    std::array<double, 4> sum{};
    size_t pixels = image.pixels.size() / 4;
    for (size_t p = 0; p < pixels; ++p) {
        bool nonFinite = false;
        for (size_t c = 0; c < 4; ++c) {
            double v = image.pixels[p * 4 + c];
            ChannelStats& ch = s.channels[c];
            if (std::isnan(v)) {
                ++ch.nan, nonFinite = true;
            } else if (std::isinf(v)) {
                ++(v > 0 ? ch.positiveInfinity : ch.negativeInfinity), nonFinite = true;
            } else {
                if (ch.finite == 0 || v < ch.min) ch.min = v;
                if (ch.finite == 0 || v > ch.max) ch.max = v;
                if (v < 0) ++ch.negative;
                ++ch.finite;
                sum[c] += v;
            }
        }
        if (nonFinite) ++s.nonFinitePixels;
    }
    for (size_t c = 0; c < 4; ++c)
        if (s.channels[c].finite) s.channels[c].mean = sum[c] / double(s.channels[c].finite);
    return s;
}

std::string formatImageStats(const ImageStats& stats, const Image& image) {
    static const char* names[4] = {"R", "G", "B", "A"};
    std::string out;
    char line[256];
    for (size_t c = 0; c < 4; ++c) {
        const ChannelStats& ch = stats.channels[c];
        std::snprintf(line, sizeof line,
                      "%s: min %.6g max %.6g mean %.6g nan %ld +inf %ld -inf %ld negative %ld\n",
                      names[c], ch.min, ch.max, ch.mean, ch.nan, ch.positiveInfinity,
                      ch.negativeInfinity, ch.negative);
        out += line;
    }
    std::snprintf(line, sizeof line, "non-finite pixels: %ld of %d x %d\n", stats.nonFinitePixels,
                  image.width, image.height);
    return out + line;
}

std::string nonFiniteSummary(const ImageStats& stats) {
    if (stats.nonFinitePixels == 0) return "";
    static const char* names[4] = {"R", "G", "B", "A"};
    std::string detail;
    for (size_t c = 0; c < 4; ++c) {
        const ChannelStats& ch = stats.channels[c];
        std::string parts;
        auto add = [&](long n, const char* what) {
            if (n) parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + what;
        };
        add(ch.nan, "NaN");
        add(ch.positiveInfinity, "+inf");
        add(ch.negativeInfinity, "-inf");
        if (!parts.empty())
            detail += (detail.empty() ? "" : "; ") + std::string(names[c]) + ": " + parts;
    }
    return std::to_string(stats.nonFinitePixels) + " pixel" +
           (stats.nonFinitePixels == 1 ? "" : "s") + " hold NaN or infinite values (" + detail +
           ")";
}

} // namespace cgrender
