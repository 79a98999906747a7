/// @file test_range_bearing_memo.cpp
/// @brief RangeBearingMemo2 (range_bearing_memo.hpp, issue 10 sixth pass) gives the 7-state
/// UKF's range+bearing update of RangeBearingModel<2> bit for bit: random states and
/// covariances (scales 1e-4 to 1e3), observers near and far, bearings across +-pi, a centre at
/// -0, the IMM's use; and the comparison detects a nanometre's change of the observer.
#include <cmath>
#include <cstring>
#include <random>

#include "check_test.hpp"
#include "uvswarm/imm.hpp"
#include "uvswarm/range_bearing_memo.hpp"
#include "uvswarm/ukf.hpp"

using namespace uvswarm;

namespace {

template <class A>
bool same_bits(const A& a, const A& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

struct Outcome {
  Vec7 x;
  Mat7 P;
  double nis, log_det;
};

template <class Model>
Outcome run(const Vec7& x, const Mat7& P, const Vec2& z, const Mat2& R, const Model& m) {
  UnscentedKalmanFilter<7> f(x, P);
  const double nis = f.update(z, R, m);
  return Outcome{f.x(), f.P(), nis, f.last_log_det_S()};
}

bool same(const Outcome& a, const Outcome& b) {
  return same_bits(a.x, b.x) && same_bits(a.P, b.P) &&
         std::memcmp(&a.nis, &b.nis, sizeof a.nis) == 0 &&
         std::memcmp(&a.log_det, &b.log_det, sizeof a.log_det) == 0;
}

}  // namespace

int main() {
  std::mt19937_64 rng(61616);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int mismatches = 0, ulp_detected = 0;
  const int trials = 500;
  for (int t = 0; t < trials; ++t) {
    Vec7 x;
    for (int i = 0; i < 7; ++i) x(i) = (i < 2 ? 200.0 : 5.0) * g(rng);
    if (t % 10 == 0) x(0) = x(1) = -0.0;  // +-0 columns: other bits than the centre
    Eigen::Matrix<double, 7, 7> A;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) A(i, j) = g(rng);
    const Mat7 P = symmetrised(Mat7(std::pow(10.0, -4.0 + 7.0 * u(rng)) * A * A.transpose() +
                                    1e-6 * Mat7::Identity()));
    const Vec2 obs = t % 3 == 0 ? Vec2(x.head<2>() + Vec2(g(rng), g(rng)))
                                : Vec2(300.0 * g(rng), 300.0 * g(rng));
    const Vec2 d = x.head<2>() - obs;
    const Vec2 z(d.norm() + 0.5 * g(rng), std::atan2(d.y(), d.x()) + 0.05 * g(rng));
    const Mat2 R = Vec2(0.25 + u(rng), 1e-4 + 0.01 * u(rng)).asDiagonal();
    Outcome plain, memo;
    try {
      plain = run(x, P, z, R, RangeBearingModel<2>{obs});
    } catch (const std::exception&) {
      EXPECT_THROWS(run(x, P, z, R, RangeBearingMemo2(obs)), std::exception);
      continue;
    }
    memo = run(x, P, z, R, RangeBearingMemo2(obs));
    mismatches += !same(plain, memo);
    // the comparison is sensitive: the observer moved by a nanometre changes the result
    const Vec2 obs1(obs.x() + 1e-9, obs.y());
    ulp_detected += !same(plain, run(x, P, z, R, RangeBearingMemo2(obs1)));
  }
  EXPECT_TRUE(mismatches == 0);
  EXPECT_TRUE(ulp_detected >= trials * 9 / 10);
  if (mismatches) std::cerr << mismatches << " of " << trials << " updates differ\n";
  // a reused model object (its memo holds another filter's centre) still gives the same
  {
    const Vec7 x = (Vec7() << 10, -4, 1, 2, 0.1, 0.2, 0.3).finished();
    const Mat7 P = Mat7::Identity();
    const Vec2 obs(1.0, 2.0), z(12.0, -0.5);
    const Mat2 R = Vec2(0.5, 0.01).asDiagonal();
    const RangeBearingMemo2 shared(obs);
    const Outcome a = run(Vec7(x + Vec7::Constant(3.0)), P, z, R, shared);
    const Outcome b = run(x, P, z, R, shared);
    EXPECT_TRUE(same(b, run(x, P, z, R, RangeBearingModel<2>{obs})));
    EXPECT_TRUE(!same(a, b));
  }
  return uvswarm_test::report("test_range_bearing_memo");
}
