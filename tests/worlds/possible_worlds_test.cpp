// Consistent possible worlds (thesis §5.3.3): Table 5.2's counts, and the
// backtracking enumeration against a brute-force filter of all 2^(N(N-1)) worlds.
#include <unpile/worlds/possible_worlds.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

namespace unpile {
namespace {

// Eq. 5.20 over distinct triples, written out as the thesis states it (the
// independent judge of isConsistent and of the enumeration).
bool transitiveOverDistinctTriples(const World& w) {
  const int n = w.size();
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        if (x != y && y != z && x != z && w.supports(x, y) && w.supports(y, z) && !w.supports(x, z)) return false;
  return true;
}

// World number `bits` of the 2^(N(N-1)): bit k is the k-th ordered pair.
World worldFromBits(int n, std::uint64_t bits) {
  World w(n);
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) w.set(i, j, (bits >> k++) & 1U);
  return w;
}

TEST(PossibleWorlds, CountsOfTable52) {
  EXPECT_EQ(consistentWorldCount(3), 29u);
  EXPECT_EQ(consistentWorldCount(4), 355u);
  EXPECT_EQ(consistentWorldCount(5), 6942u);
  EXPECT_EQ(consistentWorldCount(6), 209527u);
  EXPECT_EQ(allWorldCount(3), 64u);
  EXPECT_EQ(allWorldCount(4), 4096u);
  EXPECT_EQ(allWorldCount(5), 1048576u);
  EXPECT_EQ(allWorldCount(6), 1073741824u);
}

// Beyond the table: OEIS A000798 (preorders, i.e. topologies, on N labelled points).
TEST(PossibleWorlds, CountsToEightAreTheNumbersOfPreorders) {
  EXPECT_EQ(consistentWorldCount(0), 1u);
  EXPECT_EQ(consistentWorldCount(1), 1u);
  EXPECT_EQ(consistentWorldCount(2), 4u);
  EXPECT_EQ(consistentWorldCount(7), 9535241u);
  EXPECT_EQ(consistentWorldCount(8), 642779354u);
}

TEST(PossibleWorlds, EnumerationEqualsBruteForceFilter) {
  for (int n = 2; n <= 4; ++n) {
    std::set<std::vector<std::uint64_t>> brute;
    for (std::uint64_t bits = 0; bits < allWorldCount(n); ++bits) {
      const World w = worldFromBits(n, bits);
      const bool consistent = transitiveOverDistinctTriples(w);
      ASSERT_EQ(isConsistent(w), consistent) << "N = " << n << ", world " << bits;
      if (consistent) brute.insert(w.supported);
    }
    std::set<std::vector<std::uint64_t>> enumerated;
    for (const World& w : consistentWorlds(n)) EXPECT_TRUE(enumerated.insert(w.supported).second) << "a repeat";
    EXPECT_EQ(enumerated, brute) << "N = " << n;
    EXPECT_EQ(consistentWorldCount(n), brute.size());
  }
}

TEST(PossibleWorlds, EveryEnumeratedWorldOfSixIsConsistent) {
  const std::vector<World> worlds = consistentWorlds(6);
  ASSERT_EQ(worlds.size(), 209527u);
  for (std::size_t k = 0; k < worlds.size(); k += 97) EXPECT_TRUE(transitiveOverDistinctTriples(worlds[k]));
}

// Fig. 5.7: (b) is consistent, removing A, B, C, D costs 3, 2, 0, 1 (eq. 5.23);
// (c) is not, SUPP(A, B) and SUPP(B, D) hold but SUPP(A, D) does not.
TEST(PossibleWorlds, FigureSevenExamples) {
  enum { A, B, C, D };
  World b(4);
  for (auto [x, y] : {std::pair{A, B}, {A, C}, {A, D}, {B, C}, {B, D}, {D, C}}) b.set(x, y, true);
  EXPECT_TRUE(isConsistent(b));
  EXPECT_EQ(b.cost(A), 3);
  EXPECT_EQ(b.cost(B), 2);
  EXPECT_EQ(b.cost(C), 0);
  EXPECT_EQ(b.cost(D), 1);
  World c(4);
  c.set(A, B, true);
  c.set(B, D, true);
  EXPECT_FALSE(isConsistent(c));
  c.set(A, D, true);
  EXPECT_TRUE(isConsistent(c));
}

// Mutual support (Fig. 5.4a-b) is allowed: SUPP(X, Y) and SUPP(Y, X) ask nothing of SUPP(X, X).
TEST(PossibleWorlds, MutualSupportIsConsistent) {
  World w(3);
  w.set(0, 1, true);
  w.set(1, 0, true);
  EXPECT_TRUE(isConsistent(w));
  w.set(1, 2, true);  // 0 supports 1 supports 2: 0 must support 2
  EXPECT_FALSE(isConsistent(w));
  w.set(0, 2, true);
  EXPECT_TRUE(isConsistent(w));
}

TEST(PossibleWorlds, SizesBeyondTheExactLimitAreRefused) {
  EXPECT_THROW(consistentWorldCount(kMaxExactObjects + 1), std::invalid_argument);
  EXPECT_THROW(allWorldCount(-1), std::invalid_argument);
}

}  // namespace
}  // namespace unpile
