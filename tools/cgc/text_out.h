// Text output of the cgc driver, without iostreams.
//
// Design note: a cold cgc process pays for every page it touches and every instruction it runs
// once (docs/performance.md, "Fourth round"), and the first std::ostream of a process costs
// libstdc++'s locale set-up: ~48 k instructions and three page faults, 0.05x of an empty
// process. So the driver writes through TextOut: to a stdio FILE (stdout, stderr, a listing
// file; the same FILE calls std::cout and std::cerr made, since they stay synced with stdio)
// or into a string (a batch job's messages, printed later in order). The static executable
// goes further and skips libstdc++'s start-up of the standard streams (standard_streams.h), so
// nothing in tools/cgc names std::cout, std::cerr or std::clog.
#pragma once

#include <charconv>
#include <concepts>
#include <cstdio>
#include <string>
#include <string_view>

namespace cgc_cli {

class TextOut {
public:
    explicit TextOut(std::FILE* file) : file_(file) {}
    explicit TextOut(std::string& buffer) : buffer_(&buffer) {}
    // A file of its own (a -l listing), created or truncated, closed by close() or the
    // destructor; open() says whether creating it worked.
    struct NewFile {
        const std::string& path;
    };
    explicit TextOut(NewFile f) : file_(std::fopen(f.path.c_str(), "wb")), closes_(true) {}
    ~TextOut() { close(); }
    TextOut(const TextOut&) = delete;
    TextOut& operator=(const TextOut&) = delete;

    TextOut& operator<<(std::string_view text);
    TextOut& operator<<(const std::string& text) { return *this << std::string_view(text); }
    TextOut& operator<<(const char* text) { return *this << std::string_view(text); }
    TextOut& operator<<(char c) { return *this << std::string_view(&c, 1); }
    template <std::integral T>
    requires(!std::same_as<T, char> && !std::same_as<T, bool>) TextOut& operator<<(T value) {
        char digits[24];
        auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
        return *this << std::string_view(digits, static_cast<size_t>(end - digits));
    }

    // Hands a FILE's buffered text to the system; false if this or any earlier write failed.
    bool flush();
    // flush(), and a file of its own closed; false if anything failed.
    bool close();
    // False once a write has failed.
    bool ok() const;
    bool open() const { return file_ || buffer_; }

private:
    std::FILE* file_ = nullptr;
    std::string* buffer_ = nullptr;
    bool closes_ = false;
    bool failed_ = false;
};

// The process's stdout and stderr.
TextOut& standardOutput();
TextOut& standardError();

} // namespace cgc_cli
