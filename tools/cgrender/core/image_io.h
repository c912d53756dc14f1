// Image files for cgrender and the golden-image tests, through OpenImageIO.
//
// Design note: the renderer's pixels are RGBA float, rows bottom first (see textures.h);
// files are written top row first like every image viewer expects, so writeImage flips.
// The format follows the extension: .png (8-bit, values clamped to 0..1 and rounded),
// .exr (32-bit float; OpenImageIO's OpenEXR plugin), .pfm (32-bit float, Portable Float Map).
// Notes: PNG alpha is straight (unassociated) both ways, never premultiplied. PFM is read and
// written here, not by OpenImageIO; it holds RGB only, so alpha is dropped on write and reads
// back as 1, and its rows are stored bottom first as the PFM format prescribes (other readers
// still show it upright).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cgrender {

struct Image {
    int width = 0, height = 0;
    std::vector<float> pixels; // RGBA, width * height * 4, rows bottom first
    const float* at(int x, int yFromTop) const {
        return &pixels[(size_t(height - 1 - yFromTop) * size_t(width) + size_t(x)) * 4];
    }
};

// Writes an image; false and `error` on failure (unknown extension, I/O error).
bool writeImage(const std::string& path, const Image& image, std::string& error);

// Reads any image OpenImageIO can read into RGBA float (grey -> rgb, missing alpha -> 1).
std::optional<Image> readImage(const std::string& path, std::string& error);

struct ImageComparison {
    bool sameSize = false;
    double maxError = 0;          // largest per-channel absolute difference
    double meanError = 0;         // mean over all channels of all pixels
    long pixelsOverTolerance = 0; // pixels with any channel differing by more than the tolerance
    int worstX = 0, worstY = 0;   // top-left-origin coordinates of the largest difference
};

// Compares two images channel by channel. `tolerance` decides pixelsOverTolerance only.
// Different sizes: sameSize = false and the other fields stay zero. A NaN against a number
// counts as an infinite difference; NaN against NaN as none.
ImageComparison compareImages(const Image& a, const Image& b, double tolerance);

// A diff image for a failed comparison: |a - b| per channel, scaled by `gain` and clamped,
// alpha 1; pixels over the tolerance are painted magenta so small errors stand out.
// Images of different sizes are aligned at the top-left; pixels only one of them has are magenta.
Image diffImage(const Image& a, const Image& b, double tolerance, double gain = 4.0);

} // namespace cgrender
