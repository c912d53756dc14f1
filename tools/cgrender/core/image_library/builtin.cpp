// No image library (CGC_IMAGE_IO=builtin): EXR through exr_lite (uncompressed float), and a
// clear refusal for PNG, so a machine without OpenImageIO can still render to .exr or .pfm.
#include "core/image_library/image_library.h"

#include "core/exr_lite.h"

namespace cgrender {
namespace {

bool isPng(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& c : ext) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext == ".png";
}

const char* const kNoPng = ": PNG needs a cgrender built with OpenImageIO (this build has none; "
                           "use .exr or .pfm)";

} // namespace

bool writeWithLibrary(const std::string& path, const Image& image, bool eightBit,
                      std::string& error) {
    if (eightBit) {
        error = "cannot write " + path + kNoPng;
        return false;
    }
    return writeUncompressedExr(path, image, error);
}

std::optional<Image> readWithLibrary(const std::string& path, std::string& error) {
    if (isPng(path)) {
        error = "cannot read " + path + kNoPng;
        return std::nullopt;
    }
    return readUncompressedExr(path, error);
}

const char* imageLibraryName() {
    return "builtin";
}

} // namespace cgrender
