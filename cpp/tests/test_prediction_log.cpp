/// @file test_prediction_log.cpp
/// @brief PredictionLog: sample indices (round half up of j (n-1)/(S-1), ends kept), rows
/// appended and moved, NaN past a short trajectory, zero covariance when none, the byte cap,
/// and every bad option named.
#include <cmath>
#include <stdexcept>
#include <string>

#include "check_test.hpp"
#include "uvswarm/prediction_log.hpp"

using namespace uvswarm;

namespace {

PredictedTrajectory line(std::size_t n, bool with_cov) {
  PredictedTrajectory p;
  p.dt_s = 0.1;
  for (std::size_t k = 0; k < n; ++k) {
    p.mean_m.push_back(Vec2(double(k), -2.0 * double(k)));
    if (with_cov) p.cov_m2.push_back((Mat2() << 1.0 + k, 0.5, 0.5, 2.0 + k).finished());
  }
  return p;
}

void test_indices() {
  PredictionLog log;
  PredictionLogParams p;
  p.every_steps = 1;
  p.samples = 7;
  log.configure(p, 31, 0.1);
  for (int j = 0; j < 7; ++j) EXPECT_TRUE(log.sample_index[j] == 5 * j);
  EXPECT_NEAR(log.offset_s.back(), 3.0, 1e-12);
  p.samples = 5;  // 7.5 -> 8, 15, 22.5 -> 23
  log.configure(p, 31, 0.1);
  EXPECT_TRUE(log.sample_index[1] == 8 && log.sample_index[2] == 15 &&
              log.sample_index[3] == 23 && log.sample_index[4] == 30);
  p.samples = 31;  // every sample
  log.configure(p, 31, 0.1);
  bool identity = true;
  for (int j = 0; j < 31; ++j) identity = identity && log.sample_index[j] == j;
  EXPECT_TRUE(identity);
}

void test_rows() {
  PredictionLog part, all;
  PredictionLogParams p;
  p.every_steps = 2;
  p.samples = 3;
  part.configure(p, 11, 0.1);
  all.configure(p, 11, 0.1);
  part.append(1.5, 4, 9, line(11, true));
  part.append(1.5, 4, 7, line(6, false));  // shorter than the horizon, no covariance
  EXPECT_TRUE(part.size() == 2 && part.mean_m.size() == 2 * 3 * 2 && part.cov_m2.size() == 24);
  EXPECT_NEAR(part.mean_m[2 * 2], 10.0, 0.0);  // row 0, sample 2 = index 10
  EXPECT_NEAR(part.cov_m2[4 * 1 + 3], 7.0, 0.0);  // row 0, sample 1 = index 5: yy = 2 + 5
  EXPECT_NEAR(part.mean_m[6 + 2], 5.0, 0.0);     // row 1, sample 1 = index 5
  EXPECT_TRUE(std::isnan(part.mean_m[6 + 4]));   // row 1, sample 2 = index 10: absent
  EXPECT_NEAR(part.cov_m2[12 + 4 + 0], 0.0, 0.0);  // no covariance given: the planner reads 0
  EXPECT_TRUE(std::isnan(part.cov_m2[12 + 8]));
  all.take(part);
  EXPECT_TRUE(all.size() == 2 && part.size() == 0 && part.mean_m.empty());
  EXPECT_TRUE(all.target[0] == 9 && all.target[1] == 7 && all.observer[1] == 4);
}

void test_cap_and_validation() {
  PredictionLogParams p;
  EXPECT_TRUE(!p.on());
  p.validate(2);  // off: a default of 7 samples must not reject a 2-sample horizon
  p.every_steps = 1;
  EXPECT_THROWS(p.validate(6), std::invalid_argument);  // 7 > 6 samples
  p.validate(31);
  p.max_mb = 1.0;
  EXPECT_TRUE(p.max_records() == (1u << 20) / PredictionLog::bytes_per_record(7));
  EXPECT_TRUE(PredictionLog::bytes_per_record(7) == 352);
  p.max_mb = 1e-5;  // 10 B: not one record
  EXPECT_THROWS(p.validate(31), std::invalid_argument);
  p.max_mb = std::nan("");
  EXPECT_THROWS(p.validate(31), std::invalid_argument);
  p.max_mb = 1.0;
  p.every_steps = -1;
  EXPECT_THROWS(p.validate(31), std::invalid_argument);
  p.every_steps = 1;
  p.samples = 1;
  EXPECT_THROWS(p.validate(31), std::invalid_argument);
  try {
    p.validate(31);
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(std::string(e.what()).find("record_predictions_samples = 1") == 0);
  }
}

}  // namespace

int main() {
  test_indices();
  test_rows();
  test_cap_and_validation();
  return uvswarm_test::report("test_prediction_log");
}
