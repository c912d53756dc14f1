// Output files: write through non-regular files, follow links, replace regular files
// atomically (design note in output_file.h).
#include "base/output_file.h"

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

} // namespace

std::optional<std::string> writeOutputFile(const std::string& path, const OutputWriter& write,
                                           const std::string& tempSuffix) {
    // Something that is not a regular file (or a file under /dev or /proc, such as
    // /dev/stdout redirected to a file) is written in place: never replace a device.
    struct stat st {};
    bool exists = ::stat(path.c_str(), &st) == 0;
    auto writeTo = [&](const std::string& file) -> std::optional<std::string> {
        if (std::optional<std::string> reason = write(file))
            return "cannot write \"" + path + "\": " + *reason;
        return std::nullopt;
    };
    if ((exists && !S_ISREG(st.st_mode)) || onSpecialFileSystem(path)) return writeTo(path);

    std::optional<std::string> target = finalTarget(path);
    if (!target) return "cannot resolve the symbolic link \"" + path + "\": " + errnoText();
    if (onSpecialFileSystem(*target)) return writeTo(path);

    std::string tmpl = dirOf(*target) + "/." + target->substr(target->find_last_of('/') + 1) +
                       ".cgc-XXXXXX" + tempSuffix;
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    int fd = ::mkstemps(name.data(), static_cast<int>(tempSuffix.size()));
    if (fd < 0) return "cannot create a temporary file beside \"" + *target + "\": " + errnoText();
    const std::string tmp(name.data());
    auto fail = [&](const std::string& msg) {
        ::unlink(tmp.c_str());
        return msg;
    };
    // Keep an existing file's permissions (and, for root, its owner); otherwise what a
    // plain create would give.
    mode_t mode;
    if (exists) {
        mode = st.st_mode & 07777;
        if (::geteuid() == 0 && ::fchown(fd, st.st_uid, st.st_gid) != 0) {
            // Best effort: the file is ours then, as a newly created one would be.
        }
    } else {
        mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(fd, mode) != 0) {
        std::string msg = "cannot set permissions for \"" + *target + "\": " + errnoText();
        ::close(fd);
        return fail(msg);
    }
    ::close(fd);
    if (std::optional<std::string> err = writeTo(tmp)) return fail(*err);
    if (::rename(tmp.c_str(), target->c_str()) != 0)
        return fail("cannot replace \"" + *target + "\": " + errnoText());
    return std::nullopt;
}

namespace {

// True when `path` leads to a regular file that holds exactly `data` and its times could be
// set to now: the same outcome as replacing it, without a temporary file, a rename and the
// writeback a file system such as ext4 starts when a file is renamed over another. Rebuilds
// mostly reproduce their outputs, and replacing an unchanged output cost more than compiling
// the shader (docs/performance.md, "Process start"). The times are set so that make & co see
// the output as new, as they would after a replacement.
bool alreadyHolds(const std::string& path, std::string_view data) {
    std::optional<std::string> target = finalTarget(path);
    if (!target || onSpecialFileSystem(*target)) return false;
    struct stat st {};
    if (::stat(target->c_str(), &st) != 0 || !S_ISREG(st.st_mode) ||
        static_cast<uint64_t>(st.st_size) != data.size())
        return false;
    int fd = ::open(target->c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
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
    return same && ::utimensat(AT_FDCWD, target->c_str(), nullptr, 0) == 0;
}

} // namespace

std::optional<std::string> writeOutputFile(const std::string& path, std::string_view data) {
    if (alreadyHolds(path, data)) return std::nullopt;
    return writeOutputFile(path, [&](const std::string& p) -> std::optional<std::string> {
        int fd = ::open(p.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC | O_NOCTTY);
        if (fd < 0) return errnoText();
        bool ok = writeAll(fd, data);
        std::string err = ok ? std::string() : errnoText();
        if (::close(fd) != 0 && ok) {
            ok = false;
            err = errnoText();
        }
        if (!ok) return err;
        return std::nullopt;
    });
}

} // namespace cgc
