#pragma once
/// @file prediction_envelope.hpp
/// @brief Where a horizon prediction can be, known without computing it (issue 10): at every
/// sample k its mean lies within e_m[k] of ref_m[k] and its 2x2 covariance's largest eigenvalue
/// is at most lambda_m2[k] (round-off margins included). Built by imm_prediction_envelope
/// (imm_reach.hpp); read by the simulator's threat shortcut and by Planner::needs_prediction.
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

struct PredictionEnvelope {
  double t0_s = 0.0;               ///< time of sample 0 [s]
  double dt_s = 0.1;               ///< sample spacing [s]
  std::vector<Vec2> ref_m;         ///< reference points [m]
  std::vector<double> e_m;         ///< |mean_k - ref_k| <= e_k [m]
  std::vector<double> lambda_m2;   ///< >= largest eigenvalue of cov_k [m²]
  std::size_t size() const { return ref_m.size(); }
};

}  // namespace uvswarm
