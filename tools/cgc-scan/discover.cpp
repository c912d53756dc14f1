// Finding the jobs of a source tree: what a project's own files say to compile.
//
// Design note: the declarations a project already has are better than any guess, so they come
// first, and a .cg file that one of them names is compiled only as declared:
//   * CgFX (.cgfx, .fx, and a .cg with techniques): every `VertexProgram = compile P f(...)`
//     and `FragmentProgram = ...` of every pass, read by the library's effect reflection
//     (compileSource with noEntry), so the scan reads effects exactly as cgc does. A pass's
//     two programs are linked.
//   * OGRE (.program, .material): `vertex_program NAME cg { source X entry_point Y
//     compile_arguments ... }` and `fragment_program`; a pass's `vertex_program_ref` and
//     `fragment_program_ref` are linked. Compiled with -DOGRE_CG. Names are global across the
//     scanned files, as in OGRE; `source` is relative to the script's folder.
//   * RetroArch presets (.cgp): `shaderN = path`, each with main_vertex and main_fragment,
//     linked.
//   * Otherwise each .cg file's functions whose outputs carry POSITION / COLOR semantics
//     (entry_heuristic.cpp); a file with exactly one vertex and one fragment entry links them.
// Files are visited in sorted path order, so reports compare between runs.
#include "scan.h"

#include "base/source_file.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace cgc_scan {

namespace fs = std::filesystem;

const char* originName(Origin o) {
    switch (o) {
    case Origin::CgFX:
        return "cgfx";
    case Origin::Ogre:
        return "ogre";
    case Origin::Preset:
        return "cgp";
    case Origin::Heuristic:
        return "semantics";
    }
    return "?";
}

namespace {

struct Context {
    ScanPlan plan;
    fs::path root;               // the scanned folder (for report folder names)
    std::set<fs::path> declared; // sources named by an effect, script or preset
};

std::string folderOf(const Context& c, const fs::path& file) {
    fs::path rel = file.parent_path().lexically_relative(c.root);
    std::string name = (c.root.filename() / rel).lexically_normal().generic_string();
    while (name.size() > 1 && name.back() == '/') name.pop_back();
    return name.empty() ? "." : name;
}

std::string shown(const Context& c, const fs::path& file) {
    return (c.root.filename() / file.lexically_relative(c.root))
        .lexically_normal()
        .generic_string();
}

std::optional<std::string> readText(const fs::path& p) {
    cgc::SourceFileRead r = cgc::readSourceFile(p.string());
    if (r.status != cgc::SourceFileRead::Status::Ok) return std::nullopt;
    return std::move(r.text);
}

size_t addJob(Context& c, const fs::path& source, const fs::path& declaredIn, std::string entry,
              cgc::ShaderStage stage, Origin origin, std::vector<std::string> macros = {}) {
    Job j;
    j.file = source.lexically_normal();
    j.folder = folderOf(c, declaredIn);
    j.declaredIn = shown(c, declaredIn);
    j.entry = std::move(entry);
    j.stage = stage;
    j.origin = origin;
    j.macros = std::move(macros);
    c.plan.jobs.push_back(std::move(j));
    return c.plan.jobs.size() - 1;
}

void problem(Context& c, const fs::path& file, const std::string& code, const std::string& what) {
    c.plan.problems.push_back({folderOf(c, file), shown(c, file), code, what});
}

// ---- CgFX -------------------------------------------------------------------------------

// True when the effect reflection found at least one compile.
bool addEffectJobs(Context& c, const fs::path& file, const std::string& text) {
    cgc::CompileOptions o;
    o.noEntry = true;
    o.effects = cgc::CompileOptions::EffectSyntax::On;
    cgc::CompileResult r = cgc::compileSource(text, file.string(), o);
    bool any = false;
    const size_t firstOfFile = c.plan.jobs.size(); // this file's jobs and links follow
    const size_t firstLinkOfFile = c.plan.links.size();
    for (const cgc::ReflectedTechnique& t : r.reflection.techniques)
        for (const cgc::ReflectedPass& p : t.passes) {
            std::optional<size_t> vertex, fragment;
            for (const cgc::ReflectedState& s : p.states) {
                if (s.compileEntry.empty()) continue;
                bool isVertex = s.state == "VertexProgram" || s.state == "VertexShader";
                bool isFragment = s.state == "FragmentProgram" || s.state == "PixelShader";
                if (!isVertex && !isFragment) continue;
                auto stage = isVertex ? cgc::ShaderStage::Vertex : cgc::ShaderStage::Fragment;
                // The same entry in several passes is one job.
                std::optional<size_t> index;
                for (size_t k = firstOfFile; k < c.plan.jobs.size(); ++k) {
                    const Job& j = c.plan.jobs[k];
                    if (j.entry == s.compileEntry && j.stage == stage) index = k;
                }
                if (!index) index = addJob(c, file, file, s.compileEntry, stage, Origin::CgFX);
                (isVertex ? vertex : fragment) = index;
                any = true;
            }
            if (vertex && fragment) {
                bool known = false;
                for (size_t k = firstLinkOfFile; k < c.plan.links.size(); ++k)
                    known = known || (c.plan.links[k].vertex == *vertex &&
                                      c.plan.links[k].fragment == *fragment);
                if (!known) c.plan.links.push_back({*vertex, *fragment});
            }
        }
    if (any) c.declared.insert(file.lexically_normal());
    return any;
}

// ---- OGRE scripts -----------------------------------------------------------------------

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string w; in >> w;) {
        if (w.starts_with("//")) break;
        if (w.size() >= 2 && w.front() == '"' && w.back() == '"') w = w.substr(1, w.size() - 2);
        out.push_back(w);
    }
    return out;
}

struct OgreProgram {
    fs::path script;
    std::string name, source, entry = "main";
    std::vector<std::string> macros;
    cgc::ShaderStage stage;
    bool cg = false;
    std::optional<size_t> job;
};

struct OgrePass {
    fs::path script;
    std::string vertexRef, fragmentRef;
};

struct OgreScripts {
    std::map<std::string, OgreProgram> programs;
    std::vector<std::string> order; // declaration order
    std::vector<OgrePass> passes;
};

// Reads declarations and pass references; brace nesting decides what a line belongs to.
void readOgreScript(Context& c, const fs::path& file, const std::string& text, OgreScripts& s) {
    std::istringstream in(text);
    std::string line;
    int depth = 0;
    OgreProgram* current = nullptr;
    int programDepth = -1;
    std::vector<int> passDepths;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::vector<std::string> w = words(line);
        if (w.empty()) continue;
        const std::string& key = w[0];
        if ((key == "vertex_program" || key == "fragment_program") && depth == 0) {
            if (w.size() < 3) {
                problem(c, file, "C0018",
                        "line " + std::to_string(lineNumber) + ": " + key +
                            " needs a name and a language");
                continue;
            }
            OgreProgram p;
            p.script = file;
            p.name = w[1];
            p.cg = w[2] == "cg";
            p.stage =
                key == "vertex_program" ? cgc::ShaderStage::Vertex : cgc::ShaderStage::Fragment;
            if (!s.programs.count(p.name)) s.order.push_back(p.name);
            s.programs[p.name] = p;
            current = &s.programs[p.name];
            programDepth = depth;
        } else if (current && depth == programDepth + 1) {
            if (key == "source" && w.size() >= 2) current->source = w[1];
            if (key == "entry_point" && w.size() >= 2) current->entry = w[1];
            if (key == "compile_arguments")
                for (size_t k = 1; k < w.size(); ++k)
                    if (w[k].starts_with("-D")) current->macros.push_back(w[k].substr(2));
        } else if (key == "pass") {
            s.passes.push_back({file, "", ""});
            passDepths.push_back(depth);
        } else if (!passDepths.empty() && depth == passDepths.back() + 1 && w.size() >= 2) {
            if (key == "vertex_program_ref") s.passes.back().vertexRef = w[1];
            if (key == "fragment_program_ref") s.passes.back().fragmentRef = w[1];
        }
        for (const std::string& x : w)
            for (char ch : x) {
                if (ch == '{') ++depth;
                if (ch == '}') {
                    --depth;
                    if (current && depth == programDepth) current = nullptr;
                    if (!passDepths.empty() && depth == passDepths.back()) passDepths.pop_back();
                }
            }
    }
    if (depth != 0) problem(c, file, "C0018", "unbalanced braces");
}

void addOgreJobs(Context& c, OgreScripts& s, const std::vector<fs::path>& cgFiles) {
    for (const std::string& name : s.order) {
        OgreProgram& p = s.programs[name];
        if (!p.cg) continue; // HLSL / GLSL programs are not ours
        if (p.source.empty()) {
            problem(c, p.script, "C0018", "program \"" + name + "\" has no source");
            continue;
        }
        fs::path source = p.script.parent_path() / p.source;
        if (!fs::exists(source)) { // OGRE resource groups: any scanned file of that name
            for (const fs::path& f : cgFiles)
                if (f.filename() == fs::path(p.source).filename()) source = f;
        }
        if (!fs::exists(source)) {
            problem(c, p.script, "C0018",
                    "program \"" + name + "\": source \"" + p.source + "\" not found");
            continue;
        }
        std::vector<std::string> macros = {"OGRE_CG"};
        macros.insert(macros.end(), p.macros.begin(), p.macros.end());
        p.job = addJob(c, source, p.script, p.entry, p.stage, Origin::Ogre, macros);
        c.declared.insert(source.lexically_normal());
    }
    for (const OgrePass& pass : s.passes) {
        auto v = s.programs.find(pass.vertexRef), f = s.programs.find(pass.fragmentRef);
        if (v == s.programs.end() || f == s.programs.end() || !v->second.job || !f->second.job)
            continue;
        c.plan.links.push_back({*v->second.job, *f->second.job});
    }
}

// ---- RetroArch presets ------------------------------------------------------------------

void addPresetJobs(Context& c, const fs::path& file, const std::string& text) {
    std::istringstream in(text);
    std::map<int, std::string> shaders;
    int declared = -1;
    for (std::string line; std::getline(in, line);) {
        size_t hash = line.find('#');
        if (hash != std::string::npos) line = line.substr(0, hash);
        size_t eq = line.find('=');
        if (eq == std::string::npos) continue;
        auto trim = [](std::string x) {
            size_t b = x.find_first_not_of(" \t\r\""), e = x.find_last_not_of(" \t\r\"");
            return b == std::string::npos ? std::string() : x.substr(b, e - b + 1);
        };
        std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        if (key == "shaders") {
            declared = std::atoi(value.c_str());
        } else if (key.starts_with("shader") && key.size() > 6 &&
                   std::all_of(key.begin() + 6, key.end(), ::isdigit)) {
            shaders[std::atoi(key.c_str() + 6)] = value;
        }
    }
    if (declared < 0) problem(c, file, "C0018", "no \"shaders = N\" line");
    for (int i = 0; i < std::max(declared, 0); ++i) {
        auto it = shaders.find(i);
        if (it == shaders.end()) {
            problem(c, file, "C0018", "shader" + std::to_string(i) + " is not given");
            continue;
        }
        fs::path source = file.parent_path() / it->second;
        if (!fs::exists(source)) {
            problem(c, file, "C0018",
                    "shader" + std::to_string(i) + " \"" + it->second + "\" not found");
            continue;
        }
        size_t v = addJob(c, source, file, "main_vertex", cgc::ShaderStage::Vertex, Origin::Preset);
        size_t f =
            addJob(c, source, file, "main_fragment", cgc::ShaderStage::Fragment, Origin::Preset);
        c.plan.links.push_back({v, f});
        c.declared.insert(source.lexically_normal());
    }
}

// ---- plain .cg files --------------------------------------------------------------------

void addHeuristicJobs(Context& c, const fs::path& file, const std::string& text) {
    std::vector<FoundEntry> entries = findEntriesBySemantics(text);
    std::vector<size_t> vertex, fragment;
    for (const FoundEntry& e : entries)
        (e.stage == cgc::ShaderStage::Vertex ? vertex : fragment)
            .push_back(addJob(c, file, file, e.name, e.stage, Origin::Heuristic));
    if (vertex.size() == 1 && fragment.size() == 1)
        c.plan.links.push_back({vertex[0], fragment[0]});
}

bool hasExtension(const fs::path& p, std::initializer_list<const char*> exts) {
    std::string e = p.extension().string();
    for (char& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    for (const char* x : exts)
        if (e == x) return true;
    return false;
}

void scanRoot(Context& c, const fs::path& root) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(root, ec)) {
        for (auto it = fs::recursive_directory_iterator(
                 root, fs::directory_options::skip_permission_denied, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec)) files.push_back(it->path());
    } else if (fs::is_regular_file(root, ec)) {
        files.push_back(root);
    }
    std::sort(files.begin(), files.end());
    std::vector<fs::path> cgFiles;
    for (const fs::path& f : files)
        if (hasExtension(f, {".cg"})) cgFiles.push_back(f);

    // Declarations first, so the sources they name are not guessed at again.
    OgreScripts ogre;
    for (const fs::path& f : files) {
        if (!hasExtension(f, {".program", ".material", ".cgp", ".cgfx", ".fx"})) continue;
        std::optional<std::string> text = readText(f);
        if (!text) {
            problem(c, f, "C0018", "cannot read the file");
            continue;
        }
        if (hasExtension(f, {".program", ".material"}))
            readOgreScript(c, f, *text, ogre);
        else if (hasExtension(f, {".cgp"}))
            addPresetJobs(c, f, *text);
        else if (!addEffectJobs(c, f, *text))
            addHeuristicJobs(c, f, *text); // an .fx without techniques: a plain program
    }
    addOgreJobs(c, ogre, cgFiles);
    for (const fs::path& f : cgFiles) {
        if (c.declared.count(f.lexically_normal())) continue;
        std::optional<std::string> text = readText(f);
        if (!text) {
            problem(c, f, "C0018", "cannot read the file");
            continue;
        }
        if (text->find("technique") != std::string::npos && addEffectJobs(c, f, *text)) continue;
        addHeuristicJobs(c, f, *text);
    }
}

} // namespace

ScanPlan discoverJobs(const std::vector<fs::path>& roots) {
    Context c;
    for (const fs::path& r : roots) {
        c.root = fs::absolute(r).lexically_normal();
        if (c.root.filename().empty()) c.root = c.root.parent_path();
        if (fs::is_regular_file(c.root)) c.root = c.root.parent_path();
        scanRoot(c, fs::absolute(r).lexically_normal());
    }
    return std::move(c.plan);
}

} // namespace cgc_scan
