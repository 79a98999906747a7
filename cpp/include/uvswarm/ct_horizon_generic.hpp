#pragma once
/// @file ct_horizon_generic.hpp
/// @brief The definition ct_mode_position_horizon (ct_horizon.hpp) must equal bit for bit:
/// horizon.hpp's generic unscented horizon with the IMM's CT flow and the horizon decays
/// a <- f_a a, omega <- f_w omega per sample (the closure imm_tracker.cpp used before issue 10's
/// third pass). Shared by cpp/tests/test_ct_horizon.cpp (the oracle) and
/// bench/bench_ct_horizon.cpp (the "before" of the timing).
#include <cstddef>
#include <vector>

#include "uvswarm/horizon.hpp"
#include "uvswarm/imm.hpp"

namespace uvswarm {

inline void ct_mode_position_horizon_generic(const Vec7& x, const Mat7& P, double f_a,
                                             double f_w, double dt_s, std::size_t n,
                                             std::vector<Vec2>& mean_m, std::vector<Mat2>& cov_m2,
                                             std::vector<Vec2>& mean_v) {
  const ModeModel ct{ModeKind::CT, 0.3, 2.0};  // the noise intensities do not enter fx
  unscented_position_horizon<7>(
      x, P,
      [&](const Vec7& s, double T) {
        Vec7 y = ct.fx(s, T);
        y.segment<2>(4) *= f_a;
        y(6) *= f_w;
        return y;
      },
      dt_s, n, SigmaPointParams{}, mean_m, cov_m2, &mean_v);
}

}  // namespace uvswarm
