// WidenVaryings (see widen_varyings.h).
#include "widen_varyings.h"
#include "verify_before_pass.h"

#include "retype_interface_vars.h"

#include <cctype>

namespace cgc::ir::passes {

namespace {

bool hasPrefixAndDigits(std::string_view s, std::string_view prefix) {
    if (s.substr(0, prefix.size()) != prefix) return false;
    for (char c : s.substr(prefix.size()))
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

} // namespace

bool isWidenedVaryingSemantic(std::string_view s) {
    return s == "FOG" || hasPrefixAndDigits(s, "COLOR") || hasPrefixAndDigits(s, "TEXCOORD") ||
           (hasPrefixAndDigits(s, "BCOL") && s.size() > 4);
}

bool WidenVaryings(Module& m, const WidenVaryingsConfig& config) {
    verifyBeforePass(m, "WidenVaryings");
    // Geometry programs: the outputs here; the per-vertex input arrays are widened where
    // lowering makes them (lower_geometry.cpp), element by element.
    AddressSpace varyingSpace =
        m.stage() == Stage::Fragment ? AddressSpace::Input : AddressSpace::Output;
    RetypeInterfaceConfig retype;
    retype.replaced = config.replaced;
    for (Instruction* g : m.globals()) {
        const Type* pt = g->type();
        if (!pt->isPointer() || pt->addressSpace() != varyingSpace) continue;
        const InterfaceInfo& info = g->interface();
        if (info.builtin != BuiltinVar::None || !isWidenedVaryingSemantic(info.semantic)) continue;
        const Type* t = pt->element();
        if (!(t->isScalar() || t->isVector()) || !isFloatKind(t->scalarKind())) continue;
        int width = config.scalarFog && info.semantic == "FOG" ? 1 : 4;
        const Type* wide = m.types().vector(t->scalarKind(), width);
        if (wide != t) retype.vars.push_back({g, wide});
    }
    if (retype.vars.empty()) return false;
    return RetypeInterfaceVars(m, retype);
}

} // namespace cgc::ir::passes
