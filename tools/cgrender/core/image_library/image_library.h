// The image library behind image_io's PNG and EXR files, chosen at build time (CGC_IMAGE_IO):
// oiio.cpp (OpenImageIO, the normal build) or builtin.cpp (no library: EXR through exr_lite,
// PNG refused), for machines without OpenImageIO's shared libraries (docs/gpu.md).
// PFM never comes here: image_io reads and writes it itself.
#pragma once

#include "core/image_io.h"

#include <optional>
#include <string>

namespace cgrender {

// Writes .png (eightBit: 8-bit, clamped, rounded) or .exr (32-bit float).
bool writeWithLibrary(const std::string& path, const Image& image, bool eightBit,
                      std::string& error);
std::optional<Image> readWithLibrary(const std::string& path, std::string& error);
// "OpenImageIO" or "builtin", for --version style reports and tests that need PNG.
const char* imageLibraryName();

} // namespace cgrender
