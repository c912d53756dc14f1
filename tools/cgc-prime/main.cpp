// cgc-prime: has the page cache hold an executable in 2 MiB pieces, so that every process that
// runs it maps its code and read-only data with a few huge-page entries.
//
//   cgc-prime [--report] FILE...
//
// Design note
// -----------
// Why: a cold cgc compile runs ~1 MiB of code and reads the tables beside it. Mapped 4 KiB at a
// time that is ~20 page faults and ~300 first touches of a page, which on a paravirtualised
// machine cost more than the compile's instructions; the same code under one 2 MiB entry costs
// one fault (docs/performance.md, "Fifth round": a cold -o compile 1.40x -> 1.06x an empty
// process).
//   * The kernel maps a file's 2 MiB folio whole into a mapping whose address and file offset
//     agree modulo 2 MiB (the cgc executable's code and read-only data are one segment that
//     starts at file offset 0 and a 2 MiB-aligned address: CMakeLists.txt, --no-rosegment),
//     and it reads a range into 2 MiB folios when the range is not cached and the mapping that
//     faults on it is marked MADV_HUGEPAGE (a page cache with large folios: ext4 from Linux
//     6.16, XFS from 5.18; transparent huge pages not "never").
//   * A file just written, copied or run is cached in small pieces. So: write out its dirty
//     pages, drop its cached pages, and read it back through a MADV_HUGEPAGE mapping. Pages
//     that a running process maps stay where they are; where the kernel cannot, nothing
//     changes and nothing breaks.
//   * A separate program, not a cgc option: a primer's own pages are mapped while it runs,
//     so cgc could not drop them for itself.
//
// --report: afterwards maps each FILE at a 2 MiB-aligned address, touches it, and prints how
// much of it the kernel mapped with huge pages (/proc/self/smaps, FilePmdMapped).
// Exit status: 0 done; 1 (--report) a file got no huge pages; 2 usage error or a file that
// cannot be read.
#include "cgc/version.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

constexpr const char* kUsage =
    "usage: cgc-prime [--report] FILE...\n"
    "  reads each FILE (an executable, e.g. cgc) back into the page cache in 2 MiB pieces, so\n"
    "  that processes running it map its code with huge pages\n"
    "  --report    then print how much of each FILE maps with huge pages; exit 1 if none\n"
    "  --version   print the version and exit\n"
    "exit status: 0 done, 1 no huge pages (--report), 2 usage error or unreadable file\n";

constexpr size_t kPage = 4096;
constexpr size_t kHugePage = size_t(2) << 20;

struct OpenFile {
    int fd = -1;
    size_t size = 0;
    ~OpenFile() {
        if (fd >= 0) ::close(fd);
    }
};

bool openRegular(const char* path, OpenFile& f) {
    f.fd = ::open(path, O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (f.fd < 0 || ::fstat(f.fd, &st) != 0) {
        std::fprintf(stderr, "cgc-prime: cannot read \"%s\": %s\n", path, std::strerror(errno));
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        std::fprintf(stderr, "cgc-prime: \"%s\" is not a regular file\n", path);
        return false;
    }
    f.size = static_cast<size_t>(st.st_size);
    return true;
}

// Reads every page of [p, p + size): one MADV_POPULATE_READ (Linux 5.14+), else a load per page.
void touchAll(const char* p, size_t size) {
    if (::madvise(const_cast<char*>(p), size, MADV_POPULATE_READ) == 0) return;
    volatile const char* v = p;
    for (size_t off = 0; off < size; off += kPage) (void)v[off];
}

bool prime(const char* path) {
    OpenFile f;
    if (!openRegular(path, f)) return false;
    if (f.size == 0) return true;
    // Dirty pages (a file the linker just wrote) cannot be dropped; written out, they can.
    ::fdatasync(f.fd);
    ::posix_fadvise(f.fd, 0, 0, POSIX_FADV_DONTNEED);
    void* p = ::mmap(nullptr, f.size, PROT_READ, MAP_PRIVATE, f.fd, 0);
    if (p == MAP_FAILED) {
        std::fprintf(stderr, "cgc-prime: cannot map \"%s\": %s\n", path, std::strerror(errno));
        return false;
    }
    // Fails where transparent huge pages are not built in; the file is then read as before.
    ::madvise(p, f.size, MADV_HUGEPAGE);
    touchAll(static_cast<const char*>(p), f.size);
    ::munmap(p, f.size);
    return true;
}

// The FilePmdMapped figure (KiB) of this process's mapping that starts at `start`.
long hugeKiBMappedAt(uintptr_t start) {
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        unsigned long from = 0, to = 0;
        if (std::sscanf(line.c_str(), "%lx-%lx ", &from, &to) == 2 && line.find(' ') != 0) {
            inside = from == start;
            continue;
        }
        long kib = 0;
        if (inside && std::sscanf(line.c_str(), "FilePmdMapped: %ld kB", &kib) == 1) return kib;
    }
    return 0;
}

// Maps the file as an executable's segment would be (file offset 0 at a 2 MiB-aligned
// address), touches every page, and returns how much of it came in huge pages (-1: error).
long reportHugeKiB(const char* path, size_t& sizeOut) {
    OpenFile f;
    if (!openRegular(path, f)) return -1;
    sizeOut = f.size;
    if (f.size == 0) return 0;
    const size_t span = f.size + kHugePage;
    void* reserved = ::mmap(nullptr, span, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (reserved == MAP_FAILED) return -1;
    const uintptr_t aligned =
        (reinterpret_cast<uintptr_t>(reserved) + kHugePage - 1) & ~uintptr_t(kHugePage - 1);
    void* p = ::mmap(reinterpret_cast<void*>(aligned), f.size, PROT_READ, MAP_PRIVATE | MAP_FIXED,
                     f.fd, 0);
    long kib = -1;
    if (p != MAP_FAILED) {
        touchAll(static_cast<const char*>(p), f.size);
        kib = hugeKiBMappedAt(aligned);
    }
    ::munmap(reserved, span);
    return kib;
}

} // namespace

int main(int argc, char** argv) {
    bool report = false;
    std::vector<const char*> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--report") {
            report = true;
        } else if (a == "--version") {
            std::printf("cgc-prime %s\n", CGC_VERSION);
            return 0;
        } else if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "cgc-prime: unknown option '%s'\n%s", argv[i], kUsage);
            return 2;
        } else {
            files.push_back(argv[i]);
        }
    }
    if (files.empty()) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    int status = 0;
    for (const char* path : files) {
        if (!prime(path)) {
            status = 2;
            continue;
        }
        if (!report) continue;
        size_t size = 0;
        const long kib = reportHugeKiB(path, size);
        if (kib < 0) {
            status = 2;
            continue;
        }
        std::printf("cgc-prime: %s: %ld of %zu KiB mapped with huge pages\n", path, kib,
                    size / 1024);
        if (kib == 0 && status == 0) status = 1;
    }
    return status;
}
