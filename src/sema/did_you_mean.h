// "Did you mean" hints for misspelled names: the pieces that need no checker.
//
// Design note: a hint is only worth printing when it is very likely right, so the bar is
// strict: the closest candidate by edit distance (insertions, deletions, substitutions and
// swaps of neighbours each cost 1; a change of case alone costs 1 too, `tex2d` → `tex2D`),
// within a third of the name's length (at least 1), and never a candidate as far from the
// name as the name is long, and only when one candidate is closer than all others. GLSL spellings
// of library functions come first: `texture2D` is one edit from nothing, but everyone porting a
// shader writes it, so it gets its own table (only the names cgc does not already accept with a
// warning, frontend/glsl_spellings.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cgc {

// Optimal string alignment distance between a and b, or limit + 1 once it exceeds limit.
size_t editDistance(std::string_view a, std::string_view b, size_t limit);

// The candidate closest to `name` under the rule above. Empty when none is close enough, when
// two different candidates are equally close (no guessing between them), or when the only
// close one is `name` itself.
// `budget`, when given, bounds the work (a comparison of a and b costs |a| * |b| and is
// subtracted); once spent, the search stops and finds nothing, so that a hostile file with
// thousands of long names and as many misspellings cannot make hints slow.
std::string closestName(std::string_view name, const std::vector<std::string>& candidates,
                        size_t* budget = nullptr);

// For a GLSL function that Cg spells differently (`texture2D`, `inversesqrt`, `dFdx`,
// `lessThan`): the note's text, `"texture2D" is GLSL; Cg spells it "tex2D"`. Empty for any
// other name.
std::string glslFunctionNote(std::string_view name);

// For a GLSL sampler type Cg spells differently (`sampler2DShadow`, `sampler2DRect`,
// `sampler2DArray`): the note's text. Empty for any other name (`vec4` & co are accepted with
// warning C7504; `samplerCube` is one edit of case away and found by closestName).
std::string glslTypeNote(std::string_view name);

// The note for a suggestion: `did you mean "frac"?`.
std::string didYouMeanNote(std::string_view suggestion);

// Cg's built-in type words (float, float3, half4x4, int2, bool, sampler2D, ...), for hints
// on a misspelled type.
const std::vector<std::string>& builtinTypeWords();

} // namespace cgc
