// Reading source files: regular files only, size-capped (design note in source_file.h).
#include "base/source_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cgc {

namespace {

const char* fileKind(mode_t mode) {
    if (S_ISDIR(mode)) return "is a directory";
    if (S_ISCHR(mode)) return "is a character device";
    if (S_ISBLK(mode)) return "is a block device";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "is a socket";
    return "is not a regular file";
}

SourceFileRead failure(SourceFileRead::Status status, std::string reason) {
    SourceFileRead r;
    r.status = status;
    r.reason = std::move(reason);
    return r;
}

// Reads until end of file or until more than maxBytes bytes were read, straight into the
// result: the file's size when known, plus one byte to see the end (a 64 KiB buffer on the
// stack, copied from, cost a cold process two stack page faults).
SourceFileRead readAll(int fd, size_t maxBytes, size_t sizeHint) {
    SourceFileRead r;
    std::string& text = r.text;
    const size_t cap = maxBytes < SIZE_MAX ? maxBytes + 1 : maxBytes; // one past the limit
    text.resize(sizeHint > 0 ? std::min(sizeHint, cap - 1) + 1 : std::min<size_t>(4096, cap));
    size_t have = 0;
    while (true) {
        // have <= maxBytes here (more returns below), so growing to at most cap makes room.
        if (have == text.size()) text.resize(have < cap / 2 ? 2 * have : cap);
        ssize_t n = ::read(fd, text.data() + have, text.size() - have);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            // A non-blocking stream with no data yet (stdin as a pipe): wait for it.
            int flags = ::fcntl(fd, F_GETFL);
            if (flags >= 0 && ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) == 0) continue;
        }
        if (n < 0) return failure(SourceFileRead::Status::ReadError, std::strerror(errno));
        if (n == 0) break;
        have += static_cast<size_t>(n);
        if (have > maxBytes)
            return failure(SourceFileRead::Status::TooLarge,
                           "is larger than the limit of " + describeByteLimit(maxBytes));
    }
    text.resize(have);
    r.status = SourceFileRead::Status::Ok;
    return r;
}

} // namespace

std::string describeByteLimit(size_t bytes) {
    if (bytes >= (size_t{1} << 20) && bytes % (size_t{1} << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

SourceFileRead readSourceFile(const std::string& path, size_t maxBytes) {
    int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        int e = errno;
        bool missing = e == ENOENT || e == ENOTDIR || e == ENAMETOOLONG || e == ELOOP;
        return failure(missing ? SourceFileRead::Status::NotFound
                               : SourceFileRead::Status::ReadError,
                       std::strerror(e));
    }
    struct FdCloser {
        int fd;
        ~FdCloser() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        return failure(SourceFileRead::Status::ReadError, std::strerror(errno));
    if (!S_ISREG(st.st_mode))
        return failure(SourceFileRead::Status::NotRegular, fileKind(st.st_mode));
    size_t size = st.st_size > 0 ? static_cast<size_t>(st.st_size) : 0;
    if (size > maxBytes)
        return failure(SourceFileRead::Status::TooLarge, "is larger than the limit of " +
                                                             describeByteLimit(maxBytes) + " (" +
                                                             std::to_string(size) + " bytes)");
    return readAll(fd, maxBytes, size);
}

SourceFileRead readSourceStream(int fd, size_t maxBytes) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && (S_ISDIR(st.st_mode)))
        return failure(SourceFileRead::Status::NotRegular, fileKind(st.st_mode));
    size_t hint = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0
                      ? static_cast<size_t>(st.st_size)
                      : 0;
    return readAll(fd, maxBytes, hint);
}

} // namespace cgc
