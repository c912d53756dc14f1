// EliminateDeadCode (ir/passes/eliminate_dead_code.h): Cg snippets lowered to IR, the pass run
// alone, the printed module compared before and after, and the result verified.
#include "ir/passes/eliminate_dead_code.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

namespace cgc::ir {
namespace {

using test::lowerCg;
const auto function = test::functionText;

TEST(EliminateDeadCode, UnusedValuesAndLocalsNeverReadGo) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0, uniform float k) : COLOR
{
    float unused = k * 3;      // a value stored in a local nobody reads
    float4 written = c;        // written twice, never read
    written = c * 2;
    float4 kept = c + 1;
    dot(c, c);                 // a pure call whose result is dropped
    return kept;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_NE(before.find("%k = var uniform float"), std::string::npos) << before;
    EXPECT_TRUE(passes::EliminateDeadCode(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "main_f"), R"(func main_f(%c.1: float4) -> float4 {
  %1:float4 = add %c.1, float4(1, 1, 1, 1)
  %kept = var function float4, %1
  %2:float4 = load %kept
  return %2
}
)");
    // k was read only by dead code: the uniform is gone (reflection lists it as unreferenced).
    EXPECT_EQ(after.find("%k = var uniform"), std::string::npos) << after;
}

TEST(EliminateDeadCode, UnreadEntryInputsLoseTheirParameterAndVariable) {
    auto l = lowerCg(R"(float4 main_f(float2 uv : TEXCOORD0, float4 unused : COLOR1,
                        float4 c : COLOR0) : COLOR
{
    return c;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    while (passes::EliminateDeadCode(*l->module)) {
    }
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "main_f"), R"(func main_f(%c.1: float4) -> float4 {
  return %c.1
}
)");
    EXPECT_EQ(after.find("TEXCOORD0"), std::string::npos) << after;
    EXPECT_EQ(after.find("COLOR1"), std::string::npos) << after;
    // The input kept keeps its location; the output stays.
    EXPECT_NE(after.find("%c = var in float4 @semantic(COLOR0) @location(0)"), std::string::npos)
        << after;
    EXPECT_NE(after.find("var out float4 @semantic(COLOR0)"), std::string::npos) << after;
}

TEST(EliminateDeadCode, AnIfHoldingOnlyDeadCodeGoesWithItsCondition) {
    auto l = lowerCg(R"(float4 main_f(float4 c : COLOR0, uniform float4 tint) : COLOR
{
    float4 scratch = 0;
    if (tint.x > 0.5) scratch = tint; // scratch is never read
    if (c.x > 0.5) discard;           // an effect: stays
    return c;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::EliminateDeadCode(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(after.find("tint"), std::string::npos) << after;
    EXPECT_NE(after.find("discard"), std::string::npos) << after;
}

TEST(EliminateDeadCode, WritesThroughOutParametersAndStaticsReadLaterStay) {
    auto l = lowerCg(R"(static float counter = 0;
void bump(out float4 o, float4 v) { counter = counter + 1; o = v * counter; }
float4 main_f(float4 c : COLOR0) : COLOR
{
    float4 r;
    bump(r, c);
    return r;
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_FALSE(passes::EliminateDeadCode(*l->module));
    EXPECT_EQ(l->text(), before);
}

TEST(EliminateDeadCode, EmittedVerticesAndPrimitivesStay) {
    // A geometry program's only effect is what it emits: emitVertex and restartStrip have no
    // result and write no variable the pass can see, yet they must stay.
    auto l = lowerCg(R"(TRIANGLE TRIANGLE_OUT void main_g(AttribArray<float4> p : POSITION)
{
    for (int i = 0; i < 3; i++) emitVertex(p[i] : POSITION);
    restartStrip();
})",
                     "glslg", "main_g");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    ASSERT_NE(before.find("emit_vertex"), std::string::npos) << before;
    passes::EliminateDeadCode(*l->module);
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("emit_vertex"), std::string::npos) << after;
    EXPECT_NE(after.find("end_primitive"), std::string::npos) << after;
}

} // namespace
} // namespace cgc::ir
