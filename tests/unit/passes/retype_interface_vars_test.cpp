// RetypeInterfaceVars (ir/passes/retype_interface_vars.h): Cg snippets lowered to IR, the pass
// run alone with the retypes the GLSL backend would ask for (glsl_interface.h), the printed
// module compared before and after, and the result verified. Two tests build their IR by hand:
// lowering already types FACE as the bool builtin, and always hands the Cg entry a function
// local for an out parameter, so no Cg program gives the pass those inputs.
#include "ir/ir.h"
#include "ir/passes/retype_interface_vars.h"
#include "ir/printer.h"
#include "ir_fixtures.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using SK = ScalarKind;
using test::globalNamed;
using test::interfaceVar;
using test::lowerCg;
const auto function = test::functionText;

TEST(IrPasses, RetypeInterfaceVarsPadsAWiderOutput) {
    // A float2 COLOR output written as the float4 GLSL's gl_FragColor is: padded with (0, 1).
    auto l = lowerCg(R"(float2 main_f(float face : FACE) : COLOR { return face.xx; })", "glslf",
                     "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_NE(before.find("%main_f_result = var out float2 @semantic(COLOR0) @location(0)\n"),
              std::string::npos)
        << before;
    EXPECT_EQ(function(before, "main"), R"(func main() -> void {
  %1:bool = load %face
  %2:float = select %1, 1.0f, -1.0f
  %3:float2 = call main_f(%2)
  store %main_f_result, %3
  return
}
)");
    Instruction* out = globalNamed(m, "main_f_result");
    ASSERT_NE(out, nullptr);
    passes::RetypeInterfaceConfig config;
    config.vars = {{out, m.types().vector(SK::Float, 4)}};
    passes::GlobalReplacements replaced;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%main_f_result = var out float4 @semantic(COLOR0) @location(0)\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:bool = load %face
  %2:float = select %1, 1.0f, -1.0f
  %3:float2 = call main_f(%2)
  %4:float4 = construct %3, 0.0f, 1.0f
  store %main_f_result, %4
  return
}
)");
    EXPECT_EQ(function(after, "main_f"), function(before, "main_f"));
    ASSERT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.count(out), 1u);
    EXPECT_EQ(replaced[out]->interface().semantic, "COLOR0");
}

TEST(IrPasses, RetypeInterfaceVarsConvertsAttributesAndNarrowsOutputs) {
    // An int2 attribute GL feeds as a float2 is converted where it is read; a float2 PSIZE
    // written to the float gl_PointSize keeps .x.
    auto l = lowerCg(R"(void main_v(int2 a : ATTR3, float4 p : POSITION,
            out float4 oPos : POSITION, out float2 size : PSIZE)
{
    oPos = p;
    size = 2;
})",
                     "glslv", "main_v");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_EQ(function(before, "main"), R"(func main() -> void {
  %1:int2 = load %a
  %2:float4 = load %p
  %oPos.1 = var function float4
  %size.1 = var function float2
  call main_v(%1, %2, %oPos.1, %size.1)
  %3:float4 = load %oPos.1
  store %oPos, %3
  %4:float2 = load %size.1
  store %size, %4
  return
}
)");
    Instruction* a = globalNamed(m, "a");
    Instruction* size = globalNamed(m, "size");
    ASSERT_TRUE(a && size);
    passes::RetypeInterfaceConfig config;
    config.vars = {{size, m.types().floatType()}, {a, m.types().vector(SK::Float, 2)}};
    passes::GlobalReplacements replaced;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_NE(after.find("%a = var in float2 @semantic(ATTR3) @location(3)\n"), std::string::npos)
        << after;
    EXPECT_NE(after.find("%size = var out float @builtin(point_size) @semantic(PSIZE)\n"),
              std::string::npos)
        << after;
    EXPECT_EQ(function(after, "main"), R"(func main() -> void {
  %1:float2 = load %a
  %2:int2 = convert %1
  %3:float4 = load %p
  %oPos.1 = var function float4
  %size.1 = var function float2
  call main_v(%2, %3, %oPos.1, %size.1)
  %4:float4 = load %oPos.1
  store %oPos, %4
  %5:float2 = load %size.1
  %6:float = swizzle %5 .x
  store %size, %6
  return
}
)");
    EXPECT_EQ(function(after, "main_v"), function(before, "main_v"));
    EXPECT_EQ(replaced.size(), 2u);
    EXPECT_EQ(replaced.count(a), 1u);
    EXPECT_EQ(replaced.count(size), 1u);
}

// Builder-based: lowering gives FACE the bool builtin's type and converts it itself (lower_entry
// .cpp), so only hand-built IR has a float FACE variable for the pass to retype.
TEST(IrPasses, RetypeInterfaceVarsFrontFacing) {
    // A float FACE input read from a bool builtin is +1 / -1.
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
    config.vars = {{face, T.boolType()}};
    passes::GlobalReplacements replaced;
    config.replaced = &replaced;
    EXPECT_TRUE(passes::RetypeInterfaceVars(m, config));
    EXPECT_VALID(m);
    EXPECT_EQ(printModule(m), "stage fragment\n"
                              "\n"
                              "%out_COLOR0 = var out float2 @semantic(COLOR0) @location(0)\n"
                              "%in_FACE = var in bool @builtin(front_facing) @semantic(FACE)\n"
                              "\n"
                              "func main() -> void {\n"
                              "  %1:bool = load %in_FACE\n"
                              "  %2:float = select %1, 1.0f, -1.0f\n"
                              "  %3:float2 = splat %2\n"
                              "  store %out_COLOR0, %3\n"
                              "  return\n"
                              "}\n"
                              "\n"
                              "entry main\n");
    EXPECT_EQ(replaced.size(), 1u);
    EXPECT_EQ(replaced.count(face), 1u);
}

// Builder-based: lowering always passes the Cg entry a function local for each out parameter
// and copies it to the stage output afterwards (-O2's PropagateCopies keeps that local), so only
// hand-built IR passes a stage output straight to a call.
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
