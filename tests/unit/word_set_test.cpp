// The parser's compile-time word sets (src/frontend/parser_impl.h): members found, every near
// miss (same initial, same length, a prefix, a longer word, another case) not, duplicates
// and empty words dropped, and the sets the parser asks (isKeyword, reservedKind) agreeing
// with their word lists.
#include "frontend/parser_impl.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace {

using cgc::parser_detail::WordSet;

constexpr WordSet<6> kSample("in inout int  if in interface");

// Built by the compiler: the set is usable in constant expressions.
static_assert(kSample.count("inout") == 1);
static_assert(kSample.count("inou") == 0);

TEST(WordSet, FindsEveryMemberAndNoNearMiss) {
    for (std::string_view w : {"in", "inout", "int", "if", "interface"})
        EXPECT_EQ(kSample.count(w), 1u) << w;
    for (std::string_view w : {"", "i", "inn", "ina", "IN", "In", "ints", "inouts", "iff", "of",
                               "interfac", "interfaces", "f", "x", "\x80n"})
        EXPECT_EQ(kSample.count(w), 0u) << w;
}

TEST(WordSet, WordsOfEveryInitialAndLength) {
    // A word per initial across the ASCII range, and lengths up to and past the length bits.
    constexpr WordSet<8> set("a zz ZZZ _x ~ 0123456789 "
                             "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
                             "aaaaaaaaaaaaaaaaaaaa a"); // 70 a
    for (std::string_view w : {"a", "zz", "ZZZ", "_x", "~", "0123456789"})
        EXPECT_EQ(set.count(w), 1u) << w;
    EXPECT_EQ(set.count(std::string(70, 'a')), 1u);
    EXPECT_EQ(set.count(std::string(69, 'a')), 0u); // shares the last length bit
    EXPECT_EQ(set.count(std::string(71, 'a')), 0u);
    for (std::string_view w : {"b", "z", "ZZ", "_", "~~", "012345678"})
        EXPECT_EQ(set.count(w), 0u) << w;
}

TEST(WordSet, ParserSetsMatchTheirLists) {
    using cgc::parser_detail::isKeyword;
    using cgc::parser_detail::Reserved;
    using cgc::parser_detail::reservedKind;
    for (std::string_view w : {"if", "else", "discard", "register", "packed", "true", "false"})
        EXPECT_TRUE(isKeyword(w)) << w;
    for (std::string_view w : {"float", "main", "switch", "i", "iff", "registers"})
        EXPECT_FALSE(isKeyword(w)) << w;
    EXPECT_EQ(reservedKind("switch"), Reserved::Unsupported);
    EXPECT_EQ(reservedKind("column_major"), Reserved::Unsupported);
    EXPECT_EQ(reservedKind("technique"), Reserved::CgFX);
    EXPECT_EQ(reservedKind("stateblock_state"), Reserved::CgFX);
    EXPECT_EQ(reservedKind("techniques"), Reserved::No);
    EXPECT_EQ(reservedKind("float4"), Reserved::No);
}

} // namespace
