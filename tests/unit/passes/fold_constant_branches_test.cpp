// FoldConstantBranches (ir/passes/fold_constant_branches.h): Cg snippets lowered to IR, the
// pass run alone, the printed module compared before and after, and the result verified.
#include "ir/passes/fold_constant_branches.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

namespace cgc::ir {
namespace {

using test::lowerCg;
const auto function = test::functionText;

TEST(FoldConstantBranches, IfTrueAndFalseKeepTheTakenBlockWithItsNames) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0) : COLOR
{
    float4 r = c;
    if (true) { float4 kept = c * 2; r = kept; } else { r = 0; }
    if (false) r = 1;
    return r;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_NE(function(l->text(), "main_f").find("if true"), std::string::npos);
    EXPECT_TRUE(passes::FoldConstantBranches(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f(%c.1: float4) -> float4 {
  %r = var function float4, %c.1
  %1:float4 = mul %c.1, float4(2, 2, 2, 2)
  %kept = var function float4, %1
  %2:float4 = load %kept
  store %r, %2
  %3:float4 = load %r
  return %3
}
)");
}

TEST(FoldConstantBranches, ConditionsOfConstantScalarOperatorsFold) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0) : COLOR
{
    if (!(2 > 1)) return 0;
    if (1 + 1 == 2 && true) return c;
    return 1;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::FoldConstantBranches(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    // The taken `return c` ends the body: the `return 1` after it is unreachable and dropped.
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f(%c.1: float4) -> float4 {
  return %c.1
}
)");
}

TEST(FoldConstantBranches, ConstantSelectIsItsChosenOperand) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0, uniform float k) : COLOR
{
    float t = false ? k : 2.0;
    float u = true ? k * 3 : k;
    return c * t * u;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = function(l->text(), "main_f");
    EXPECT_NE(before.find("select false"), std::string::npos) << before;
    EXPECT_TRUE(passes::FoldConstantBranches(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = function(l->text(), "main_f");
    EXPECT_EQ(after.find("select"), std::string::npos) << after;
    // Both sides are still computed (Cg evaluates both); EliminateDeadCode drops the unused.
    EXPECT_NE(after.find("%t = var function float, 2.0f"), std::string::npos) << after;
}

TEST(FoldConstantBranches, NothingConstantLeavesTheModuleAlone) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0) : COLOR
{
    if (c.x > 0) return c;
    return c.x > 1 ? c : 0;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_FALSE(passes::FoldConstantBranches(*l->module));
    EXPECT_EQ(l->text(), before);
}

} // namespace
} // namespace cgc::ir
