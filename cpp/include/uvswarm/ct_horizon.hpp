#pragma once
/// @file ct_horizon.hpp
/// @brief The IMM's coordinated-turn mode over the horizon (imm_tracker.cpp, issue 10): the
/// unscented horizon of horizon.hpp specialised to the CT flow of imm.hpp (ModeModel::fx with
/// kind CT) followed by the horizon decays a <- f_a a, omega <- f_w omega per sample.
///
/// Bit for bit the result of
///   unscented_position_horizon<7>(x, P, [](x, dt) { y = ct.fx(x, dt); y.a *= f_a;
///                                                  y.omega *= f_w; return y; }, dt, n, ...)
/// (cpp/tests/test_ct_horizon.cpp compares the two bitwise): the same sigma points, the same
/// floating-point operations in the same order per sigma point, the same accumulation of the
/// moments. What changes is the layout: the 15 sigma points are kept as one array per state
/// component (no 7-vector copies per flow) and the flow of the 15 points runs as loops over
/// arrays that vectorise (the sines and cosines stay libm's).
#include <cstddef>
#include <vector>

#include "uvswarm/imm_state.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// Mean and 2x2 covariance of the position (and mean velocity) at t0 + k dt_s, k = 0..n-1, of
/// the CT mode (x, P) with default sigma-point parameters; process noise is not included (the
/// caller adds it in closed form). Outputs are resized to n. Throws std::invalid_argument when
/// x is not finite or P is not symmetric positive definite (as the UKF's constructor).
void ct_mode_position_horizon(const Vec7& x, const Mat7& P, double f_a, double f_w,
                              double dt_s, std::size_t n, std::vector<Vec2>& mean_m,
                              std::vector<Mat2>& cov_m2, std::vector<Vec2>& mean_v);

}  // namespace uvswarm
