// Geometry profile options (profile_geometry.h).
#include "profile_geometry.h"

#include <algorithm>

namespace cgc {

int parseGeometryOption(Profile& p, const std::string& key, const std::string& value,
                        DiagnosticEngine& diags) {
    static const std::pair<const char*, GeometryInputOption> inputs[] = {
        {"POINT", GeometryInputOption::Point},
        {"LINE", GeometryInputOption::Line},
        {"LINE_ADJ", GeometryInputOption::LineAdj},
        {"TRIANGLE", GeometryInputOption::Triangle},
        {"TRIANGLE_ADJ", GeometryInputOption::TriangleAdj}};
    static const std::pair<const char*, GeometryOutputOption> outputs[] = {
        {"POINT_OUT", GeometryOutputOption::PointOut},
        {"LINE_OUT", GeometryOutputOption::LineOut},
        {"TRIANGLE_OUT", GeometryOutputOption::TriangleOut}};
    if (value.empty()) {
        for (const auto& [word, option] : inputs)
            if (key == word) {
                p.geometryInput = option;
                return 1;
            }
        for (const auto& [word, option] : outputs)
            if (key == word) {
                p.geometryOutput = option;
                return 1;
            }
    }
    if (key != "MaxVertices" && key != "Vertices") return 0;
    bool digits =
        !value.empty() && value.size() <= 4 && std::all_of(value.begin(), value.end(), ::isdigit);
    int n = digits ? std::stoi(value) : 0;
    if (n < 1 || n > 1024) {
        diags.error("C1300", {},
                    "profile option \"" + key + "=" + value + "\" for profile " + p.name +
                        " needs a vertex count from 1 to 1024 (GL_MAX_GEOMETRY_OUTPUT_VERTICES "
                        "is at least 256)");
        return -1;
    }
    p.maxVertices = n;
    return 1;
}

bool checkGeometryVersion(const Profile& p, DiagnosticEngine& diags) {
    if (p.language != TargetLanguage::Glsl) return true;
    if (p.es) {
        diags.error("C3520", {},
                    "profile " + p.name +
                        " targets desktop GLSL (1.50 or later); GLSL ES has geometry shaders "
                        "only from 3.20, which cgc does not target");
        return false;
    }
    if (p.glslVersion >= 150) return true;
    diags.error("C3520", {},
                "profile " + p.name +
                    " needs GLSL 1.50 or later (version=" + std::to_string(p.glslVersion) +
                    " would need GL_EXT_geometry_shader4, which cgc's GLSL validator, glslang, "
                    "does not accept; docs/geometry.md)");
    return false;
}

} // namespace cgc
