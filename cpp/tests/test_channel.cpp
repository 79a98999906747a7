// Channel power models and Lambert-W ranging against closed forms and the numeric inverse.
#include <random>

#include "check_test.hpp"
#include "uvswarm/channel.hpp"

using namespace uvswarm;

static void test_round_trip(ChannelParams ch) {
  for (double r = 0.1; r <= 500.0; r *= 1.07) {
    const double pr = received_power_W(ch, r);
    const double back = range_from_power_m(ch, pr);
    EXPECT_NEAR(back / r, 1.0, 1e-10);
    const double num = range_from_power_numeric_m(ch.amplitude_A(), ch.decay_B_per_m(),
                                                  ch.exponent_alpha(), pr);
    EXPECT_NEAR(num / r, 1.0, 1e-10);
  }
}

int main() {
  ChannelParams los;
  // LOS closed form Pr = Pt·Ar·cosψ·e^{−Ke r}/(4π r²)
  const double r = 37.0, ke = los.atmosphere.Ke_per_m();
  EXPECT_NEAR(received_power_W(los, r) /
                  (los.Pt_W * los.Ar_m2 * std::exp(-ke * r) / (4 * kPi * r * r)), 1.0, 1e-14);
  // LOS inverse r = (2/Ke)·W0((Ke/2)·sqrt(K/Pr)): check against the explicit formula's defining
  // identity r·e^{Ke r/2} = sqrt(K/Pr).
  const double pr = received_power_W(los, r);
  const double rr = range_from_power_m(los, pr);
  const double K = los.Pt_W * los.Ar_m2 / (4 * kPi);
  EXPECT_NEAR(rr * std::exp(ke * rr / 2) / std::sqrt(K / pr), 1.0, 1e-12);
  test_round_trip(los);

  ChannelParams nlos;
  nlos.model = ChannelModel::NLOS;
  test_round_trip(nlos);
  // NLOS alpha = 1: r = W0(A·B/Pr)/B ⇔ r·e^{B r} = A/Pr
  const double pn = received_power_W(nlos, 80.0);
  const double rn = range_from_power_m(nlos, pn);
  EXPECT_NEAR(rn * std::exp(nlos.decay_B_per_m() * rn) * pn / nlos.amplitude_A(), 1.0, 1e-12);
  for (double a : {0.4, 0.8, 1.5, 2.4}) {
    nlos.nlos.alpha = a;
    test_round_trip(nlos);
  }
  // Extremes: tiny power (overflowing W0 argument) → numeric fallback, finite result.
  nlos.nlos.alpha = 0.4;
  const double far = range_from_power_m(nlos, 1e-300);
  EXPECT_TRUE(std::isfinite(far) && far > 1e3);
  // check in logs (Pr itself underflows): ln A − B r − α ln r = ln Pr
  EXPECT_NEAR(std::log(nlos.amplitude_A()) - nlos.decay_B_per_m() * far - 0.4 * std::log(far),
              std::log(1e-300), 1e-9);
  // Huge power → tiny range.
  EXPECT_TRUE(range_from_power_m(los, 1e6) < 1e-3);
  // Bad powers.
  EXPECT_THROWS(range_from_power_m(los, 0.0), std::invalid_argument);
  EXPECT_THROWS(range_from_power_m(los, -1.0), std::invalid_argument);
  EXPECT_THROWS(range_from_power_m(los, std::nan("")), std::invalid_argument);
  // Validation names the field.
  ChannelParams bad;
  bad.Ar_m2 = -1;
  try { bad.validate(); EXPECT_TRUE(false); } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(std::string(e.what()).find("Ar_m2") != std::string::npos);
  }
  bad = ChannelParams{};
  bad.atmosphere.Ka_per_m = std::nan("");
  EXPECT_THROWS(bad.validate(), std::invalid_argument);

  // Detection ranges and calibrated defaults.
  const ChannelSet set = ChannelSet::defaults();
  const ZoneRadii z = zone_radii_from_channels(set);
  EXPECT_NEAR(z.R1_m, 10.0, 1e-9);
  EXPECT_NEAR(z.R2_m, 30.0, 1e-9);
  EXPECT_NEAR(z.R3_m, 60.0, 1e-9);
  EXPECT_NEAR(expected_signal_counts(set.lambda3, received_power_W(set.lambda3, 60.0)),
              set.lambda3.threshold_counts, 1e-6);
  EXPECT_THROWS(set.by_name("lambda9"), std::invalid_argument);

  // Noisy ranging: unbiased-ish and σ consistent with the empirical spread.
  std::mt19937_64 rng(42);
  const ChannelParams& c3 = set.lambda3;
  for (double rt : {5.0, 20.0, 45.0}) {
    double s = 0, s2 = 0, sig = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      RangeEstimate e = measure_range(c3, rt, rng);
      EXPECT_TRUE(e.detected);
      s += e.range_m; s2 += e.range_m * e.range_m; sig += e.sigma_m;
    }
    const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean), msig = sig / n;
    EXPECT_NEAR(mean / rt, 1.0, 0.02);
    EXPECT_NEAR(sd / msig, 1.0, 0.15);
  }
  // Beyond the detection range: mostly undetected.
  int det = 0;
  for (int i = 0; i < 1000; ++i) det += measure_range(c3, 90.0, rng).detected ? 1 : 0;
  EXPECT_TRUE(det < 50);

  // Seed form: dimensionally inconsistent, differs from the physical inverse.
  const double rs = seed_form_range_m(los.Pt_W, los.Ar_m2, ke, pr);
  EXPECT_TRUE(std::isfinite(rs) && std::abs(rs - r) > 1.0);
  // Issue 12: these spun forever (unbounded bracket search lost to rounding); now the range
  // (e^{-2.3e20} m, e^{-6.9e299} m) is reported as not representable.
  EXPECT_THROWS(range_from_power_numeric_m(1e-9, 1e-3, 1e-20, 1e-8), std::domain_error);
  EXPECT_THROWS(range_from_power_numeric_m(1.0, 0.0, 1e-300, 2.0), std::domain_error);
  EXPECT_NEAR(range_from_power_numeric_m(1.0, 0.0, 2.0, 1.0 / 400.0), 20.0, 1e-12);
  {  // a denormal extinction coefficient is rejected, not turned into inf / NaN ranges
    ChannelParams ch;
    ch.atmosphere.Kr_per_m = ch.atmosphere.Km_per_m = 0.0;
    ch.atmosphere.Ka_per_m = 1e-308;
    EXPECT_THROWS(detection_range_m(ch), std::invalid_argument);
  }
  return uvswarm_test::report("test_channel");
}
