// Finding entry functions in a plain .cg file that no effect, OGRE script or preset names.
//
// Design note: a text heuristic, not the library's parser. The parser needs the file to
// preprocess and parse cleanly, and a scan must still list the entries of a file that has an
// error (that error is what the scan is for); it also needs every macro a build would pass. A
// function is an entry when its outputs carry a stage's semantics: its return value, the
// members of the struct it returns, or its `out` / `inout` parameters (and their struct
// members). POSITION (HPOS, SV_Position) makes a vertex program; otherwise COLOR (COLn,
// SV_Target) or DEPTH makes a fragment program. Comments, strings and preprocessor lines are
// skipped, so a commented-out function is not a job.
#include "scan.h"

#include <cctype>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cgc_scan {

namespace {

struct Token {
    std::string text;
    bool identifier = false;
};

std::vector<Token> tokenize(const std::string& s) {
    std::vector<Token> tokens;
    size_t i = 0;
    bool lineStart = true;
    while (i < s.size()) {
        char c = s[i];
        if (c == '\n') {
            lineStart = true;
            ++i;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
            continue;
        }
        if (c == '#' && lineStart) { // a directive, with its continuation lines
            while (i < s.size() && s[i] != '\n') i += (s[i] == '\\' && i + 1 < s.size()) ? 2 : 1;
            continue;
        }
        lineStart = false;
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
            while (i < s.size() && s[i] != '\n') ++i;
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
            size_t end = s.find("*/", i + 2);
            i = end == std::string::npos ? s.size() : end + 2;
            continue;
        }
        if (c == '"') {
            ++i;
            while (i < s.size() && s[i] != '"' && s[i] != '\n') i += s[i] == '\\' ? 2 : 1;
            ++i;
            tokens.push_back({"\"\"", false});
            continue;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            size_t start = i;
            while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_'))
                ++i;
            tokens.push_back({s.substr(start, i - start), true});
            continue;
        }
        tokens.push_back({std::string(1, c), false});
        ++i;
    }
    return tokens;
}

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

bool isVertexSemantic(const std::string& s) {
    return s == "POSITION" || s == "POSITION0" || s == "HPOS" || s == "SV_POSITION";
}

bool isFragmentSemantic(const std::string& s) {
    return s.starts_with("COLOR") || s.starts_with("COL") || s.starts_with("DEPTH") ||
           s.starts_with("SV_TARGET") || s == "SV_DEPTH";
}

// Index of the token closing the bracket at `open`, or tokens.size().
size_t matching(const std::vector<Token>& t, size_t open, const char* o, const char* c) {
    int depth = 0;
    for (size_t i = open; i < t.size(); ++i) {
        if (t[i].text == o) ++depth;
        if (t[i].text == c && --depth == 0) return i;
    }
    return t.size();
}

// The semantics after each ':' in [begin, end) (skipping `::` and `?:` is not needed in
// declarations).
std::vector<std::string> semanticsIn(const std::vector<Token>& t, size_t begin, size_t end) {
    std::vector<std::string> out;
    for (size_t i = begin; i + 1 < end; ++i)
        if (t[i].text == ":" && t[i + 1].identifier) out.push_back(upper(t[i + 1].text));
    return out;
}

} // namespace

std::vector<FoundEntry> findEntriesBySemantics(const std::string& source) {
    const std::vector<Token> t = tokenize(source);
    std::map<std::string, std::vector<std::string>> structSemantics;
    std::vector<FoundEntry> found;
    for (size_t i = 0; i < t.size(); ++i) {
        // struct NAME { ... }
        if (t[i].text == "struct" && i + 2 < t.size() && t[i + 1].identifier &&
            t[i + 2].text == "{") {
            size_t close = matching(t, i + 2, "{", "}");
            structSemantics[t[i + 1].text] = semanticsIn(t, i + 3, close);
            i = close;
            continue;
        }
        if (t[i].text == "{") { // a body or initializer we are not in: skip it
            i = matching(t, i, "{", "}");
            continue;
        }
        // TYPE NAME ( PARAMS ) [: SEMANTIC] {
        if (!(t[i].text == "(" && i >= 2 && t[i - 1].identifier && t[i - 2].identifier)) continue;
        size_t close = matching(t, i, "(", ")");
        size_t after = close + 1;
        std::string returnSemantic;
        if (after + 1 < t.size() && t[after].text == ":" && t[after + 1].identifier) {
            returnSemantic = upper(t[after + 1].text);
            after += 2;
        }
        if (after >= t.size() || t[after].text != "{") {
            i = close;
            continue;
        }
        std::vector<std::string> outputs;
        if (!returnSemantic.empty()) outputs.push_back(returnSemantic);
        if (auto s = structSemantics.find(t[i - 2].text); s != structSemantics.end())
            outputs.insert(outputs.end(), s->second.begin(), s->second.end());
        // Parameters: split at top-level commas; an `out`/`inout` one contributes its
        // semantic and its struct type's member semantics.
        size_t start = i + 1;
        int depth = 0;
        for (size_t k = i + 1; k <= close; ++k) {
            const std::string& x = t[k].text;
            if (x == "(" || x == "[" || x == "{") ++depth;
            if ((x == ")" || x == "]" || x == "}") && k != close) --depth;
            if (!((x == "," && depth == 0) || k == close)) continue;
            bool isOut = false;
            for (size_t p = start; p < k; ++p)
                isOut = isOut || t[p].text == "out" || t[p].text == "inout";
            if (isOut) {
                for (auto& s : semanticsIn(t, start, k)) outputs.push_back(s);
                for (size_t p = start; p < k; ++p)
                    if (auto s = structSemantics.find(t[p].text); s != structSemantics.end())
                        outputs.insert(outputs.end(), s->second.begin(), s->second.end());
            }
            start = k + 1;
        }
        bool vertex = false, fragment = false;
        for (const std::string& s : outputs) {
            vertex = vertex || isVertexSemantic(s);
            fragment = fragment || isFragmentSemantic(s);
        }
        if (vertex || fragment)
            found.push_back(
                {t[i - 1].text, vertex ? cgc::ShaderStage::Vertex : cgc::ShaderStage::Fragment});
        i = matching(t, after, "{", "}");
    }
    return found;
}

} // namespace cgc_scan
