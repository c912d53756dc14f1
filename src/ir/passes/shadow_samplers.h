// ShadowSamplers: samplers read by shadow-compare lookups become depth-compare samplers.
//
// Design: Cg has no shadow sampler type. A lookup compares when its coordinate carries a
// compare value (tex2D(s, float3), texCUBE(s, float4), tex1D(s, float2), tex1Dproj(s, float3),
// texRECT(s, float3), their explicit-derivative forms, tex1D/2Dcmpbias/cmplod; the
// reference pages say "an extra coordinate ... is used to perform a shadow comparison"), and
// the texture unit decides the rest. GLSL (sampler2DShadow) and Vulkan (an image with
// Depth = 1 read through a sampler with compareEnable) fix that choice per sampler, so:
//   - analyzeShadowSamplers groups every value that carries one sampler (the uniform, its
//     loads, locals it is stored to, function parameters it is passed to) and classifies
//     each group by its lookups: Compare, Plain, or both (a conflict the backends report);
//   - tex2Dproj(s, float4) and texRECTproj(s, float4) (z = compare value, w = q) are
//     ambiguous: Cg's manual has them compare only on a unit configured for depth
//     compare. They compare when the group is a shadow group (because another lookup of
//     the same sampler compares) and are plain projective lookups otherwise;
//   - size queries fit both; everything else (fetches, plain lookups) is Plain;
//   - ShadowSamplers retypes every value of a Compare group to the depth-compare variant
//     of its sampler type (TypeTable::sampler(dim, true)), so the backends print / emit
//     shadow samplers and Dref lookups from types alone.
// A group that reaches a sampler inside a struct or an array cannot be retyped: a compare
// lookup of it is reported (the group's `aggregate`).
#pragma once

#include "ir/ir.h"

#include <vector>

namespace cgc::ir::passes {

enum class SamplerUse : uint8_t { None, Plain, Compare, Either, Size };

// How a library call uses its sampler argument (None: the builtin takes no sampler).
SamplerUse builtinSamplerUse(BuiltinFn fn, int overload);

struct SamplerGroupReport {
    const Instruction* compare = nullptr;    // first compare lookup, or null
    const Instruction* plain = nullptr;      // first plain lookup, or null
    bool aggregate = false;                  // the group reaches a sampler in a struct/array
    std::string name;                        // the sampler's name (uniform or parameter)
    std::vector<const Instruction*> lookups; // every library call reading the group
};

// Groups with a compare lookup (with or without a conflicting plain one), in program order.
std::vector<SamplerGroupReport> analyzeShadowSamplers(const Module& m);

// Retypes the values of every group with compare lookups and no conflict. Returns true if
// the module changed.
bool ShadowSamplers(Module& m);

} // namespace cgc::ir::passes
