// Raise: the IR passes that shape a module for one GLSL version, in their order.
//
// Design: one function owns the pass order, so adding a pass means one place to read.
//   -. before GLSL 4.00 and on ES, InlineSamplerArrayCalls (ir/passes/
//      inline_sampler_array_calls.h; the pipeline ran it already before canGenerate, so this
//      run finds nothing left unless raise is called alone), then UnrollLoops
//      (ir/passes/unroll_loops.h): loops indexing an array of samplers with a compile-time
//      trip count are unrolled, so the index is a literal (canGenerate reports C3510 for one
//      that stays non-constant);
//   -. before GLSL 1.20 / ES 3.00, ReturnThroughOutParam (ir/passes/return_through_out_param.h):
//      a function returning a struct that holds an array, or (where MatricesAsRowArrays
//      runs) anything holding a non-square matrix, returns it through an `out` parameter;
//   -. from GLSL 1.30, ClipDistances (ir/passes/clip_distances.h): CLP0..CLP5 outputs, and
//      the clip vertex CLPV (gl_ClipVertex up to 1.20), become gl_ClipDistance[n];
//   -. with the fixed-function interface (GLSL 1.10/1.20), SplitInterfaceSlots
//      (ir/passes/split_interface_slots.h): a matrix or array varying/attribute becomes one
//      variable per row/element on consecutive semantics (float3x3 at TEXCOORD1 is
//      gl_TexCoord[1..3]);
//   0. before GLSL 1.20 / ES 3.00, MatricesAsRowArrays (ir/passes/matrices_as_row_arrays.h):
//      non-square matrices become arrays of their rows (float4x3 is vec3[4]); then, before
//      GLSL 4.30, FlattenArrays (ir/passes/flatten_arrays.h): arrays of arrays become
//      one-dimensional arrays (a[i][j] of T a[N][M] is element i * M + j);
//   1. WidenVaryings (ir/passes/widen_varyings.h): color/texcoord/fog varyings become
//      float4 (FOG a float where it maps to gl_FogFragCoord), so any vertex program
//      links with any fragment program using the same semantics;
//   2. RetypeInterfaceVars (ir/passes/retype_interface_vars.h) with the GLSL-side type of
//      each built-in or otherwise constrained interface variable (glsl_interface.h);
//   3. ShadowSamplers (ir/passes/shadow_samplers.h): samplers read by shadow-compare
//      lookups become sampler*Shadow;
//   4. on GLSL ES, Sampler1DAs2D (ir/passes/sampler1d_as_2d.h): sampler1D becomes a
//      sampler2D of height 1 read at its row centre, tex1D(s, x) is tex2D(s, (x, 0.5))
//      (ES 3.00: sampler1DARRAY a sampler2DArray likewise);
//      after ShadowSamplers, which classifies the Cg 1D forms (sampler1DShadow becomes
//      sampler2DShadow); reflection keeps the Cg type (RaisedModule::cgTypes).
//   5. BuiltinPolyfill (ir/passes/builtin_polyfill.h): the library functions GLSL has no
//      function of the Cg meaning for become cg_* helper functions (builtins.cpp polyfillsFor).
// Each pass that replaces globals reports old -> new; raise keeps one map from every
// replaced global to the global that holds its value at the end (RaisedModule::
// replacedGlobals), updated as each pass runs, rather than composing the maps afterwards.
#include "builtins.h"
#include "glsl_backend.h"
#include "glsl_interface.h"
#include "ir/passes/clip_distances.h"
#include "ir/passes/flatten_arrays.h"
#include "ir/passes/inline_sampler_array_calls.h"
#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/passes/return_through_out_param.h"
#include "ir/passes/retype_interface_vars.h"
#include "ir/passes/sampler1d_as_2d.h"
#include "ir/passes/shadow_samplers.h"
#include "ir/passes/split_interface_slots.h"
#include "ir/passes/unroll_loops.h"
#include "ir/passes/widen_varyings.h"

namespace cgc::glsl {

using namespace cgc::ir;

namespace {

// A pass replaced `replaced`: each old global now lives in its successor, and so does
// every global replaced earlier whose value was in one of the old ones.
void record(RaisedModule& raised, const passes::GlobalReplacements& replaced) {
    for (auto& [old, now] : raised.replacedGlobals)
        if (auto it = replaced.find(now); it != replaced.end()) now = it->second;
    for (const auto& [old, now] : replaced) raised.replacedGlobals[old] = now;
}

} // namespace

void inlineSamplerArrayHelpers(Module& m, const Target& t) {
    if (!t.dynamicSamplerIndexing()) passes::InlineSamplerArrayCalls(m);
}

RaisedModule raise(Module& m, const Target& t) {
    RaisedModule raised;
    inlineSamplerArrayHelpers(m, t);
    if (!t.dynamicSamplerIndexing()) passes::UnrollLoops(m, passes::samplerIndexUnrolling());
    if (!t.arrayReturn()) {
        // Structs holding an array (canGenerate refuses returning arrays themselves), and
        // anything holding a non-square matrix where MatricesAsRowArrays makes it an array.
        passes::ReturnThroughOutParamConfig rc;
        bool rowArrays = !t.nonSquareMatrices();
        rc.rewrite = [rowArrays](const Type* rt) {
            return (rt->isStruct() && passes::holdsArray(rt)) ||
                   (rowArrays && passes::holdsRowArrayMatrix(rt)) || passes::holdsBoolMatrix(rt);
        };
        passes::ReturnThroughOutParam(m, rc);
    }
    if (t.clipDistances()) {
        passes::GlobalReplacements clipped;
        passes::ClipDistancesConfig cc;
        cc.clipVertex = true;
        cc.replaced = &clipped;
        passes::ClipDistances(m, cc);
        record(raised, clipped);
    }
    if (t.fixedFunctionInterface()) {
        passes::GlobalReplacements split; // a split variable -> its first slot
        passes::SplitInterfaceConfig sc;
        sc.select = [&](const Instruction* g) { return splitsIntoFixedSlots(m, t, g); };
        sc.replaced = &split;
        passes::SplitInterfaceSlots(m, sc);
        record(raised, split);
    }
    {
        // Non-square float matrices before 1.20; bool matrices everywhere (GLSL has none).
        passes::GlobalReplacements rowArrays;
        passes::MatricesAsRowArraysConfig mc;
        mc.replaced = &rowArrays;
        mc.nonSquareFloat = !t.nonSquareMatrices();
        passes::MatricesAsRowArrays(m, mc);
        record(raised, rowArrays);
    }
    if (!t.arraysOfArrays()) {
        passes::GlobalReplacements flattened;
        passes::FlattenArraysConfig fc;
        fc.replaced = &flattened;
        passes::FlattenArrays(m, fc);
        record(raised, flattened);
    }
    // After the row arrays and flattening, which make arrays of their own.
    if (!t.arrayOutParameters())
        passes::InlineSamplerArrayCalls(m, {.everyArrayOutParameter = true});
    passes::GlobalReplacements widened;
    passes::WidenVaryingsConfig wc;
    wc.scalarFog = t.fixedFunctionInterface();
    wc.replaced = &widened;
    passes::WidenVaryings(m, wc);
    record(raised, widened);
    passes::GlobalReplacements retyped;
    passes::RetypeInterfaceConfig rc;
    rc.vars = interfaceRetypes(m, t);
    rc.replaced = &retyped;
    passes::RetypeInterfaceVars(m, rc);
    record(raised, retyped);
    passes::ShadowSamplers(m);
    if (t.es) {
        passes::Sampler1DAs2DConfig sc;
        sc.cgTypes = &raised.cgTypes;
        sc.arrays = t.modern(); // ES 3.00: sampler1DARRAY as sampler2DArray
        passes::Sampler1DAs2D(m, sc);
    }
    passes::BuiltinPolyfill(m, polyfillsFor(t));
    return raised;
}

} // namespace cgc::glsl
