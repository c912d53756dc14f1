// The corpus header parser (grammar in corpus.h).
#include "corpus.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace cgc::test {

namespace {

std::string trim(std::string_view s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

std::string restOf(std::istringstream& ss) {
    std::string rest;
    std::getline(ss, rest);
    return trim(rest);
}

// One directive (the text after the `//!` prefix, comment removed); problems go to `h`.
void parseDirective(const std::string& text, int lineNo, CorpusHeader& h) {
    auto problem = [&](const std::string& what) {
        h.problems.push_back("line " + std::to_string(lineNo) + ": " + what + ": " + text);
    };
    std::istringstream ss(text);
    std::string key;
    ss >> key;
    if (!key.empty() && key.back() == ':') key.pop_back();
    if (key == "title") {
        h.title = restOf(ss);
    } else if (key == "book-lines") {
        h.bookLines = restOf(ss);
    } else if (key == "vertex" || key == "fragment") {
        std::string entry;
        if (!(ss >> entry)) return problem("no entry");
        (key == "vertex" ? h.vertexEntries : h.fragmentEntries).push_back(entry);
    } else if (key == "link") {
        std::string v, f;
        if (!(ss >> v >> f)) return problem("link needs a vertex and a fragment entry");
        CorpusLink link{v, "", f};
        if (auto colon = f.find(':'); colon != std::string::npos) {
            link.fragmentFile = f.substr(0, colon);
            link.fragmentEntry = f.substr(colon + 1);
        }
        h.links.push_back(link);
    } else if (key == "variant") {
        MacroList macros;
        std::string arg;
        while (ss >> arg) {
            if (arg.rfind("-D", 0) != 0 || arg.size() == 2)
                return problem("a variant lists -DNAME[=VALUE] arguments only");
            cgc::MacroDefinition d;
            std::string def = arg.substr(2);
            auto eq = def.find('=');
            d.name = def.substr(0, eq);
            if (eq != std::string::npos) d.value = def.substr(eq + 1);
            macros.push_back(d);
        }
        h.variants.push_back(macros);
    } else if (key == "expect-fail") {
        h.expectFail = restOf(ss);
        if (h.expectFail.empty()) h.expectFail = "(no reason given)";
    } else if (key == "expect-fail-target") {
        std::string target;
        if (!(ss >> target)) return problem("no target");
        std::string reason = restOf(ss);
        h.expectFailTargets[target] = reason.empty() ? "(no reason given)" : reason;
    } else if (key == "error" || key == "warning") {
        ExpectedDiagnostic x;
        x.isError = key == "error";
        if (!(ss >> x.stage >> x.entry >> x.code >> x.line))
            return problem("expected: " + key + " vertex|fragment ENTRY CODE LINE");
        if (x.stage != "vertex" && x.stage != "fragment")
            return problem("the stage is vertex or fragment");
        h.expectedDiagnostics.push_back(x);
    } else if (key == "expect") {
        double v = 0;
        h.expectRgba.clear();
        while (ss >> v) h.expectRgba.push_back(v);
        ss.clear(); // the read that ended the numbers; what follows must be nothing
        if (h.expectRgba.size() != 4 || !restOf(ss).empty()) {
            h.expectRgba.clear();
            return problem("expect needs four numbers R G B A");
        }
    } else if (key == "tol") {
        if (!(ss >> h.tolerance) || !restOf(ss).empty() || h.tolerance < 0)
            return problem("tol needs one number");
    } else if (key == "set") {
        std::string word;
        while (ss >> word) h.uniformSets.push_back(word);
    } else if (key == "texture") {
        std::string spec = restOf(ss);
        if (spec.find('=') == std::string::npos) return problem("texture needs NAME=SPEC");
        h.textures.push_back(spec);
    } else if (key == "probe") {
        std::string xy = restOf(ss);
        int x = 0, y = 0;
        char comma = 0, extra = 0;
        std::istringstream p(xy);
        if (!(p >> x >> comma >> y) || comma != ',' || (p >> extra)) return problem("probe is X,Y");
        h.probe = xy;
    } else if (key == "render") {
        h.render = restOf(ss);
        if (h.render != "no" && h.render != "spirv") return problem("render is no or spirv");
    } else if (key == "optimize") {
        if (restOf(ss) != "yes") return problem("optimize is yes");
        h.optimize = true;
    } else if (key == "refuse") {
        std::string target, code;
        if (!(ss >> target >> code) || !restOf(ss).empty())
            return problem("refuse needs a TARGET and a CODE");
        h.refusals[target] = code;
    } else {
        problem("unknown directive '" + key + "'");
    }
}

} // namespace

std::vector<MacroList> CorpusHeader::variantsOrDefault() const {
    if (variants.empty()) return {MacroList{}};
    return variants;
}

CorpusHeader parseCorpusHeader(std::string_view text, HeaderSyntax syntax) {
    CorpusHeader h;
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (syntax == HeaderSyntax::CgComments) {
            if (line.rfind("//!", 0) != 0) continue;
            line = line.substr(3);
        }
        if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        line = trim(line);
        if (line.empty()) continue;
        parseDirective(line, lineNo, h);
    }
    return h;
}

CorpusHeader readCorpusHeader(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    CorpusHeader h =
        parseCorpusHeader(ss.str(), path.extension() == ".manifest" ? HeaderSyntax::Manifest
                                                                    : HeaderSyntax::CgComments);
    if (!in.is_open()) h.problems.push_back("cannot read " + path.string());
    return h;
}

std::string variantLabel(const MacroList& macros) {
    std::string s;
    for (const auto& d : macros) s += " -D" + d.name + (d.value ? "=" + *d.value : "");
    return s.empty() ? " (no -D)" : s;
}

std::string variantSlug(const MacroList& macros) {
    std::string s;
    for (const auto& d : macros) {
        if (!s.empty()) s += '+';
        s += d.name;
        if (d.value) {
            s += '-';
            for (char c : *d.value)
                s += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
        }
    }
    return s;
}

} // namespace cgc::test
