// WidenVaryings: every color / texture-coordinate / fog varying becomes a float4.
//
// Design: Cg lets a vertex program write `float3 worldPos : TEXCOORD0` and a fragment
// program read `float4 position : TEXCOORD0` (the book's Bank BRDF pair): the varying
// registers are four-wide, unwritten components read as (0, 0, 0, 1). GLSL links
// varyings by name and exact type, so separately compiled stages only link if both sides
// agree on one type per semantic. This pass makes that type float4 for every varying
// semantic (COLORn, TEXCOORDn, FOG, and the back colors BCOLn), on the vertex program's
// outputs and the fragment program's inputs that are not built-ins:
//   - vertex side: the value is written padded with the components of (0, 0, 0, 1)
//     (float3 v -> float4(v, 1), float2 -> float4(v, 0, 1), float -> float4(v, 0, 0, 1));
//   - fragment side: the first N components of the float4 are read.
// The precision (float/half/fixed) of the variable is kept. Integer and bool varyings
// and matrices/arrays/structs are left alone.
//
// `scalarFog` is for targets whose FOG varying is a single float (GLSL <= 1.20's
// gl_FogFragCoord): FOG is then made a float instead (the first component is written;
// a wider read pads with (0, 0, 1)).
//
// The rewrite itself is RetypeInterfaceVars (retype_interface_vars.h). Returns true if the
// module changed.
#pragma once

#include "rebuild.h"

#include <string_view>

namespace cgc::ir::passes {

struct WidenVaryingsConfig {
    bool scalarFog = false;
    GlobalReplacements* replaced = nullptr; // optional: old var -> new var
};

bool WidenVaryings(Module& m, const WidenVaryingsConfig& config = {});

// COLORn, TEXCOORDn, FOG, BCOLn (canonical spellings; also COLOR / TEXCOORD unnumbered).
bool isWidenedVaryingSemantic(std::string_view semantic);

} // namespace cgc::ir::passes
