// Whether this test binary runs under AddressSanitizer, and how much slower a time bound may
// be there.
//
// Why: the reliability tests bound the time of hostile inputs to catch quadratic or unbounded
// work, not to measure speed. The sanitizer build (clang, -O0 debug, every access checked) runs
// such inputs several times slower, and on a loaded 2-core machine slower still; the hostile
// suite already allows 60 s there against 10 s in the release build, and these bounds scale the
// same way. Sanitizers also keep freed memory in quarantine, so peak-memory checks mean nothing.
#pragma once

namespace cgc::test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// A time bound of `seconds` in the release build, as it stands in this build.
constexpr double timeBound(double seconds) {
    return kSanitized ? seconds * 6 : seconds;
}

} // namespace cgc::test
