#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "routegraph/model/flat_index_map.hpp"

using routegraph::model::FlatIndexMap;

TEST(FlatIndexMap, InsertsOnceAndFindsWhatWasInserted) {
  FlatIndexMap map;
  EXPECT_EQ(map.find(7), nullptr);  // empty: no array yet
  auto [first, added] = map.try_emplace(7, 1);
  EXPECT_TRUE(added);
  EXPECT_EQ(first, 1u);
  auto [again, added_again] = map.try_emplace(7, 2);
  EXPECT_FALSE(added_again);
  EXPECT_EQ(again, 1u);  // the stored value, not the offered one
  again = 5;             // the reference writes through
  ASSERT_NE(map.find(7), nullptr);
  EXPECT_EQ(*map.find(7), 5u);
  EXPECT_EQ(map.size(), 1u);
}

TEST(FlatIndexMap, EveryKeyIsValidZeroAndAllOnesIncluded) {
  FlatIndexMap map;
  map.try_emplace(0, 10);
  map.try_emplace(~std::uint64_t{0}, 20);
  ASSERT_NE(map.find(0), nullptr);
  ASSERT_NE(map.find(~std::uint64_t{0}), nullptr);
  EXPECT_EQ(*map.find(0), 10u);
  EXPECT_EQ(*map.find(~std::uint64_t{0}), 20u);
  EXPECT_EQ(map.find(1), nullptr);
}

// Against std::unordered_map through many growths, with keys shaped like the importers' (pairs
// of indices packed into 64 bits, and hashed grid cells).
TEST(FlatIndexMap, AgreesWithUnorderedMapThroughGrowth) {
  FlatIndexMap map;
  std::unordered_map<std::uint64_t, std::uint32_t> reference;
  std::mt19937_64 random(3);
  for (std::uint32_t i = 0; i < 200'000; ++i) {
    const std::uint64_t a = random() % 5000, b = random() % 5000;
    const std::uint64_t key = i % 2 ? (a << 32 | b) : random();
    const bool added = map.try_emplace(key, i).second;
    EXPECT_EQ(added, reference.try_emplace(key, i).second);
  }
  EXPECT_EQ(map.size(), reference.size());
  for (const auto& [key, value] : reference) {
    const std::uint32_t* found = map.find(key);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(*found, value);
  }
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t key = random();
    EXPECT_EQ(map.find(key) != nullptr, reference.count(key) == 1);
  }
  map.clear();
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.find(reference.begin()->first), nullptr);
}
