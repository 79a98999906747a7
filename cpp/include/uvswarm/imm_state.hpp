#pragma once
/// @file imm_state.hpp
/// @brief The common track state of the turn-aware models and the IMM (light header: no UKF).
///
/// Common state (world frame, Cartesian): x = [px, py, vx, vy, ax, ay, omega]. Every mode
/// (constant acceleration, coordinated turn) lives in this one vector, so IMM mixing is a
/// plain weighted sum (exactly what filterpy's IMMEstimator does) and a broadcast state
/// message z = [p, v] stays a linear measurement. The first six entries are the CA track
/// layout of TrackEstimate. docs/algorithm.md section 4.4.
#include <Eigen/Core>
#include <vector>

namespace uvswarm {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

/// Which motion model a track runs.
enum class TrackModel { CA = 0, CT = 1, IMM = 2 };

/// Per-mode means and covariances plus mode probabilities (one mode for a plain CT track).
struct ImmState {
  std::vector<Vec7> x;     ///< per-mode mean
  std::vector<Mat7> P;     ///< per-mode covariance
  std::vector<double> mu;  ///< mode probabilities (sum 1)
  bool empty() const { return x.empty(); }
  /// Moment-matched combination: x = sum mu_j x_j, P = sum mu_j (P_j + d_j d_j^T).
  Vec7 mean() const {
    Vec7 m = Vec7::Zero();
    for (std::size_t j = 0; j < x.size(); ++j) m += mu[j] * x[j];
    return m;
  }
  Mat7 cov() const {
    const Vec7 m = mean();
    Mat7 c = Mat7::Zero();
    for (std::size_t j = 0; j < x.size(); ++j) {
      const Vec7 d = x[j] - m;
      c += mu[j] * (P[j] + d * d.transpose());
    }
    return c;
  }
};

}  // namespace uvswarm
