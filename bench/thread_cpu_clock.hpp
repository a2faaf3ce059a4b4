#pragma once
// Thread CPU time, so that ratios measured inside one benchmark are not skewed
// by other processes on a busy machine.
#include <ctime>

namespace unpile::bench {

inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace unpile::bench
