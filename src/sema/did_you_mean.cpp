// "Did you mean" hints: edit distance and the GLSL function names (design note in the header).
#include "did_you_mean.h"

#include <algorithm>
#include <array>

namespace cgc {

size_t editDistance(std::string_view a, std::string_view b, size_t limit) {
    size_t n = a.size(), m = b.size();
    if ((n > m ? n - m : m - n) > limit) return limit + 1;
    // Three rows of the optimal string alignment table (the swap looks two rows back).
    std::vector<size_t> twoBack(m + 1), prev(m + 1), cur(m + 1);
    for (size_t j = 0; j <= m; ++j) prev[j] = j;
    for (size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        size_t rowMin = cur[0];
        for (size_t j = 1; j <= m; ++j) {
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                best = std::min(best, twoBack[j - 2] + 1);
            cur[j] = best;
            rowMin = std::min(rowMin, best);
        }
        if (rowMin > limit) return limit + 1;
        std::swap(twoBack, prev);
        std::swap(prev, cur);
    }
    return std::min(prev[m], limit + 1);
}

std::string closestName(std::string_view name, const std::vector<std::string>& candidates,
                        size_t* budget) {
    if (name.empty()) return {};
    size_t limit = std::max<size_t>(1, name.size() / 3);
    size_t bestDistance = limit + 1;
    const std::string* best = nullptr;
    bool tied = false;
    for (const std::string& c : candidates) {
        if (c == name || c.empty()) continue;
        if (budget) {
            size_t cost = name.size() * c.size();
            if (cost > *budget) {
                *budget = 0;
                return {};
            }
            *budget -= cost;
        }
        size_t d = editDistance(name, c, limit);
        // A one-letter name is one edit from every other one-letter name: not a hint.
        if (d > limit || d >= c.size() || d >= name.size() || d > bestDistance) continue;
        if (d < bestDistance) {
            bestDistance = d;
            best = &c;
            tied = false;
        } else if (c != *best) {
            tied = true; // `float5`: float, float1 ... float4 are all one edit away
        }
    }
    return best && !tied ? *best : std::string();
}

namespace {

struct GlslName {
    const char* glsl;
    const char* note; // the rest of the note, after `"NAME" is GLSL; `
};

// clang-format off
constexpr std::array kGlslNames = {
    GlslName{"texture1D", "Cg spells it \"tex1D\""},
    GlslName{"texture2D", "Cg spells it \"tex2D\""},
    GlslName{"texture3D", "Cg spells it \"tex3D\""},
    GlslName{"textureCube", "Cg spells it \"texCUBE\""},
    GlslName{"texture2DRect", "Cg spells it \"texRECT\""},
    GlslName{"texture1DProj", "Cg spells it \"tex1Dproj\""},
    GlslName{"texture2DProj", "Cg spells it \"tex2Dproj\""},
    GlslName{"texture3DProj", "Cg spells it \"tex3Dproj\""},
    GlslName{"texture1DLod", "Cg spells it \"tex1Dlod\""},
    GlslName{"texture2DLod", "Cg spells it \"tex2Dlod\""},
    GlslName{"texture3DLod", "Cg spells it \"tex3Dlod\""},
    GlslName{"textureCubeLod", "Cg spells it \"texCUBElod\""},
    GlslName{"shadow1D", "Cg spells it \"tex1D\" (a float3 coordinate compares with depth)"},
    GlslName{"shadow2D", "Cg spells it \"tex2D\" (a float3 coordinate compares with depth)"},
    GlslName{"shadow2DProj", "Cg spells it \"tex2Dproj\" (a float4 coordinate compares with depth)"},
    GlslName{"texture", "Cg names each lookup by its sampler: \"tex2D\", \"tex3D\", \"texCUBE\" ..."},
    GlslName{"textureProj", "Cg names each lookup by its sampler: \"tex2Dproj\", \"tex3Dproj\" ..."},
    GlslName{"textureLod", "Cg names each lookup by its sampler: \"tex2Dlod\", \"texCUBElod\" ..."},
    GlslName{"texelFetch", "Cg names each lookup by its sampler: \"tex2Dfetch\", \"tex3Dfetch\" ..."},
    GlslName{"textureSize", "Cg names each lookup by its sampler: \"tex2Dsize\", \"texCUBEsize\" ..."},
    GlslName{"inversesqrt", "Cg spells it \"rsqrt\""},
    GlslName{"dFdx", "Cg spells it \"ddx\""},
    GlslName{"dFdy", "Cg spells it \"ddy\""},
    GlslName{"floatBitsToInt", "Cg spells it \"floatToRawIntBits\""},
    GlslName{"lessThan", "Cg compares vectors componentwise with \"<\""},
    GlslName{"lessThanEqual", "Cg compares vectors componentwise with \"<=\""},
    GlslName{"greaterThan", "Cg compares vectors componentwise with \">\""},
    GlslName{"greaterThanEqual", "Cg compares vectors componentwise with \">=\""},
    GlslName{"equal", "Cg compares vectors componentwise with \"==\""},
    GlslName{"notEqual", "Cg compares vectors componentwise with \"!=\""},
    GlslName{"matrixCompMult", "Cg multiplies matrices componentwise with \"*\" (\"mul\" is the matrix product)"},
};
// clang-format on

} // namespace

std::string glslFunctionNote(std::string_view name) {
    for (const GlslName& g : kGlslNames)
        if (name == g.glsl) return "\"" + std::string(name) + "\" is GLSL; " + g.note;
    return {};
}

std::string glslTypeNote(std::string_view name) {
    static constexpr std::array<std::pair<const char*, const char*>, 8> kTypes = {{
        {"sampler1DShadow", "Cg uses \"sampler1D\" (tex1D with a float2 coordinate compares)"},
        {"sampler2DShadow", "Cg uses \"sampler2D\" (tex2D with a float3 coordinate compares)"},
        {"samplerCubeShadow", "Cg uses \"samplerCUBE\" (texCUBE with a float4 coordinate "
                              "compares)"},
        {"sampler2DRect", "Cg spells it \"samplerRECT\""},
        {"sampler1DArray", "Cg spells it \"sampler1DARRAY\""},
        {"sampler2DArray", "Cg spells it \"sampler2DARRAY\""},
        {"samplerCubeArray", "Cg spells it \"samplerCUBEARRAY\""},
        {"samplerBuffer", "Cg spells it \"samplerBUF\""},
    }};
    for (const auto& [glsl, note] : kTypes)
        if (name == glsl) return "\"" + std::string(name) + "\" is GLSL; " + note;
    return {};
}

std::string didYouMeanNote(std::string_view suggestion) {
    return "did you mean \"" + std::string(suggestion) + "\"?";
}

const std::vector<std::string>& builtinTypeWords() {
    static const std::vector<std::string> words = [] {
        std::vector<std::string> w = {"void", "string"};
        for (const char* base : {"float", "half", "fixed", "int", "uint", "bool"}) {
            w.emplace_back(base);
            for (char n = '1'; n <= '4'; ++n) w.push_back(base + std::string(1, n));
            for (char r = '1'; r <= '4'; ++r)
                for (char c = '1'; c <= '4'; ++c) w.push_back(base + std::string{r, 'x', c});
        }
        for (const char* s :
             {"sampler", "sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "samplerRECT",
              "sampler1DARRAY", "sampler2DARRAY", "samplerCUBEARRAY", "samplerBUF"})
            w.emplace_back(s);
        return w;
    }();
    return words;
}

} // namespace cgc
