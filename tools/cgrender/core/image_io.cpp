// Image files: PFM here, PNG and EXR through the image library chosen at build time
// (core/image_library/, see image_io.h).
#include "core/image_io.h"
#include "core/image_library/image_library.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

namespace cgrender {
namespace {

std::string lowerExtension(const std::string& path) {
    size_t slash = path.find_last_of('/');
    size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool validImage(const Image& image, std::string& error) {
    if (image.width <= 0 || image.height <= 0) {
        error = "image has no pixels (" + std::to_string(image.width) + "x" +
                std::to_string(image.height) + ")";
        return false;
    }
    if (image.pixels.size() != size_t(image.width) * size_t(image.height) * 4) {
        error = "image pixel buffer has " + std::to_string(image.pixels.size()) +
                " floats, expected " + std::to_string(size_t(image.width) * image.height * 4);
        return false;
    }
    return true;
}

struct FileCloser {
    void operator()(std::FILE* f) const {
        if (f) std::fclose(f);
    }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

bool hostIsLittleEndian() {
    const uint32_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

// PFM ("PF", RGB, little endian). PFM stores rows bottom first -- the same order as Image, so
// no flip. PFM has no alpha channel: alpha is dropped on write (and reads back as 1).
bool writePfm(const std::string& path, const Image& image, std::string& error) {
    File f(std::fopen(path.c_str(), "wb"));
    if (!f) {
        error = "cannot open " + path + " for writing: " + std::strerror(errno);
        return false;
    }
    std::fprintf(f.get(), "PF\n%d %d\n-1.0\n", image.width, image.height);
    std::vector<float> rgb(size_t(image.width) * size_t(image.height) * 3);
    for (size_t i = 0, n = size_t(image.width) * size_t(image.height); i < n; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + size_t(c)] = image.pixels[i * 4 + size_t(c)];
    if (!hostIsLittleEndian()) {
        for (float& v : rgb) {
            unsigned char b[4];
            std::memcpy(b, &v, 4);
            std::swap(b[0], b[3]);
            std::swap(b[1], b[2]);
            std::memcpy(&v, b, 4);
        }
    }
    if (std::fwrite(rgb.data(), sizeof(float), rgb.size(), f.get()) != rgb.size()) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    if (std::fclose(f.release()) != 0) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

// Reads one whitespace-delimited header token of a PFM file.
bool pfmToken(std::FILE* f, std::string& token) {
    token.clear();
    int c = std::fgetc(f);
    while (c != EOF && std::isspace(c)) c = std::fgetc(f);
    while (c != EOF && !std::isspace(c)) {
        token.push_back(char(c));
        c = std::fgetc(f);
    }
    return !token.empty() && c != EOF; // the single whitespace after the token is consumed
}

std::optional<Image> readPfm(const std::string& path, std::string& error) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        error = "cannot open " + path + ": " + std::strerror(errno);
        return std::nullopt;
    }
    std::string magic, ws, hs, scales;
    if (!pfmToken(f.get(), magic) || (magic != "PF" && magic != "Pf") || !pfmToken(f.get(), ws) ||
        !pfmToken(f.get(), hs) || !pfmToken(f.get(), scales)) {
        error = path + ": not a PFM file (bad header)";
        return std::nullopt;
    }
    char* end = nullptr;
    long w = std::strtol(ws.c_str(), &end, 10);
    bool ok = *end == '\0';
    long h = std::strtol(hs.c_str(), &end, 10);
    ok = ok && *end == '\0';
    double scale = std::strtod(scales.c_str(), &end);
    ok = ok && *end == '\0' && scale != 0 && w > 0 && h > 0 && w <= 65536 && h <= 65536;
    if (!ok) {
        error = path + ": not a PFM file (bad size or scale)";
        return std::nullopt;
    }
    const int channels = magic == "PF" ? 3 : 1;
    std::vector<float> data(size_t(w) * size_t(h) * size_t(channels));
    if (std::fread(data.data(), sizeof(float), data.size(), f.get()) != data.size()) {
        error = path + ": truncated PFM file";
        return std::nullopt;
    }
    if ((scale < 0) != hostIsLittleEndian()) {
        for (float& v : data) {
            unsigned char b[4];
            std::memcpy(b, &v, 4);
            std::swap(b[0], b[3]);
            std::swap(b[1], b[2]);
            std::memcpy(&v, b, 4);
        }
    }
    Image image;
    image.width = int(w);
    image.height = int(h);
    image.pixels.resize(size_t(w) * size_t(h) * 4);
    for (size_t i = 0, n = size_t(w) * size_t(h); i < n; ++i) {
        for (int c = 0; c < 3; ++c)
            image.pixels[i * 4 + size_t(c)] =
                data[i * size_t(channels) + size_t(channels == 3 ? c : 0)];
        image.pixels[i * 4 + 3] = 1.0f;
    }
    return image;
}

} // namespace

bool writeImage(const std::string& path, const Image& image, std::string& error) {
    if (!validImage(image, error)) {
        error = "cannot write " + path + ": " + error;
        return false;
    }
    std::string ext = lowerExtension(path);
    if (ext == ".png") return writeWithLibrary(path, image, true, error);
    if (ext == ".exr") return writeWithLibrary(path, image, false, error);
    if (ext == ".pfm") return writePfm(path, image, error);
    error = "cannot write " + path + ": unknown image extension '" + ext +
            "' (expected .png, .exr or .pfm)";
    return false;
}

std::optional<Image> readImage(const std::string& path, std::string& error) {
    if (lowerExtension(path) == ".pfm") return readPfm(path, error);
    return readWithLibrary(path, error);
}

ImageComparison compareImages(const Image& a, const Image& b, double tolerance) {
    ImageComparison r;
    r.sameSize = a.width == b.width && a.height == b.height &&
                 a.pixels.size() == size_t(a.width) * size_t(a.height) * 4 &&
                 b.pixels.size() == a.pixels.size();
    if (!r.sameSize || a.pixels.empty()) return r;
    double sum = 0;
    double worst = -1;
    for (int yTop = 0; yTop < a.height; ++yTop) {
        for (int x = 0; x < a.width; ++x) {
            const float* pa = a.at(x, yTop);
            const float* pb = b.at(x, yTop);
            bool over = false;
            for (int c = 0; c < 4; ++c) {
                double d;
                bool na = std::isnan(pa[c]), nb = std::isnan(pb[c]);
                if (na || nb)
                    d = (na && nb) ? 0.0 : HUGE_VAL;
                else
                    d = std::fabs(double(pa[c]) - double(pb[c]));
                if (std::isnan(d)) d = 0.0; // inf - inf of the same sign is no difference
                sum += d;
                if (d > tolerance) over = true;
                if (d > worst) {
                    worst = d;
                    r.worstX = x;
                    r.worstY = yTop;
                }
            }
            if (over) ++r.pixelsOverTolerance;
        }
    }
    r.maxError = worst;
    r.meanError = sum / double(a.pixels.size());
    return r;
}

Image diffImage(const Image& a, const Image& b, double tolerance, double gain) {
    // Aligned at the top-left corner (like compareImages' coordinates); where only one image
    // has a pixel the diff is magenta too.
    Image d;
    d.width = std::max(a.width, b.width);
    d.height = std::max(a.height, b.height);
    d.pixels.assign(size_t(std::max(d.width, 0)) * size_t(std::max(d.height, 0)) * 4, 0.0f);
    auto valid = [](const Image& im) {
        return im.pixels.size() ==
               size_t(std::max(im.width, 0)) * size_t(std::max(im.height, 0)) * 4;
    };
    const bool va = valid(a), vb = valid(b);
    for (int yTop = 0; yTop < d.height; ++yTop) {
        for (int x = 0; x < d.width; ++x) {
            float* out = &d.pixels[(size_t(d.height - 1 - yTop) * size_t(d.width) + size_t(x)) * 4];
            bool inA = va && x < a.width && yTop < a.height;
            bool inB = vb && x < b.width && yTop < b.height;
            bool over = !(inA && inB);
            if (!over) {
                const float* pa = a.at(x, yTop);
                const float* pb = b.at(x, yTop);
                for (int c = 0; c < 4; ++c) {
                    double diff = std::fabs(double(pa[c]) - double(pb[c]));
                    bool na = std::isnan(pa[c]), nb = std::isnan(pb[c]);
                    if (na || nb) diff = (na && nb) ? 0.0 : HUGE_VAL;
                    if (std::isnan(diff)) diff = 0.0;
                    if (diff > tolerance) over = true;
                    if (c < 3) out[c] = float(std::clamp(diff * gain, 0.0, 1.0));
                }
            }
            if (over) {
                out[0] = 1.0f;
                out[1] = 0.0f;
                out[2] = 1.0f;
            }
            out[3] = 1.0f;
        }
    }
    return d;
}

} // namespace cgrender
