// CgFX techniques, passes and states of a parsed file -> Reflection::techniques.
#pragma once

#include "cgc/compiler.h"
#include "frontend/ast.h"

namespace cgc {

std::vector<ReflectedTechnique> reflectTechniques(const ast::TranslationUnit& tu);

} // namespace cgc
