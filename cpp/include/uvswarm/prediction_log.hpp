#pragma once
/// @file prediction_log.hpp
/// @brief Opt-in record of the neighbour predictions each planner planned against (issue 11:
/// the predicted trajectories in `uvswarm replay`). Observation only: nothing here feeds back.
///
/// At every `every_steps`-th control step, for each cooperative observer and each neighbour in
/// the list its planner receives (PlanInput::neighbours, i.e. every track it holds), the
/// record keeps `samples` of that neighbour's PredictedTrajectory: the means and 2x2 position
/// covariances at sample indices round(j (n-1) / (samples-1)), j = 0..samples-1, of the n =
/// horizon_s/dt_s + 1 samples (so offset 0 and the full horizon are always kept). Off by
/// default (every_steps = 0): then the simulator does no extra work and results are
/// bit-identical to a build without it.
///
/// Memory: bytes_per_record(S) = 16 + 48 S (t, two ids, S x (2 + 4) doubles), e.g. 352 B for
/// the default S = 7. The record is capped at max_mb MiB: the first step whose records would
/// exceed the cap is dropped whole, recording stops and `truncated_at_s` says when (never a
/// silent clamp: Python warns and stores the time). The cap is applied per step in the serial
/// merge, so what is kept does not depend on the thread count.
#include <cstddef>
#include <limits>
#include <vector>

#include "uvswarm/prediction.hpp"

namespace uvswarm {

/// SimConfig::record_predictions (Python keys record_predictions_every / _samples / _max_mb).
struct PredictionLogParams {
  int every_steps = 0;   ///< record at steps k with k % every_steps == 0; 0 = off, [0, 1e9]
  int samples = 7;       ///< samples kept per trajectory, [2, horizon_s/dt_s + 1]
  double max_mb = 256.0; ///< cap of the stored records [MiB], (0, 1e6]
  bool on() const { return every_steps > 0; }
  /// Throws std::invalid_argument naming record_predictions_{every,samples,max_mb};
  /// n_pred_samples = prediction_sample_count(horizon_s, dt_s).
  void validate(std::size_t n_pred_samples) const;
  /// Records that fit under max_mb.
  std::size_t max_records() const;
};

/// The recorded predictions; R rows, S samples each, row-major.
struct PredictionLog {
  int every_steps = 0;
  std::vector<double> offset_s;    ///< (S) time of each sample after the row's t_s [s]
  std::vector<int> sample_index;   ///< (S) index into the planner's PredictedTrajectory
  std::vector<double> t_s;         ///< (R) time the prediction was made (= the decision) [s]
  std::vector<int> observer;       ///< (R) id of the predicting drone
  std::vector<int> target;         ///< (R) id of the predicted neighbour
  std::vector<double> mean_m;      ///< (R, S, 2) predicted positions [m]
  std::vector<double> cov_m2;      ///< (R, S, 2, 2) position covariances [m^2] (0: none given)
  /// Time of the first dropped step (the cap was reached), NaN when the record is complete.
  double truncated_at_s = std::numeric_limits<double>::quiet_NaN();

  std::size_t size() const { return t_s.size(); }
  std::size_t samples() const { return sample_index.size(); }
  static std::size_t bytes_per_record(std::size_t samples) { return 16 + 48 * samples; }
  /// Sets every_steps and the S sample indices/offsets for trajectories of n samples at dt.
  void configure(const PredictionLogParams& p, std::size_t n_pred_samples, double dt_s);
  /// Appends one row: trajectory `pred` of `target` as predicted by `observer` at t_s.
  /// Samples beyond pred.size() are NaN (never read out of range).
  void append(double t_s, int observer, int target, const PredictedTrajectory& pred);
  /// Moves `part`'s rows to the end of this record and clears `part` (keeps its capacity).
  void take(PredictionLog& part);
  void clear_rows();
};

}  // namespace uvswarm
