// Constant folding agrees with run time (docs/optimization.md): FoldConstantBranches folds,
// through ir/constant_fold.h, exactly the scalar operations every target computes the same
// way, rounded in single precision from single-precision operands, and leaves infinities,
// NaNs, subnormals, float division and remainder, integer division by zero and every library
// function (pow(0, 0), normalize(0), fmod(x, 0)) to the GPU.
#include "ir/passes/fold_constant_branches.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

namespace cgc::ir {
namespace {

// The entry's IR after FoldConstantBranches for `float r = EXPR; return r;`.
std::string foldedBody(const std::string& type, const std::string& expr) {
    auto l = test::lowerCg("float4 main_f() : COLOR { " + type + " r = " + expr +
                               "; return float4(r, 0, 0, 1); }",
                           "glslf", "main_f");
    if (!l->ok()) return l->diagnostics;
    passes::FoldConstantBranches(*l->module);
    std::string errors = l->verifierErrors();
    if (!errors.empty()) return errors;
    return test::functionText(l->text(), "main_f");
}

bool foldedTo(const std::string& body, const std::string& constant) {
    return body.find("%r = var function float, " + constant + "\n") != std::string::npos ||
           body.find("%r = var function int, " + constant + "\n") != std::string::npos;
}

TEST(ConstantFoldAgreement, FiniteNormalArithmeticFoldsInSinglePrecision) {
    EXPECT_TRUE(foldedTo(foldedBody("float", "2.0 * 3.0 + 1.0"), "7.0f"))
        << foldedBody("float", "2.0 * 3.0 + 1.0");
    // Rounded to single precision (the render check of the same values against the GPU is
    // tests/semantic/fold_special_cases.cg).
    std::string p = foldedBody("float", "1.1 * 1.1");
    EXPECT_TRUE(foldedTo(p, "1.21f")) << p; // printed as the shortest float that reads back
    EXPECT_TRUE(foldedTo(foldedBody("int", "7 * 6"), "42i")) << foldedBody("int", "7 * 6");
}

TEST(ConstantFoldAgreement, NonFiniteAndSubnormalValuesAreLeftToTheGpu) {
    for (const char* expr :
         {"1e30 * 1e10",   // overflows to infinity
          "0.0 * 1e39",    // 1e39 is infinite in single precision: 0 * inf
          "1e-30 * 1e-10", // a subnormal result (targets may flush it)
          "1e-40 + 0.0",   // a subnormal operand
          "1.0 / 0.0", "fmod(1.0, 0.0)", "pow(0.0, 0.0)", "length(normalize(float3(0, 0, 0)))"}) {
        std::string body = foldedBody("float", expr);
        EXPECT_NE(body.find("%r = var function float, %"), std::string::npos)
            << expr << " was folded:\n"
            << body;
        EXPECT_NE(body.find("func main_f"), std::string::npos) << expr << ": " << body;
    }
}

TEST(ConstantFoldAgreement, IntegerDivisionByZeroIsLeftToTheGpu) {
    std::string body = foldedBody("int", "7 / (1 - 1)");
    EXPECT_NE(body.find(" div "), std::string::npos) << body;
}

} // namespace
} // namespace cgc::ir
