// Effect state for reflection: the parser keeps techniques as written; this copies them out
// of the AST into the public types, spelling `compile` arguments back as source text.
#include "api/effect_reflection.h"

namespace cgc {
namespace {

// The arguments a `compile` passes are uniforms in practice: names, their members and
// elements, literals. Anything else is reported as "...", not re-printed approximately.
std::string spell(const ast::Expr* e) {
    switch (e->kind) {
    case ast::ExprKind::Name:
        return static_cast<const ast::NameExpr*>(e)->name;
    case ast::ExprKind::IntLiteral:
        return static_cast<const ast::IntLiteralExpr*>(e)->spelling;
    case ast::ExprKind::FloatLiteral:
        return static_cast<const ast::FloatLiteralExpr*>(e)->spelling;
    case ast::ExprKind::BoolLiteral:
        return static_cast<const ast::BoolLiteralExpr*>(e)->value ? "true" : "false";
    case ast::ExprKind::Member: {
        const auto* m = static_cast<const ast::MemberExpr*>(e);
        std::string base = spell(m->base);
        return base == "..." ? base : base + "." + m->member;
    }
    case ast::ExprKind::Index: {
        const auto* ix = static_cast<const ast::IndexExpr*>(e);
        std::string base = spell(ix->base), index = spell(ix->index);
        return base == "..." || index == "..." ? "..." : base + "[" + index + "]";
    }
    default:
        return "...";
    }
}

ReflectedState reflectState(const ast::StateAssignment& s) {
    ReflectedState rs;
    rs.state = s.state;
    rs.index = s.index;
    rs.value = s.value;
    rs.compileProfile = s.compileProfile;
    rs.compileEntry = s.compileEntry;
    for (const ast::Expr* arg : s.compileArgs) rs.compileArgs.push_back(spell(arg));
    rs.line = s.loc.line;
    return rs;
}

std::vector<ReflectedAnnotation> reflectAnnotations(const std::vector<ast::Annotation>& in) {
    std::vector<ReflectedAnnotation> out;
    for (const ast::Annotation& a : in)
        out.push_back({a.type, a.name, a.value, a.numbers, a.loc.line});
    return out;
}

} // namespace

std::vector<ReflectedTechnique> reflectTechniques(const ast::TranslationUnit& tu) {
    std::vector<ReflectedTechnique> techniques;
    for (const ast::Technique& t : tu.techniques) {
        ReflectedTechnique rt{t.name, t.loc.line, {}, reflectAnnotations(t.annotations)};
        for (const ast::Pass& p : t.passes) {
            ReflectedPass rp{p.name, p.loc.line, {}, reflectAnnotations(p.annotations)};
            for (const ast::StateAssignment& s : p.states) rp.states.push_back(reflectState(s));
            rt.passes.push_back(std::move(rp));
        }
        techniques.push_back(std::move(rt));
    }
    return techniques;
}

void attachSamplerStates(const ast::TranslationUnit& tu, Reflection& reflection) {
    for (const ast::SamplerStateBlock& block : tu.samplerStates)
        for (ReflectedVariable& sampler : reflection.samplers)
            if (sampler.cgName == block.sampler) {
                sampler.samplerState.clear();
                for (const ast::StateAssignment& s : block.states)
                    sampler.samplerState.push_back(reflectState(s));
            }
}

void attachAnnotations(const ast::TranslationUnit& tu, const std::string& entry,
                       Reflection& reflection) {
    // File-scope declarations first, then the entry's parameters (uniform parameters are
    // reflected under their own names).
    std::vector<const ast::VarDecl*> decls;
    for (const ast::TopLevel& t : tu.decls) {
        if (t.kind == ast::TopLevel::Kind::Variables)
            for (const ast::VarDecl* v : t.vars) decls.push_back(v);
        if (t.kind == ast::TopLevel::Kind::Function && t.function && t.function->body &&
            t.function->name == entry)
            for (const ast::VarDecl* v : t.function->params) decls.push_back(v);
    }
    for (std::vector<ReflectedVariable>* list : {&reflection.uniforms, &reflection.samplers})
        for (ReflectedVariable& var : *list)
            for (const ast::VarDecl* d : decls)
                if (!d->annotations.empty() && d->name == var.cgName) {
                    var.annotations = reflectAnnotations(d->annotations);
                    break;
                }
}

} // namespace cgc
