// `-O` for the SPIR-V profiles: SPIRV-Tools' performance passes on the emitted words.
#include "spirv_backend.h"
#include "spirv_internal.h"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

namespace cgc::spirv {

std::string optimize(std::vector<uint32_t>& words, uint32_t spirvVersion) {
    spvtools::Optimizer optimizer(targetEnvFor(spirvVersion));
    std::string errors;
    optimizer.SetMessageConsumer(
        [&](spv_message_level_t level, const char*, const spv_position_t& pos, const char* msg) {
            if (level > SPV_MSG_WARNING) return; // info and debug chatter
            errors += "word " + std::to_string(pos.index) + ": " + msg + "\n";
        });
    optimizer.RegisterPerformancePasses();
    spvtools::OptimizerOptions options;
    // Keeps every variable with a descriptor set and binding (the uniform block and the
    // samplers) and so their names, even when the passes find them unread.
    options.set_preserve_bindings(true);
    std::vector<uint32_t> optimized;
    if (!optimizer.Run(words.data(), words.size(), &optimized, options) || optimized.empty()) {
        if (errors.empty()) errors = "SPIR-V optimizer failed\n";
        return errors;
    }
    words = std::move(optimized);
    return {};
}

} // namespace cgc::spirv
