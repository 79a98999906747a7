/// @file test_track_manager.cpp
/// @brief TrackManager: in-order equals a plain CaUkf2 run; out-of-sequence data re-filtered to
/// the in-order result; stale / old data rejected; NaN never poisons; predictions exact.
#include <algorithm>
#include <random>

#include "check_test.hpp"
#include "uvswarm/ca_model.hpp"
#include "uvswarm/track_manager.hpp"

using namespace uvswarm;

namespace {

struct Scene {
  std::vector<RangeBearingMeasurement> rb;
  std::vector<StateMessage> msgs;
};

// A neighbour on a curved path observed from a moving observer at 10 Hz, messages at 10 Hz
// stamped 0.05 s after each range measurement.
Scene make_scene(int n) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Scene s;
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k;
    const Vec2 obs(0.3 * t, 0.0);
    const Vec2 p(10.0 + 2.0 * t, 5.0 * std::sin(0.3 * t));
    const Vec2 v(2.0, 1.5 * std::cos(0.3 * t));
    const Vec2 d = p - obs;
    RangeBearingMeasurement z;
    z.id = 4;
    z.t_s = t;
    z.range_m = d.norm() + 0.2 * g(rng);
    z.range_sigma_m = 0.2;
    z.bearing_rad = std::atan2(d.y(), d.x()) + 0.01 * g(rng);
    z.bearing_sigma_rad = 0.01;
    z.observer_p_m = obs;
    s.rb.push_back(z);
    StateMessage m;
    m.sender_id = 4;
    m.timestamp_s = t + 0.05;
    m.p_m = p + Vec2(0.3 * g(rng), 0.3 * g(rng));
    m.v_mps = v + Vec2(0.1 * g(rng), 0.1 * g(rng));
    s.msgs.push_back(m);
  }
  return s;
}

double diff(const TrackEstimate& a, const TrackEstimate& b) {
  return std::max((a.x - b.x).cwiseAbs().maxCoeff(), (a.P - b.P).cwiseAbs().maxCoeff());
}

// Track manager in order == a CaUkf2 started from the same initial state.
void test_in_order_equals_filter() {
  const Scene s = make_scene(50);
  TrackManagerParams p;
  TrackManager tm(p);
  tm.update_range_bearing(s.rb[0]);
  const TrackEstimate e0 = tm.estimate(4, 0.0);
  EXPECT_NEAR(e0.x(0), s.rb[0].observer_p_m.x() + s.rb[0].range_m * std::cos(s.rb[0].bearing_rad), 1e-12);
  CaUkf2 f(e0.x, e0.P, p.q_jerk, 0.1);
  double t = 0.0;
  for (std::size_t k = 1; k < s.rb.size(); ++k) {
    tm.update_range_bearing(s.rb[k]);
    f.predict(s.rb[k].t_s - t);
    t = s.rb[k].t_s;
    const Mat2 R = Vec2(0.04, 1e-4).asDiagonal();
    f.update_range_bearing(Vec2(s.rb[k].range_m, s.rb[k].bearing_rad), R, s.rb[k].observer_p_m);
  }
  const TrackEstimate e = tm.estimate(4, t);
  EXPECT_TRUE((e.x - f.x()).cwiseAbs().maxCoeff() < 1e-12);
  EXPECT_TRUE((e.P - f.P()).cwiseAbs().maxCoeff() < 1e-12);
}

// Messages delayed by up to 0.3 s arrive after later UV measurements: re-filtering gives the
// in-order estimate exactly.
void test_out_of_sequence_reprocessing() {
  const Scene s = make_scene(60);
  TrackManager ordered, delayed;
  for (std::size_t k = 0; k < s.rb.size(); ++k) {
    ordered.update_range_bearing(s.rb[k]);
    ordered.update_state_message(s.msgs[k]);
  }
  // delivery: message k arrives after range measurement k + 3
  for (std::size_t k = 0; k < s.rb.size(); ++k) {
    delayed.update_range_bearing(s.rb[k]);
    if (k >= 3) delayed.update_state_message(s.msgs[k - 3]);
  }
  for (std::size_t k = s.rb.size() - 3; k < s.rb.size(); ++k) delayed.update_state_message(s.msgs[k]);
  const double t = s.msgs.back().timestamp_s;
  EXPECT_TRUE(diff(ordered.estimate(4, t), delayed.estimate(4, t)) < 1e-9);
  EXPECT_TRUE(delayed.reprocessed_count() >= s.rb.size() - 3);
  EXPECT_TRUE(delayed.rejected_count() == 0);
  EXPECT_TRUE(ordered.reprocessed_count() == 0);
  // too old: rejected, counted, state unchanged
  const TrackEstimate before = delayed.estimate(4, t);
  StateMessage old = s.msgs[40];
  old.timestamp_s = t - 0.6;
  delayed.update_state_message(old);
  EXPECT_TRUE(delayed.rejected_count() == 1);
  EXPECT_TRUE(diff(before, delayed.estimate(4, t)) == 0.0);
}

void test_bad_input_and_lifecycle() {
  const Scene s = make_scene(5);
  TrackManager tm;
  tm.update_range_bearing(s.rb[0]);
  tm.update_range_bearing(s.rb[1]);
  const TrackEstimate before = tm.estimate(4, 0.1);
  RangeBearingMeasurement bad = s.rb[2];
  bad.range_m = NAN;
  EXPECT_THROWS(tm.update_range_bearing(bad), std::invalid_argument);
  bad = s.rb[2];
  bad.bearing_sigma_rad = 0.0;
  EXPECT_THROWS(tm.update_range_bearing(bad), std::invalid_argument);
  StateMessage m = s.msgs[2];
  m.v_mps.x() = NAN;
  EXPECT_THROWS(tm.update_state_message(m), std::invalid_argument);
  EXPECT_THROWS(tm.update_range_only(4, 0.2, 3.0, -1.0, Vec2::Zero()), std::invalid_argument);
  EXPECT_TRUE(diff(before, tm.estimate(4, 0.1)) == 0.0);
  EXPECT_THROWS(tm.estimate(4, 0.0), std::invalid_argument);  // before the track time
  EXPECT_THROWS(tm.estimate(99, 1.0), std::invalid_argument);  // unknown id
  // issue 12: horizon 1e300 overflowed the size_t sample count (UBSan float-cast-overflow)
  // and 1e7 s threw bad_alloc; both are a clear invalid_argument before any cast or allocation
  EXPECT_THROWS(tm.predict_trajectory(4, 0.1, 1e300, 0.1), std::invalid_argument);
  EXPECT_THROWS(tm.predict_trajectory(4, 0.1, 1e7, 0.1), std::invalid_argument);
  tm.update_range_only(7, 0.2, 3.0, 0.1, Vec2::Zero());  // cannot start a track
  EXPECT_TRUE(!tm.has(7) && tm.rejected_count() == 1);
  tm.update_range_only(4, 0.2, 12.0, 0.1, Vec2::Zero());
  EXPECT_TRUE(tm.size() == 1 && tm.ids() == std::vector<int>{4});
  tm.drop_stale(2.1);  // last update 0.2, timeout 2.0
  EXPECT_TRUE(tm.has(4));
  tm.drop_stale(2.25);
  EXPECT_TRUE(!tm.has(4) && tm.size() == 0);
  TrackManagerParams p;
  p.timeout_s = 0.0;
  EXPECT_THROWS(TrackManager{p}, std::invalid_argument);
}

// predict_trajectory: exact CA propagation, equal to the UKF's own predict (UT exact for
// linear fx), n = horizon/dt + 1 samples.
void test_predict_trajectory() {
  const Scene s = make_scene(20);
  TrackManager tm;
  for (const auto& z : s.rb) tm.update_range_bearing(z);
  const double t = s.rb.back().t_s + 0.05;
  const PredictedTrajectory tr = tm.predict_trajectory(4, t, 3.0, 0.1);
  EXPECT_TRUE(tr.size() == 31 && tr.cov_m2.size() == 31);
  EXPECT_NEAR(tr.t0_s, t, 0.0);
  const TrackEstimate e = tm.estimate(4, t);
  CaUkf2 f(e.x, e.P, tm.params().q_jerk, 0.1);
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (k > 0) f.predict(0.1);
    worst = std::max(worst, (tr.mean_m[k] - f.x().head<2>()).norm());
    worst = std::max(worst, (tr.cov_m2[k] - f.P().topLeftCorner<2, 2>()).norm() /
                                f.P().topLeftCorner<2, 2>().norm());
    if (k > 0) EXPECT_TRUE(tr.cov_m2[k].trace() > tr.cov_m2[k - 1].trace());
  }
  EXPECT_TRUE(worst < 1e-9);
  EXPECT_THROWS(tm.predict_trajectory(4, t, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROWS(tm.predict_trajectory(4, t, -1.0, 0.1), std::invalid_argument);
}

}  // namespace

int main() {
  test_in_order_equals_filter();
  test_out_of_sequence_reprocessing();
  test_bad_input_and_lifecycle();
  test_predict_trajectory();
  return uvswarm_test::report("test_track_manager");
}
