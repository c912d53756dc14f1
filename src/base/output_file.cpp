// Output files: write through non-regular files, follow links, replace regular files
// atomically (design note in output_file.h).
#include "base/output_file.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <variant>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cgc {

namespace {

std::string errnoText() {
    return std::strerror(errno);
}

std::string dirOf(const std::string& path) {
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// The file a chain of symbolic links ends at (the path itself if it is no link); the
// target need not exist (a dangling link creates it). nullopt for a loop.
std::optional<std::string> finalTarget(std::string path) {
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
        std::vector<char> buf(static_cast<size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
        ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size() - 1);
        if (n < 0) return path;
        std::string link(buf.data(), static_cast<size_t>(n));
        path = link.starts_with('/') ? link : dirOf(path) + "/" + link;
    }
    errno = ELOOP;
    return std::nullopt;
}

bool writeAll(int fd, std::string_view data) {
    while (!data.empty()) {
        ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data.remove_prefix(static_cast<size_t>(n));
    }
    return true;
}

bool onSpecialFileSystem(const std::string& path) {
    return path.starts_with("/dev/") || path.starts_with("/proc/");
}

// Where a write to `path` goes.
struct Destination {
    std::string target;   // the file at the end of any chain of links
    bool inPlace = false; // not a regular file (or under /dev, /proc): written through
    bool exists = false;  // target exists (st holds its status)
    struct stat st {};
};

// One lstat for the common case (a regular file or nothing); links are followed only when
// there is one.
std::variant<Destination, std::string> resolve(const std::string& path) {
    Destination d;
    d.target = path;
    if (onSpecialFileSystem(path)) {
        d.inPlace = true;
        return d;
    }
    const bool found = ::lstat(path.c_str(), &d.st) == 0;
    if (found && S_ISLNK(d.st.st_mode)) {
        std::optional<std::string> target = finalTarget(path);
        if (!target) return "cannot resolve the symbolic link \"" + path + "\": " + errnoText();
        d.target = *target;
        if (onSpecialFileSystem(d.target)) {
            d.inPlace = true;
            return d;
        }
        d.exists = ::stat(d.target.c_str(), &d.st) == 0;
    } else {
        d.exists = found;
    }
    d.inPlace = d.exists && !S_ISREG(d.st.st_mode);
    return d;
}

// Creates the temporary beside d.target: `.NAME.cgc-XXXXXX` + suffix, with an existing
// file's mode (and, for root, owner), else what a plain create gives (0666 less the umask,
// applied by the kernel). Returns its descriptor and name, or why not.
std::variant<std::pair<int, std::string>, std::string> createTemporary(const Destination& d,
                                                                       const std::string& suffix) {
    static const char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static std::atomic<uint64_t> counter{0};
    const std::string stem =
        dirOf(d.target) + "/." + d.target.substr(d.target.find_last_of('/') + 1) + ".cgc-";
    // Names differ between processes by the pid and, where the stack's address is randomised,
    // by that address; a clash is answered by the next name (O_EXCL). No clock: reading it was
    // the process's only use of the vDSO, two page faults (docs/performance.md, "Fifth round").
    uint64_t state = (static_cast<uint64_t>(::getpid()) << 32) ^
                     static_cast<uint64_t>(reinterpret_cast<uintptr_t>(&stem));
    for (int attempt = 0; attempt < 100; ++attempt) {
        state += 0x9E3779B97F4A7C15ull * (counter.fetch_add(1, std::memory_order_relaxed) + 1);
        uint64_t bits = state ^ (state >> 29);
        std::string name = stem;
        for (int i = 0; i < 6; ++i, bits /= 62) name += kLetters[bits % 62];
        name += suffix;
        int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY,
                        d.exists ? 0600 : 0666);
        if (fd < 0 && errno == EEXIST) continue;
        if (fd < 0) break;
        if (d.exists) {
            if (::geteuid() == 0 && ::fchown(fd, d.st.st_uid, d.st.st_gid) != 0) {
                // Best effort: the file is ours then, as a newly created one would be.
            }
            if (::fchmod(fd, d.st.st_mode & 07777) != 0) {
                std::string msg = "cannot set permissions for \"" + d.target + "\": " + errnoText();
                ::close(fd);
                ::unlink(name.c_str());
                return msg;
            }
        }
        return std::pair<int, std::string>(fd, std::move(name));
    }
    return "cannot create a temporary file beside \"" + d.target + "\": " + errnoText();
}

// Puts the finished temporary in the target's place. An existing target is swapped with it
// (RENAME_EXCHANGE) and the old file, now under the temporary's name, unlinked: readers see
// the old file or the new one, never neither, as with rename; but ext4 (auto_da_alloc)
// starts writing a file out when it is renamed over another, which cost more than the
// compile (docs/performance.md, "Third round"), and not when two names are exchanged. Where
// exchanging is not supported, or the target has gone meanwhile, a plain rename.
std::optional<std::string> replaceTarget(const std::string& tmp, const Destination& d) {
    if (d.exists &&
        ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, d.target.c_str(), RENAME_EXCHANGE) == 0) {
        ::unlink(tmp.c_str());
        return std::nullopt;
    }
    if (::rename(tmp.c_str(), d.target.c_str()) != 0) {
        std::string msg = "cannot replace \"" + d.target + "\": " + errnoText();
        ::unlink(tmp.c_str());
        return msg;
    }
    return std::nullopt;
}

// Creates the temporary, has `fill` write it (given its descriptor, which fill closes, and its
// name; fill returns the message if that failed) and puts it in the target's place; on any
// failure the temporary is gone and the target untouched.
std::optional<std::string> replaceThrough(
    const Destination& d, const std::string& suffix,
    const std::function<std::optional<std::string>(int fd, const std::string& tmp)>& fill) {
    auto created = createTemporary(d, suffix);
    if (auto* err = std::get_if<std::string>(&created)) return *err;
    auto [fd, tmp] = std::get<std::pair<int, std::string>>(std::move(created));
    if (std::optional<std::string> err = fill(fd, tmp)) {
        ::unlink(tmp.c_str());
        return err;
    }
    return replaceTarget(tmp, d);
}

} // namespace

std::optional<std::string> writeOutputFile(const std::string& path, const OutputWriter& write,
                                           const std::string& tempSuffix) {
    auto resolved = resolve(path);
    if (auto* err = std::get_if<std::string>(&resolved)) return *err;
    const Destination& d = std::get<Destination>(resolved);
    auto writeTo = [&](const std::string& file) -> std::optional<std::string> {
        if (std::optional<std::string> reason = write(file))
            return "cannot write \"" + path + "\": " + *reason;
        return std::nullopt;
    };
    if (d.inPlace) return writeTo(path);
    return replaceThrough(d, tempSuffix, [&](int fd, const std::string& tmp) {
        ::close(fd); // the writer opens the temporary by name
        return writeTo(tmp);
    });
}

namespace {

// True when the regular file d.target holds exactly `data` and its times could be set to
// now: the same outcome as replacing it, without a temporary file and a rename. Rebuilds
// mostly reproduce their outputs, and replacing an unchanged output cost more than compiling
// the shader (docs/performance.md, "Process start"). The times are set so that make & co see
// the output as new, as they would after a replacement.
bool alreadyHolds(const Destination& d, std::string_view data) {
    if (!d.exists || d.inPlace || static_cast<uint64_t>(d.st.st_size) != data.size()) return false;
    int fd = ::open(d.target.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return false;
    std::string existing(data.size(), '\0');
    size_t have = 0;
    while (have < existing.size()) {
        ssize_t n = ::read(fd, existing.data() + have, existing.size() - have);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        have += static_cast<size_t>(n);
    }
    char extra;
    bool same = have == data.size() && ::read(fd, &extra, 1) == 0 && existing == data;
    ::close(fd);
    return same && ::utimensat(AT_FDCWD, d.target.c_str(), nullptr, 0) == 0;
}

// Writes all of `data` to fd and closes it; strerror text on failure.
std::optional<std::string> writeAndClose(int fd, std::string_view data) {
    bool ok = writeAll(fd, data);
    std::string err = ok ? std::string() : errnoText();
    if (::close(fd) != 0 && ok) {
        ok = false;
        err = errnoText();
    }
    if (!ok) return err;
    return std::nullopt;
}

} // namespace

// The same rules as the writer overload, with the temporary written through the descriptor
// that created it.
std::optional<std::string> writeOutputFile(const std::string& path, std::string_view data) {
    auto resolved = resolve(path);
    if (auto* err = std::get_if<std::string>(&resolved)) return *err;
    const Destination& d = std::get<Destination>(resolved);
    if (alreadyHolds(d, data)) return std::nullopt;
    auto fill = [&](int fd) -> std::optional<std::string> {
        if (fd < 0) return "cannot write \"" + path + "\": " + errnoText();
        if (std::optional<std::string> reason = writeAndClose(fd, data))
            return "cannot write \"" + path + "\": " + *reason;
        return std::nullopt;
    };
    if (d.inPlace) return fill(::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC | O_NOCTTY));
    return replaceThrough(d, "", [&](int fd, const std::string&) { return fill(fd); });
}

} // namespace cgc
