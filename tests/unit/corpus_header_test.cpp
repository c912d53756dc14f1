// The shared corpus header parser (tests/support/corpus.h): both syntaxes read one grammar, and
// a line it cannot read is reported rather than dropped.
#include "corpus.h"

#include <gtest/gtest.h>

namespace {

using cgc::test::HeaderSyntax;
using cgc::test::parseCorpusHeader;

TEST(CorpusHeader, CgCommentLinesAndManifestLinesReadTheSame) {
    const char* cg = "//! vertex main_v\n"
                     "//! fragment: main_f   # the colon is optional\n"
                     "// an ordinary comment: vertex other\n"
                     "//! variant\n"
                     "//! variant -DA -DB=0.5\n"
                     "float4 main_f() : COLOR { return 1; }\n";
    const char* manifest = "# a comment line\n"
                           "vertex: main_v\n"
                           "fragment main_f\n"
                           "\n"
                           "variant:\n"
                           "variant: -DA -DB=0.5\n";
    for (auto [text, syntax] :
         {std::pair{cg, HeaderSyntax::CgComments}, std::pair{manifest, HeaderSyntax::Manifest}}) {
        cgc::test::CorpusHeader h = parseCorpusHeader(text, syntax);
        EXPECT_TRUE(h.problems.empty()) << h.problems.front();
        EXPECT_EQ(h.vertexEntries, std::vector<std::string>{"main_v"});
        EXPECT_EQ(h.fragmentEntries, std::vector<std::string>{"main_f"});
        ASSERT_EQ(h.variants.size(), 2u);
        EXPECT_TRUE(h.variants[0].empty());
        ASSERT_EQ(h.variants[1].size(), 2u);
        EXPECT_EQ(h.variants[1][0].name, "A");
        EXPECT_FALSE(h.variants[1][0].value.has_value());
        EXPECT_EQ(h.variants[1][1].value.value_or(""), "0.5");
    }
}

TEST(CorpusHeader, ReadsLinksExpectationsAndKnownFailures) {
    cgc::test::CorpusHeader h =
        parseCorpusHeader("link: v f\n"
                          "link: v other.cg:main_f\n"
                          "error: vertex main_v C1008 12\n"
                          "warning: fragment main_f C1080 20\n"
                          "expect-fail-target glslf:110 integer samplers need 1.30\n"
                          "expect-fail\n",
                          HeaderSyntax::Manifest);
    EXPECT_TRUE(h.problems.empty());
    ASSERT_EQ(h.links.size(), 2u);
    EXPECT_EQ(h.links[0].fragmentFile, "");
    EXPECT_EQ(h.links[0].fragmentEntry, "f");
    EXPECT_EQ(h.links[1].fragmentFile, "other.cg");
    EXPECT_EQ(h.links[1].fragmentEntry, "main_f");
    ASSERT_EQ(h.expectedDiagnostics.size(), 2u);
    EXPECT_TRUE(h.expectedDiagnostics[0].isError);
    EXPECT_EQ(h.expectedDiagnostics[0].code, "C1008");
    EXPECT_EQ(h.expectedDiagnostics[0].line, 12);
    EXPECT_FALSE(h.expectedDiagnostics[1].isError);
    EXPECT_EQ(h.expectFailTargets.at("glslf:110"), "integer samplers need 1.30");
    EXPECT_EQ(h.expectFail, "(no reason given)");
}

TEST(CorpusHeader, ReportsWhatItCannotRead) {
    cgc::test::CorpusHeader h = parseCorpusHeader("//! vertexx main_v\n"
                                                  "//! variant DEBUG\n"
                                                  "//! error: vertex main_v C1008\n"
                                                  "//! error: geometry main_g C1008 3\n"
                                                  "//! fragment\n",
                                                  HeaderSyntax::CgComments);
    ASSERT_EQ(h.problems.size(), 5u);
    EXPECT_NE(h.problems[0].find("line 1: unknown directive 'vertexx'"), std::string::npos);
    EXPECT_NE(h.problems[1].find("line 2:"), std::string::npos);
    EXPECT_TRUE(h.vertexEntries.empty() && h.fragmentEntries.empty() && h.variants.empty());
}

TEST(CorpusHeader, ReadsTheRenderedChecks) {
    cgc::test::CorpusHeader h =
        parseCorpusHeader("// expect: 9 9 9 9   (an ordinary comment: not a directive)\n"
                          "//! expect: 0.25 0.5 -1 1\n"
                          "//! tol: 2e-3\n"
                          "//! set: k=1,2 m=3\n"
                          "//! texture: g=1d-gradient\n"
                          "//! texture: t=data:texels4x2.pfm\n"
                          "//! probe: 3,7\n"
                          "//! render: spirv\n"
                          "//! refuse: glslf-110 C3501\n"
                          "//! refuse: spirvv C3502\n",
                          HeaderSyntax::CgComments);
    EXPECT_TRUE(h.problems.empty()) << h.problems.front();
    EXPECT_EQ(h.expectRgba, (std::vector<double>{0.25, 0.5, -1, 1}));
    EXPECT_DOUBLE_EQ(h.tolerance, 2e-3);
    EXPECT_EQ(h.uniformSets, (std::vector<std::string>{"k=1,2", "m=3"}));
    EXPECT_EQ(h.textures, (std::vector<std::string>{"g=1d-gradient", "t=data:texels4x2.pfm"}));
    EXPECT_EQ(h.probe, "3,7");
    EXPECT_EQ(h.render, "spirv");
    EXPECT_EQ(h.refusals.at("glslf-110"), "C3501");
    EXPECT_EQ(h.refusals.at("spirvv"), "C3502");

    cgc::test::CorpusHeader d =
        parseCorpusHeader("//! expect: 1 1 1 1\n", HeaderSyntax::CgComments);
    EXPECT_DOUBLE_EQ(d.tolerance, 1e-4);
    EXPECT_EQ(d.probe, "4,4");
    EXPECT_EQ(d.render, "");
}

TEST(CorpusHeader, ReportsBadRenderedChecks) {
    cgc::test::CorpusHeader h = parseCorpusHeader("//! expect: 1 1 1\n"
                                                  "//! expect: 1 1 1 1 x\n"
                                                  "//! tol: small\n"
                                                  "//! texture: gradient\n"
                                                  "//! probe: 4\n"
                                                  "//! render: maybe\n"
                                                  "//! refuse: glslf-110\n",
                                                  HeaderSyntax::CgComments);
    EXPECT_EQ(h.problems.size(), 7u);
    EXPECT_TRUE(h.expectRgba.empty());
}

TEST(CorpusHeader, VariantsNameSnapshotFiles) {
    cgc::test::CorpusHeader none = parseCorpusHeader("//! vertex v\n", HeaderSyntax::CgComments);
    ASSERT_EQ(none.variantsOrDefault().size(), 1u);
    EXPECT_EQ(cgc::test::variantSlug(none.variantsOrDefault()[0]), "");
    EXPECT_EQ(cgc::test::variantLabel({}), " (no -D)");
    cgc::test::CorpusHeader h = parseCorpusHeader(
        "//! variant -DSHADOW_MASK=1 -DCURVATURE -DSHRINK=0.35\n", HeaderSyntax::CgComments);
    ASSERT_EQ(h.variants.size(), 1u);
    EXPECT_EQ(cgc::test::variantSlug(h.variants[0]), "SHADOW_MASK-1+CURVATURE+SHRINK-0_35");
    EXPECT_EQ(cgc::test::variantLabel(h.variants[0]), " -DSHADOW_MASK=1 -DCURVATURE -DSHRINK=0.35");
}

} // namespace
