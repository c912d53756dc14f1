// Sema's compatibility rules (docs/compatibility.md): GLSL function spellings, interpolation
// modifiers, and the questionable constructs -strict flags.
//
// Design note: these rules are kept apart from the core checker because each one is an
// exception to the written spec, accepted because NVIDIA's cgc accepted it (or, for
// -strict, a warning about valid code). A rule that would change the meaning of a
// program that declares the name itself never fires: the GLSL spellings apply only
// where lookup finds no user declaration (a helper called `mix` wins).
#include "frontend/glsl_spellings.h"
#include "ir/semantics.h"
#include "sema_impl.h"

namespace cgc {

using namespace ast;

const ir::BuiltinInfo* Checker::glslSpelledBuiltin(CallExpr* e) {
    if (e->object) return nullptr;
    const GlslFunctionSpelling* spelling = findGlslFunctionSpelling(e->callee);
    if (!spelling) return nullptr;
    diags_.warning(spelling->code, e->calleeLoc.valid() ? e->calleeLoc : e->loc, spelling->hint);
    return ir::findBuiltin(spelling->builtin);
}

void Checker::checkInterpolationModifier(const std::string& semantic, const std::string& c,
                                         bool output, SourceLoc loc) {
    std::string mode = interpolationModifier(semantic);
    if (mode.empty()) return;
    bool vertex = profile_.stage == TargetStage::Vertex;
    // Only values passed from the vertex to the fragment program are interpolated.
    bool varying = (vertex == output || geometry()) && varyingSemantic(c).has_value();
    if (varying) return;
    diags_.warning("C1202", loc,
                   "interpolation modifier ." + mode + " on \"" + c + "\" is ignored: only " +
                       (vertex ? "vertex outputs" : "fragment inputs") +
                       " passed between the stages (COLORn, TEXCOORDn, FOG) are interpolated");
}

void Checker::warnAssignmentAsCondition(const Expr* cond) {
    if (!options_.questionableWarnings || !cond || cond->kind != ExprKind::Assign) return;
    diags_.warning("C7531", cond->loc,
                   "assignment used as a condition; write \"==\" to compare, or put the "
                   "assignment in parentheses and compare its value");
}

void Checker::warnFloatToIntTruncation(const Expr* e, const ir::Type* from, const ir::Type* to) {
    if (!options_.questionableWarnings || isUntypedConstant(e)) return;
    if (!from->isFloatLike() || !to->isIntegral()) return;
    diags_.warning("C7530", e->loc,
                   "implicit conversion from \"" + typeName(from) + "\" to \"" + typeName(to) +
                       "\" truncates toward zero; write (" + typeName(to) +
                       ") to say so, or round() / floor() first");
}

} // namespace cgc
