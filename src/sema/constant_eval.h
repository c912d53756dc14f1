// Compile-time values of Cg constant expressions, for lowering: the IR constants lowering
// emits for literals, casts and constructors of constants, uniform default values, and the
// operands that must be constant (texel offsets).
//
// Design notes (why, not what):
// - Every conversion and integer operator goes through ir/constant_fold.h, so a folded value
//   is the value the GPU would compute from the unfolded code: int <-> uint reinterpret the
//   bits (`int(4294967295u)` is -1), integer arithmetic wraps modulo 2^32, float -> int
//   truncates. Where the target has no defined result the fold either saturates and warns
//   (float -> int out of range, C1092) or leaves the value to run time and warns (integer
//   division by zero, shift counts outside 0..31, C1093): a uniform default is then absent.
// - Values are kept per component, converted to the expression's own scalar kind at every
//   node, so a subexpression's kind (not the context's) decides how it is computed, as in C.
// - Each warning is reported once per expression, however often lowering asks for it.
// - Split out of lower.cpp, which walks statements and expressions; this file only evaluates.
#pragma once

#include "frontend/ast.h"
#include "ir/constant_fold.h"
#include "ir/ir.h"

#include "cgc/diagnostics.h"

#include <optional>
#include <set>
#include <vector>

namespace cgc {

class ConstantEvaluator {
public:
    ConstantEvaluator(ir::Module& m, DiagnosticEngine& diags) : m_(m), diags_(diags) {}

    // The IR constant for a literal, a +/- of one, a cast/conversion or a constructor of
    // constants; null for anything else (lowering emits the operations).
    ir::Constant* fold(ast::Expr* e);
    // A uniform's default (UniformInfo::defaultValue): the initializer flattened in Cg element
    // order, or empty when it is not a compile-time constant.
    std::vector<double> uniformDefault(ast::Expr* init, const ir::Type* t);
    // The components of a numeric constant expression (literals, `const` variables, + - * / %
    // << >> & | ^ ~ and casts; row-major for matrices) in the expression's own type.
    std::optional<std::vector<double>> value(ast::Expr* e, int depth = 0);

private:
    bool flatten(ast::Expr* e, const ir::Type* t, std::vector<double>& out, int depth);
    // Converts every component from `from` to `to`, warning (C1092) at `at` when a float does
    // not fit the integer type.
    void convert(std::vector<double>& v, ir::ScalarKind from, ir::ScalarKind to, ast::Expr* at);
    [[gnu::cold]] void warnOnce(ast::Expr* at, const char* code, const std::string& message);

    ir::Module& m_;
    DiagnosticEngine& diags_;
    std::set<std::pair<const ast::Expr*, std::string>> warned_;
};

} // namespace cgc
