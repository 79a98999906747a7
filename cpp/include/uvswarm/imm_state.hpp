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
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace uvswarm {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

/// Which motion model a track runs.
enum class TrackModel { CA = 0, CT = 1, IMM = 2 };

/// Most modes an ImmState holds: the track models use one (CT) or two (CA + CT).
constexpr std::size_t kMaxImmModes = 2;

/// A fixed-capacity array of per-mode values (at most kMaxImmModes): an ImmState, and so a
/// TrackEstimate, is copied without a heap allocation (issue 10: the buffered out-of-sequence
/// estimates copied three std::vectors per measurement and per estimate).
template <class T>
class ModeArray {
 public:
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  T& operator[](std::size_t j) { return v_[j]; }
  const T& operator[](std::size_t j) const { return v_[j]; }
  /// Bounds-checked access (std::out_of_range, an IndexError in Python).
  const T& at(std::size_t j) const {
    if (j >= n_) throw std::out_of_range("mode index " + std::to_string(j) + " >= " + std::to_string(n_));
    return v_[j];
  }
  const T* begin() const { return v_.data(); }
  const T* end() const { return v_.data() + n_; }
  /// n copies of value; throws std::invalid_argument for n > kMaxImmModes.
  void assign(std::size_t n, const T& value) {
    check_count(n);
    n_ = n;
    for (std::size_t j = 0; j < n; ++j) v_[j] = value;
  }
  ModeArray& operator=(const std::vector<T>& v) {
    check_count(v.size());
    n_ = v.size();
    for (std::size_t j = 0; j < n_; ++j) v_[j] = v[j];
    return *this;
  }
  std::vector<T> to_vector() const { return std::vector<T>(begin(), end()); }

 private:
  static void check_count(std::size_t n) {
    if (n > kMaxImmModes)
      throw std::invalid_argument("IMM modes: " + std::to_string(n) + " (allowed: 1 to " +
                                  std::to_string(kMaxImmModes) + ")");
  }
  std::array<T, kMaxImmModes> v_{};
  std::size_t n_ = 0;
};

/// A symmetric 7 x 7 matrix stored as its lower triangle (28 of 49 numbers). Lossless for the
/// IMM's per-mode covariances, which every writer symmetrises exactly (make_imm_state,
/// imm_predict, imm_update: (M + M^T)/2 is bitwise symmetric), so an ImmState, the buffered
/// estimates' main content, is 600 instead of 936 bytes (issue 10). Converts to and from Mat7
/// implicitly; the upper triangle of an assigned matrix is not read.
class SymMat7 {
 public:
  SymMat7() = default;
  SymMat7(const Mat7& m) { *this = m; }  // NOLINT: implicit by design
  SymMat7& operator=(const Mat7& m) {
    int k = 0;
    for (int j = 0; j < 7; ++j)
      for (int i = j; i < 7; ++i) a_[std::size_t(k++)] = m(i, j);
    return *this;
  }
  operator Mat7() const {  // NOLINT: implicit by design
    Mat7 m;
    int k = 0;
    for (int j = 0; j < 7; ++j)
      for (int i = j; i < 7; ++i) m(i, j) = m(j, i) = a_[std::size_t(k++)];
    return m;
  }

 private:
  std::array<double, 28> a_{};
};

/// Per-mode means and covariances plus mode probabilities (one mode for a plain CT track).
struct ImmState {
  ModeArray<Vec7> x;     ///< per-mode mean
  ModeArray<SymMat7> P;  ///< per-mode covariance (symmetric, packed)
  ModeArray<double> mu;  ///< mode probabilities (sum 1)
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
      c += mu[j] * (Mat7(P[j]) + d * d.transpose());
    }
    return c;
  }
};

}  // namespace uvswarm
