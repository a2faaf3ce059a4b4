#include <unpile/worlds/possible_worlds.hpp>

#include "insertion_internal.hpp"
#include "last_two_internal.hpp"

#include <bit>
#include <stdexcept>
#include <string>

namespace unpile {

using worlds_internal::forEachInsertion;
using worlds_internal::InsertionPairs;
using worlds_internal::Relation;

void World::set(int i, int j, bool value) {
  const std::uint64_t bit = std::uint64_t{1} << j;
  supported[i] = value ? supported[i] | bit : supported[i] & ~bit;
}

int World::cost(int i) const { return std::popcount(supported[i]); }

bool isConsistent(const World& world) {
  const int n = world.size();
  for (int x = 0; x < n; ++x) {
    if ((world.supported[x] >> x) & 1U) throw std::invalid_argument("a world holds no SUPP(X, X)");
    for (std::uint64_t m = world.supported[x]; m; m &= m - 1) {
      const int y = std::countr_zero(m);
      // SUPP(x, y) and SUPP(y, z), z != x, must give SUPP(x, z).
      const std::uint64_t through_y = world.supported[y] & ~(std::uint64_t{1} << x);
      if (through_y & ~world.supported[x]) return false;
    }
  }
  return true;
}

namespace {

void checkExactSize(int n) {
  if (n < 0 || n > kMaxExactObjects)
    throw std::invalid_argument("consistent worlds are enumerated for 0 to " + std::to_string(kMaxExactObjects) +
                                " objects, not " + std::to_string(n));
}

// The last two objects together (last_two_internal.hpp): each insertion of the
// first goes with a set of the second's under each relation between the two.
std::uint64_t countLastTwo(const Relation& r, int k) {
  const InsertionPairs c(r, k);
  std::uint64_t count = 0;
  for (int x = 0; x < c.size(); ++x)
    count += c.unrelated(x).count() + c.aSupportsB(x).count() + c.bSupportsA(x).count() + 1;
  return count;
}

std::uint64_t countFrom(const Relation& r, int k, int n) {
  if (k + 2 == n) return countLastTwo(r, k);
  std::uint64_t count = 0;
  forEachInsertion(r, k, [&](std::uint64_t D, std::uint64_t U) {
    Relation next = r;
    next.insert(k, D, U);
    count += countFrom(next, k + 1, n);
  });
  return count;
}

void listFrom(const Relation& r, int k, int n, std::vector<World>& worlds) {
  if (k == n) {
    World& w = worlds.emplace_back(n);
    for (int i = 0; i < n; ++i) w.supported[i] = r.supported[i];
    return;
  }
  forEachInsertion(r, k, [&](std::uint64_t D, std::uint64_t U) {
    Relation next = r;
    next.insert(k, D, U);
    listFrom(next, k + 1, n, worlds);
  });
}

}  // namespace

std::uint64_t allWorldCount(int n) {
  checkExactSize(n);
  return std::uint64_t{1} << (n * (n - 1));
}

std::uint64_t consistentWorldCount(int n) {
  checkExactSize(n);
  return n <= 1 ? 1 : countFrom(Relation{}, 0, n);
}

std::vector<World> consistentWorlds(int n) {
  checkExactSize(n);
  std::vector<World> worlds;
  listFrom(Relation{}, 0, n, worlds);
  return worlds;
}

}  // namespace unpile
