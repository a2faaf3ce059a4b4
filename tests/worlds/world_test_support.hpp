#pragma once
// Shared by the worlds tests: seeded random support matrices and the brute-force
// reference, the normalised distribution over all 2^(N(N-1)) worlds filtered by
// eq. 5.20 written out triple by triple.
#include <unpile/core/random.hpp>
#include <unpile/worlds/support_marginals.hpp>

#include <cstdint>
#include <vector>

namespace unpile::test {

inline SupportMatrix randomSupportMatrix(int n, std::uint64_t seed) {
  Random random(seed);
  SupportMatrix m(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) m(i, j) = random.uniform(0.02, 0.98);
  return m;
}

// P(SUPP(i, j) | consistent) by summing eq. 5.19 over every world of all 2^eta
// that is transitive over distinct triples, normalised as eqs. 5.21-5.22.
inline std::vector<double> bruteForceMarginals(const SupportMatrix& m) {
  const int n = m.n;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) pairs.emplace_back(i, j);
  std::vector<double> mass(static_cast<std::size_t>(n) * n, 0.0);
  double total = 0.0;
  std::vector<std::vector<bool>> s(n, std::vector<bool>(n, false));
  for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << pairs.size()); ++bits) {
    double joint = 1.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [i, j] = pairs[k];
      s[i][j] = (bits >> k) & 1U;
      joint *= s[i][j] ? m(i, j) : 1.0 - m(i, j);
    }
    bool consistent = true;
    for (int x = 0; x < n && consistent; ++x)
      for (int y = 0; y < n && consistent; ++y)
        for (int z = 0; z < n && consistent; ++z)
          if (x != y && y != z && x != z && s[x][y] && s[y][z] && !s[x][z]) consistent = false;
    if (!consistent) continue;
    total += joint;
    for (const auto& [i, j] : pairs)
      if (s[i][j]) mass[static_cast<std::size_t>(i) * n + j] += joint;
  }
  for (double& v : mass) v /= total;
  return mass;
}

// P(SUPP(i, j) | consistent) for N = 2..7 one world at a time, independently of
// the sets exactWorlds sums: every consistent world of the first N-1 objects
// (consistentWorlds) extended by every way to add the last, l, that keeps eq. 5.20
// (its supporters closed downwards, the objects it supports closed upwards, every
// supporter supporting every supported object other than itself).
inline std::vector<double> worldByWorldMarginals(const SupportMatrix& m) {
  const int n = m.n, l = n - 1;
  std::vector<double> mass(static_cast<std::size_t>(n) * n, 0.0);
  double total = 0.0;
  const auto holds = [](std::uint64_t set, int j) { return ((set >> j) & 1U) != 0; };
  for (const World& w : consistentWorlds(l)) {
    std::vector<std::uint64_t> supporters(l, 0);
    double prefix = 1.0;  // eq. 5.19 over the pairs of the first N-1
    for (int i = 0; i < l; ++i)
      for (int j = 0; j < l; ++j)
        if (i != j) {
          prefix *= w.supports(i, j) ? m(i, j) : 1.0 - m(i, j);
          if (w.supports(i, j)) supporters[j] |= std::uint64_t{1} << i;
        }
    const auto closed = [&](std::uint64_t set, const std::vector<std::uint64_t>& next) {
      for (int y = 0; y < l; ++y)
        if (holds(set, y) && (next[y] & ~set)) return false;
      return true;
    };
    double extensions = 0.0;
    for (std::uint64_t down = 0; down < (std::uint64_t{1} << l); ++down) {
      if (!closed(down, supporters)) continue;
      for (std::uint64_t up = 0; up < (std::uint64_t{1} << l); ++up) {
        if (!closed(up, w.supported)) continue;
        bool consistent = true;
        for (int d = 0; d < l; ++d)
          if (holds(down, d) && (up & ~(w.supported[d] | std::uint64_t{1} << d))) consistent = false;
        if (!consistent) continue;
        double joint = prefix;
        for (int y = 0; y < l; ++y) {
          joint *= holds(down, y) ? m(y, l) : 1.0 - m(y, l);
          joint *= holds(up, y) ? m(l, y) : 1.0 - m(l, y);
        }
        for (int y = 0; y < l; ++y) {
          if (holds(down, y)) mass[static_cast<std::size_t>(y) * n + l] += joint;
          if (holds(up, y)) mass[static_cast<std::size_t>(l) * n + y] += joint;
        }
        extensions += joint;
      }
    }
    for (int i = 0; i < l; ++i)
      for (int j = 0; j < l; ++j)
        if (i != j && w.supports(i, j)) mass[static_cast<std::size_t>(i) * n + j] += extensions;
    total += extensions;
  }
  for (double& v : mass) v /= total;
  return mass;
}

}  // namespace unpile::test
