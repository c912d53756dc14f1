// Uncompressed single-part scanline OpenEXR with FLOAT channels (see exr_lite.h).
//
// Layout written (all little endian): magic 20000630, version 2; header attributes
// channels, compression, dataWindow, displayWindow, lineOrder, pixelAspectRatio,
// screenWindowCenter, screenWindowWidth, then a 0 byte; one uint64 offset per scanline; each
// scanline block is int32 y, int32 byte count, then width floats of A, then B, G, R.
#include "core/exr_lite.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace cgrender {
namespace {

static_assert(std::endian::native == std::endian::little, "exr_lite copies values as stored");

constexpr uint32_t kMagic = 20000630;
constexpr int32_t kFloatPixels = 2;
// Larger images than this are refused before any allocation (cgrender renders far smaller).
constexpr int64_t kMaxPixels = int64_t(1) << 28;
const char* const kChannels[4] = {"A", "B", "G", "R"};
constexpr int kChannelOfRgba[4] = {3, 2, 1, 0}; // A B G R -> index into RGBA

struct Writer {
    std::vector<unsigned char> bytes;
    void raw(const void* p, size_t n) {
        const size_t at = bytes.size();
        bytes.resize(at + n);
        std::memcpy(bytes.data() + at, p, n);
    }
    // The format is little endian, like every host this builds on (static_assert below).
    template <typename T> void value(T v) { raw(&v, sizeof v); }
    void text(const char* s) { raw(s, std::strlen(s) + 1); }
    void attribute(const char* name, const char* type, const Writer& v) {
        text(name);
        text(type);
        value(int32_t(v.bytes.size()));
        raw(v.bytes.data(), v.bytes.size());
    }
};

struct Reader {
    const std::vector<unsigned char>& bytes;
    size_t at = 0;
    bool failed = false;
    bool take(void* out, size_t n) {
        if (failed || n > bytes.size() - at) return failed = true, false;
        std::memcpy(out, bytes.data() + at, n);
        at += n;
        return true;
    }
    template <typename T> T value() {
        T v{};
        take(&v, sizeof v);
        return v;
    }
    std::string text() {
        std::string s;
        while (!failed) {
            if (at >= bytes.size() || s.size() > 255) return failed = true, s;
            char c = char(bytes[at++]);
            if (c == 0) break;
            s += c;
        }
        return s;
    }
};

} // namespace

bool writeUncompressedExr(const std::string& path, const Image& image, std::string& error) {
    const int32_t w = image.width, h = image.height;
    if (w <= 0 || h <= 0 || int64_t(w) * h > kMaxPixels ||
        image.pixels.size() != size_t(w) * size_t(h) * 4) {
        error = "cannot write " + path + ": image has no pixels or a wrong pixel count";
        return false;
    }
    Writer f;
    f.value(kMagic);
    f.value(int32_t(2));
    Writer channels;
    for (const char* c : kChannels) {
        channels.text(c);
        channels.value(kFloatPixels);
        channels.value(uint32_t(0)); // pLinear + 3 reserved bytes
        channels.value(int32_t(1));  // x sampling
        channels.value(int32_t(1));  // y sampling
    }
    channels.value(uint8_t(0));
    f.attribute("channels", "chlist", channels);
    Writer none;
    none.value(uint8_t(0));
    f.attribute("compression", "compression", none);
    Writer window;
    for (int32_t v : {0, 0, w - 1, h - 1}) window.value(v);
    f.attribute("dataWindow", "box2i", window);
    f.attribute("displayWindow", "box2i", window);
    f.attribute("lineOrder", "lineOrder", none); // INCREASING_Y
    Writer one;
    one.value(1.0f);
    f.attribute("pixelAspectRatio", "float", one);
    Writer centre;
    centre.value(0.0f);
    centre.value(0.0f);
    f.attribute("screenWindowCenter", "v2f", centre);
    f.attribute("screenWindowWidth", "float", one);
    f.value(uint8_t(0));

    const uint64_t blockBytes = 8 + uint64_t(w) * 4 * 4;
    const uint64_t first = f.bytes.size() + uint64_t(h) * 8;
    for (int32_t y = 0; y < h; ++y) f.value(uint64_t(first + uint64_t(y) * blockBytes));
    for (int32_t y = 0; y < h; ++y) {
        f.value(y);
        f.value(int32_t(w * 16));
        const float* row = &image.pixels[size_t(h - 1 - y) * size_t(w) * 4]; // file row 0 = top
        for (int c : kChannelOfRgba)
            for (int32_t x = 0; x < w; ++x) f.value(row[size_t(x) * 4 + size_t(c)]);
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (out)
        out.write(reinterpret_cast<const char*>(f.bytes.data()), std::streamsize(f.bytes.size()));
    if (!out) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

std::optional<Image> readUncompressedExr(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read " + path + ": " + std::strerror(errno);
        return std::nullopt;
    }
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    auto fail = [&](const std::string& why) -> std::optional<Image> {
        error = "cannot read " + path + ": " + why;
        return std::nullopt;
    };
    Reader r{bytes};
    if (r.value<uint32_t>() != kMagic || r.failed) return fail("not an OpenEXR file");
    if ((r.value<uint32_t>() & ~0x400u) != 2) // 0x400: long names, harmless
        return fail("only single-part scanline EXR files can be read without OpenImageIO");
    std::map<std::string, std::vector<unsigned char>> attributes;
    for (;;) {
        std::string name = r.text();
        if (r.failed) return fail("truncated header");
        if (name.empty()) break;
        r.text();
        int32_t size = r.value<int32_t>();
        if (r.failed || size < 0 || size_t(size) > bytes.size() - r.at)
            return fail("truncated header");
        attributes[name].assign(bytes.begin() + long(r.at), bytes.begin() + long(r.at) + size);
        r.at += size_t(size);
    }
    auto attribute = [&](const char* name) -> const std::vector<unsigned char>* {
        auto it = attributes.find(name);
        return it == attributes.end() ? nullptr : &it->second;
    };
    const auto* compression = attribute("compression");
    if (!compression || compression->size() != 1 || (*compression)[0] != 0)
        return fail("compressed EXR files need a cgrender built with OpenImageIO");
    const auto* window = attribute("dataWindow");
    if (!window || window->size() != 16) return fail("no dataWindow");
    int32_t box[4];
    std::memcpy(box, window->data(), 16);
    const int64_t w64 = int64_t(box[2]) - box[0] + 1, h64 = int64_t(box[3]) - box[1] + 1;
    if (w64 <= 0 || h64 <= 0 || w64 * h64 > kMaxPixels) return fail("bad dataWindow");
    const int32_t w = int32_t(w64), h = int32_t(h64);
    const auto* order = attribute("lineOrder");
    if (order && (order->size() != 1 || (*order)[0] > 1))
        return fail("unsupported lineOrder (only increasing or decreasing y)");

    // Channels: any subset of R, G, B, A (Y for grey), all FLOAT and unsampled.
    const auto* chlist = attribute("channels");
    if (!chlist) return fail("no channels");
    Reader cr{*chlist};
    std::vector<int> slots; // RGBA index per stored channel, -1 = skipped
    bool grey = false;
    for (;;) {
        std::string name = cr.text();
        if (cr.failed) return fail("bad channel list");
        if (name.empty()) break;
        int32_t type = cr.value<int32_t>();
        cr.value<uint32_t>();
        int32_t xs = cr.value<int32_t>(), ys = cr.value<int32_t>();
        if (cr.failed) return fail("bad channel list");
        if (type != kFloatPixels || xs != 1 || ys != 1)
            return fail("channel " + name +
                        " is not full-resolution FLOAT (needs OpenImageIO to be read)");
        int slot = name == "R" ? 0 : name == "G" ? 1 : name == "B" ? 2 : name == "A" ? 3 : -1;
        if (name == "Y") slot = 0, grey = true;
        slots.push_back(slot);
    }
    if (slots.empty()) return fail("no channels");
    bool hasAlpha = false;
    for (int s : slots) hasAlpha |= s == 3;

    const uint64_t dataBytes = uint64_t(w) * 4 * slots.size();
    // Each scanline needs an offset, a block header and its data: a dataWindow the file is too
    // short for is refused before anything is allocated for it.
    if (uint64_t(h) * (16 + dataBytes) > bytes.size() - r.at)
        return fail("file is shorter than its dataWindow needs");
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.assign(size_t(w) * size_t(h) * 4, 0.0f);
    for (int32_t i = 0; i < h; ++i) {
        uint64_t offset = r.value<uint64_t>();
        if (r.failed) return fail("truncated offset table");
        if (offset > bytes.size() || bytes.size() - offset < 8 + dataBytes)
            return fail("scanline offset out of the file");
        Reader block{bytes, size_t(offset)};
        int32_t y = block.value<int32_t>() - box[1];
        int32_t count = block.value<int32_t>();
        if (y < 0 || y >= h || uint64_t(count) != dataBytes) return fail("bad scanline block");
        float* row = &image.pixels[size_t(h - 1 - y) * size_t(w) * 4];
        for (int slot : slots)
            for (int32_t x = 0; x < w; ++x) {
                float v = block.value<float>();
                if (slot >= 0) row[size_t(x) * 4 + size_t(slot)] = v;
            }
    }
    for (size_t p = 0; p < size_t(w) * size_t(h); ++p) {
        float* px = &image.pixels[p * 4];
        if (grey) px[1] = px[2] = px[0];
        if (!hasAlpha) px[3] = 1.0f;
    }
    return image;
}

} // namespace cgrender
