// The standard streams' deferred start-up (design note in standard_streams.h).
#include "standard_streams.h"

#include <ios>

#if CGC_DEFERRED_IOS_INIT
// std::ios_base::Init::Init(): the linker renames every call to it (from the static
// initialisers of files that include <iostream>) to __wrap_..., and names the real one
// __real_... .
extern "C" void __real__ZNSt8ios_base4InitC1Ev(void* self);
extern "C" void __wrap__ZNSt8ios_base4InitC1Ev(void*) {}
#endif

namespace cgc_cli {

void enableStandardStreams() {
#if CGC_DEFERRED_IOS_INIT
    // Never destroyed: the Init objects of the files that include <iostream> are, and the
    // first of them flushes the streams at exit (libstdc++ counts the Init objects).
    static const bool once = [] {
        alignas(std::ios_base::Init) static unsigned char init[sizeof(std::ios_base::Init)];
        __real__ZNSt8ios_base4InitC1Ev(init);
        return true;
    }();
    (void)once;
#endif
}

bool profileNeedsStandardStreams(std::string_view profile) {
    return !profile.starts_with("glsl") && !profile.starts_with("gles");
}

} // namespace cgc_cli
