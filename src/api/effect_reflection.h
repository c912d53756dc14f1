// CgFX techniques, passes and states, and sampler_state blocks, of a parsed file -> Reflection.
#pragma once

#include "cgc/compiler.h"
#include "frontend/ast.h"

namespace cgc {

std::vector<ReflectedTechnique> reflectTechniques(const ast::TranslationUnit& tu);
// Copies each reflected sampler's `sampler_state` block (matched by Cg name) into it.
void attachSamplerStates(const ast::TranslationUnit& tu, Reflection& reflection);
// Copies the annotations of each reflected uniform and sampler (file-scope declarations and
// parameters of the entry function, matched by Cg name) into it.
void attachAnnotations(const ast::TranslationUnit& tu, const std::string& entry,
                       Reflection& reflection);

} // namespace cgc
