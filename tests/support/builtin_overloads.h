// Every overload of every standard-library function (src/ir/builtins.def), for the tests that
// check them all: the GLSL and SPIR-V backends (IR modules) and the stdlib table (Cg source).
//
// Why shared: each of those tests walked BuiltinFn 0..Count and each overload by hand and bound
// the generic sizes of a signature (N, R, C, K) its own way. The walk and the binding live here;
// each test still picks its own sizes, so what it covers is unchanged.
#pragma once

#include "ir/builtins.h"
#include "ir/types.h"

#include <cstddef>
#include <map>
#include <string>

namespace cgc::test {

// Calls f(fn, info, overload) for every overload of every builtin, in builtins.def order.
template <typename F> void forEachBuiltinOverload(F&& f) {
    for (size_t id = 0; id < static_cast<size_t>(ir::BuiltinFn::Count); ++id) {
        auto fn = static_cast<ir::BuiltinFn>(id);
        const ir::BuiltinInfo& info = ir::builtinInfo(fn);
        for (size_t overload = 0; overload < info.overloads.size(); ++overload)
            f(fn, info, overload);
    }
}

// The sizes a signature's generic letters stand for; a digit stands for itself.
struct GenericSizes {
    int n, r, c, k;
    int of(char dim) const {
        if (dim >= '1' && dim <= '4') return dim - '0';
        return dim == 'N' ? n : dim == 'R' ? r : dim == 'C' ? c : k;
    }
};

// The IR type a signature pattern means at the given sizes (float for a texel result).
inline const ir::Type* instantiatePattern(ir::TypeTable& T, const ir::TypePattern& p,
                                          const GenericSizes& sizes) {
    using Base = ir::TypePattern::Base;
    if (p.base == Base::Void) return T.voidType();
    if (p.base == Base::Sampler) return T.sampler(ir::samplerDimFromName(p.sampler));
    ir::ScalarKind k = p.base == Base::Int    ? ir::ScalarKind::Int
                       : p.base == Base::UInt ? ir::ScalarKind::UInt
                       : p.base == Base::Bool ? ir::ScalarKind::Bool
                                              : ir::ScalarKind::Float;
    if (p.dims == 0) return T.scalar(k);
    if (p.dims == 1) return T.vector(k, sizes.of(p.dim[0]));
    return T.matrix(k, sizes.of(p.dim[0]), sizes.of(p.dim[1]));
}

// A concrete Cg spelling for a pattern under a size binding; `texel` "i" / "u" spells the
// samplers as isampler* / usampler* and texel results (builtins.def `t`) as int / uint.
inline std::string spellPattern(const ir::TypePattern& p, const std::map<char, int>& sizes,
                                const std::string& texel = "") {
    auto size = [&](char c) { return c >= '1' && c <= '4' ? c - '0' : sizes.at(c); };
    std::string base;
    switch (p.base) {
    case ir::TypePattern::Base::Void:
        return "void";
    case ir::TypePattern::Base::Sampler:
        return texel + "sampler" + p.sampler;
    case ir::TypePattern::Base::Float:
        base = p.floatKind == 'h' ? "half" : "float";
        if (p.texel && !texel.empty()) base = texel == "i" ? "int" : "uint";
        break;
    case ir::TypePattern::Base::Int:
        base = "int";
        break;
    case ir::TypePattern::Base::UInt:
        base = "uint";
        break;
    case ir::TypePattern::Base::Bool:
        base = "bool";
        break;
    }
    if (p.dims == 0) return base;
    if (p.dims == 1) {
        int n = size(p.dim[0]);
        return n == 1 ? base : base + std::to_string(n);
    }
    return base + std::to_string(size(p.dim[0])) + "x" + std::to_string(size(p.dim[1]));
}

} // namespace cgc::test
