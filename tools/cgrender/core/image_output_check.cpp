// The up-front -o check (design note in image_output_check.h).
#include "core/image_output_check.h"

#include "core/image_library/image_library.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <unistd.h>

namespace cgrender {

std::optional<std::string> imageOutputProblem(const std::string& path) {
    namespace fs = std::filesystem;
    const std::string head = "cannot write " + path + ": ";
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".png" && ext != ".exr" && ext != ".pfm")
        return head + "unknown image extension '" + ext + "' (expected .png, .exr or .pfm)";
    if (ext == ".png" && std::string(imageLibraryName()) != "OpenImageIO")
        return head + "PNG needs a cgrender built with OpenImageIO (write .exr or .pfm)";
    std::error_code ec;
    if (fs::is_directory(path, ec)) return head + "is a directory";
    fs::path dir = fs::path(path).parent_path();
    if (dir.empty()) dir = ".";
    if (!fs::is_directory(dir, ec)) return head + "no folder " + dir.string();
    if (::access(dir.c_str(), W_OK) != 0) return head + std::strerror(errno);
    return std::nullopt;
}

} // namespace cgrender
