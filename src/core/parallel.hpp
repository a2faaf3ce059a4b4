#pragma once
// The one parallel loop of the library (oneTBB; private to the modules that link
// TBB::tbb). Bodies write their results into per-index slots, so the output
// does not depend on the schedule or on the number of threads.
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace unpile {
namespace parallel_detail {

// `threads` <= 0: every core; N: at most N threads.
inline tbb::task_arena threadArena(int threads) {
  return tbb::task_arena(threads > 0 ? threads : tbb::task_arena::automatic);
}

// One task per index: the loops' items (a removal, a simulated run, a row of
// rays) are coarse and uneven, and chunks of them would leave threads idle.
template <class Body>
void forEachIndex(int count, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, count, 1),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int i = r.begin(); i < r.end(); ++i) body(i);
                    },
                    tbb::simple_partitioner());
}

}  // namespace parallel_detail

// body(i) for every i in [0, count), on up to `threads` threads. The first
// exception a body throws cancels the indices not started yet and is rethrown here.
template <class Body>
void parallelFor(int count, int threads, const Body& body) {
  if (count <= 0) return;
  parallel_detail::threadArena(threads).execute([&] { parallel_detail::forEachIndex(count, body); });
}

// The same with one State per worker thread, made by make() when a thread first
// needs it and reused for its later indices (state that is costly to build,
// e.g. a physics world): body(state, i).
template <class Make, class Body>
void parallelFor(int count, int threads, const Make& make, const Body& body) {
  if (count <= 0) return;
  tbb::enumerable_thread_specific<decltype(make())> states(make);
  parallel_detail::threadArena(threads).execute(
      [&] { parallel_detail::forEachIndex(count, [&](int i) { body(states.local(), i); }); });
}

}  // namespace unpile
