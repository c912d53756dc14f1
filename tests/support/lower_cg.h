// Cg source lowered to an IR module, for the IR pass tests (tests/unit/passes/): a pass test
// starts from the Cg a user writes rather than from hand-built IR, runs one pass and compares
// the printed module before and after.
//
//   LoweredCg l = lowerCg(src, "glslf", "main_f");
//   ASSERT_TRUE(l.ok()) << l.diagnostics;
//   std::string before = l.text(); passes::EliminateDeadCode(*l.module); ...
#pragma once

#include "frontend/parser.h"
#include "frontend/preprocessor.h"
#include "ir/ir.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "sema/lower.h"
#include "sema/sema.h"

#include <memory>
#include <string>

namespace cgc::test {

struct LoweredCg {
    SourceManager sources;
    DiagnosticEngine diags;
    std::unique_ptr<ast::TranslationUnit> tu;
    std::unique_ptr<ir::Module> module;
    std::string diagnostics; // formatted, when something failed
    bool ok() const { return module != nullptr && diagnostics.empty(); }
    std::string text() const { return ir::printModule(*module); }
    // The verifier's messages, one per line ("" for a valid module).
    std::string verifierErrors() const {
        std::string s;
        for (const std::string& e : ir::verifyModule(*module)) s += e + "\n";
        return s;
    }
};

// Preprocesses, parses, checks and lowers `source` for `profile` (glslv, glslf, spirvf ...).
inline std::unique_ptr<LoweredCg> lowerCg(const std::string& source, const std::string& profile,
                                          const std::string& entry = "main") {
    auto l = std::make_unique<LoweredCg>();
    uint32_t file = l->sources.addFile("test.cg", source);
    auto p = parseProfile(profile, {}, l->diags);
    auto fail = [&]() {
        l->diagnostics = formatDiagnostics(l->diags.all(), l->sources, true);
        if (l->diagnostics.empty()) l->diagnostics = "failed";
        l->module.reset();
        return std::move(l);
    };
    if (!p) return fail();
    PreprocessResult pp = preprocess(l->sources, file, {}, l->diags);
    l->tu = parse(pp.tokens, l->diags, {});
    if (l->diags.hasErrors()) return fail();
    l->module =
        std::make_unique<ir::Module>(p->stage == TargetStage::Vertex     ? ir::Stage::Vertex
                                     : p->stage == TargetStage::Geometry ? ir::Stage::Geometry
                                                                         : ir::Stage::Fragment);
    SemaOptions so;
    so.entry = entry;
    SemaResult sema = analyze(*l->tu, *p, so, l->module->types(), l->diags);
    if (l->diags.hasErrors()) return fail();
    lowerToIr(*l->tu, sema, *p, *l->module, l->diags);
    if (l->diags.hasErrors()) return fail();
    return l;
}

} // namespace cgc::test
