// ReturnThroughOutParam (ir/passes/return_through_out_param.h): a Cg snippet lowered to IR, the
// pass run alone with its default config (arrays and structs holding one), the printed
// functions compared before and after, and the result verified.
#include "ir/passes/return_through_out_param.h"
#include "ir_function_text.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, ReturnThroughOutParamRewritesStructsHoldingArrays) {
    // f returns a struct holding an array: it becomes void f(float4 v, out S result), and the
    // call stores into a local f_result that the caller then reads.
    auto l = lowerCg(R"(struct S { float4 a[2]; };
S f(float4 v) { S s; s.a[0] = v; s.a[1] = v; return s; }
float4 main_f() : COLOR
{
    S r = f(1);
    return r.a[1];
})",
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    std::string before = l->text();
    EXPECT_EQ(function(before, "f"), R"(func f(%v: float4) -> S {
  %s = var function S
  %1:ptr<function, float4[2]> = access %s, 0i
  %2:ptr<function, float4> = access %1, 0i
  store %2, %v
  %3:ptr<function, float4[2]> = access %s, 0i
  %4:ptr<function, float4> = access %3, 1i
  store %4, %v
  %5:S = load %s
  return %5
}
)");
    EXPECT_EQ(function(before, "main_f"), R"(func main_f() -> float4 {
  %1:S = call f(float4(1, 1, 1, 1))
  %r = var function S, %1
  %2:ptr<function, float4[2]> = access %r, 0i
  %3:ptr<function, float4> = access %2, 1i
  %4:float4 = load %3
  return %4
}
)");

    EXPECT_TRUE(passes::ReturnThroughOutParam(*l->module));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "f"), R"(func f(%v: float4, %result: ptr<function, S> out) -> void {
  %s = var function S
  %1:ptr<function, float4[2]> = access %s, 0i
  %2:ptr<function, float4> = access %1, 0i
  store %2, %v
  %3:ptr<function, float4[2]> = access %s, 0i
  %4:ptr<function, float4> = access %3, 1i
  store %4, %v
  %5:S = load %s
  store %result, %5
  return
}
)");
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
  %f_result = var function S
  call f(float4(1, 1, 1, 1), %f_result)
  %1:S = load %f_result
  %r = var function S, %1
  %2:ptr<function, float4[2]> = access %r, 0i
  %3:ptr<function, float4> = access %2, 1i
  %4:float4 = load %3
  return %4
}
)");
    // The entry's wrapper (main_f returns a float4) is left alone.
    EXPECT_EQ(function(after, "main"), function(before, "main"));
    EXPECT_FALSE(passes::ReturnThroughOutParam(*l->module));
    EXPECT_EQ(l->text(), after);

    ASSERT_EQ(l->module->structs().size(), 1u);
    const Type* s = l->module->structs()[0];
    EXPECT_TRUE(passes::holdsArray(s));
    EXPECT_FALSE(passes::holdsArray(l->module->types().vector(ScalarKind::Float, 4)));
}

} // namespace
} // namespace cgc::ir
