// ReturnThroughOutParam (ir/passes/return_through_out_param.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/return_through_out_param.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "ir_fixtures.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

using SK = ScalarKind;
using test::interfaceVar;

TEST(IrPasses, ReturnThroughOutParamRewritesStructsHoldingArrays) {
    // struct S { float4 a[2]; } f(float4 v) { S s; s.a[0] = v; s.a[1] = v; return s; }
    // main: S r = f(1); -> void f(float4 v, out S result) and a local f_result at the call.
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    const Type* f4 = T.vector(SK::Float, 4);
    Type* st = T.createStruct("S");
    T.setStructMembers(st, {{"a", T.array(f4, 2), ""}});
    m.addStruct(st);
    const Type* s = st;
    Instruction* out = interfaceVar(m, "out_COLOR0", f4, AddressSpace::Output, "COLOR0", 0);
    Function* f = m.createFunction("f", s, {{f4, ParamDirection::In}}, {"v"});
    Builder b(m);
    b.setInsertBlock(f->body());
    Instruction* local = b.var("s", s);
    Value* arr = b.access(local, {b.constInt(0)}, T.array(f4, 2));
    b.store(b.access(arr, {b.constInt(0)}, f4), f->params()[0]);
    b.store(b.access(arr, {b.constInt(1)}, f4), f->params()[0]);
    b.ret(b.load(local));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* r = b.call(f, {m.splatConstant(f4, 1.0)});
    Value* a = b.access(r, {b.constInt(0)}, T.array(f4, 2));
    b.store(out, b.access(a, {b.constInt(1)}, f4));
    b.ret();
    EXPECT_VALID(m);

    EXPECT_TRUE(passes::ReturnThroughOutParam(m));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "struct S { float4[2] a; }\n"
                              "\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "\n"
                              "func f(%v: float4, %result: ptr<function, S> out) -> void {\n"
                              "  %s = var function S\n"
                              "  %1:ptr<function, float4[2]> = access %s, 0i\n"
                              "  %2:ptr<function, float4> = access %1, 0i\n"
                              "  store %2, %v\n"
                              "  %3:ptr<function, float4> = access %1, 1i\n"
                              "  store %3, %v\n"
                              "  %4:S = load %s\n"
                              "  store %result, %4\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %f_result = var function S\n"
                              "  call f(float4(1, 1, 1, 1), %f_result)\n"
                              "  %1:S = load %f_result\n"
                              "  %2:float4[2] = access %1, 0i\n"
                              "  %3:float4 = access %2, 1i\n"
                              "  store %out_COLOR0, %3\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_FALSE(passes::ReturnThroughOutParam(m));
    EXPECT_TRUE(passes::holdsArray(s));
    EXPECT_FALSE(passes::holdsArray(f4));
}

} // namespace
} // namespace cgc::ir
