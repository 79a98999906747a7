// Simulator step profile without Python (issue 10): a random field of N UAVF drones at a given
// area per drone, stepped for a few steps with the per-phase timers on; prints microseconds
// per drone-step per phase. A target for perf (the module is stripped, this executable is not):
//   cmake -DUVSWARM_BUILD_BENCH=ON ... && perf record ./build/.../bench_step 1000 20 400 1
// Arguments: N steps area_per_drone_m2 threads predictor pred_err (defaults 1000 20 400 1 intent
// 0: the predictor every Python entry point passes, simulate.DEFAULT_PREDICTOR, its tracks are
// IMM; pred_err 1 records prediction errors as simulate() does by default, which turns the
// horizon thinning off).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "uvswarm/simulator.hpp"

using namespace uvswarm;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 20;
  const double area = argc > 3 ? std::atof(argv[3]) : 400.0;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const char* predictor = argc > 5 ? argv[5] : "intent";
  // 6th argument 1: record prediction errors (the Python simulate() default; no thinning)
  const bool pred_err = argc > 6 && std::atoi(argv[6]) != 0;
  const double side = std::sqrt(n * area);
  std::mt19937_64 rng(static_cast<unsigned long>(n));
  std::uniform_real_distribution<double> u(0.0, side);
  SimConfig c;
  c.planner = "uavf";
  c.predictor = predictor;
  c.t_max_s = steps * c.dt_s;
  c.threads = threads;
  c.record_prediction_errors = pred_err;
  c.profile_phases = true;
  c.bounds_min_m = Vec2(-50.0, -50.0);
  c.bounds_max_m = Vec2(side + 50.0, side + 50.0);
  for (int i = 0; i < n; ++i) {
    DroneConfig d;
    d.id = i;
    d.start_m = Vec2(u(rng), u(rng));
    d.goal_m = Vec2(u(rng), u(rng));
    if ((d.goal_m - d.start_m).norm() < 5.0) d.goal_m = d.start_m + Vec2(5.0, 5.0);
    const Vec2 g = d.goal_m - d.start_m;
    d.heading0_rad = std::atan2(g.y(), g.x());
    d.v0_mps = 3.0;
    c.drones.push_back(d);
  }
  const SimResult r = run_simulation(c);
  const double ds = double(n) * double(steps);
  std::printf("N=%d steps=%d area=%.0f threads=%d predictor=%s pred_err=%d: %.1f us/drone-step "
              "wall\n", n, steps, area, threads, predictor, int(pred_err), 1e6 * r.wall_time_s / ds);
  const auto skipped = r.counters.find("horizons_skipped");  // thin_far_horizons (issue 10)
  if (skipped != r.counters.end())
    std::printf("  horizons skipped per drone-step: %.2f\n", double(skipped->second) / ds);
  for (const auto& kv : r.counters)
    if (kv.first.rfind("prof_ns_", 0) == 0)
      std::printf("  %-12s %8.1f us\n", kv.first.c_str() + 8, 1e-3 * double(kv.second) / ds);
  return 0;
}
