// The stage interface of a GLSL geometry shader (glslg; docs/geometry.md).
//
// Design (why, not what):
// - Inputs keep the vertex shader's names (`cg_v_TEXCOORD0`, as arrays `[N]`, with the same
//   layout(location) at 4.10+), so a vertex shader of glslv links with them by name at every
//   version. Outputs cannot take the same names in the same shader: they are `cg_g_<SEM>`,
//   with layout(location) at 4.10+ where the fragment shader matches them by location; below
//   4.10 GLSL matches only by name, so a fragment shader of glslf cannot read them there
//   (docs/geometry.md: link vertex + geometry + fragment at version=410 or later).
// - POSITION and PSIZE inputs are gl_in[i].gl_Position / gl_in[i].gl_PointSize: the global is
//   named gl_in and EmitContext::perVertexMember holds the member the printer puts after the
//   vertex index (lowering reads these inputs one vertex at a time).
#pragma once

#include "glsl_emit.h"

#include <string>

namespace cgc::glsl {

// Names the geometry stage variable g (ctx.globalName is set by the caller from `name`) and
// gives its declaration line (empty for a built-in). Always true (g is handled).
bool planGeometryVar(EmitContext& ctx, const ir::Instruction* g, std::string& name,
                     std::string& decl, int& location);

// `layout(triangles) in;` and `layout(triangle_strip, max_vertices = 3) out;`.
std::string geometryLayoutLines(const ir::Module& m);

} // namespace cgc::glsl
