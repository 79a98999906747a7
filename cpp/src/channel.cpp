/// @file channel.cpp
/// @brief UV channel power models, Lambert-W range inversion, photon-counting noise.
#include "uvswarm/channel.hpp"

#include <algorithm>
#include <boost/math/special_functions/lambert_w.hpp>
#include <limits>

#include "uvswarm/check.hpp"
#include "uvswarm/poisson.hpp"

namespace uvswarm {
namespace {

constexpr double kPlanck_Js = 6.62607015e-34;
constexpr double kLight_mps = 299792458.0;
/// ln of the smallest / largest range the numeric inverse reports [ln m]: 1e-300 m .. 1e300 m
/// (outside, r = e^u under- or overflows a double; no physical UV link is near either end).
constexpr double kLnRmin_m = -690.7755278982137;
constexpr double kLnRmax_m = 690.7755278982137;
constexpr double kMinK_per_m = 1e-12;
constexpr double kMaxK_per_m = 10.0;

/// An extinction coefficient is 0 (absent) or in [kMinK_per_m, kMaxK_per_m]: below 1e-12 /m
/// the term changes no range below 1e9 m, and a denormal one (1e-308) made α/B overflow to inf
/// in the Lambert-W inverse; above 10 /m (visibility < 0.4 m) no UV link exists.
void check_extinction(const char* field, double k_per_m) {
  if (k_per_m == 0.0) return;
  UVSWARM_CHECK(std::isfinite(k_per_m) && k_per_m >= kMinK_per_m && k_per_m <= kMaxK_per_m,
                field << " = " << k_per_m << " (allowed: 0 or [" << kMinK_per_m << ", "
                      << kMaxK_per_m << "] per m)");
}

}  // namespace

void Atmosphere::validate() const {
  check_extinction("Ka_per_m", Ka_per_m);
  check_extinction("Kr_per_m", Kr_per_m);
  check_extinction("Km_per_m", Km_per_m);
  check_range("gamma", gamma, 0.0, 1.0);
  check_range("g", g, -1.0, 1.0, true, true);
  check_range("f", f, 0.0, 1.0);
}

void NlosGeometry::validate() const {
  check_range("theta_t_rad", theta_t_rad, 0.0, kPi / 2, true, false);
  check_range("theta_r_rad", theta_r_rad, 0.0, kPi / 2, true, false);
  check_range("phi_t_rad", phi_t_rad, 0.0, kPi, true, false);
  check_range("phi_r_rad", phi_r_rad, 0.0, kPi, true, false);
  check_range("alpha", alpha, 0.0, 10.0, true, false);
}

void ChannelParams::validate() const {
  check_range("wavelength_nm", wavelength_nm, 200.0, 300.0);
  check_positive("Pt_W", Pt_W);
  check_positive("Ar_m2", Ar_m2);
  check_range("psi_rad", psi_rad, 0.0, kPi / 2, false, true);
  atmosphere.validate();
  if (model == ChannelModel::NLOS) {
    nlos.validate();
    UVSWARM_CHECK(atmosphere.Ks_per_m() > 0.0,
                  "Kr_per_m + Km_per_m = 0: the NLOS model needs scattering (allowed: > 0)");
  }
  check_range("eta", eta, 0.0, 1.0, true, false);
  check_positive("T_int_s", T_int_s);
  check_nonnegative("dark_rate_cps", dark_rate_cps);
  check_positive("threshold_counts", threshold_counts);
  check_range("power_jitter_rel", power_jitter_rel, 0.0, 1.0);
}

double phase_function(const Atmosphere& atm, double theta_s_rad) {
  atm.validate();
  check_finite("theta_s_rad", theta_s_rad);
  const double c = std::cos(theta_s_rad);
  const double gm = atm.gamma, g = atm.g;
  const double p_ray = 3.0 * (1.0 + 3.0 * gm + (1.0 - gm) * c * c) / (16.0 * kPi * (1.0 + 2.0 * gm));
  const double p_mie = (1.0 - g * g) / (4.0 * kPi) *
                       (1.0 / std::pow(1.0 + g * g - 2.0 * g * c, 1.5) +
                        atm.f * 0.5 * (3.0 * c * c - 1.0) / std::pow(1.0 + g * g, 1.5));
  const double ks = atm.Ks_per_m();
  if (ks <= 0.0) return 0.0;
  return (atm.Kr_per_m * p_ray + atm.Km_per_m * p_mie) / ks;
}

double ChannelParams::amplitude_A() const {
  if (model == ChannelModel::LOS) return Pt_W * Ar_m2 * std::cos(psi_rad) / (4.0 * kPi);
  // Narrow-beam single scatter (docs/algorithm.md §2): irradiance Pt·e^{−Ke r1}/(Ωt r1²) on
  // the common volume V ≈ Ωt r1²·r2 φr/sinθs, scattered Ks·P(θs)·V per sr, collected Ar/r2²,
  // r2 = r·sinθt/sinθs. Xu et al. (2008)'s printed prefactor φt²·sinθs/(32π³(1−cos(φt/2)))
  // is ≈ sinθs/(4π³) of this (143× below a direct numerical integral at the defaults:
  // tests/test_bad_inputs_nlos.py), so it is not used.
  const NlosGeometry& q = nlos;
  const double ts = q.theta_t_rad + q.theta_r_rad;
  return Pt_W * Ar_m2 * atmosphere.Ks_per_m() * phase_function(atmosphere, ts) * q.phi_r_rad /
         std::sin(q.theta_t_rad);
}

double ChannelParams::decay_B_per_m() const {
  const double ke = atmosphere.Ke_per_m();
  if (model == ChannelModel::LOS) return ke;
  const NlosGeometry& q = nlos;
  return ke * (std::sin(q.theta_t_rad) + std::sin(q.theta_r_rad)) /
         std::sin(q.theta_t_rad + q.theta_r_rad);
}

double ChannelParams::exponent_alpha() const { return model == ChannelModel::LOS ? 2.0 : nlos.alpha; }

double ChannelParams::photon_energy_J() const {
  return kPlanck_Js * kLight_mps / (wavelength_nm * 1e-9);
}

double received_power_W(const ChannelParams& ch, double r_m) {
  check_positive("r_m", r_m);
  return ch.amplitude_A() * std::exp(-ch.decay_B_per_m() * r_m) / std::pow(r_m, ch.exponent_alpha());
}

double received_power_slope_W_per_m(const ChannelParams& ch, double r_m) {
  // d/dr [A e^{-Br} r^{-α}] = −Pr·(α/r + B)
  return -received_power_W(ch, r_m) * (ch.exponent_alpha() / r_m + ch.decay_B_per_m());
}

double range_from_power_numeric_m(double A, double B_per_m, double alpha, double Pr_W) {
  check_positive("A", A);
  check_nonnegative("B_per_m", B_per_m);
  check_positive("alpha", alpha);
  check_positive("Pr_W", Pr_W);
  // Solve h(u) = α·u + B·e^u − L = 0 with u = ln r, L = ln(A/Pr); h' = α + B e^u > 0, so the
  // root is unique. A double r = e^u exists only for u in [kLnRmin, kLnRmax]: bracket there
  // (a fixed, finite interval, so the loop below is bounded: no unbounded bracket search,
  // which used to spin forever when α·u lost the +1 steps to rounding, e.g. α = 1e-20).
  const double L = std::log(A) - std::log(Pr_W);
  auto h = [&](double u) { return alpha * u + B_per_m * std::exp(u) - L; };
  double lo = kLnRmin_m, hi = kLnRmax_m;
  UVSWARM_CHECK_DOMAIN(h(lo) < 0.0, "range_from_power_numeric: A = " << A << ", B_per_m = "
                           << B_per_m << ", alpha = " << alpha << ", Pr_W = " << Pr_W
                           << " give a range below " << std::exp(kLnRmin_m)
                           << " m (not representable: Pr_W must be well below A)");
  UVSWARM_CHECK_DOMAIN(h(hi) >= 0.0, "range_from_power_numeric: A = " << A << ", B_per_m = "
                           << B_per_m << ", alpha = " << alpha << ", Pr_W = " << Pr_W
                           << " give a range above " << std::exp(kLnRmax_m)
                           << " m (not representable)");
  double u = B_per_m > 0.0 ? std::min(hi, std::max(lo, std::log(std::max(L, 1.0) / B_per_m)))
                           : std::min(hi, std::max(lo, L / alpha));
  // Safeguarded Newton: at most ~60 bisections halve [lo, hi] to 1e-15, so 200 always ends.
  for (int it = 0; it < 200; ++it) {
    const double eu = std::exp(u);
    const double hu = alpha * u + B_per_m * eu - L;
    if (hu >= 0.0) hi = u; else lo = u;
    double un = u - hu / (alpha + B_per_m * eu);
    if (!(un > lo && un < hi)) un = 0.5 * (lo + hi);
    const bool done = std::abs(un - u) <= 1e-15 * std::max(1.0, std::abs(u));
    u = un;
    if (done || hi - lo <= 1e-15 * std::max(1.0, std::abs(u))) break;
  }
  return std::exp(u);
}

namespace {
/// The inverse's result must be a usable range; never hand back inf, 0 or NaN silently.
double checked_range_m(double r_m, double A, double B, double alpha, double Pr_W) {
  UVSWARM_CHECK_DOMAIN(std::isfinite(r_m) && r_m > 0.0,
                       "range_from_power: Pr_W = " << Pr_W << " with A = " << A << ", B = " << B
                           << " per m, alpha = " << alpha << " gives r = " << r_m
                           << " m (not a representable range)");
  return r_m;
}

double lambert_range_m(double A, double B, double alpha, double c0, double logA, double Pr_W) {
  if (B <= 0.0) return checked_range_m(std::pow(A / Pr_W, 1.0 / alpha), A, B, alpha, Pr_W);
  // r = (α/B)·W0((B/α)·(A/Pr)^{1/α}), computed in logs to avoid overflow of A/Pr.
  const double log_arg = c0 + (logA - std::log(Pr_W)) / alpha;
  if (log_arg > 700.0) return range_from_power_numeric_m(A, B, alpha, Pr_W);
  return checked_range_m((alpha / B) * boost::math::lambert_w0(std::exp(log_arg)), A, B, alpha,
                         Pr_W);
}
}  // namespace

double range_from_power_m(const ChannelParams& ch, double Pr_W) {
  if (!(std::isfinite(Pr_W) && Pr_W > 0.0)) {
    std::ostringstream os;
    os << "Pr_W = " << Pr_W << " (allowed: finite and > 0; 0 means no signal, range unbounded)";
    throw std::invalid_argument(os.str());
  }
  const double A = ch.amplitude_A(), B = ch.decay_B_per_m(), alpha = ch.exponent_alpha();
  return lambert_range_m(A, B, alpha, std::log(B / alpha), std::log(A), Pr_W);
}

void range_from_power_m(const ChannelParams& ch, const double* Pr_W, double* r_m, std::size_t n) {
  const double A = ch.amplitude_A(), B = ch.decay_B_per_m(), alpha = ch.exponent_alpha();
  const double logA = std::log(A), c0 = std::log(B / alpha);
  for (std::size_t i = 0; i < n; ++i) {
    const double p = Pr_W[i];
    r_m[i] = std::isfinite(p) && p > 0.0 ? lambert_range_m(A, B, alpha, c0, logA, p)
                                         : range_from_power_m(ch, p);  // throws the message
  }
}

double seed_form_range_m(double Pt_W, double Ar_m2, double Ke_per_m, double Pr_W) {
  check_positive("Pt_W", Pt_W);
  check_positive("Ar_m2", Ar_m2);
  check_positive("Ke_per_m", Ke_per_m);
  check_positive("Pr_W", Pr_W);
  const double X = Pt_W * Ar_m2 * Ke_per_m / Pr_W;
  return std::sqrt(X * boost::math::lambert_w0(X));
}

double expected_signal_counts(const ChannelParams& ch, double Pr_W) {
  check_nonnegative("Pr_W", Pr_W);
  return Pr_W * ch.T_int_s * ch.eta / ch.photon_energy_J();
}

RangeEstimate range_from_counts(const ChannelParams& ch, double counts) {
  check_nonnegative("counts", counts);
  RangeEstimate out;
  out.counts = counts;
  const double dark = ch.dark_rate_cps * ch.T_int_s;
  const double signal = counts - dark;
  if (signal < ch.threshold_counts) return out;  // not detected
  const double per_count_W = ch.photon_energy_J() / (ch.T_int_s * ch.eta);
  const double Pr = signal * per_count_W;
  out.detected = true;
  out.range_m = range_from_power_m(ch, Pr);
  const double rel_poisson = std::sqrt(counts) / signal;
  const double rel = std::sqrt(rel_poisson * rel_poisson + ch.power_jitter_rel * ch.power_jitter_rel);
  // σ_r = σ_P / |dPr/dr| = (σ_P/Pr) / (α/r + B)
  out.sigma_m = rel / (ch.exponent_alpha() / out.range_m + ch.decay_B_per_m());
  return out;
}

RangeEstimate measure_range(const ChannelParams& ch, double true_range_m, std::mt19937_64& rng) {
  check_positive("true_range_m", true_range_m);
  double Pr = received_power_W(ch, true_range_m);
  if (ch.power_jitter_rel > 0.0) {
    std::normal_distribution<double> n01(0.0, 1.0);
    const double s = ch.power_jitter_rel;
    Pr *= std::exp(s * n01(rng) - 0.5 * s * s);  // unit-mean lognormal
  }
  const double mean = expected_signal_counts(ch, Pr) + ch.dark_rate_cps * ch.T_int_s;
  double counts;
  if (mean < 1e7) {
    counts = double(sample_poisson(mean, rng));  // thread-safe (no global signgam)
  } else {  // normal approximation, exact enough and avoids integer overflow
    std::normal_distribution<double> nd(mean, std::sqrt(mean));
    counts = std::max(0.0, std::round(nd(rng)));
  }
  return range_from_counts(ch, counts);
}

double detection_range_m(const ChannelParams& ch) {
  ch.validate();
  const double Pr_thr = ch.threshold_counts * ch.photon_energy_J() / (ch.T_int_s * ch.eta);
  return range_from_power_m(ch, Pr_thr);
}

double pt_for_detection_range_W(const ChannelParams& ch, double R_m) {
  check_positive("R_m", R_m);
  // Pr ∝ Pt: scale Pt so that Pr(R) equals the threshold power.
  ChannelParams c = ch;
  c.Pt_W = 1.0;
  c.validate();
  const double Pr_thr = c.threshold_counts * c.photon_energy_J() / (c.T_int_s * c.eta);
  const double Pt_W = Pr_thr / received_power_W(c, R_m);
  // A huge R (1e308) underflows Pr to 0 and a tiny one (1e-300) overflows it: Pt would be
  // inf or 0, which ChannelParams::validate later reports without naming R.
  UVSWARM_CHECK(std::isfinite(Pt_W) && Pt_W > 0.0 && Pt_W < 1e30,
                "R_m = " << R_m << " needs a transmit power Pt_W = " << Pt_W
                         << " W (allowed: a detection range whose Pt_W is finite, > 0 and < 1e30)");
  return Pt_W;
}

ChannelSet ChannelSet::defaults() {
  ChannelSet s;
  s.lambda1.name = "lambda1";
  s.lambda1.wavelength_nm = 255.0;
  s.lambda2.name = "lambda2";
  s.lambda2.wavelength_nm = 265.0;
  s.lambda3.name = "lambda3";
  s.lambda3.wavelength_nm = 275.0;
  s.lambda1.Pt_W = pt_for_detection_range_W(s.lambda1, 10.0);
  s.lambda2.Pt_W = pt_for_detection_range_W(s.lambda2, 30.0);
  s.lambda3.Pt_W = pt_for_detection_range_W(s.lambda3, 60.0);
  return s;
}

const ChannelParams& ChannelSet::by_name(const std::string& name) const {
  if (name == "lambda1") return lambda1;
  if (name == "lambda2") return lambda2;
  if (name == "lambda3") return lambda3;
  throw std::invalid_argument("unknown channel name '" + name +
                              "' (allowed: lambda1, lambda2, lambda3)");
}

void ChannelSet::validate() const {
  lambda1.validate();
  lambda2.validate();
  lambda3.validate();
}

ZoneRadii zone_radii_from_channels(const ChannelSet& set) {
  ZoneRadii z;
  z.R1_m = detection_range_m(set.lambda1);
  z.R2_m = detection_range_m(set.lambda2);
  z.R3_m = detection_range_m(set.lambda3);
  z.validate();
  return z;
}

}  // namespace uvswarm
