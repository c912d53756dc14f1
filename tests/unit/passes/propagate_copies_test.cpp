// PropagateCopies (ir/passes/propagate_copies.h): Cg snippets lowered to IR, the pass run
// alone, the printed module compared before and after, and the result verified.
#include "ir/passes/propagate_copies.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

namespace cgc::ir {
namespace {

using test::lowerCg;
const auto function = test::functionText;

TEST(PropagateCopies, ACopyStoredOnceIsReadAsTheValueAndKeepsItsName) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0) : COLOR
{
    float4 a = c * 2;
    float4 b = a;      // a copy: its loads become the loaded value, named b
    float t = 0.5;     // a constant
    return b * t;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::PropagateCopies(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f(%c.1: float4) -> float4 {
  %1:float4 = mul %c.1, float4(2, 2, 2, 2)
  %a = var function float4, %1
  %b:float4 = load %a
  %b.1 = var function float4, %b
  %t = var function float, 0.5f
  %2:float4 = splat 0.5f
  %3:float4 = mul %b, %2
  return %3
}
)");
}

TEST(PropagateCopies, OnlyReadsTheStoreReachesInStraightLineOrder) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0) : COLOR
{
    float4 r;
    if (c.x > 0) {
        r = c;            // the one store, inside the branch
        c = r * 2;        // reached: after it in its block
    }
    return r;             // not reached: r may be unwritten here
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::PropagateCopies(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = function(l->text(), "main_f");
    EXPECT_NE(after.find("load %r"), std::string::npos) << after;          // the final return
    EXPECT_EQ(after.find("load %r\n"), after.rfind("load %r\n")) << after; // only that one
}

TEST(PropagateCopies, NamedExpressionsPartialWritesAndPointersAreLeftAlone) {
    auto l = lowerCg(R"(void set(out float4 o, float4 v) { o = v; }
float4 main_f(float4 c : COLOR0) : COLOR
{
    float d = dot(c, c);  // an expression the user named
    float4 s = c;
    s.x = 1;              // a partial write
    float4 o;
    set(o, c);            // written through a pointer
    return s * d + o;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_FALSE(passes::PropagateCopies(*l->module));
    EXPECT_EQ(l->text(), before);
}

} // namespace
} // namespace cgc::ir
