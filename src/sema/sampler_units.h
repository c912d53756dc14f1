// Texture units of sampler uniforms: `uniform sampler2D t : TEXUNIT3` and `register(s3)`.
//
// Why here: the unit is a fact of the Cg source (a semantic or a register binding), so it is
// read once, after lowering has made every sampler uniform an IR global, and written to
// ir::UniformInfo::samplerUnit. The backends and reflection then read only that field: GLSL
// 4.20+ prints layout(binding = N), SPIR-V decorates Binding N + 1 (docs/spirv.md), and the
// reflection reports the unit; none of them parses semantics again. Conflicts are Cg errors
// (two samplers on one unit, a semantic and a register that disagree, a unit past the range
// OpenGL guarantees), reported here with the declarations' locations (C1044-C1046).
#pragma once

#include "cgc/diagnostics.h"
#include "ir/ir.h"

#include <string>

namespace cgc {

// Units OpenGL 4.x guarantees (GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS is at least 80), which is
// also what glslang accepts in layout(binding = N) by default.
inline constexpr int kSamplerUnitCount = 80;

// The unit named by a semantic `TEXUNITn` (any case) or a register `sN` (`s3`, `S3`); -1 for
int samplerUnitFromSpelling(const std::string& semanticOrRegister);

// Sets samplerUnit on every sampler uniform global of `m` (and arrays of samplers: element i
// is unit N + i) that names one, and reports conflicts.
void assignSamplerUnits(ir::Module& m, DiagnosticEngine& diags);

} // namespace cgc
