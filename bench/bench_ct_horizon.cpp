// CPU time of the IMM CT mode's horizon (issue 10): the generic unscented horizon of
// horizon.hpp with the CT flow against ct_mode_position_horizon (ct_horizon.hpp) with libm's
// sines and cosines (bitwise the same result), on random tracks, 31 samples at 0.1 s (the
// simulator's 3 s horizon). Thread
// CPU time, so a loaded machine inflates both alike; prints µs per track and the ratio.
//   ./build/dev/bench_ct_horizon [tracks]
#include <cstdio>
#include <cstdlib>
#include <random>

#include "uvswarm/ct_horizon.hpp"
#include "uvswarm/ct_reach.hpp"
#include "uvswarm/ct_horizon_generic.hpp"
#include "uvswarm/horizon.hpp"
#include "uvswarm/imm.hpp"
#include "uvswarm/thread_clock.hpp"

using namespace uvswarm;

int main(int argc, char** argv) {
  const int n_tracks = argc > 1 ? std::atoi(argv[1]) : 2000;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec7> xs;
  std::vector<Mat7> Ps;
  for (int t = 0; t < n_tracks; ++t) {
    Vec7 x;
    for (int i = 0; i < 7; ++i) x(i) = 3.0 * g(rng);
    x(6) = 0.3 * g(rng);
    Mat7 A;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) A(i, j) = 0.3 * g(rng);
    if (t % 2 == 1) {  // half the tracks like the simulator's far UV-only ones: the turn rate
      A.row(6) *= 0.05;  // weakly correlated with the rest, its own sigma about 1 rad/s
      A(6, 6) = 1.0;
    }
    xs.push_back(x);
    Ps.push_back(symmetrised(Mat7(A * A.transpose() + 0.01 * Mat7::Identity())));
  }
  const double f_a = std::exp(-0.2), f_w = std::exp(-0.2), dt = 0.1;
  const std::size_t n = 31;
  std::vector<Vec2> m, v;
  std::vector<Mat2> c;
  double sink = 0.0;
  const double t0 = thread_cpu_time_us();
  for (int t = 0; t < n_tracks; ++t) {
    ct_mode_position_horizon_generic(xs[t], Ps[t], f_a, f_w, dt, n, m, c, v);
    sink += m.back().x();
  }
  const double t1 = thread_cpu_time_us();
  for (int t = 0; t < n_tracks; ++t) {
    ct_mode_position_horizon(xs[t], Ps[t], f_a, f_w, dt, n, m, c, v);
    sink -= m.back().x();
  }
  const double t2 = thread_cpu_time_us();
  std::vector<CtSampleBound> bounds;  // the envelope's CT mode (ct_reach.hpp, fifth pass)
  CtReachScale scale;
  for (int t = 0; t < n_tracks; ++t) {
    if (ct_mode_bounds(xs[t], Ps[t], 0.3, 2.0, f_a, f_w, dt, n, HUGE_VAL, bounds, scale))
      sink += bounds.back().slack_m2;
  }
  const double t3 = thread_cpu_time_us();
  for (int t = 0; t < n_tracks; ++t) {
    if (ct_mode_bounds(xs[t], Ps[t], 0.3, 2.0, f_a, f_w, dt, n, kCtExactPairRotation, bounds, scale))
      sink += bounds.back().slack_m2;
  }
  const double t4 = thread_cpu_time_us();
  const double a = (t1 - t0) / n_tracks, b = (t2 - t1) / n_tracks, e = (t3 - t2) / n_tracks;
  const double x = (t4 - t3) / n_tracks;
  std::printf("CT horizon, 31 samples, CPU per track: generic %.2f us, SoA %.2f us (%.2fx); "
              "its bound (ct_mode_bounds): every pair by Taylor %.2f us, with exact pairs "
              "%.2f us [sink %g]\n", a, b, a / b, e, x, sink);
  return 0;
}
