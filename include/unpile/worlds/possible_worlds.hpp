#pragma once
// Possible worlds of support relations between N detected objects (thesis §5.3.3).
// A world assigns true or false to SUPP(X, Y), "X supports Y", for every ordered
// pair X != Y: eta = N(N-1) binary variables (eq. 5.18), q = 2^eta worlds. A world
// is consistent when it is transitive over distinct triples (eq. 5.20):
// SUPP(X, Y) and SUPP(Y, Z) imply SUPP(X, Z) for X, Y, Z distinct, so X and Y may
// support each other (thesis Fig. 5.4a-b). Adding the diagonal makes a consistent
// world a preorder, so the consistent worlds are counted by OEIS A000798:
// 29, 355, 6942, 209527 for N = 3..6 (Table 5.2), 9535241 and 642779354 for 7, 8.
#include <cstdint>
#include <vector>

namespace unpile {

// Worlds are held as bit rows: bit j of supported[i] is SUPP(i, j).
inline constexpr int kMaxWorldObjects = 64;
// The largest N whose consistent worlds are enumerated (counted or summed exactly).
inline constexpr int kMaxExactObjects = 8;

struct World {
  std::vector<std::uint64_t> supported;  // supported[i]: the objects i supports

  explicit World(int n = 0) : supported(n, 0) {}
  int size() const { return static_cast<int>(supported.size()); }
  bool supports(int i, int j) const { return (supported[i] >> j) & 1U; }
  void set(int i, int j, bool value);
  // The cost of removing i in this world (eq. 5.23): how many objects i supports.
  int cost(int i) const;
};

// Transitive over distinct triples (eq. 5.20); O(N^2) word operations.
bool isConsistent(const World& world);

// 2^(N(N-1)), for N <= 8 (N(N-1) <= 56 bits).
std::uint64_t allWorldCount(int n);
// The consistent worlds of N <= kMaxExactObjects objects, counted by enumerating
// them (backtracking that inserts one object at a time into a consistent world of
// the others, so no inconsistent world is ever built).
std::uint64_t consistentWorldCount(int n);
// Every consistent world of N objects, in the enumeration's order (for small N:
// N = 6 is already 209527 worlds).
std::vector<World> consistentWorlds(int n);

}  // namespace unpile
