// The geometry profiles' options (glslg, spirvg): primitives, the vertex limit, the versions.
//
// Why a file of its own: gp4gp's options (POINT ... TRIANGLE_OUT, Vertices=N) exist for no
// other stage, and the version rule for glslg (1.50 or later) is a consequence of the GLSL
// validator we test with, documented in docs/geometry.md.
#pragma once

#include "profile.h"

namespace cgc {

// One -po option of a geometry profile: 1 if it was one (taken), 0 if it is not a geometry
// option (the caller goes on), -1 if it was one with a bad value (reported).
int parseGeometryOption(Profile& p, const std::string& key, const std::string& value,
                        DiagnosticEngine& diags);

// glslg: GLSL 1.50 or later, desktop only (C3520). False if reported.
bool checkGeometryVersion(const Profile& p, DiagnosticEngine& diags);

} // namespace cgc
