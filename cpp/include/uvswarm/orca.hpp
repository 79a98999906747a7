#pragma once
/// @file orca.hpp
/// @brief Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha, "Reciprocal
/// n-body collision avoidance", ISRR 2011): the ORCA half-planes of one agent and the linear
/// programs that pick its new holonomic velocity. Own implementation of the published
/// algorithm; tests/test_orca_oracle.py checks it against RVO2 (through pyrvo) on random
/// configurations.
///
/// Conventions (as in the paper): relative position p = p_B - p_A, relative velocity
/// v = v_A - v_B, combined radius r = r_A + r_B. VO^tau is the truncated cone of relative
/// velocities that collide within tau (cut off by the disc of centre p/tau, radius r/tau). u is
/// the smallest change of the relative velocity onto the VO boundary, n its outward normal;
/// ORCA^tau = {v | (v - (v_A + f·u))·n >= 0} with f = 1/2 (reciprocal: each agent takes half) or
/// f = 1 (static obstacle: the agent takes all). Colliding agents (|p| <= r) use the cut-off
/// disc of time dt_s (one control period) instead, so they separate within one step.
#include <cstddef>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// A half-plane boundary: the permitted velocities lie on the left of `direction` (unit), i.e.
/// det(direction, v - point) >= 0.
struct OrcaLine {
  Vec2 point{0.0, 0.0};
  Vec2 direction{1.0, 0.0};
};

/// Another agent or a static disc as seen by the ORCA agent.
struct OrcaNeighbour {
  Vec2 p_m{0.0, 0.0};    ///< position [m]
  Vec2 v_mps{0.0, 0.0};  ///< velocity [m/s] (0 for static discs)
  double radius_m = 0.5; ///< radius [m] (inflation included by the caller)
};

/// Tolerance of parallel-line tests in the linear programs (RVO2's value, 1e-5).
constexpr double kOrcaEpsilon = 1e-5;

/// The ORCA half-plane of agent A (p_a, v_a, r_a) induced by neighbour B.
/// @param tau_s   time horizon tau (> 0) [s]
/// @param dt_s    control period (> 0) [s], horizon of the colliding case
/// @param share   f in v_A + f·u: 0.5 reciprocal, 1.0 static obstacle
OrcaLine orca_half_plane(const Vec2& p_a_m, const Vec2& v_a_mps, double r_a_m,
                         const OrcaNeighbour& b, double tau_s, double dt_s, double share);

/// 2D linear program over the disc |v| <= max_speed and the half-planes: the permitted velocity
/// nearest to `v_pref` (or, with `optimise_direction`, the one furthest along the unit vector
/// v_pref). Incremental algorithm (Seidel / de Berg et al., the paper's §5.2): lines are added
/// in order; when the current optimum violates line i, the 1D problem on line i is solved.
/// Returns lines.size() on success, else the index of the first line that made it infeasible
/// (`result` then holds the optimum of the lines before it).
std::size_t orca_lp2(const std::vector<OrcaLine>& lines, double max_speed_mps, const Vec2& v_pref,
                     bool optimise_direction, Vec2& result);

/// The paper's 3D fallback when the half-planes have no common point within the speed disc:
/// the velocity minimising the largest violation distance of the agent lines (lines from
/// `first_agent_line` on); lines before it (static obstacles) stay hard constraints. Starts at
/// `begin_line` (the index orca_lp2 failed at) with `result` from orca_lp2.
void orca_lp3(const std::vector<OrcaLine>& lines, std::size_t first_agent_line,
              std::size_t begin_line, double max_speed_mps, Vec2& result);

/// ORCA parameters of one agent (RVO2's agent defaults, in SI units).
struct OrcaAgentParams {
  double neighbor_dist_m = 60.0;    ///< agents nearer than this are considered, (0, 1e4]
  int max_neighbors = 10;           ///< at most this many (the nearest), [1, 1000]
  double time_horizon_s = 5.0;      ///< tau for agents, (0, 100]
  double time_horizon_obst_s = 3.0; ///< tau for static discs, (0, 100]
  double max_speed_mps = 10.0;      ///< speed disc, [0, 1e3]
  void validate() const;
};

/// The new holonomic velocity of agent A: half-planes of the static discs (share 1, first,
/// hard), then of the `max_neighbors` nearest agents strictly within neighbor_dist_m (share
/// 1/2, sorted by distance, ties in input order), orca_lp2 towards v_pref and orca_lp3 when it
/// is infeasible. Throws std::invalid_argument for non-finite inputs or bad parameters.
/// `lines_out` (optional) receives the half-planes in LP order.
Vec2 orca_velocity(const Vec2& p_m, const Vec2& v_mps, double radius_m, const Vec2& v_pref_mps,
                   const std::vector<OrcaNeighbour>& agents,
                   const std::vector<OrcaNeighbour>& static_discs, const OrcaAgentParams& P,
                   double dt_s, std::vector<OrcaLine>* lines_out = nullptr);

}  // namespace uvswarm
