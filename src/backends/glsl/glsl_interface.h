// The stage interface in GLSL: which name and declaration each Input/Output Var gets.
//
// Design (docs/semantics.md has the full table): a varying is identified by its
// canonical semantic only, so the two stages agree without seeing each other:
//   - desktop <= 1.20 without userTexCoord: cgc's built-ins (glslv.txt / glslf.txt):
//     gl_Vertex, gl_Normal, gl_Color, gl_MultiTexCoordN, gl_TexCoord[N], gl_FrontColor,
//     gl_FogFragCoord, gl_FragColor / gl_FragData[N] ...; other semantics as below;
//   - otherwise vertex inputs `cg_in_<SEM>` (layout(location) at 3.30+ / ES 3.00 from
//     semantics.h), varyings `cg_v_<SEM>` (the same in both stages; layout(location)
//     at 4.10+), fragment outputs `cg_out_COLOR<n>` (layout(location = n) at 3.30+ /
//     ES 3.00); before 1.30 / ES 3.00 `attribute` / `varying` and gl_FragColor /
//     gl_FragData[n] for the outputs;
//   - POSITION, PSIZE, WPOS, FACE, DEPTH: gl_Position, gl_PointSize, gl_FragCoord,
//     gl_FrontFacing, gl_FragDepth (gl_FragDepthEXT with GL_EXT_frag_depth on ES 1.00).
// Fragment color outputs at 1.30-1.50, which cannot have layout(location): a lone COLOR0
// is `out vec4 cg_out_COLOR0;` (the only output gets draw buffer 0); several outputs use
// gl_FragData[n] at 1.30/1.40 and GL_ARB_explicit_attrib_location at 1.50.
//
// interfaceRetypes() gives the GLSL-side type of each variable where it differs from the
// Cg one (gl_Normal is a vec3, gl_FragColor a vec4, gl_FrontFacing a bool, bool varyings
// travel as float, ...); raise() applies them with RetypeInterfaceVars before printing.
#pragma once

#include "glsl_emit.h"
#include "ir/passes/retype_interface_vars.h"

#include <string>
#include <vector>

namespace cgc::glsl {

std::vector<ir::passes::InterfaceRetype> interfaceRetypes(ir::Module& m, const Target& t);

// Names every Input/Output global (ctx.globalName) and returns the declaration lines
// of those that need one, inputs before outputs, each in location order.
std::vector<std::string> planInterface(EmitContext& ctx);

// "COLOR" -> "COLOR0", "TEXCOORD" -> "TEXCOORD0"; others unchanged.
std::string normalizedSemantic(const std::string& semantic);

// True if stage variable g is a matrix or array that the fixed-function interface (GLSL
// 1.10/1.20 without userTexCoord) passes as one built-in per slot: every consecutive
// semantic it occupies (TEXCOORD1..3 for a float3x3 at TEXCOORD1) names a built-in
// (gl_TexCoord[n], gl_MultiTexCoordn, gl_FragData[n] for COLORn outputs, ...). The GLSL backend
// splits those (ir/passes/split_interface_slots.h) before any other pass.
bool splitsIntoFixedSlots(const ir::Module& m, const Target& t, const ir::Instruction* g);

// canGenerate: varyings with an interpolation modifier (`TEXCOORD0.FLAT`) the version cannot
// express (C3511): all three need 1.30 / ES 3.00, and ES has no noperspective.
void checkInterpolationModifiers(const ir::Module& m, const Target& t, DiagnosticEngine& diags);

// GLSL 1.30+ / ES 3.00 qualifiers of a user varying ("flat ", "centroid " ...): Cg's semantic
// modifier; integer varyings are always flat. Vertex, geometry and fragment programs alike.
const char* interpolationQualifier(ir::Interpolation mode, bool integer);

} // namespace cgc::glsl
