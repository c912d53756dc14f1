// Texture units of sampler uniforms (design note in sampler_units.h).
#include "sampler_units.h"

#include <cctype>
#include <map>

namespace cgc {

namespace {

// The number after `prefix` (case-insensitive) when the rest of `s` is 1-4 digits; else -1.
int numberAfter(const std::string& s, const std::string& prefix) {
    if (s.size() <= prefix.size() || s.size() > prefix.size() + 4) return -1;
    for (size_t i = 0; i < prefix.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(s[i])) != prefix[i]) return -1;
    int n = 0;
    for (size_t i = prefix.size(); i < s.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return -1;
        n = n * 10 + (s[i] - '0');
    }
    return n;
}

// How many units a uniform of type `t` occupies: 1 for a sampler, the element count for an
// array of samplers (GLSL gives element i binding N + i); 0 for anything else.
int unitsOccupied(const ir::Type* t) {
    int count = 1;
    while (t->isArray()) {
        if (t->arrayLength() <= 0) return 0;
        count *= t->arrayLength();
        if (count > kSamplerUnitCount) return kSamplerUnitCount + 1;
        t = t->element();
    }
    return t->isSampler() ? count : 0;
}

} // namespace

int samplerUnitFromSpelling(const std::string& s) {
    int unit = numberAfter(s, "TEXUNIT");
    return unit >= 0 ? unit : numberAfter(s, "S");
}

void assignSamplerUnits(ir::Module& m, DiagnosticEngine& diags) {
    std::map<int, const ir::Instruction*> owner; // unit -> the sampler uniform holding it
    for (ir::Instruction* g : m.globals()) {
        if (g->space() != ir::AddressSpace::Uniform) continue;
        int count = unitsOccupied(g->type()->element());
        if (count == 0) continue;
        ir::UniformInfo& u = m.uniformOf(g);
        int fromSemantic = samplerUnitFromSpelling(u.semantic);
        int fromRegister = samplerUnitFromSpelling(u.registerBinding);
        if (fromSemantic >= 0 && fromRegister >= 0 && fromSemantic != fromRegister) {
            diags.error("C1045", g->loc(),
                        "sampler \"" + u.cgName + "\" is given texture unit " +
                            std::to_string(fromSemantic) + " by its semantic \"" + u.semantic +
                            "\" and unit " + std::to_string(fromRegister) + " by register(" +
                            u.registerBinding + "); give it one unit");
            continue;
        }
        int unit = fromSemantic >= 0 ? fromSemantic : fromRegister;
        if (unit < 0) continue;
        if (unit + count > kSamplerUnitCount) {
            std::string what =
                count > 1 ? "units " + std::to_string(unit) + "-" + std::to_string(unit + count - 1)
                          : "unit " + std::to_string(unit);
            diags.error("C1046", g->loc(),
                        "sampler \"" + u.cgName + "\" needs texture " + what + ", beyond the " +
                            std::to_string(kSamplerUnitCount) + " units OpenGL guarantees (0-" +
                            std::to_string(kSamplerUnitCount - 1) + ")");
            continue;
        }
        bool clash = false;
        for (int i = unit; i < unit + count && !clash; ++i) {
            auto [it, inserted] = owner.emplace(i, g);
            if (inserted) continue;
            clash = true;
            diags.error("C1044", g->loc(),
                        "texture unit " + std::to_string(i) + " is given to sampler \"" + u.cgName +
                            "\" and to sampler \"" + it->second->uniform().cgName +
                            "\"; each sampler needs a unit of its own");
            diags.note(it->second->loc(),
                       "\"" + it->second->uniform().cgName + "\" is declared here");
        }
        if (!clash) u.samplerUnit = unit;
    }
}

} // namespace cgc
