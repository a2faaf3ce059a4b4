#include <unpile/worlds/support_marginals.hpp>

#include <unpile/core/error.hpp>

namespace unpile {

SupportMatrix SupportMatrix::submatrix(const std::vector<int>& keep) const {
  SupportMatrix s(static_cast<int>(keep.size()), 0.0);
  for (int a = 0; a < s.n; ++a)
    for (int b = 0; b < s.n; ++b) s(a, b) = (*this)(keep[a], keep[b]);
  return s;
}

void checkSupportMatrix(const SupportMatrix& m) {
  if (m.n < 0 || m.p.size() != static_cast<std::size_t>(m.n) * m.n)
    throw InputError("", "", "p", "a support matrix of " + std::to_string(m.n) + " objects needs " +
                                      std::to_string(m.n) + " x " + std::to_string(m.n) + " probabilities");
  for (int i = 0; i < m.n; ++i)
    for (int j = 0; j < m.n; ++j)
      if (i != j && !(m(i, j) >= 0.0 && m(i, j) <= 1.0))  // NaN fails both
        throw InputError("", "", "p", "P(SUPP(" + std::to_string(i) + ", " + std::to_string(j) +
                                          ")) must be a probability in [0, 1]");
}

std::string toString(WorldMethod method) { return method == WorldMethod::kExact ? "exact" : "sampled"; }

}  // namespace unpile
