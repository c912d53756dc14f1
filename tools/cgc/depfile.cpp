// Make dependency files (design note in depfile.h).
#include "depfile.h"

namespace cgc_cli {

namespace {

std::string escapeForMake(const std::string& path) {
    std::string out;
    for (char c : path) {
        if (c == ' ' || c == '\t' || c == '#') out += '\\';
        if (c == '$') out += '$';
        out += c;
    }
    return out;
}

} // namespace

std::string formatDepfile(const std::string& target, const std::vector<std::string>& deps) {
    std::string out = escapeForMake(target) + ":";
    for (const std::string& d : deps) out += " \\\n  " + escapeForMake(d);
    return out + "\n";
}

std::string defaultDepfilePath(const std::string& outputFile) {
    size_t slash = outputFile.rfind('/');
    size_t dot = outputFile.rfind('.');
    bool hasExtension =
        dot != std::string::npos && dot != 0 && (slash == std::string::npos || dot > slash + 1);
    return (hasExtension ? outputFile.substr(0, dot) : outputFile) + ".d";
}

} // namespace cgc_cli
