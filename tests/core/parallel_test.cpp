// The one parallel loop: every index exactly once, at most the threads asked
// for, exceptions reach the caller, per-thread state is built once per thread.
#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace unpile {
namespace {

// The threads that ran body while `threads` were allowed, each index exactly once.
std::set<std::thread::id> runAll(int count, int threads) {
  std::vector<int> visits(count, 0);
  std::set<std::thread::id> workers;
  std::mutex mutex;
  parallelFor(count, threads, [&](int i) {
    ++visits[i];  // one slot per index: no two bodies share one
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // give other threads a chance to join
    const std::lock_guard<std::mutex> lock(mutex);
    workers.insert(std::this_thread::get_id());
  });
  for (int i = 0; i < count; ++i) EXPECT_EQ(visits[i], 1) << i;
  return workers;
}

TEST(ParallelFor, EveryIndexOnceWithAtMostTheThreadsAsked) {
  EXPECT_EQ(runAll(50, 1), std::set<std::thread::id>{std::this_thread::get_id()});
  EXPECT_LE(runAll(200, 2).size(), 2u);
  EXPECT_LE(runAll(200, 7).size(), 7u);
  EXPECT_LE(runAll(200, 0).size(), std::max(1u, std::thread::hardware_concurrency()));
  parallelFor(0, 2, [](int) { FAIL() << "no index to run"; });
}

TEST(ParallelFor, AnExceptionReachesTheCaller) {
  for (int threads : {1, 2})
    EXPECT_THROW(parallelFor(100, threads,
                             [](int i) {
                               if (i == 37) throw std::runtime_error("body failed");
                             }),
                 std::runtime_error);
}

TEST(ParallelFor, StateIsMadeOncePerThreadAndReused) {
  for (int threads : {1, 2, 7}) {
    std::atomic<int> made{0};
    std::vector<int> owner(300, -1);
    parallelFor(
        300, threads, [&] { return made++; },
        [&](int& state, int i) {
          owner[i] = state;
          std::this_thread::sleep_for(std::chrono::microseconds(100));
        });
    EXPECT_GE(made.load(), 1);
    EXPECT_LE(made.load(), threads);
    for (int o : owner) EXPECT_TRUE(o >= 0 && o < made.load());
  }
}

}  // namespace
}  // namespace unpile
