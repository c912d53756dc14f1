// Renders a Scene through OpenGL (`cgrender --path gl[:VERSION]`): cgc's GLSL compiled by the
// driver itself, on an EGL surfaceless context (Mesa's llvmpipe here; no window system).
//
// Design note: the Vulkan paths compile cgc's GLSL with glslang and run SPIR-V, so GLSL as
// an OpenGL driver reads it (1.10/1.20 built-ins, loose uniforms, ES 1.00) never ran. This
// path hands cgc's text to glShaderSource as a user's application would: an OpenGL 4.5
// compatibility context for desktop versions (110 ... 460: gl_Vertex & co come from client
// arrays), an OpenGL ES 3.2 context for ES (100, 300es). It draws the same picture as the
// Vulkan renderer (renderer.h's conventions): memory row 0 is the bottom row, which is GL's
// own; depth 0..w through glClipControl (or EXT_clip_control on ES); uniforms are uploaded by
// name from the program's active uniforms, filled by the same code (uniform_values.h) in Cg
// order, matrices with transpose = GL_FALSE (docs/matrices.md), so every uniform gets its
// setting, scene value or Cg default even where GLSL has no initialisers.
#pragma once

#include "renderer.h"

namespace cgrender {

// Throws std::runtime_error on any failure (no EGL/GL, compile or link error, unsupported
// texture kind). options.glslVersion is the GLSL version; options.glslEs selects ES.
RenderResult renderSceneGl(const Scene& scene, const RenderOptions& options);

} // namespace cgrender
