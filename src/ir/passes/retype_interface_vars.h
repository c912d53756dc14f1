// RetypeInterfaceVars: give stage input/output variables another scalar/vector type.
//
// Design: a target often fixes the type of an interface variable regardless of the Cg
// declaration: GLSL's gl_Normal is a vec3, gl_FragColor a vec4, gl_FrontFacing a bool,
// and WidenVaryings makes every color/texcoord varying a float4. This pass replaces each
// requested Input/Output Var by a new global of the requested type (same name, space
// and InterfaceInfo) and converts at the accesses, so the rest of the program still sees
// the Cg type:
//   - reading (new -> Cg type): extra components are dropped (a swizzle), the scalar
//     kind is converted, and missing components are filled from (0, 0, 0, 1) (a
//     Construct), as OpenGL fills missing attribute components. A bool FrontFacing builtin read as
//     a float gives +1 (front) / -1 (back), Cg's FACE.
//   - writing (Cg -> new type): the same rules the other way, so a float3 written to a
//     float4 varying becomes float4(v, 1).
// Loads and Stores of the whole variable are rewritten in place. Any other use (an
// Access into it, a StoreSwizzle, passing it to an out parameter) makes the pass keep the
// Cg-typed storage as a Private "shadow" global that the rest of the code uses
// unchanged; the entry point copies inputs into their shadows at its start and shadows
// out to the outputs before each return and at its end.
//
// Only scalar and vector types are converted (between any of them); other requests are
// ignored. Returns true if the module changed.
#pragma once

#include "rebuild.h"

#include <vector>

namespace cgc::ir::passes {

struct InterfaceRetype {
    Instruction* var = nullptr; // an Input or Output global
    const Type* type = nullptr; // its new pointee type (scalar or vector)
};

struct RetypeInterfaceConfig {
    std::vector<InterfaceRetype> vars;
    GlobalReplacements* replaced = nullptr; // optional: old var -> new var
};

bool RetypeInterfaceVars(Module& m, const RetypeInterfaceConfig& config);

// The conversion used at the accesses (exposed for other passes): converts scalar or
// vector `v` to scalar or vector type `to`. `frontFacing`: bool <-> float uses Cg's FACE
// encoding (+1 / -1) instead of 1 / 0.
Value* convertInterfaceValue(Builder& b, Value* v, const Type* to, bool frontFacing = false);

} // namespace cgc::ir::passes
