#pragma once
/// @file lookahead.hpp
/// @brief Parameters of UAVF's look-ahead of neighbour conflicts past the roll-out horizon
/// (docs/algorithm.md §5.18; the cost is in cpp/src/uavf_ahead.cpp).

namespace uvswarm {

struct AheadParams {
  /// Weight of the look-ahead conflict term w_ahead·(1 − min(t_a, L)/L) in the selection score
  /// (units of B(c), like w_ttc), [0, 1e3]; 0 = off.
  double w_ahead = 0.0;
  /// Look-ahead L [s], (horizon, 60]: roll-outs and predictions continued straight to it; at
  /// most the horizon = off.
  double lookahead_s = 6.0;
  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
};

}  // namespace uvswarm
