// The printed text of one function of a printed IR module, for the pass tests.
#pragma once

#include <string>

namespace cgc::test {

// From "func NAME(" to its closing brace and newline; "" if the module has no such function.
inline std::string functionText(const std::string& module, const std::string& name) {
    size_t at = module.find("func " + name + "(");
    if (at == std::string::npos) return "";
    size_t end = module.find("\n}\n", at);
    return module.substr(at, end == std::string::npos ? std::string::npos : end + 3 - at);
}

} // namespace cgc::test
