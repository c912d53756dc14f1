// Per-file options for several input files (design note in input_files.h).
#include "input_files.h"

namespace cgc_cli {

std::optional<std::string> checkPerFileCounts(const std::vector<PerFileOption>& options,
                                              size_t fileCount) {
    if (fileCount < 2) return std::nullopt;
    for (const PerFileOption& o : options) {
        size_t n = o.values.size();
        if (n == 0 || n == fileCount || (n == 1 && o.sharedWhenGivenOnce)) continue;
        return "option \"" + std::string(o.name) + "\" given " + std::to_string(n) +
               (n == 1 ? " time" : " times") + " for " + std::to_string(fileCount) +
               " input files: give it once per input file, in the same order" +
               (o.sharedWhenGivenOnce ? ", or once for all of them" : "");
    }
    return std::nullopt;
}

std::string valueForFile(const PerFileOption& option, size_t index, size_t fileCount,
                         const std::string& fallback) {
    if (option.values.empty()) return fallback;
    if (fileCount > 1 && option.values.size() == fileCount) return option.values[index];
    return option.values.back(); // one file: the last one given wins, as before
}

} // namespace cgc_cli
