#pragma once
/// @file vfh_plus.hpp
/// @brief Baseline VFH+ (Ulrich & Borenstein 1998) on CURRENT neighbour positions (no
/// prediction): primary histogram m = c*²(a - b·d²) over the enlargement angle
/// gamma = arcsin(r_{r+s}/d), binary histogram with hysteresis (tau_low, tau_high), masked
/// histogram from the minimum turning radius v/omega_max, valleys (narrow / wide by s_max),
/// candidate directions and g(c) = mu1·D(c,k_t) + mu2·D(c,theta/alpha) + mu3·D(c,k_{n,i-1})
/// with mu = (5, 2, 2). The chosen direction becomes (v, omega) by direction_to_command.
#include <vector>

#include "uvswarm/histogram.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm {

struct VfhPlusParams {
  int n_sectors = 72;             ///< n, [8, 720]
  double window_radius_m = 20.0;  ///< active window radius d_max [m], (0, 1e4]
  double b = 0.01;                ///< VFH+ b [1/m²]; a = 1 + b·d_max² so m(d_max) = 1, (0, 1e3]
  double tau_low = 1.5;           ///< free below, [0, tau_high]
  double tau_high = 2.5;          ///< blocked above, [tau_low, 1e6]
  int s_max = 16;                 ///< wide valley above s_max sectors, [1, n]
  double mu1 = 5.0;               ///< target direction weight, [0, 1e3]
  double mu2 = 2.0;               ///< current heading weight, [0, 1e3]
  double mu3 = 2.0;               ///< previous direction weight, [0, 1e3]; mu1 > mu2 + mu3
  double safety_margin_m = 0.5;   ///< s in r_{r+s} [m], [0, 100]
  double k_omega = 2.0;           ///< omega = k·(heading error) [1/s], (0, 100]
  double h_m = 10.0;              ///< speed control: full stop at h_c >= h_m, (0, 1e6]
  double v_cruise_mps = 8.0;      ///< v_ref of the speed control [m/s], [0, 100]
  double goal_tolerance_m = 1.0;  ///< (0, 100]
  double obstacle_sample_m = 1.0; ///< polygon boundary sampling [m], [0.05, 100]
  /// Active-window sizing rule (docs/algorithm.md §6.2), [0, 60] s: > 0 sizes the window from
  /// the drone's limits as Ulrich & Borenstein size it for their robot (a few seconds of
  /// travel plus the braking distance), d_max = window_time_s·v_max + v_max²/(2|a_min|), and
  /// scales b so that the certainty shape a = 1 + b·d_max² of (window_radius_m, b) is kept;
  /// 0 uses window_radius_m and b as given.
  double window_time_s = 3.0;
  void validate() const;
  double a() const { return 1.0 + b * window_radius_m * window_radius_m; }
};

/// The parameters a decision uses: P itself when window_time_s = 0, else P with
/// window_radius_m = window_time_s·v_max + v_max²/(2|a_min|) and b = (P.a() - 1)/window_radius_m²
/// (same a, so m(d) = a - (a - 1)(d/d_max)² keeps its shape over the larger window and the
/// thresholds block at the same fraction of it).
VfhPlusParams vfh_window(const VfhPlusParams& P, const KinematicLimits& lim);

/// Current neighbour positions (radius_m as body) and static obstacles near p as world discs.
void baseline_discs(const PlanInput& in, const Vec2& p_m, double margin_m, double range_m,
                    double obstacle_sample_m, std::vector<WorldDisc>& out);

/// VFH+ primary histogram at position p: every disc whose surface distance d = |c - p| - body
/// is within the window adds m = a - b·d² to the sectors of its enlargement angle; mask_out
/// receives the discs relative to p for the masked histogram.
void vfh_primary_histogram(const VfhPlusParams& P, const Vec2& p_m,
                           const std::vector<WorldDisc>& discs, std::vector<double>& H,
                           std::vector<PolarDisc>& mask_out);

/// VFH+ g(c) over the candidate directions; ties go to the candidate furthest clockwise of
/// the heading (keep right), so two drones meeting head-on turn apart. Returns the chosen
/// sector or -1 when there is no candidate; *cost_out receives g of the choice.
int vfh_select(const VfhPlusParams& P, const std::vector<int>& candidates, int k_t,
               double heading_rad, int k_prev, double* cost_out);

/// Steers toward the chosen sector (VFH+ and VFH* share it): direction -> (v, omega) through
/// `direction_to_command` with the speed control of the heading's sector, fills the command and
/// chosen direction of `out`, and remembers the direction and heading in `mem`.
void vfh_steer(const VfhPlusParams& P, int sector, double d_goal_m, const PlanInput& in,
               PlanOutput& out, PlannerMemory& mem);

class VfhPlusPlanner final : public Planner {
 public:
  VfhPlusPlanner() = default;
  explicit VfhPlusPlanner(const VfhPlusParams& p);
  std::string name() const override { return "vfh_plus"; }
  std::vector<ParamInfo> params() const override;
  void set_param(const std::string& name, double value) override;
  PlanOutput plan(const PlanInput& in, PlannerMemory& mem) const override;
  /// It reads no neighbour prediction at all (positions, velocities and radii only).
  bool needs_prediction(const PlanInput&, const NeighbourTrack&,
                        const PredictionEnvelope&) const override {
    return false;
  }
  const VfhPlusParams& parameters() const { return p_; }

 private:
  VfhPlusParams p_;
};

/// VFH+'s parameter declarations (VFH* lifts them onto its `base` member).
const std::vector<ParamSpec<VfhPlusParams>>& vfh_plus_param_specs();

}  // namespace uvswarm
