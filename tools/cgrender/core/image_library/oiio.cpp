// PNG and EXR through OpenImageIO (the normal build; CGC_IMAGE_IO=oiio).
#include "core/image_library/image_library.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cgrender {

bool writeWithLibrary(const std::string& path, const Image& image, bool eightBit,
                      std::string& error) {
    const size_t w = size_t(image.width), h = size_t(image.height);
    const size_t rowFloats = w * 4;
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        error = "cannot create an image writer for " + path + ": " + OIIO::geterror();
        return false;
    }
    OIIO::TypeDesc type = eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    OIIO::ImageSpec spec(image.width, image.height, 4, type);
    spec.alpha_channel = 3;
    // Our pixels are straight (unassociated) alpha; without this OIIO's PNG writer would
    // "un-premultiply" them, changing every translucent pixel.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    bool ok = out->open(path, spec);
    if (ok) {
        if (eightBit) {
            std::vector<uint8_t> bytes(w * h * 4);
            for (size_t y = 0; y < h; ++y) {
                const float* src = &image.pixels[(h - 1 - y) * rowFloats]; // file row 0 = top
                uint8_t* dst = &bytes[y * rowFloats];
                for (size_t i = 0; i < rowFloats; ++i) {
                    float v = src[i];
                    v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
                    dst[i] = uint8_t(std::lround(v * 255.0f));
                }
            }
            ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
        } else {
            std::vector<float> flipped(w * h * 4);
            for (size_t y = 0; y < h; ++y)
                std::copy_n(&image.pixels[(h - 1 - y) * rowFloats], rowFloats,
                            &flipped[y * rowFloats]);
            ok = out->write_image(OIIO::TypeDesc::FLOAT, flipped.data());
        }
    }
    if (ok) ok = out->close();
    if (!ok) {
        error = "cannot write " + path + ": " + out->geterror();
        if (error.back() == ' ') error += "unknown error";
        return false;
    }
    return true;
}

std::optional<Image> readWithLibrary(const std::string& path, std::string& error) {
    // Keep alpha as stored (straight): OIIO would otherwise premultiply PNG colours by it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        error = "cannot read " + path + ": " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, channels = spec.nchannels;
    if (w <= 0 || h <= 0 || channels <= 0) {
        error = "cannot read " + path + ": image has no pixels";
        return std::nullopt;
    }
    std::vector<float> data(size_t(w) * size_t(h) * size_t(channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) {
        error = "cannot read " + path + ": " + in->geterror();
        return std::nullopt;
    }
    in->close();
    // Grey (+ alpha) or RGB (+ alpha, + anything beyond which is dropped).
    int alpha = spec.alpha_channel;
    if (alpha < 0 && (channels == 2 || channels >= 4)) alpha = channels == 2 ? 1 : 3;
    const bool grey = channels <= 2;
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.resize(size_t(w) * size_t(h) * 4);
    for (size_t y = 0; y < size_t(h); ++y) {
        const float* srcRow = &data[y * size_t(w) * size_t(channels)]; // file row 0 = top
        float* dstRow = &image.pixels[(size_t(h) - 1 - y) * size_t(w) * 4];
        for (size_t x = 0; x < size_t(w); ++x) {
            const float* src = srcRow + x * size_t(channels);
            float* dst = dstRow + x * 4;
            for (int c = 0; c < 3; ++c) dst[c] = src[grey ? 0 : c];
            dst[3] = (alpha >= 0 && alpha < channels) ? src[alpha] : 1.0f;
        }
    }
    return image;
}

const char* imageLibraryName() {
    return "OpenImageIO";
}

} // namespace cgrender
