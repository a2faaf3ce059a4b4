#pragma once
// CLP asserts, and so aborts the whole program, on NaN or enormous numbers in
// an LP (ClpNonLinearCost: |bound| < 1e100). Every LP is checked first; one
// that fails the check is not solved and counts as a solver failure, which the
// reports show (lp_failures, docs/format.md). Infinite bounds are written as
// +-DBL_MAX (COIN_DBL_MAX) and pass.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

namespace unpile {

inline constexpr double kLargestLpNumber = 1e30;

inline bool lpNumbersUsable(std::initializer_list<const std::vector<double>*> arrays) {
  constexpr double kInfinite = std::numeric_limits<double>::max();
  for (const std::vector<double>* numbers : arrays)
    for (const double v : *numbers)
      if (std::isnan(v) || (std::abs(v) > kLargestLpNumber && std::abs(v) != kInfinite)) return false;
  return true;
}

}  // namespace unpile
