// RetypeInterfaceVars (ir/passes/retype_interface_vars.h).
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/retype_interface_vars.h"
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

TEST(IrPasses, RetypeInterfaceVarsFrontFacingAndAttributes) {
    // A float FACE input read from a bool builtin is +1 / -1; a float4 NORMAL read from
    // a float3 attribute is padded with 1 (as GL fills attributes).
    Module m(Stage::Fragment);
    TypeTable& T = m.types();
    Instruction* face = interfaceVar(m, "in_FACE", T.floatType(), AddressSpace::Input, "FACE", -1,
                                     BuiltinVar::FrontFacing);
    Instruction* out =
        interfaceVar(m, "out_COLOR0", T.vector(SK::Float, 2), AddressSpace::Output, "COLOR0", 0);
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    Builder b(m);
    b.setInsertBlock(main->body());
    b.store(out, b.splat(T.vector(SK::Float, 2), b.load(face)));
    b.ret();
    passes::RetypeInterfaceConfig config;
    config.vars = {{face, T.boolType()}, {out, T.vector(SK::Float, 4)}};
    passes::GlobalReplacements replaced;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "%in_FACE = var in bool @builtin(front_facing) @semantic(FACE)\n"
                              "%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:bool = load %in_FACE\n"
                              "  %2:float = select %1, 1.0f, -1.0f\n"
                              "  %3:float2 = splat %2\n"
                              "  %4:float4 = construct %3, 0.0f, 1.0f\n"
                              "  store %out_COLOR0, %4\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_EQ(replaced.size(), 2u);
    EXPECT_EQ(replaced.count(face), 1u);
    EXPECT_EQ(replaced.count(out), 1u);
}

TEST(IrPasses, RetypeInterfaceVarsShadowsOutputsPassedToCalls) {
    // The Cg entry writes its out parameter straight into the stage output: the call
    // gets the private shadow, which main copies out (narrowed to a float) at its end.
    Module m(Stage::Vertex);
    TypeTable& T = m.types();
    const Type* f2 = T.vector(SK::Float, 2);
    Instruction* psize =
        interfaceVar(m, "out_PSIZE", f2, AddressSpace::Output, "PSIZE", -1, BuiltinVar::PointSize);
    Instruction* in =
        interfaceVar(m, "in_ATTR3", T.vector(SK::Int, 2), AddressSpace::Input, "ATTR3", 3);
    Function* f =
        m.createFunction("main_v", T.voidType(),
                         {{T.pointer(f2, AddressSpace::Function), ParamDirection::Out}}, {"size"});
    Builder b(m);
    b.setInsertBlock(f->body());
    b.store(f->params()[0], m.splatConstant(f2, 2));
    Function* main = m.createFunction("main", T.voidType(), {}, {});
    m.setEntryPoint(main);
    b.setInsertBlock(main->body());
    Value* v = b.load(in);
    (void)v;
    b.call(f, {psize});
    passes::RetypeInterfaceConfig config;
    config.vars = {{psize, T.floatType()}, {in, T.vector(SK::Float, 2)}};
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage vertex\n"
                              "\n"
                              "%out_PSIZE = var out float @builtin(point_size) @semantic(PSIZE)\n"
                              "%out_PSIZE.1 = var private float2\n"
                              "%in_ATTR3 = var in float2 @semantic(ATTR3) @location(3)\n"
                              "\n"
                              "func main_v(%size: ptr<function, float2> out) -> void {\n"
                              "  store %size, float2(2, 2)\n"
                              "}\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:float2 = load %in_ATTR3\n"
                              "  %2:int2 = convert %1\n"
                              "  call main_v(%out_PSIZE.1)\n"
                              "  %3:float2 = load %out_PSIZE.1\n"
                              "  %4:float = swizzle %3 .x\n"
                              "  store %out_PSIZE, %4\n"
                              "}\n"
                              "\n"
                              "entry main\n");
}

} // namespace
} // namespace cgc::ir
