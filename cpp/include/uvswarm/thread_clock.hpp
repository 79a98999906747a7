#pragma once
/// @file thread_clock.hpp
/// @brief CPU time of the calling thread [µs] (CLOCK_THREAD_CPUTIME_ID): the planning-time
/// metric. Wall time (steady_clock) of a ~50 µs planner call includes every preemption of the
/// thread; on a loaded 2-core machine the scheduler's 4 ms time slices turned a few calls per
/// run into 12-28 ms "outliers" (exact multiples of 4 ms) that dominated the mean and max
/// (docs/algorithm.md, "Reporting, figures and replay"). Thread CPU time counts only the
/// planner's own work.
#include <ctime>

namespace uvswarm {

/// Thread CPU time [µs]; falls back to process CPU time (std::clock) where the POSIX
/// per-thread clock is unavailable.
inline double thread_cpu_time_us() noexcept {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0) {
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
  }
#endif
  return static_cast<double>(std::clock()) * (1e6 / CLOCKS_PER_SEC);
}

}  // namespace uvswarm
