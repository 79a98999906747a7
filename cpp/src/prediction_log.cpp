/// @file prediction_log.cpp
/// @brief The opt-in record of the planners' neighbour predictions (prediction_log.hpp).
#include "uvswarm/prediction_log.hpp"

#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

namespace {
constexpr double kMiB = 1024.0 * 1024.0;
}  // namespace

void PredictionLogParams::validate(std::size_t n_pred_samples) const {
  UVSWARM_CHECK(every_steps >= 0 && every_steps <= 1000000000,
                "record_predictions_every = " << every_steps
                                              << " (allowed: [0, 1e9] steps; 0 = off)");
  // The upper bound depends on the horizon; it binds only when recording (a default of 7
  // must not reject a short horizon in a run that records nothing).
  const std::size_t hi = on() ? n_pred_samples : std::size_t(1000000);
  UVSWARM_CHECK(samples >= 2 && static_cast<std::size_t>(samples) <= hi,
                "record_predictions_samples = "
                    << samples << " (allowed: [2, " << hi
                    << "] = 2 .. horizon_s/dt_s + 1 samples of the predicted trajectory)");
  check_range("record_predictions_max_mb", max_mb, 0.0, 1e6, true, false);
  UVSWARM_CHECK(max_records() >= 1,
                "record_predictions_max_mb = " << max_mb << " holds no record of "
                    << PredictionLog::bytes_per_record(samples)
                    << " B (allowed: >= that many bytes)");
}

std::size_t PredictionLogParams::max_records() const {
  const double n = std::floor(max_mb * kMiB / double(PredictionLog::bytes_per_record(samples)));
  return n > 0.0 ? static_cast<std::size_t>(n) : 0;
}

void PredictionLog::configure(const PredictionLogParams& p, std::size_t n_pred_samples,
                              double dt_s) {
  every_steps = p.every_steps;
  sample_index.clear();
  offset_s.clear();
  const std::size_t S = static_cast<std::size_t>(p.samples);
  for (std::size_t j = 0; j < S; ++j) {
    // round(j (n-1) / (S-1)): strictly increasing since S <= n, ends at 0 and n-1
    const std::size_t idx = (2 * j * (n_pred_samples - 1) + (S - 1)) / (2 * (S - 1));
    sample_index.push_back(static_cast<int>(idx));
    offset_s.push_back(double(idx) * dt_s);
  }
}

void PredictionLog::append(double t, int obs, int tgt, const PredictedTrajectory& pred) {
  t_s.push_back(t);
  observer.push_back(obs);
  target.push_back(tgt);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int idx : sample_index) {
    const std::size_t k = static_cast<std::size_t>(idx);
    const bool have = k < pred.mean_m.size();
    mean_m.push_back(have ? pred.mean_m[k].x() : nan);
    mean_m.push_back(have ? pred.mean_m[k].y() : nan);
    const bool have_cov = have && k < pred.cov_m2.size();
    const Mat2 c = have_cov ? pred.cov_m2[k] : Mat2::Zero();  // none: the planner reads 0
    const double fill = have ? 0.0 : nan;
    cov_m2.push_back(have_cov ? c(0, 0) : fill);
    cov_m2.push_back(have_cov ? c(0, 1) : fill);
    cov_m2.push_back(have_cov ? c(1, 0) : fill);
    cov_m2.push_back(have_cov ? c(1, 1) : fill);
  }
}

void PredictionLog::take(PredictionLog& part) {
  t_s.insert(t_s.end(), part.t_s.begin(), part.t_s.end());
  observer.insert(observer.end(), part.observer.begin(), part.observer.end());
  target.insert(target.end(), part.target.begin(), part.target.end());
  mean_m.insert(mean_m.end(), part.mean_m.begin(), part.mean_m.end());
  cov_m2.insert(cov_m2.end(), part.cov_m2.begin(), part.cov_m2.end());
  part.clear_rows();
}

void PredictionLog::clear_rows() {
  t_s.clear();
  observer.clear();
  target.clear();
  mean_m.clear();
  cov_m2.clear();
}

}  // namespace uvswarm
