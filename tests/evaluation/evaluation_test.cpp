// Held-out sets from dataset rows, and the costs each DM pays on them (thesis §5.5.4).
#include <unpile/core/error.hpp>
#include <unpile/evaluation/evaluation.hpp>

#include <gtest/gtest.h>

namespace unpile {
namespace {

// A set of three objects, A on the floor supporting B, B supporting C (and A
// supporting C through B); heights 0.2, 0.6, 1.0 in h_x / h_y.
TrainingTable stack() {
  const std::vector<std::string> ids = {"A", "B", "C"};
  const double heights[3] = {0.2, 0.6, 1.0};
  TrainingTable table;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) {
      if (x == y) continue;
      TrainingRow row;
      row.pile = "box-000001";
      row.kind = "box";
      row.x = ids[x];
      row.y = ids[y];
      row.features[0] = heights[x];
      row.features[1] = heights[y];
      row.label = x < y ? 1 : 0;
      table.rows.push_back(row);
    }
  return table;
}

TEST(HeldOutSets, GroupPairsIntoSetsWithTheirTrueCosts) {
  TrainingTable table = stack();
  const std::vector<HeldOutSet> sets = heldOutSets(table, "t.csv");
  ASSERT_EQ(sets.size(), 1u);
  const HeldOutSet& s = sets[0];
  EXPECT_EQ(s.ids, (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(s.heights, (std::vector<double>{0.2, 0.6, 1.0}));
  // Removing A costs 2 (B and C move), B costs 1, C costs 0 (eq. 5.23).
  EXPECT_EQ(s.true_cost, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(s.rows[0 * 3 + 1], 0);  // (A, B) is the first row
  EXPECT_EQ(s.rows[1 * 3 + 1], -1);
}

TEST(HeldOutSets, ASetWithoutEveryPairIsAnInputError) {
  TrainingTable table = stack();
  table.rows.pop_back();
  try {
    heldOutSets(table, "t.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box-000001 set 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5 pairs of 3 objects"), std::string::npos) << e.what();
  }
  table = stack();
  table.rows.push_back(table.rows.front());
  EXPECT_THROW(heldOutSets(table, "t.csv"), InputError);
}

}  // namespace
}  // namespace unpile
