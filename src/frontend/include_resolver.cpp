// Include search with failure reasons, a case-insensitive fallback and a root check
// (design note in include_resolver.h).
#include "include_resolver.h"

#include <filesystem>
#include <optional>
#include <string_view>

#include <sys/stat.h>

namespace cgc {

namespace {

bool isAbsolute(const std::string& p) {
    return !p.empty() && (p[0] == '/' || p[0] == '\\' || (p.size() > 1 && p[1] == ':'));
}

bool isDriveAbsolute(const std::string& p) {
    return p.size() > 1 && p[1] == ':';
}

// Path components, split at '/' and '\' (code written on Windows uses either); empty and
// "." components dropped.
std::vector<std::string> components(std::string_view p) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= p.size()) {
        size_t end = p.find_first_of("/\\", start);
        if (end == std::string_view::npos) end = p.size();
        std::string_view c = p.substr(start, end - start);
        if (!c.empty() && c != ".") out.emplace_back(c);
        start = end + 1;
    }
    return out;
}

std::string currentDir() {
    std::error_code ec;
    std::filesystem::path cwd = std::filesystem::current_path(ec);
    return ec ? std::string("/") : cwd.string();
}

// Whether `name` looked up in folder `dir` climbs above / (`..` there is / again on
// POSIX, so the path would silently name something else). `hint` says how deep the start
// folder is.
bool climbsAboveRoot(const std::string& dir, const std::string& name, std::string& hint) {
    if (isDriveAbsolute(dir) || isDriveAbsolute(name)) return false;
    std::string start = isAbsolute(name)  ? std::string("/")
                        : isAbsolute(dir) ? dir
                        : dir.empty()     ? currentDir()
                                          : joinIncludePath(currentDir(), dir);
    size_t depth = 0;
    for (const std::string& c : components(start)) {
        if (c != "..")
            ++depth;
        else if (depth > 0)
            --depth;
    }
    const size_t startDepth = depth;
    size_t ups = 0;
    bool escapes = false;
    for (const std::string& c : components(name)) {
        if (c != "..") {
            ++depth;
        } else {
            ++ups;
            if (depth == 0) escapes = true;
            depth = depth > 0 ? depth - 1 : 0;
        }
    }
    if (escapes)
        hint = "it starts in \"" + start + "\", " + std::to_string(startDepth) +
               (startDepth == 1 ? " folder" : " folders") + " below /, and goes up " +
               std::to_string(ups) + " times; check the number of \"../\", or name the " +
               "folder with -I";
    return escapes;
}

char lowerAscii(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equalIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (lowerAscii(a[i]) != lowerAscii(b[i])) return false;
    return true;
}

// The path on disk that `name` in `dir` names when case is ignored (and '\' separates
// folders): each component that does not exist as written must match exactly one entry
// of its folder ignoring case.
std::optional<std::string> matchIgnoringCase(const std::string& dir, const std::string& name) {
    std::string cur = isAbsolute(name) ? std::string("/") : dir;
    for (const std::string& c : components(name)) {
        std::string exact = joinIncludePath(cur, c);
        struct stat st {};
        if (c == ".." || ::stat(exact.c_str(), &st) == 0) {
            cur = std::move(exact);
            continue;
        }
        std::error_code ec;
        std::optional<std::string> match;
        int matches = 0;
        for (std::filesystem::directory_iterator it(cur.empty() ? "." : cur, ec), end;
             !ec && it != end; it.increment(ec)) {
            std::string entry = it->path().filename().string();
            if (equalIgnoringCase(entry, c)) {
                ++matches;
                match = entry;
            }
        }
        if (matches != 1) return std::nullopt;
        cur = joinIncludePath(cur, *match);
    }
    return cur;
}

} // namespace

std::string includeDirOf(const std::string& path) {
    size_t slash = path.find_last_of("/\\");
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string joinIncludePath(const std::string& dir, const std::string& name) {
    if (dir.empty()) return name;
    if (dir.back() == '/' || dir.back() == '\\') return dir + name;
    return dir + "/" + name;
}

IncludeProblem describeIncludeProblem(const IncludeSearch& r, const std::string& name) {
    const std::string quoted = "\"" + name + "\"";
    const std::string path = "\"" + r.path + "\"";
    switch (r.outcome) {
    case IncludeSearch::Outcome::Found:
        return {"C0118",
                "#include " + quoted + " found " + path +
                    " only by ignoring case (or reading '\\' as '/'); write the name as it is on "
                    "disk, this file system is case-sensitive"};
    case IncludeSearch::Outcome::NotFound:
        return {"C9999", "cannot open include file " + quoted};
    case IncludeSearch::Outcome::ReadError:
        return {"C9999", "cannot read include file " + quoted + " (" + path + "): " + r.reason};
    case IncludeSearch::Outcome::NotRegular:
        return {"C0117",
                "#include " + quoted + ": " + path + " " + r.reason + ", not a regular file"};
    case IncludeSearch::Outcome::TooLarge:
        return {"C0116", "#include " + quoted + ": " + path + " " + r.reason, true};
    case IncludeSearch::Outcome::EscapesRoot:
        return {"C0119", "#include " + quoted + " climbs above the root of the file system (" +
                             path + "): " + r.hint};
    }
    return {"C9999", "cannot open include file " + quoted};
}

bool IncludeResolver::load(const std::string& path, IncludeSearch& out) {
    out.path = path;
    if (auto it = loaded_.find(path); it != loaded_.end()) {
        out.outcome = IncludeSearch::Outcome::Found;
        out.file = it->second;
        return true;
    }
    SourceManager::LoadFailure why;
    std::optional<uint32_t> id = sm_.loadFile(path, &why);
    if (id) {
        loaded_.emplace(path, *id);
        loadedOrder_.push_back(path);
        out.outcome = IncludeSearch::Outcome::Found;
        out.file = *id;
        return true;
    }
    using K = SourceManager::LoadFailure::Kind;
    out.outcome = why.kind == K::NotRegular  ? IncludeSearch::Outcome::NotRegular
                  : why.kind == K::TooLarge  ? IncludeSearch::Outcome::TooLarge
                  : why.kind == K::ReadError ? IncludeSearch::Outcome::ReadError
                                             : IncludeSearch::Outcome::NotFound;
    out.reason = std::move(why.reason);
    return false;
}

IncludeSearch IncludeResolver::find(const std::string& name, bool angled,
                                    const std::string& includer) {
    std::vector<std::string> dirs; // folders to look in, in order ("" for none)
    if (isAbsolute(name)) {
        dirs.emplace_back();
    } else {
        if (!angled) dirs.push_back(includeDirOf(includer));
        dirs.insert(dirs.end(), includeDirs_.begin(), includeDirs_.end());
    }
    const bool disk = sm_.readsFromDisk();
    IncludeSearch escaped;
    std::vector<const std::string*> usable;
    for (const std::string& dir : dirs) {
        std::string hint;
        if (disk && climbsAboveRoot(dir, name, hint)) {
            if (escaped.outcome != IncludeSearch::Outcome::EscapesRoot) {
                escaped.outcome = IncludeSearch::Outcome::EscapesRoot;
                escaped.path = joinIncludePath(dir, name);
                escaped.hint = std::move(hint);
            }
            continue;
        }
        usable.push_back(&dir);
        IncludeSearch r;
        if (load(joinIncludePath(dir, name), r) || r.outcome != IncludeSearch::Outcome::NotFound)
            return r;
    }
    if (disk)
        for (const std::string* dir : usable)
            if (std::optional<std::string> real = matchIgnoringCase(*dir, name)) {
                IncludeSearch r;
                r.foundIgnoringCase = true;
                if (load(*real, r) || r.outcome != IncludeSearch::Outcome::NotFound) return r;
            }
    if (escaped.outcome == IncludeSearch::Outcome::EscapesRoot) return escaped;
    return IncludeSearch{};
}

} // namespace cgc
