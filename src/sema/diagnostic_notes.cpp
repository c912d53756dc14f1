// Notes after sema's errors: "did you mean", the overloads a call could have meant, and the
// functions a missing entry could have been.
//
// Design note: a note is printed right after its error (DiagnosticEngine keeps the pair
// together: a note of a dropped diagnostic is dropped too) and at the error's own location,
// so cgc's format does not repeat the source line. The candidates come from what the checker
// sees at the point of the error (the scopes open there, the library table, the struct's
// members), never from a second walk of the program, so a hint can only name something the
// program could really have used there. Lists are capped so that a call of `tex2D` with the
// wrong arguments does not print the whole texture library.
#include "did_you_mean.h"
#include "sema_impl.h"

#include <algorithm>
#include <set>

namespace cgc {

using namespace ast;

namespace {

constexpr size_t kMaxCandidateNotes = 10;

// builtins.def's patterns in Cg's words: fN -> floatN, iRxC -> intRxC, s2D -> sampler2D.
std::string patternName(const ir::TypePattern& p) {
    using B = ir::TypePattern::Base;
    std::string s;
    if (p.isOut) s += "out ";
    switch (p.base) {
    case B::Float:
        s += p.floatKind == 'h' ? "half" : "float";
        break;
    case B::Int:
        s += "int";
        break;
    case B::UInt:
        s += "uint";
        break;
    case B::Bool:
        s += "bool";
        break;
    case B::Void:
        return s + "void";
    case B::Sampler:
        return s + "sampler" + p.sampler;
    }
    if (p.dims == 1) s += p.dim[0];
    if (p.dims == 2) s += std::string{p.dim[0], 'x', p.dim[1]};
    return s;
}

// Only names whose length is within closestName's reach are gathered at all (a file may
// declare thousands of names; copying them all for each misspelling would be the cost).
bool mayBeClose(std::string_view name, std::string_view c) {
    size_t limit = std::max<size_t>(1, name.size() / 3);
    return (c.size() > name.size() ? c.size() - name.size() : name.size() - c.size()) <= limit;
}

// The names of the symbols `wanted` accepts that may be close to `name`: innermost scope
// first, each scope's names sorted (the scopes are hash maps; the hint must not depend on
// their order).
template <typename Scopes, typename Wanted>
std::vector<std::string> closeNamesInScope(const Scopes& scopes, const std::string& name,
                                           Wanted wanted) {
    std::vector<std::string> names;
    for (auto it = scopes.rbegin(); it != scopes.rend(); ++it) {
        std::vector<std::string> scope;
        for (const auto& [n, symbol] : *it)
            if (wanted(symbol) && mayBeClose(name, n)) scope.push_back(n);
        std::sort(scope.begin(), scope.end());
        names.insert(names.end(), scope.begin(), scope.end());
    }
    return names;
}

} // namespace

void Checker::noteSimilarVariable(const std::string& name, SourceLoc loc) {
    if (hintBudget_ == 0) return;
    std::vector<std::string> names =
        closeNamesInScope(scopes_, name, [](const auto& s) { return s.var != nullptr; });
    std::string best = closestName(name, names, &hintBudget_);
    if (!best.empty()) diags_.note(loc, didYouMeanNote(best));
}

void Checker::noteSimilarFunction(const std::string& name, SourceLoc loc) {
    if (std::string glsl = glslFunctionNote(name); !glsl.empty()) {
        diags_.note(loc, glsl);
        return;
    }
    if (hintBudget_ == 0) return;
    std::vector<std::string> names =
        closeNamesInScope(scopes_, name, [](const auto& s) { return !s.functions.empty(); });
    for (size_t i = 0; i < static_cast<size_t>(ir::BuiltinFn::Count); ++i) {
        const ir::BuiltinInfo& info = ir::builtinInfo(static_cast<ir::BuiltinFn>(i));
        if (std::string_view(info.name) != "debug") names.emplace_back(info.name);
    }
    std::string best = closestName(name, names, &hintBudget_);
    if (!best.empty()) diags_.note(loc, didYouMeanNote(best));
}

void Checker::noteSimilarType(const std::string& name, SourceLoc loc) {
    if (std::string glsl = glslTypeNote(name); !glsl.empty()) {
        diags_.note(loc, glsl);
        return;
    }
    if (hintBudget_ == 0) return;
    std::vector<std::string> names =
        closeNamesInScope(scopes_, name, [](const auto& s) { return s.type != nullptr; });
    const std::vector<std::string>& words = builtinTypeWords();
    names.insert(names.end(), words.begin(), words.end());
    std::string best = closestName(name, names, &hintBudget_);
    if (!best.empty()) diags_.note(loc, didYouMeanNote(best));
}

void Checker::noteSimilarMember(const ir::Type* structType, const std::string& name,
                                SourceLoc loc) {
    std::vector<std::string> names;
    for (const ir::StructMember& m : structType->members()) names.push_back(m.name);
    std::string best = closestName(name, names, &hintBudget_);
    if (!best.empty()) diags_.note(loc, didYouMeanNote(best));
}

void Checker::noteSimilarMethod(const StructDecl* s, const std::string& name, SourceLoc loc) {
    std::vector<std::string> names;
    for (const FunctionDecl* m : s->methods) names.push_back(m->name);
    std::string best = closestName(name, names, &hintBudget_);
    if (!best.empty()) diags_.note(loc, didYouMeanNote(best));
}

std::string Checker::functionSignature(const FunctionDecl* f) const {
    std::string s = f->resolvedReturn ? typeName(f->resolvedReturn) : f->returnType.name;
    s += ' ';
    if (f->ownerStruct) s += f->ownerStruct->name + "::";
    s += f->name + "(";
    for (size_t i = 0; i < f->params.size(); ++i) {
        const VarDecl* p = f->params[i];
        if (i) s += ", ";
        if (p->quals.isUniform) s += "uniform ";
        if (p->quals.direction == ParamDirection::Out) s += "out ";
        if (p->quals.direction == ParamDirection::InOut) s += "inout ";
        s += p->type ? typeName(p->type) : p->typeSpec.name;
        if (!p->name.empty()) s += " " + p->name;
        if (p->init) s += " = ...";
    }
    return s + ")";
}

void Checker::noteUserCandidates(const std::vector<FunctionDecl*>& candidates) {
    size_t shown = 0;
    for (const FunctionDecl* f : candidates) {
        if (shown == kMaxCandidateNotes) {
            diags_.note({}, "... and " + std::to_string(candidates.size() - shown) +
                                " more candidates");
            return;
        }
        diags_.note(f->loc, "candidate: " + functionSignature(f));
        ++shown;
    }
}

void Checker::noteLibraryCandidates(const ir::BuiltinInfo& info, SourceLoc loc) {
    // One line per distinct spelling (the f/F/h float variants of a pattern print alike).
    std::vector<std::string> lines;
    for (const ir::BuiltinSignature& sig : info.overloads) {
        std::string s = patternName(sig.result) + " " + info.name + "(";
        for (size_t i = 0; i < sig.params.size(); ++i)
            s += (i ? ", " : "") + patternName(sig.params[i]);
        s += ")";
        if (std::find(lines.begin(), lines.end(), s) == lines.end()) lines.push_back(s);
    }
    for (size_t i = 0; i < lines.size(); ++i) {
        if (i == kMaxCandidateNotes) {
            diags_.note(loc, "... and " + std::to_string(lines.size() - i) + " more candidates");
            return;
        }
        diags_.note(loc, "candidate: " + lines[i]);
    }
}

void Checker::noteDefinedFunctions() {
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (const FunctionDecl* f : functions_)
        if (f->body && !f->ownerStruct && seen.insert(f->name).second) names.push_back(f->name);
    if (names.empty()) {
        diags_.note({}, "the file defines no functions");
        return;
    }
    std::string best = closestName(options_.entry, names, &hintBudget_);
    std::string list;
    for (size_t i = 0; i < names.size() && i < kMaxCandidateNotes; ++i)
        list += (i ? ", " : "") + names[i];
    if (names.size() > kMaxCandidateNotes)
        list += " and " + std::to_string(names.size() - kMaxCandidateNotes) + " more";
    diags_.note({}, "functions defined: " + list + " (choose one with -entry)");
    if (!best.empty()) diags_.note({}, didYouMeanNote(best));
}

} // namespace cgc
