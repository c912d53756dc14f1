// Raise: the IR passes that shape a module for SPIR-V, in their order.
//
// Design: InlineSamplerArrayCalls inlines every call passing an array of samplers or a struct
// holding samplers (SPIR-V cannot pass them, C3604; the pipeline ran it before canGenerate,
// so this run finds nothing left unless raise is called alone); UnrollLoops as the GLSL
// backend does below 4.00 (a loop indexing an array of samplers with a compile-time trip
// count is unrolled, so the index is a constant and Vulkan's
// shaderSampledImageArrayDynamicIndexing is not needed; canGenerate warns, C3614, about an
// index that stays dynamic); ClipDistances (CLP0..CLP5 and the clip vertex CLPV become the
// ClipDistance built-in, CLPV against the glstate.clip[i].plane uniforms); WidenVaryings
// exactly as the GLSL backend does (COLOR/TEXCOORD/FOG varyings become float4), so the
// SPIR-V and GLSL interfaces match; ShadowSamplers (samplers read by shadow-compare lookups
// get Depth = 1 images); MatricesAsRowArrays for bool matrices only (no OpTypeMatrix of
// bool); BuiltinPolyfill for the library functions SPIR-V has no instruction of the Cg
// meaning for (ir/passes/builtin_polyfill.h).
#include "spirv_backend.h"

#include "ir/passes/builtin_polyfill.h"
#include "ir/passes/clip_distances.h"
#include "ir/passes/inline_sampler_array_calls.h"
#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/passes/shadow_samplers.h"
#include "ir/passes/unroll_loops.h"
#include "ir/passes/widen_varyings.h"

namespace cgc::spirv {

using namespace cgc::ir;

void inlineSamplerArrayHelpers(Module& m) {
    passes::InlineSamplerArrayCalls(m, {.everySamplerAggregate = true});
}

void raise(Module& m) {
    inlineSamplerArrayHelpers(m);
    passes::UnrollLoops(m, passes::samplerIndexUnrolling());
    passes::ClipDistancesConfig cc;
    cc.clipVertex = true; // SPIR-V has no clip vertex
    passes::ClipDistances(m, cc);
    passes::WidenVaryingsConfig wc;
    wc.scalarFog = false;
    passes::WidenVaryings(m, wc); // reflection reads the raised module: no replacement map
    passes::ShadowSamplers(m);
    passes::MatricesAsRowArraysConfig boolRows; // bool matrices only: no OpTypeMatrix of bool
    boolRows.nonSquareFloat = false;
    passes::MatricesAsRowArrays(m, boolRows);
    passes::BuiltinPolyfillConfig pc; // what SPIR-V has no instruction of Cg's meaning for
    pc.lit = pc.smoothstep = pc.log10 = pc.ldexp = pc.isfinite = pc.sincos = true;
    pc.floatToIntBits = pc.inverse = pc.packUnpack = true;
    passes::BuiltinPolyfill(m, pc);
}

} // namespace cgc::spirv
