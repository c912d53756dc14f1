// In-process GLSL validation of geometry shaders (glslg), built on glslang's C++ API like
// glslang_check.h: one geometry shader, or a vertex + geometry + fragment program linked.
#pragma once

#include "glslang_check.h"

#include <string>

namespace cgc::test {

// Compiles one geometry shader (its own #version line decides version and profile) and links
// it as a single-stage program, as compileGlsl() does for the other stages.
GlslCheckResult compileGeometryGlsl(const std::string& source);

// Compiles the three stages and links them with glslang::TProgram::link(), plus an interface
// check glslang does not do: every geometry input (an array per vertex) has a vertex output of
// the same name or the same layout(location) whose type is the input's element type, and
// every statically used fragment input a geometry output so matched, of the same type.
// Built-ins (gl_*) are not checked.
GlslCheckResult linkGlslWithGeometry(const std::string& vertexSource,
                                     const std::string& geometrySource,
                                     const std::string& fragmentSource);

} // namespace cgc::test
