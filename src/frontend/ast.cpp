// Spelling helpers for the AST's operator enums (declared in ast.h): the source text of
// each operator, for diagnostics and dumps.
#include "ast.h"

#include <map>
#include <set>

namespace cgc::ast {

const char* unaryOpSpelling(UnaryOp op) {
    switch (op) {
    case UnaryOp::Plus:
        return "+";
    case UnaryOp::Minus:
        return "-";
    case UnaryOp::Not:
        return "!";
    case UnaryOp::BitNot:
        return "~";
    case UnaryOp::PreInc:
    case UnaryOp::PostInc:
        return "++";
    case UnaryOp::PreDec:
    case UnaryOp::PostDec:
        return "--";
    }
    return "?";
}

const char* binaryOpSpelling(BinaryOp op) {
    switch (op) {
    case BinaryOp::Mul:
        return "*";
    case BinaryOp::Div:
        return "/";
    case BinaryOp::Mod:
        return "%";
    case BinaryOp::Add:
        return "+";
    case BinaryOp::Sub:
        return "-";
    case BinaryOp::Shl:
        return "<<";
    case BinaryOp::Shr:
        return ">>";
    case BinaryOp::Less:
        return "<";
    case BinaryOp::Greater:
        return ">";
    case BinaryOp::LessEqual:
        return "<=";
    case BinaryOp::GreaterEqual:
        return ">=";
    case BinaryOp::Equal:
        return "==";
    case BinaryOp::NotEqual:
        return "!=";
    case BinaryOp::BitAnd:
        return "&";
    case BinaryOp::BitXor:
        return "^";
    case BinaryOp::BitOr:
        return "|";
    case BinaryOp::LogicalAnd:
        return "&&";
    case BinaryOp::LogicalOr:
        return "||";
    }
    return "?";
}

const char* assignOpSpelling(AssignOp op) {
    switch (op) {
    case AssignOp::None:
        return "=";
    case AssignOp::Mul:
        return "*=";
    case AssignOp::Div:
        return "/=";
    case AssignOp::Mod:
        return "%=";
    case AssignOp::Add:
        return "+=";
    case AssignOp::Sub:
        return "-=";
    case AssignOp::Shl:
        return "<<=";
    case AssignOp::Shr:
        return ">>=";
    case AssignOp::BitAnd:
        return "&=";
    case AssignOp::BitXor:
        return "^=";
    case AssignOp::BitOr:
        return "|=";
    }
    return "?";
}

namespace {

struct GlstateTable {
    std::map<std::string, GlstateEntry> entries;
    std::set<std::string> prefixes;

    void add(const std::string& path, const char* type, std::string builtin) {
        entries[path] = GlstateEntry{type, std::move(builtin)};
        for (size_t i = 1; i < path.size(); ++i)
            if (path[i] == '.' || path[i] == '[') prefixes.insert(path.substr(0, i));
    }

    GlstateTable() {
        // Matrices. cgc stores a Cg matrix as its transpose (docs/matrices.md), so the Cg
        // meaning of glstate.matrix.X (GL's matrix X, mul(X, v) = X v) is stored as GL's
        // X transposed: gl_XTranspose. transpose.X is then gl_X, invtrans.X gl_XInverse.
        struct Base {
            const char* name;
            const char* gl;
            int count; // 0: not indexed
            int glCount;
        };
        const Base bases[] = {{"modelview", "gl_ModelViewMatrix", 8, 1},
                              {"projection", "gl_ProjectionMatrix", 0, 0},
                              {"mvp", "gl_ModelViewProjectionMatrix", 0, 0},
                              {"texture", "gl_TextureMatrix", 8, 8},
                              {"palette", "", 32, 0},
                              {"program", "", 32, 0}};
        const std::pair<const char*, const char*> prefixesOf[] = {{"", "Transpose"},
                                                                  {"inverse.", "InverseTranspose"},
                                                                  {"transpose.", ""},
                                                                  {"invtrans.", "Inverse"}};
        for (const Base& b : bases) {
            for (const auto& [pre, suffix] : prefixesOf) {
                std::string path = std::string("glstate.matrix.") + pre + b.name;
                if (b.count == 0) {
                    add(path, "float4x4", *b.gl ? std::string(b.gl) + suffix : "");
                    continue;
                }
                for (int i = 0; i < b.count; ++i) {
                    std::string gl;
                    if (*b.gl && i < b.glCount)
                        gl = std::string(b.gl) + suffix +
                             (b.glCount > 1 ? "[" + std::to_string(i) + "]" : "");
                    add(path + "[" + std::to_string(i) + "]", "float4x4", gl);
                }
            }
        }
        // Vectors (all float4 in Cg).
        for (int i = 0; i < 8; ++i) {
            std::string n = std::to_string(i);
            std::string l = "glstate.light[" + n + "].";
            std::string gl = "gl_LightSource[" + n + "].";
            add(l + "ambient", "float4", gl + "ambient");
            add(l + "diffuse", "float4", gl + "diffuse");
            add(l + "specular", "float4", gl + "specular");
            add(l + "position", "float4", gl + "position");
            add(l + "half", "float4", gl + "halfVector");
            add(l + "attenuation", "float4", "");
            add(l + "spot.direction", "float4", "");
            std::string lp = "glstate.lightprod[" + n + "].";
            std::string glp = "gl_FrontLightProduct[" + n + "].";
            add(lp + "ambient", "float4", glp + "ambient");
            add(lp + "diffuse", "float4", glp + "diffuse");
            add(lp + "specular", "float4", glp + "specular");
            std::string tg = "glstate.texgen[" + n + "].";
            for (const char* plane : {"eye", "object"}) {
                std::string glPlane =
                    std::string(plane) == "eye" ? "gl_EyePlane" : "gl_ObjectPlane";
                for (const char* c : {"s", "t", "r", "q"}) {
                    std::string upper(1, static_cast<char>(*c - 'a' + 'A'));
                    add(tg + plane + "." + c, "float4", glPlane + upper + "[" + n + "]");
                }
            }
        }
        for (int i = 0; i < 6; ++i)
            add("glstate.clip[" + std::to_string(i) + "].plane", "float4",
                "gl_ClipPlane[" + std::to_string(i) + "]");
        add("glstate.lightmodel.ambient", "float4", "gl_LightModel.ambient");
        add("glstate.lightmodel.scenecolor", "float4", "gl_FrontLightModelProduct.sceneColor");
        for (const char* m : {"ambient", "diffuse", "specular", "emission"})
            add(std::string("glstate.material.") + m, "float4",
                std::string("gl_FrontMaterial.") + m);
        add("glstate.material.shininess", "float4", "");
        add("glstate.fog.color", "float4", "gl_Fog.color");
        add("glstate.fog.params", "float4", "");
        add("glstate.point.size", "float4", "");
        add("glstate.point.attenuation", "float4", "");
    }
};

const GlstateTable& glstateTable() {
    static const GlstateTable table;
    return table;
}

} // namespace

const GlstateEntry* findGlstate(const std::string& path) {
    const auto& t = glstateTable();
    auto it = t.entries.find(path);
    return it == t.entries.end() ? nullptr : &it->second;
}

bool isGlstatePrefix(const std::string& path) {
    return glstateTable().prefixes.count(path) != 0;
}

} // namespace cgc::ast
