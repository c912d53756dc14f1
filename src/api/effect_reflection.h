// CgFX techniques, passes and states, and sampler_state blocks, of a parsed file -> Reflection.
#pragma once

#include "cgc/compiler.h"
#include "frontend/ast.h"

namespace cgc {

std::vector<ReflectedTechnique> reflectTechniques(const ast::TranslationUnit& tu);
// Copies each reflected sampler's `sampler_state` block (matched by Cg name) into it.
void attachSamplerStates(const ast::TranslationUnit& tu, Reflection& reflection);

} // namespace cgc
