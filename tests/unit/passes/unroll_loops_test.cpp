// UnrollLoops (ir/passes/unroll_loops.h); the end-to-end compiles are in
// tests/unit/unroll_loops_test.cpp. Cg snippets lowered to IR, the pass run alone with the
// backends' configuration (samplerIndexUnrolling; raise.cpp runs InlineSamplerArrayCalls first,
// which has nothing to inline here: the loops are in the entry itself), the printed entry
// compared before and after, and the result verified.
#include "ir/passes/unroll_loops.h"
#include "ir_function_text.h"
#include "ir_lookup.h"
#include "lower_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace cgc::ir {
namespace {

using test::functionNamed;
using test::instructionsOf;
using test::lowerCg;
const auto function = test::functionText;

// `uniform sampler2D layers[4]`, uniforms u and n, a float4 local `c` summing lookups of the
// layers in `loop`, returned as COLOR.
std::string layersProgram(const std::string& loop) {
    return "uniform sampler2D layers[4];\n"
           "uniform float u;\n"
           "uniform int n;\n"
           "float4 main_f() : COLOR\n"
           "{\n"
           "    float4 c = 0;\n" +
           loop +
           "    return c;\n"
           "}\n";
}

TEST(IrPasses, UnrollLoopsGivesEachCopyItsCounter) {
    // Three copies reading layers[0], layers[1], layers[2]; the loop, its counter and its step
    // are gone.
    auto l = lowerCg(layersProgram(R"(    for (int i = 0; i < 3; i++)
        c += tex2D(layers[i], float2(0.5, 0.5));
)"),
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    Module& m = *l->module;
    std::string before = l->text();
    EXPECT_EQ(function(before, "main_f"), R"(func main_f() -> float4 {
  %c = var function float4, float4(0, 0, 0, 0)
  loop {
    init {
      %i = var function int, 0i
    }
    cond {
      %1:int = load %i
      %2:bool = lt %1, 3i
    } -> %2
    body {
      %3:int = load %i
      %4:ptr<uniform, sampler2D> = access %layers, %3
      %5:sampler2D = load %4
      %6:float4 = builtin tex2D#0 %5, float2(0.5, 0.5)
      %7:float4 = load %c
      %8:float4 = add %7, %6
      store %c, %8
    }
    continuing {
      %9:int = load %i
      %10:int = add %9, 1i
      store %i, %10
    }
  }
  %11:float4 = load %c
  return %11
}
)");
    auto loops = instructionsOf(*functionNamed(m, "main_f"), Op::Loop);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_TRUE(passes::indexesSamplerArray(loops[0]));
    EXPECT_TRUE(passes::analyzeDynamicSamplerIndices(m, passes::samplerIndexUnrolling()).empty());
    EXPECT_TRUE(passes::UnrollLoops(m, passes::samplerIndexUnrolling()));
    EXPECT_EQ(l->verifierErrors(), "");
    std::string after = l->text();
    EXPECT_EQ(function(after, "main_f"), R"(func main_f() -> float4 {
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
  return %16
}
)");
    EXPECT_EQ(function(after, "main"), function(before, "main"));
}

TEST(IrPasses, UnrollLoopsContinueLeavesARunOnceLoop) {
    // In the first copy `i == 0` folds to true, so the continue ends the copy and nothing is
    // left of it; in the second the `if` folds away, and the continue that depends on u makes
    // the copy a loop that runs once (continue is its break). The index i + 3 folds to 4,
    // clamped to 3 (the array has 4 elements).
    auto l = lowerCg(layersProgram(R"(    for (int i = 0; i < 2; i++) {
        if (i == 0) continue;
        if (u > 0.5) continue;
        c += tex2D(layers[i + 3], float2(0.5, 0.5));
    }
)"),
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::UnrollLoops(*l->module, passes::samplerIndexUnrolling()));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f() -> float4 {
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
  return %8
}
)");
}

TEST(IrPasses, UnrollLoopsBreakAndContinueUseAFlag) {
    // A flag set by the break guards the copies after the first; the copy for i = 2 is empty.
    auto l = lowerCg(layersProgram(R"(    for (int i = 3; i > 0; i--) {
        if (i == 2) continue;
        if (u > 0.5) break;
        if (u < 0.25) continue;
        c += tex2D(layers[3 - i], float2(0.5, 0.5));
    }
)"),
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::UnrollLoops(*l->module, passes::samplerIndexUnrolling()));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f() -> float4 {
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
  return %21
}
)");
}

TEST(IrPasses, UnrollLoopsBreakLeavesOneRunOnceLoop) {
    // One loop that runs once holds the three copies, and the break leaves it.
    auto l = lowerCg(layersProgram(R"(    for (int i = 0; i < 3; i++) {
        if (u > 0.5) break;
        c += tex2D(layers[i], float2(0.5, 0.5));
    }
)"),
                     "glslf", "main_f");
    ASSERT_TRUE(l->ok()) << l->diagnostics;
    EXPECT_TRUE(passes::UnrollLoops(*l->module, passes::samplerIndexUnrolling()));
    EXPECT_EQ(l->verifierErrors(), "");
    EXPECT_EQ(function(l->text(), "main_f"), R"(func main_f() -> float4 {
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
  return %22
}
)");
}

TEST(IrPasses, UnrollLoopsLeavesLoopsWithoutATripCountAlone) {
    // Each loop indexes layers[i] but is kept, and the index is reported with the reason:
    // a uniform bound, a counter written in the body, 2000 iterations, and 4 iterations over
    // a budget of 8 instructions.
    struct Case {
        const char* why;
        const char* loop;
        long long budget;
    };
    for (const Case& k : {
             Case{"its condition does not compare a local counter with a constant",
                  "    for (int i = 0; i < n; i++) c += tex2D(layers[i], float2(0.5, 0.5));\n",
                  16384},
             Case{"its counter is written in the loop body",
                  "    for (int i = 0; i < 4; i++) {\n"
                  "        c += tex2D(layers[i], float2(0.5, 0.5));\n"
                  "        i = 3;\n"
                  "    }\n",
                  16384},
             Case{"it runs more than 1024 iterations",
                  "    for (int i = 0; i < 2000; i++) c += tex2D(layers[i], float2(0.5, 0.5));\n",
                  16384},
             Case{"its 4 iterations of 7 instructions exceed the unrolling budget of 8",
                  "    for (int i = 0; i < 4; i++) c += tex2D(layers[i], float2(0.5, 0.5));\n", 8},
         }) {
        SCOPED_TRACE(k.why);
        auto l = lowerCg(layersProgram(k.loop), "glslf", "main_f");
        ASSERT_TRUE(l->ok()) << l->diagnostics;
        Module& m = *l->module;
        EXPECT_EQ(l->verifierErrors(), "");
        auto loops = instructionsOf(*functionNamed(m, "main_f"), Op::Loop);
        ASSERT_EQ(loops.size(), 1u);
        passes::UnrollLoopsConfig cfg = passes::samplerIndexUnrolling();
        cfg.maxInstructions = k.budget;
        auto dyn = passes::analyzeDynamicSamplerIndices(m, cfg);
        ASSERT_EQ(dyn.size(), 1u);
        EXPECT_EQ(dyn[0].loop, loops[0]);
        EXPECT_EQ(dyn[0].why, k.why);
        EXPECT_EQ(dyn[0].name, "layers");
        std::string before = l->text();
        EXPECT_FALSE(passes::UnrollLoops(m, cfg));
        EXPECT_EQ(l->text(), before);
    }
}

TEST(IrPasses, UnrollLoopsDropsWhatFollowsACopyThatLeavesTheFunction) {
    // The copy for i = 1 discards or returns whatever the input: the copy for 2 and the code
    // after the loop cannot run, and are not copied behind the jump (a fuzzer found the return
    // after the loop copied after `discard`, invalid IR that only a verifying build noticed).
    for (const std::string jump : {"discard;", "return c * 2.0;"}) {
        SCOPED_TRACE(jump);
        auto l = lowerCg(layersProgram("    for (int i = 0; i < 3; i++) {\n"
                                       "        c += tex2D(layers[i], float2(0.5, 0.5));\n"
                                       "        if (i == 1) " +
                                       jump +
                                       "\n"
                                       "    }\n"),
                         "glslf", "main_f");
        ASSERT_TRUE(l->ok()) << l->diagnostics;
        Module& m = *l->module;
        EXPECT_TRUE(passes::UnrollLoops(m, passes::samplerIndexUnrolling()));
        EXPECT_EQ(l->verifierErrors(), "");
        const std::string after = function(l->text(), "main_f");
        EXPECT_NE(after.find("access %layers, 1i"), std::string::npos) << after;
        EXPECT_EQ(after.find("access %layers, 2i"), std::string::npos) << after;
        // One jump, the function's last instruction, and none of the other kind.
        const bool discards = jump == "discard;";
        const std::string word = discards ? "discard" : "return";
        const size_t lastLine = after.rfind('\n', after.size() - 4) + 1; // the line before "}"
        EXPECT_EQ(after.substr(lastLine, word.size() + 2), "  " + word) << after;
        EXPECT_EQ(after.find(word), after.rfind(word)) << after;
        EXPECT_EQ(after.find(discards ? "return" : "discard"), std::string::npos) << after;
    }
}

} // namespace
} // namespace cgc::ir
