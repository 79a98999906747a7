/// @file close_range.cpp
/// @brief UAVF's close-range rule at rest (close_range.hpp, docs/algorithm.md §5.26).
#include "uvswarm/close_range.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/track_manager.hpp"

namespace uvswarm {
namespace {

/// Largest 1-sigma radius of a 2x2 covariance [m] (0 for a non-finite or negative one).
double sigma_radius(const Mat2& c) {
  const Mat2 s = 0.5 * (c + c.transpose());
  const double tr = 0.5 * (s(0, 0) + s(1, 1));
  const double det = s(0, 0) * s(1, 1) - s(0, 1) * s(1, 0);
  const double lmax = tr + std::sqrt(std::max(0.0, tr * tr - det));
  return std::isfinite(lmax) && lmax > 0.0 ? std::sqrt(lmax) : 0.0;
}

/// The drone can stop within the period: the reachable speed window starts at 0.
bool can_stop_now(const PlanInput& in) {
  return std::max(in.limits.v_min_mps, in.self.v_mps + in.limits.a_min_mps2 * in.dt_s) <= 1e-9;
}

}  // namespace

void CloseRangeParams::validate() const {
  UVSWARM_CHECK(enabled == 0 || enabled == 1, "close_range " << enabled << " (allowed: 0 or 1)");
  check_range("close_band_min_m", band_min_m, 0.0, 10.0);
  check_range("close_band_max_m", band_max_m, band_min_m, 10.0);
  check_range("close_k_sigma", k_sigma, 0.0, 10.0);
  check_range("close_k_bearing", k_bearing, 0.0, 10.0);
}

double close_range_band(const CloseRangeParams& P, const NeighbourTrack& nb) {
  const double age = std::isfinite(nb.msg_age_s) ? std::max(0.0, nb.msg_age_s) : 0.0;
  const double v_bound = nb.v_mps.norm() + P.k_sigma * sigma_radius(nb.vel_cov_m2ps2);
  const double b = P.k_sigma * sigma_radius(nb.pos_cov_m2) + age * v_bound;
  return std::clamp(std::isfinite(b) ? b : P.band_max_m, P.band_min_m, P.band_max_m);
}

CloseRangeSet close_range_set(const CloseRangeParams& P, const PlanInput& in) {
  CloseRangeSet cr;
  if (!P.enabled || !in.neighbours || !can_stop_now(in)) return cr;
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (!(nb.uv_age_s <= 0.5 * in.dt_s)) continue;  // no measurement of this period
    const double gap =
        nb.uv_range_m - P.k_bearing * nb.uv_range_sigma_m - in.radius_m - nb.radius_m;
    if (!(gap < close_range_band(P, nb))) continue;
    const double margin = std::min(0.5 * kPi, P.k_bearing * nb.uv_bearing_sigma_rad);
    cr.near.push_back({nb.id, Vec2(std::cos(nb.uv_bearing_rad), std::sin(nb.uv_bearing_rad)),
                       -std::sin(margin), gap});
  }
  return cr;
}

bool closes_measured_distance(const CloseRangeSet& cr, const PlanInput& in, double v_cmd_mps,
                              double omega_cmd_radps) {
  if (!cr.active()) return false;
  double v = v_cmd_mps, w = omega_cmd_radps;
  saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
  if (!(v > 0.0)) return false;  // no motion in the period
  const double h = in.self.heading_rad + 0.5 * w * in.dt_s;  // chord of the arc G_B
  const Vec2 d(std::cos(h), std::sin(h));
  for (const CloseNeighbour& c : cr.near)
    if (d.dot(c.u) > c.cos_max + 1e-12) return true;
  return false;
}

namespace {

/// A chord direction h that the rule forbids (some close measurement within its cone).
bool heading_blocked(const CloseRangeSet& cr, double h_rad) {
  const Vec2 d(std::cos(h_rad), std::sin(h_rad));
  for (const CloseNeighbour& c : cr.near)
    if (d.dot(c.u) > c.cos_max + 1e-12) return true;
  return false;
}

}  // namespace

bool close_range_turn(const CloseRangeSet& cr, const PlanInput& in, double goal_bearing_rad,
                      double v_cmd_mps, double& omega_cmd_radps) {
  if (!cr.active()) return false;
  double v = v_cmd_mps, w = omega_cmd_radps;
  saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
  const double a0 = in.self.heading_rad;
  if (v > 0.0 || !heading_blocked(cr, a0 + w * in.dt_s)) return false;
  // candidates: the goal bearing and the edges of every blocked cone (just outside)
  constexpr double kEdge_rad = 1e-3;
  double best = HUGE_VAL, best_err = HUGE_VAL;
  auto consider = [&](double h) {
    if (heading_blocked(cr, h)) return;
    const double err = std::abs(wrap_angle(h - goal_bearing_rad));
    if (err < best_err) best_err = err, best = h;
  };
  consider(goal_bearing_rad);
  for (const CloseNeighbour& c : cr.near) {
    const double beta = std::atan2(c.u.y(), c.u.x());
    const double half = std::acos(std::clamp(c.cos_max, -1.0, 1.0)) + kEdge_rad;
    consider(beta + half);
    consider(beta - half);
  }
  if (!std::isfinite(best)) return false;  // blocked all around: stay
  const double wmax = in.limits.omega_max_radps;
  omega_cmd_radps = std::clamp(wrap_angle(best - a0) / in.dt_s, -wmax, wmax);
  return true;
}

void set_uv_fix(const std::vector<RangeBearingMeasurement>& fixes, double t_s,
                NeighbourTrack& nb) {
  const auto it = std::lower_bound(
      fixes.begin(), fixes.end(), nb.id,
      [](const RangeBearingMeasurement& z, int id) { return z.id < id; });
  if (it == fixes.end() || it->id != nb.id) return;
  nb.uv_age_s = std::max(0.0, t_s - it->t_s);
  nb.uv_range_m = it->range_m;
  nb.uv_bearing_rad = it->bearing_rad;
  nb.uv_range_sigma_m = it->range_sigma_m;
  nb.uv_bearing_sigma_rad = it->bearing_sigma_rad;
}

void validate_uv_measurement(const NeighbourTrack& nb) {
  UVSWARM_CHECK(!std::isnan(nb.uv_age_s) && nb.uv_age_s >= 0.0,
                "neighbour.uv_age_s " << nb.uv_age_s << " (allowed: [0, inf], inf = none)");
  if (std::isinf(nb.uv_age_s)) return;
  check_range("neighbour.uv_range_m", nb.uv_range_m, 0.0, 1e6, true, false);
  check_finite("neighbour.uv_bearing_rad", nb.uv_bearing_rad);
  check_range("neighbour.uv_range_sigma_m", nb.uv_range_sigma_m, 0.0, 1e6);
  check_range("neighbour.uv_bearing_sigma_rad", nb.uv_bearing_sigma_rad, 0.0, 10.0);
}

}  // namespace uvswarm
