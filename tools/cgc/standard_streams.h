// libstdc++'s standard streams (std::cout, std::cerr, ...) in the cgc executable.
//
// Design note: with GCC 12 every translation unit that includes <iostream> constructs a
// std::ios_base::Init at start-up, and the first one builds the eight standard streams and
// libstdc++'s "C" locale: ~48 k instructions and three page faults of every cold process, where
// a whole compile of a book shader runs ~800 k (docs/performance.md, "Fourth round"). The
// driver itself writes through TextOut (text_out.h); SPIRV-Tools' files include <iostream>
// and print to std::cerr or std::cout in a few places. So the static executable is linked with
// those start-up calls diverted to a function that does nothing (CMakeLists.txt:
// -Wl,--wrap=_ZNSt8ios_base4InitC1Ev, CGC_DEFERRED_IOS_INIT), and the driver calls
// enableStandardStreams() before any compile that may reach SPIRV-Tools: one to a profile
// that is not a GLSL one (compile_job.cpp, on the command line and in a batch). Elsewhere (a
// dynamic or sanitizer build) the start-up is libstdc++'s own and enableStandardStreams() does
// nothing.
#pragma once

#include <string_view>

namespace cgc_cli {

// Sets the standard streams up if start-up did not (once, thread-safe).
void enableStandardStreams();

// Whether a compile to `profile` may reach code that uses the standard streams: every profile
// except the GLSL ones (glsl*, gles*), an unknown one included.
bool profileNeedsStandardStreams(std::string_view profile);

} // namespace cgc_cli
