/// @file fence.cpp
/// @brief UV virtual fence: zones, closest approach, threat states, link state machine.
#include "uvswarm/fence.hpp"

#include <algorithm>

#include "uvswarm/check.hpp"

namespace uvswarm {

void ZoneRadii::validate() const {
  // Physical bounds: a UV fence zone below 1 cm is inside the drone's own body and one beyond
  // 10 km is beyond any solar-blind UV link (R3 = 1e308 made the calibrated Pt_W infinite).
  check_range("R1_m", R1_m, 0.01, 1e4);
  check_range("R2_m", R2_m, 0.01, 1e4);
  check_range("R3_m", R3_m, 0.01, 1e4);
  UVSWARM_CHECK(R1_m < R2_m, "R1_m = " << R1_m << " must be < R2_m = " << R2_m
                                       << " (allowed: 0 < R1 < R2 < R3)");
  UVSWARM_CHECK(R2_m < R3_m, "R2_m = " << R2_m << " must be < R3_m = " << R3_m
                                       << " (allowed: 0 < R1 < R2 < R3)");
}

const char* to_string(Zone z) {
  switch (z) {
    case Zone::Critical: return "critical";
    case Zone::Communication: return "communication";
    case Zone::Warning: return "warning";
    case Zone::OutOfRange: return "out_of_range";
  }
  return "?";
}

const char* to_string(ThreatState s) {
  switch (s) {
    case ThreatState::Safe: return "safe";
    case ThreatState::PotentialDanger: return "potential_danger";
    case ThreatState::Emergency: return "emergency";
  }
  return "?";
}

const char* to_string(LinkState s) {
  switch (s) {
    case LinkState::None: return "none";
    case LinkState::Detected: return "detected";
    case LinkState::LinkSetup: return "link_setup";
    case LinkState::Connected: return "connected";
  }
  return "?";
}

Zone classify_zone(double range_m, const ZoneRadii& radii) {
  check_nonnegative("range_m", range_m);
  radii.validate();
  if (range_m <= radii.R1_m) return Zone::Critical;
  if (range_m <= radii.R2_m) return Zone::Communication;
  if (range_m <= radii.R3_m) return Zone::Warning;
  return Zone::OutOfRange;
}

namespace {
/// Minimum over s in [0, 1] of |d0 + s·(d1 − d0)|, and the minimising s.
double segment_min(const Vec2& d0, const Vec2& d1, double& s_min) {
  const Vec2 dd = d1 - d0;
  const double a = dd.squaredNorm();
  s_min = a > 0.0 ? std::clamp(-d0.dot(dd) / a, 0.0, 1.0) : 0.0;
  return (d0 + s_min * dd).norm();
}
}  // namespace

ClosestApproach closest_approach(const PredictedTrajectory& self, const PredictedTrajectory& other,
                                 double sigma_scale) {
  UVSWARM_CHECK(!self.mean_m.empty() && !other.mean_m.empty(),
                "closest_approach: empty trajectory");
  UVSWARM_CHECK(std::abs(self.t0_s - other.t0_s) < 1e-9 && std::abs(self.dt_s - other.dt_s) < 1e-12,
                "closest_approach: trajectories must share t0_s and dt_s (got t0 "
                    << self.t0_s << " vs " << other.t0_s << ", dt " << self.dt_s << " vs "
                    << other.dt_s << ")");
  check_nonnegative("sigma_scale", sigma_scale);
  const std::size_t n = std::min(self.size(), other.size());
  ClosestApproach ca;
  auto rel = [&](std::size_t k) -> Vec2 { return other.mean_m[k] - self.mean_m[k]; };
  auto shrink = [&](std::size_t k) { return sigma_scale * other.sigma_radius_m(k); };
  ca.d_now_m = std::max(0.0, rel(0).norm() - shrink(0));
  ca.d_min_m = ca.d_now_m;
  ca.t_min_s = self.t0_s;
  double shrink_k = shrink(0);  // each sample's sigma radius computed once
  for (std::size_t k = 0; k + 1 < n; ++k) {
    double s;
    const double d = segment_min(rel(k), rel(k + 1), s);
    const double shrink_next = shrink(k + 1);
    const double dshrunk = std::max(0.0, d - ((1.0 - s) * shrink_k + s * shrink_next));
    shrink_k = shrink_next;
    if (dshrunk < ca.d_min_m) {
      ca.d_min_m = dshrunk;
      ca.t_min_s = self.t0_s + self.dt_s * (double(k) + s);
    }
  }
  ca.range_rate_mps = n < 2 ? 0.0 : (rel(1).norm() - rel(0).norm()) / self.dt_s;
  ca.diverging = ca.range_rate_mps >= 0.0 && ca.t_min_s <= self.t0_s + 1e-12;
  return ca;
}

void ThreatParams::validate() const {
  check_nonnegative("hysteresis_m", hysteresis_m);
  check_nonnegative("min_opening_rate_mps", min_opening_rate_mps);
}

namespace {
ThreatState level(double d, double R1, double R2) {
  if (d <= R1) return ThreatState::Emergency;
  if (d <= R2) return ThreatState::PotentialDanger;
  return ThreatState::Safe;
}
}  // namespace

ThreatState assess_threat(const ClosestApproach& ca, const ZoneRadii& radii,
                          const ThreatParams& params, ThreatState previous) {
  radii.validate();
  params.validate();
  UVSWARM_CHECK(ca.d_min_m >= 0.0,  // +inf (the default: no approach) is allowed, NaN is not
                "closest.d_min_m = " << ca.d_min_m << " (allowed: [0, inf])");
  check_finite("closest.range_rate_mps", ca.range_rate_mps);
  // Seed: "Safe Flight (drone moving away)": a neighbour opening faster than
  // min_opening_rate_mps with its closest approach now is safe.
  const bool away = ca.diverging && ca.range_rate_mps >= params.min_opening_rate_mps;
  const ThreatState raw = away ? ThreatState::Safe : level(ca.d_min_m, radii.R1_m, radii.R2_m);
  if (raw >= previous) return raw;  // escalate at once
  // De-escalate only once d clears the bounds by the hysteresis margin.
  const double h = params.hysteresis_m;
  const ThreatState relaxed =
      away ? ThreatState::Safe : level(ca.d_min_m, radii.R1_m + h, radii.R2_m + h);
  return std::min(previous, relaxed);
}

void LinkParams::validate() const {
  check_nonnegative("setup_time_s", setup_time_s);
  check_nonnegative("timeout_s", timeout_s);
}

LinkState LinkStateMachine::update(Zone z, double t_s, const LinkParams& params) {
  check_finite("t_s", t_s);
  params.validate();
  const bool visible = z != Zone::OutOfRange;
  if (visible) last_seen_s = t_s;
  if (!visible && t_s - last_seen_s > params.timeout_s) {
    if (state != LinkState::None) since_s = t_s;
    state = LinkState::None;
    return state;
  }
  switch (state) {
    case LinkState::None:
      if (visible) { state = LinkState::Detected; since_s = t_s; }
      break;
    case LinkState::Detected:  // detected over λ3: start the handshake
      if (visible) { state = LinkState::LinkSetup; since_s = t_s; }
      break;
    case LinkState::LinkSetup:
      if (t_s - since_s >= params.setup_time_s) { state = LinkState::Connected; since_s = t_s; }
      break;
    case LinkState::Connected:
      break;
  }
  return state;
}

}  // namespace uvswarm
