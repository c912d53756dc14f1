// base/pointer_set.h against the standard containers: random inserts, erases and lookups
// (erase's backward shift is where an open-addressing table goes wrong), growth, clear and
// the map's values.
#include "base/pointer_set.h"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>
#include <unordered_set>
#include <vector>

using namespace cgc;

namespace {

struct Node {
    int payload = 0;
};

TEST(PointerSet, MatchesUnorderedSetUnderRandomInsertsAndErases) {
    // Keys from one array: adjacent addresses, the case the hash has to spread.
    std::vector<Node> nodes(600);
    std::mt19937 rng(12345);
    PointerSet<Node> set;
    std::unordered_set<const Node*> reference;
    for (int step = 0; step < 50000; ++step) {
        const Node* key = &nodes[rng() % nodes.size()];
        switch (rng() % 3) {
        case 0:
            ASSERT_EQ(set.insert(key), reference.insert(key).second) << "step " << step;
            break;
        case 1:
            ASSERT_EQ(set.erase(key), reference.erase(key) == 1) << "step " << step;
            break;
        default:
            ASSERT_EQ(set.contains(key), reference.count(key) == 1) << "step " << step;
        }
        ASSERT_EQ(set.size(), reference.size());
    }
    for (const Node& n : nodes) EXPECT_EQ(set.contains(&n), reference.count(&n) == 1);
}

TEST(PointerSet, ScopedInsertAndEraseLeavesItEmpty) {
    // The verifier's use: a scope's values go in, and all come out when it closes.
    std::vector<Node> nodes(1000);
    PointerSet<Node> set;
    set.reserve(10);
    for (const Node& n : nodes) EXPECT_TRUE(set.insert(&n));
    EXPECT_FALSE(set.insert(&nodes[17]));
    EXPECT_EQ(set.size(), 1000u);
    for (size_t i = 0; i < nodes.size(); i += 2) EXPECT_TRUE(set.erase(&nodes[i]));
    for (size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(set.contains(&nodes[i]), i % 2 == 1) << i;
    for (size_t i = 1; i < nodes.size(); i += 2) EXPECT_TRUE(set.erase(&nodes[i]));
    EXPECT_TRUE(set.empty());
    EXPECT_FALSE(set.erase(&nodes[3]));
    for (const Node& n : nodes) EXPECT_FALSE(set.contains(&n));
}

TEST(PointerSet, ClearKeepsItUsable) {
    std::vector<Node> nodes(40);
    PointerSet<Node> set;
    EXPECT_FALSE(set.contains(&nodes[0])); // empty table: no slots yet
    EXPECT_FALSE(set.erase(&nodes[0]));
    for (const Node& n : nodes) set.insert(&n);
    set.clear();
    EXPECT_EQ(set.size(), 0u);
    EXPECT_FALSE(set.contains(&nodes[5]));
    EXPECT_TRUE(set.insert(&nodes[5]));
    EXPECT_EQ(set.count(&nodes[5]), 1u);
}

TEST(PointerMap, MatchesUnorderedMap) {
    std::vector<Node> nodes(300);
    std::mt19937 rng(777);
    PointerMap<Node, size_t> map;
    std::unordered_map<const Node*, size_t> reference;
    for (int step = 0; step < 20000; ++step) {
        const Node* key = &nodes[rng() % nodes.size()];
        size_t value = rng();
        switch (rng() % 4) {
        case 0:
            ASSERT_EQ(map.emplace(key, value), reference.emplace(key, value).second);
            break;
        case 1:
            ASSERT_EQ(map.erase(key), reference.erase(key) == 1);
            break;
        case 2:
            map[key] += value;
            reference[key] += value;
            break;
        default: {
            const size_t* got = map.find(key);
            auto want = reference.find(key);
            ASSERT_EQ(got != nullptr, want != reference.end()) << "step " << step;
            if (got) {
                ASSERT_EQ(*got, want->second) << "step " << step;
            }
        }
        }
        ASSERT_EQ(map.size(), reference.size());
    }
}

} // namespace
