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

}  // namespace unpile::test
