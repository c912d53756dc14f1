// The cgc executable's global operator new and delete: small blocks come from per-thread free
// lists, larger ones from malloc.
//
// Design note
// -----------
// Why: a compile allocates and frees thousands of small objects (tokens' strings, AST and IR
// nodes, the GLSL printer's expression pieces, hash nodes), and glibc's malloc spent a quarter
// of a warm book shader's instructions on them (docs/performance.md, "Speed at the process
// limit"): its per-thread cache keeps only 7 blocks of a size, so a phase that frees a few
// hundred nodes falls through to the general bins and their consolidation. Here a freed block of
// at most kMaxLarge (16 KiB) bytes goes onto its thread's list for its size class (16-byte steps
// up to 1 KiB, then powers of two) and the next request of that class takes it back, in a few
// instructions.
//   * Each block has a 16-byte header holding its size class (0: it came from malloc), so an
//     unsized delete knows where the block goes, and payloads keep malloc's 16-byte alignment
//     (__STDCPP_DEFAULT_NEW_ALIGNMENT__).
//   * Lists are thread_local and trivially initialised (no TLS guard, usable before main and in
//     every thread). A block freed by another thread joins that thread's list: `cgc -batch`'s
//     printing thread frees what workers built, and keeps those blocks for its own requests.
//   * Pooled memory is never handed back; a compile's peak is what it holds anyway, and the
//     process ends after it. Blocks are carved from kChunkBytes chunks mapped from the kernel
//     (a book shader's compile fits one), whose pages are made present a step ahead of use
//     (populateAhead).
//   * Only the executable does this: the library leaves allocation to its host. Sanitizer
//     builds keep the sanitizer's operator new (this file is then empty), so ASan still sees
//     every allocation.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) ||                         \
    __has_feature(thread_sanitizer)
#define CGC_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CGC_SANITIZED_BUILD 1
#endif

#ifndef CGC_SANITIZED_BUILD

namespace {

constexpr size_t kHeader = 16;      // keeps payloads 16-byte aligned
constexpr size_t kGranule = 16;     // size classes are multiples of this
constexpr size_t kMaxPooled = 1024; // classes of kGranule steps up to here
constexpr size_t kClasses = kMaxPooled / kGranule;
// Then four power-of-two classes, 2, 4, 8 and 16 KiB (a compile's token vectors, source and
// output strings): served from the chunks too, they are mapped ahead with the rest instead of
// page-faulting in glibc's heap. Larger payloads come from malloc.
constexpr size_t kLargeClasses = 4;
constexpr size_t kMaxLarge = kMaxPooled << kLargeClasses;
constexpr size_t payloadBytes(size_t sizeClass) {
    return sizeClass <= kClasses ? sizeClass * kGranule : kMaxPooled << (sizeClass - kClasses);
}
constexpr size_t kChunkBytes = 256 * 1024; // mapped, not malloc'd: pages as used (populateAhead)

struct FreeBlock {
    FreeBlock* next;
};

struct ThreadLists {
    FreeBlock* free[kClasses + kLargeClasses + 1]; // by size class; [0] unused
    char* cursor;                                  // the rest of the current chunk
    char* end;
    char* ready; // cursor may move up to here without more work: pages mapped (populateAhead)
};
// Zero-initialised and trivial: no constructor runs, in any thread.
thread_local ThreadLists lists;

// The header: the size class of the block (0: malloc'd).
inline size_t& classOf(void* payload) {
    return *reinterpret_cast<size_t*>(static_cast<char*>(payload) - kHeader);
}

// Maps the chunk's pages kPopulateStep bytes at a time, ahead of the cursor, with one
// madvise(MADV_POPULATE_WRITE) each instead of a page fault per page: on a paravirtualised
// machine a fault costs about twice as much per page as a populated range (docs/performance.md,
// "Third round"), and a compile fills its chunks front to back, so at most one step's pages
// go unused. Kernels before 5.14 answer EINVAL, and pages then fault in as before.
constexpr size_t kPageBytes = 4096;
constexpr size_t kPopulateStep = 16 * 1024;
std::atomic<bool> populateWorks{true}; // any thread may find out that it does not

constexpr uintptr_t pageDown(uintptr_t a) {
    return a & ~uintptr_t(kPageBytes - 1);
}

// Makes the pages of [from, to) (page-aligned) present.
void populate(uintptr_t from, uintptr_t to) {
    if (to > from && populateWorks.load(std::memory_order_relaxed) &&
        ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE) != 0 &&
        errno == EINVAL)
        populateWorks.store(false, std::memory_order_relaxed);
}

// Moves lists.ready past `upTo` (at most to the chunk's end), mapping the pages between.
void populateAhead(char* upTo) {
    const uintptr_t from = pageDown(reinterpret_cast<uintptr_t>(lists.ready));
    const uintptr_t to = std::min(reinterpret_cast<uintptr_t>(lists.end),
                                  pageDown(reinterpret_cast<uintptr_t>(upTo) + kPopulateStep));
    populate(from, to);
    lists.ready = reinterpret_cast<char*>(to);
}

void* carve(size_t sizeClass) {
    const size_t block = kHeader + payloadBytes(sizeClass);
    if (static_cast<size_t>(lists.end - lists.cursor) < block) {
        // Straight from the kernel: a chunk from malloc came with malloc's bookkeeping in the
        // page after it, one more page fault per chunk.
        void* mapped = ::mmap(nullptr, kChunkBytes, PROT_READ | PROT_WRITE,
                              MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (mapped == MAP_FAILED) return nullptr;
        char* chunk = static_cast<char*>(mapped);
        lists.cursor = chunk;
        lists.end = chunk + kChunkBytes;
        lists.ready = chunk;
    }
    char* b = lists.cursor;
    lists.cursor += block;
    if (lists.cursor > lists.ready) populateAhead(lists.cursor);
    void* p = b + kHeader;
    classOf(p) = sizeClass; // for the block's whole life: a freed block keeps its class
    return p;
}

void* allocate(size_t size) noexcept {
    if (size <= kMaxLarge) {
        size_t sizeClass = size == 0 ? 1 : (size + kGranule - 1) / kGranule;
        if (size > kMaxPooled) {
            sizeClass = kClasses + 1;
            while (payloadBytes(sizeClass) < size) ++sizeClass;
        }
        if (FreeBlock* head = lists.free[sizeClass]) {
            lists.free[sizeClass] = head->next;
            return head;
        }
        return carve(sizeClass);
    }
    if (size > SIZE_MAX - kHeader) return nullptr;
    char* b = static_cast<char*>(std::malloc(size + kHeader));
    if (!b) return nullptr;
    // Large blocks (token vectors, sources, outputs) fill from the front: their first
    // kPopulateStep bytes made present in one call cost about half their page faults.
    populate(pageDown(reinterpret_cast<uintptr_t>(b)),
             pageDown(reinterpret_cast<uintptr_t>(b) + std::min(size + kHeader, kPopulateStep)));
    void* p = b + kHeader;
    classOf(p) = 0;
    return p;
}

void release(void* p) noexcept {
    if (!p) return;
    const size_t sizeClass = classOf(p);
    if (sizeClass == 0) {
        std::free(static_cast<char*>(p) - kHeader);
        return;
    }
    FreeBlock* b = static_cast<FreeBlock*>(p);
    b->next = lists.free[sizeClass];
    lists.free[sizeClass] = b;
}

[[gnu::noinline]] void* allocateOrThrow(size_t size) {
    while (true) {
        if (void* p = allocate(size)) return p;
        std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

// The common cases, a block of a size freed before or the next piece of the current chunk, in
// a leaf function that saves no registers; everything else goes the long way (a third of the
// allocator's instructions went to the long way's register saves).
inline void* allocateFast(size_t size) {
    if (size - 1 < kMaxPooled) {
        const size_t sizeClass = (size + kGranule - 1) / kGranule;
        if (FreeBlock* head = lists.free[sizeClass]) {
            lists.free[sizeClass] = head->next;
            return head;
        }
        char* b = lists.cursor;
        const size_t block = kHeader + sizeClass * kGranule;
        if (static_cast<size_t>(lists.ready - b) >= block) {
            lists.cursor = b + block;
            void* p = b + kHeader;
            classOf(p) = sizeClass;
            return p;
        }
    }
    return allocateOrThrow(size);
}

} // namespace

void* operator new(size_t size) {
    return allocateFast(size);
}
void* operator new[](size_t size) {
    return allocateFast(size);
}
void* operator new(size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocateOrThrow(size);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocateOrThrow(size);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p) noexcept {
    release(p);
}
void operator delete[](void* p) noexcept {
    release(p);
}
void operator delete(void* p, size_t) noexcept {
    release(p);
}
void operator delete[](void* p, size_t) noexcept {
    release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    release(p);
}

#endif // CGC_SANITIZED_BUILD
