#pragma once
/// @file channel.hpp
/// @brief Wireless UV channel: received power (LOS and simplified NLOS single scatter), range
/// inversion with the Lambert W function, Poisson photon-counting detector noise, detection
/// range and fence radii from channel sensitivity.
///
/// Equations (docs/algorithm.md §2):
///  LOS   Pr = Pt·Ar·cosψ·exp(−Ke·r)/(4π r²)                      (α = 2, A = Pt·Ar·cosψ/4π, B = Ke)
///  NLOS  Pr = A·exp(−B·r)/r^α, narrow-beam single scatter (B and the 1/r law of Xu et al.
///        2008; their printed prefactor is ≈ sinθs/(4π³) of the integral, see algorithm.md §2):
///        A = Pt·Ar·Ks·P(θs)·φr / sinθt,
///        B = Ke·(sinθt + sinθr)/sin(θt+θr),  θs = θt + θr,  α = 1 in the closed form.
///  Inverse for any α > 0:  r^α·e^{B r} = A/Pr  ⇒  r = (α/B)·W0((B/α)·(A/Pr)^{1/α})
///        (LOS: r = (2/Ke)·W0((Ke/2)·sqrt(K/Pr)); NLOS α=1: r = W0(A·B/Pr)/B).
///  Seed's printed form (units do not close; comparison only): ρ = sqrt(X·W0(X)), X = Pt·Ar·Ke/Pr.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "uvswarm/fence.hpp"

namespace uvswarm {

enum class ChannelModel { LOS = 0, NLOS = 1 };

/// Extinction Ke = Ka + Ks, Ks = Kr + Km (Rayleigh + Mie), per metre. Defaults: Xu/Chen's
/// solar-blind values Ka = 0.802, Kr = 0.266, Km = 0.284 per km.
struct Atmosphere {
  double Ka_per_m = 0.802e-3;
  double Kr_per_m = 0.266e-3;
  double Km_per_m = 0.284e-3;
  double gamma = 0.017;  ///< Rayleigh depolarisation parameter
  double g = 0.72;       ///< Mie asymmetry (generalised Henyey–Greenstein)
  double f = 0.5;        ///< Mie HG correction weight
  double Ke_per_m() const { return Ka_per_m + Kr_per_m + Km_per_m; }
  double Ks_per_m() const { return Kr_per_m + Km_per_m; }
  void validate() const;
};

/// Non-line-of-sight geometry (single scatter, coplanar).
struct NlosGeometry {
  double theta_t_rad = 0.5235987755982988;  ///< transmitter elevation (30°)
  double theta_r_rad = 0.5235987755982988;  ///< receiver elevation (30°)
  double phi_t_rad = 0.2617993877991494;    ///< transmitter full beam divergence (15°)
  double phi_r_rad = 0.5235987755982988;    ///< receiver full field of view (30°)
  double alpha = 1.0;                       ///< path-loss exponent (1 = closed form of Xu 2008)
  void validate() const;
};

/// One wavelength channel (λ1, λ2 or λ3) of the fence: transmitter, atmosphere, detector.
struct ChannelParams {
  std::string name = "lambda3";
  double wavelength_nm = 265.0;       ///< solar-blind band [250, 280] nm
  ChannelModel model = ChannelModel::LOS;
  double Pt_W = 0.01;                 ///< optical transmit power [W]
  double Ar_m2 = 1.77e-4;             ///< receiver aperture (15 mm PMT) [m²]
  double psi_rad = 0.0;               ///< LOS incidence angle ψ [rad], [0, π/2)
  Atmosphere atmosphere;
  NlosGeometry nlos;
  double eta = 0.2;                   ///< detector quantum efficiency (0, 1]
  double T_int_s = 1e-4;              ///< photon-counting integration time [s]
  double dark_rate_cps = 1000.0;      ///< dark-count rate [counts/s]
  double threshold_counts = 50.0;     ///< detection threshold on expected signal counts
  double power_jitter_rel = 0.02;     ///< lognormal σ of received power (turbulence, pointing)
  /// Throws std::invalid_argument naming the bad field and its allowed range.
  void validate() const;
  /// Model amplitude A [W·m^α], decay B [1/m] and exponent α of Pr = A·e^{−B r}/r^α.
  double amplitude_A() const;
  double decay_B_per_m() const;
  double exponent_alpha() const;
  /// Energy of one photon h·c/λ [J].
  double photon_energy_J() const;
};

/// Mixed Rayleigh + Mie scattering phase function P(θs) [1/sr] (Xu et al. 2008).
double phase_function(const Atmosphere& atm, double theta_s_rad);

/// Received power at range r [W] for the channel's model. r > 0.
double received_power_W(const ChannelParams& ch, double r_m);
/// dPr/dr [W/m] (for the delta-method range σ).
double received_power_slope_W_per_m(const ChannelParams& ch, double r_m);

/// Range from received power through the closed-form Lambert-W inverse (any α > 0).
/// Pr must be finite and > 0 (std::invalid_argument otherwise). Where the W0 argument
/// overflows (Pr → 0 with small α) the log-domain numeric inverse is used.
double range_from_power_m(const ChannelParams& ch, double Pr_W);
/// Vectorised inverse over n powers.
void range_from_power_m(const ChannelParams& ch, const double* Pr_W, double* r_m, std::size_t n);
/// Numeric inverse of Pr = A e^{−Br}/r^α in log space (safeguarded Newton on u = ln r);
/// independent of Lambert W: the cross-check and the overflow fallback.
double range_from_power_numeric_m(double A, double B_per_m, double alpha, double Pr_W);
/// The seed's printed formula ρ = sqrt(X·W0(X)), X = Pt·Ar·Ke/Pr (dimensionally inconsistent;
/// kept for comparison only).
double seed_form_range_m(double Pt_W, double Ar_m2, double Ke_per_m, double Pr_W);

/// Expected signal counts in one integration: Pr·T·η/(hc/λ).
double expected_signal_counts(const ChannelParams& ch, double Pr_W);

/// Result of one noisy ranging.
struct RangeEstimate {
  bool detected = false;     ///< signal counts above threshold
  double range_m = 0.0;      ///< estimated range (valid if detected)
  double sigma_m = 0.0;      ///< 1-σ range uncertainty (delta method)
  double counts = 0.0;       ///< total counts observed (signal + dark)
};

/// Range (and σ) from an observed total count n: P̂r = (n − N_dark)·E/(T·η); σ_P from Poisson
/// (√n) and jitter; σ_r = σ_P/|dPr/dr|.
RangeEstimate range_from_counts(const ChannelParams& ch, double counts);
/// One noisy measurement at true range r: jittered power, Poisson counts, inversion.
RangeEstimate measure_range(const ChannelParams& ch, double true_range_m, std::mt19937_64& rng);

/// Range at which expected signal counts fall to the detection threshold [m].
double detection_range_m(const ChannelParams& ch);
/// Transmit power that puts the detection range at R [W] (calibration helper).
double pt_for_detection_range_W(const ChannelParams& ch, double R_m);

/// The fence's three channels: λ1 (link establishment, R1), λ2 (communication, R2),
/// λ3 (warning, R3).
struct ChannelSet {
  ChannelParams lambda1, lambda2, lambda3;
  /// Defaults calibrated so that detection ranges are 10, 30 and 60 m.
  static ChannelSet defaults();
  /// By name "lambda1" | "lambda2" | "lambda3"; throws std::invalid_argument otherwise.
  const ChannelParams& by_name(const std::string& name) const;
  void validate() const;
};

/// R1, R2, R3 as each channel's detection range (validated to be increasing).
ZoneRadii zone_radii_from_channels(const ChannelSet& set);

}  // namespace uvswarm
