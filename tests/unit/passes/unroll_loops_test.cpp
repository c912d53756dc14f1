// UnrollLoops (ir/passes/unroll_loops.h); the end-to-end compiles are in
// tests/unit/unroll_loops_test.cpp.
// The test builds a module the way lowering does, runs the pass and compares the printed module
// (src/ir/printer.cpp's text form) before and after; every result is also run through the
// verifier. Split from the former ir_passes_test.cpp: one file per pass.
#include "ir/ir.h"
#include "ir/passes/unroll_loops.h"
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

// `uniform sampler2D layers[N]`, a float4 local `c`, and loops over the layers in main:
// open() starts `for (int i = start; i op bound; i += step)` and leaves the builder in its
// body, lookup(index) adds tex2D(layers[index], 0.5), finish() writes c to COLOR0.
struct SamplerLoopFixture {
    Module m{Stage::Fragment};
    Builder b{m};
    Instruction* layers = nullptr;
    Instruction* out = nullptr;
    Instruction* c = nullptr;
    Function* main = nullptr;
    explicit SamplerLoopFixture(int n = 4) {
        TypeTable& T = m.types();
        layers =
            m.addGlobal("layers", T.array(T.sampler(SamplerDim::Dim2D), n), AddressSpace::Uniform);
        out = interfaceVar(m, "out_COLOR0", f4(), AddressSpace::Output, "COLOR0", 0);
        main = m.createFunction("main", T.voidType(), {}, {});
        m.setEntryPoint(main);
        b.setInsertBlock(main->body());
        c = b.var("c", f4(), m.splatConstant(f4(), 0));
    }
    const Type* f4() { return m.types().vector(SK::Float, 4); }
    Instruction* open(int start, BinaryOp op, Value* bound, int step, Instruction*& i) {
        TypeTable& T = m.types();
        Instruction* loop = b.loop();
        b.setInsertBlock(loop->block(0));
        i = b.var("i", T.intType(), b.constInt(start));
        b.setInsertBlock(loop->block(1));
        b.setLoopCondition(loop, b.binary(op, T.boolType(), b.load(i), bound));
        b.setInsertBlock(loop->block(3));
        b.store(i, b.binary(BinaryOp::Add, T.intType(), b.load(i), b.constInt(step)));
        b.setInsertBlock(loop->block(2));
        return loop;
    }
    void lookup(Value* index) {
        const Type* s2 = m.types().sampler(SamplerDim::Dim2D);
        Value* uv = m.splatConstant(m.types().vector(SK::Float, 2), 0.5);
        Value* t =
            b.builtin(BuiltinFn::Tex2D, 0, f4(), {b.load(b.access(layers, {index}, s2)), uv});
        b.store(c, b.binary(BinaryOp::Add, f4(), b.load(c), t));
    }
    void finish() {
        b.setInsertBlock(main->body());
        b.store(out, b.load(c));
        b.ret();
    }
};

TEST(IrPasses, UnrollLoopsGivesEachCopyItsCounter) {
    // for (int i = 0; i < 3; i++) c += tex2D(layers[i], 0.5): three copies reading layers[0],
    // layers[1], layers[2]; the loop, its counter and its step are gone.
    SamplerLoopFixture f;
    Instruction* i = nullptr;
    Instruction* loop = f.open(0, BinaryOp::Less, f.b.constInt(3), 1, i);
    f.lookup(f.b.load(i));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::indexesSamplerArray(loop));
    EXPECT_TRUE(passes::analyzeDynamicSamplerIndices(f.m, passes::samplerIndexUnrolling()).empty());
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  %1:ptr<uniform, sampler2D> = access %layers, 0i
  %2:sampler2D = load %1
  %3:float4 = builtin tex2D#0 %2, float2(0.5, 0.5)
  %4:float4 = load %c
  %5:float4 = add %4, %3
  store %c, %5
  %6:ptr<uniform, sampler2D> = access %layers, 1i
  %7:sampler2D = load %6
  %8:float4 = builtin tex2D#0 %7, float2(0.5, 0.5)
  %9:float4 = load %c
  %10:float4 = add %9, %8
  store %c, %10
  %11:ptr<uniform, sampler2D> = access %layers, 2i
  %12:sampler2D = load %11
  %13:float4 = builtin tex2D#0 %12, float2(0.5, 0.5)
  %14:float4 = load %c
  %15:float4 = add %14, %13
  store %c, %15
  %16:float4 = load %c
  store %out_COLOR0, %16
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsContinueLeavesARunOnceLoop) {
    // for (int i = 0; i < 2; i++) { if (i == 0) continue; if (u > 0.5) continue;
    // c += tex2D(layers[i + 3]); }: in the first copy `i == 0` folds to true, so the continue
    // ends the copy and nothing is left of it; in the second the `if` folds away, and the
    // continue that depends on u makes the copy a loop that runs once (continue is its break).
    // The index i + 3 folds to 4, clamped to 3 (the array has 4 elements).
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(0, BinaryOp::Less, f.b.constInt(2), 1, i);
    Block* body = f.b.insertBlock();
    Instruction* skip =
        f.b.ifElse(f.b.binary(BinaryOp::Equal, T.boolType(), f.b.load(i), f.b.constInt(0)));
    f.b.setInsertBlock(skip->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    Instruction* maybe =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(maybe->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.binary(BinaryOp::Add, T.intType(), f.b.load(i), f.b.constInt(3)));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        break
      } else {}
      %3:ptr<uniform, sampler2D> = access %layers, 3i
      %4:sampler2D = load %3
      %5:float4 = builtin tex2D#0 %4, float2(0.5, 0.5)
      %6:float4 = load %c
      %7:float4 = add %6, %5
      store %c, %7
      break
    }
    continuing {}
  }
  %8:float4 = load %c
  store %out_COLOR0, %8
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsBreakAndContinueUseAFlag) {
    // for (int i = 3; i > 0; i += -1) { if (i == 2) continue; if (u > 0.5) break;
    // if (u < 0.25) continue; c += tex2D(layers[3 - i]); }: a flag set by the break guards the
    // copies after the first; the copy for i = 2 is empty.
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(3, BinaryOp::Greater, f.b.constInt(0), -1, i);
    Block* body = f.b.insertBlock();
    Instruction* skip =
        f.b.ifElse(f.b.binary(BinaryOp::Equal, T.boolType(), f.b.load(i), f.b.constInt(2)));
    f.b.setInsertBlock(skip->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    Instruction* stop =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(stop->block(0));
    f.b.breakLoop();
    f.b.setInsertBlock(body);
    Instruction* next =
        f.b.ifElse(f.b.binary(BinaryOp::Less, T.boolType(), f.b.load(u), f.b.constFloat(0.25)));
    f.b.setInsertBlock(next->block(0));
    f.b.continueLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.binary(BinaryOp::Sub, T.intType(), f.b.constInt(3), f.b.load(i)));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  %unroll_break = var function bool, false
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        store %unroll_break, true
        break
      } else {}
      %3:float = load %u
      %4:bool = lt %3, 0.25f
      if %4 {
        break
      } else {}
      %5:ptr<uniform, sampler2D> = access %layers, 0i
      %6:sampler2D = load %5
      %7:float4 = builtin tex2D#0 %6, float2(0.5, 0.5)
      %8:float4 = load %c
      %9:float4 = add %8, %7
      store %c, %9
      break
    }
    continuing {}
  }
  %10:bool = load %unroll_break
  %11:bool = not %10
  if %11 {
    loop {
      init {}
      cond {}
      body {
        %12:float = load %u
        %13:bool = gt %12, 0.5f
        if %13 {
          store %unroll_break, true
          break
        } else {}
        %14:float = load %u
        %15:bool = lt %14, 0.25f
        if %15 {
          break
        } else {}
        %16:ptr<uniform, sampler2D> = access %layers, 2i
        %17:sampler2D = load %16
        %18:float4 = builtin tex2D#0 %17, float2(0.5, 0.5)
        %19:float4 = load %c
        %20:float4 = add %19, %18
        store %c, %20
        break
      }
      continuing {}
    }
  } else {}
  %21:float4 = load %c
  store %out_COLOR0, %21
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsBreakLeavesOneRunOnceLoop) {
    // for (int i = 0; i < 3; i++) { if (u > 0.5) break; c += tex2D(layers[i]); }: one loop
    // that runs once holds the three copies, and the break leaves it.
    SamplerLoopFixture f;
    TypeTable& T = f.m.types();
    Instruction* u = f.m.addGlobal("u", T.floatType(), AddressSpace::Uniform);
    Instruction* i = nullptr;
    f.open(0, BinaryOp::Less, f.b.constInt(3), 1, i);
    Block* body = f.b.insertBlock();
    Instruction* stop =
        f.b.ifElse(f.b.binary(BinaryOp::Greater, T.boolType(), f.b.load(u), f.b.constFloat(0.5)));
    f.b.setInsertBlock(stop->block(0));
    f.b.breakLoop();
    f.b.setInsertBlock(body);
    f.lookup(f.b.load(i));
    f.finish();
    EXPECT_VALID(f.m);
    EXPECT_TRUE(passes::UnrollLoops(f.m, passes::samplerIndexUnrolling()));
    EXPECT_VALID(f.m);
    EXPECT_EQ(printModule(f.m), R"(stage fragment

%layers = var uniform sampler2D[4]
%out_COLOR0 = var out float4 @semantic(COLOR0) @location(0)
%u = var uniform float

func main() -> void {
  %c = var function float4, float4(0, 0, 0, 0)
  loop {
    init {}
    cond {}
    body {
      %1:float = load %u
      %2:bool = gt %1, 0.5f
      if %2 {
        break
      } else {}
      %3:ptr<uniform, sampler2D> = access %layers, 0i
      %4:sampler2D = load %3
      %5:float4 = builtin tex2D#0 %4, float2(0.5, 0.5)
      %6:float4 = load %c
      %7:float4 = add %6, %5
      store %c, %7
      %8:float = load %u
      %9:bool = gt %8, 0.5f
      if %9 {
        break
      } else {}
      %10:ptr<uniform, sampler2D> = access %layers, 1i
      %11:sampler2D = load %10
      %12:float4 = builtin tex2D#0 %11, float2(0.5, 0.5)
      %13:float4 = load %c
      %14:float4 = add %13, %12
      store %c, %14
      %15:float = load %u
      %16:bool = gt %15, 0.5f
      if %16 {
        break
      } else {}
      %17:ptr<uniform, sampler2D> = access %layers, 2i
      %18:sampler2D = load %17
      %19:float4 = builtin tex2D#0 %18, float2(0.5, 0.5)
      %20:float4 = load %c
      %21:float4 = add %20, %19
      store %c, %21
      break
    }
    continuing {}
  }
  %22:float4 = load %c
  store %out_COLOR0, %22
  return
}

entry main
)");
}

TEST(IrPasses, UnrollLoopsLeavesLoopsWithoutATripCountAlone) {
    // Each loop indexes layers[i] but is kept, and the index is reported with the reason:
    // a uniform bound, a counter written in the body, 2000 iterations, and 4 iterations over
    // a budget of 8 instructions.
    struct Case {
        const char* why;
        int iterations;
        bool uniformBound, writesCounter;
        long long budget;
    };
    for (const Case& k :
         {Case{"its condition does not compare a local counter with a constant", 4, true, false,
               16384},
          Case{"its counter is written in the loop body", 4, false, true, 16384},
          Case{"it runs more than 1024 iterations", 2000, false, false, 16384},
          Case{"its 4 iterations of 7 instructions exceed the unrolling budget of 8", 4, false,
               false, 8}}) {
        SCOPED_TRACE(k.why);
        SamplerLoopFixture f;
        TypeTable& T = f.m.types();
        Instruction* n = f.m.addGlobal("n", T.intType(), AddressSpace::Uniform);
        f.b.setInsertBlock(f.main->body());
        Instruction* i = nullptr;
        Instruction* loop = nullptr;
        if (k.uniformBound) {
            loop = f.b.loop();
            f.b.setInsertBlock(loop->block(0));
            i = f.b.var("i", T.intType(), f.b.constInt(0));
            f.b.setInsertBlock(loop->block(1));
            f.b.setLoopCondition(
                loop, f.b.binary(BinaryOp::Less, T.boolType(), f.b.load(i), f.b.load(n)));
            f.b.setInsertBlock(loop->block(3));
            f.b.store(i, f.b.binary(BinaryOp::Add, T.intType(), f.b.load(i), f.b.constInt(1)));
            f.b.setInsertBlock(loop->block(2));
        } else {
            loop = f.open(0, BinaryOp::Less, f.b.constInt(k.iterations), 1, i);
        }
        f.lookup(f.b.load(i));
        if (k.writesCounter) f.b.store(i, f.b.constInt(3));
        f.finish();
        EXPECT_VALID(f.m);
        passes::UnrollLoopsConfig cfg = passes::samplerIndexUnrolling();
        cfg.maxInstructions = k.budget;
        auto dyn = passes::analyzeDynamicSamplerIndices(f.m, cfg);
        ASSERT_EQ(dyn.size(), 1u);
        EXPECT_EQ(dyn[0].loop, loop);
        EXPECT_EQ(dyn[0].why, k.why);
        EXPECT_EQ(dyn[0].name, "layers");
        std::string before = printModule(f.m);
        EXPECT_FALSE(passes::UnrollLoops(f.m, cfg));
        EXPECT_EQ(printModule(f.m), before);
    }
}

} // namespace
} // namespace cgc::ir
